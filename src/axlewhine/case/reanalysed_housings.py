"""The FE side of the housing parameters of a sensitivity study (rule design_housing_reanalysis):
the stored baseline basis (rule housing_modes' reduced basis, checked against its skin basis),
then each morphed housing assembled and reanalysed on it, enriched with its perturbation's own
shapes (:func:`axlewhine.fem.reanalysis.enrichment`; :mod:`axlewhine.case.housing_reanalysis`
carries the results to the study's bands).

The band ATVs exist per vector of the stored skin basis only. A reanalysed mode is a baseline
part plus an enrichment part; the enrichment vectors' skin normal displacement is written in
the stored skin basis by an area-weighted least-squares fit on the FE skin
(:func:`axlewhine.fem.reanalysis.output_fit`), so the radiation of a reanalysed mode is that of
its skin normal displacement projected onto the stored basis'. The part the fit leaves is not
radiated: per entry, the summary reports it relative to each mode's skin normal displacement
(the error of the BEM reuse). The dynamics (frequencies, shapes at the sleeves) use the whole
enriched basis.
"""

from __future__ import annotations

import logging
import time

import numpy as np
import scipy.sparse as sp

from axlewhine.acoustics.contributions import vertex_areas
from axlewhine.fem.eigen import spd_solver
from axlewhine.fem.reanalysis import enrichment, off_basis, output_fit, reanalysed_basis
from axlewhine.fem.sparse_dense import times
from axlewhine.housing.modes import HousingModel
from axlewhine.housing.morph import morph_field, morphed, volume_ratios
from axlewhine.housing.skin import fe_skin

from .housing import housing_geometry
from .housing_fe import housing_fe_model
from .housing_reanalysis import entries

log = logging.getLogger(__name__)

#: Agreement of the stored reduced basis, at the skin, with the stored skin basis, relative:
#: one job wrote both from the same numbers, so only a mismatched pair of files differs.
BASIS_TOLERANCE = 1e-12


def skin_operators(model: HousingModel) -> tuple[sp.csr_matrix, sp.csr_matrix, np.ndarray]:
    """On the FE skin's vertices (the BEM's input): the map from q to their (x, y, z)
    displacements (3 n_s, n_q), point by point, the map to their outward normal displacement
    (n_s, n_q) (area-weighted vertex normals), and their lumped areas (n_s,) [m^2]."""
    nodes, skin = fe_skin(model.mesh.points, model.mesh.tetra10, model.mesh.groups["skin"])
    P = model.point_operator(nodes)
    n = skin.vertex_normals
    N = sum(sp.diags(n[:, c]) @ P[c::3] for c in range(3)).tocsr()
    return P, N, vertex_areas(skin.points, skin.triangles)


def check_stored_basis(P: sp.csr_matrix, T: np.ndarray, stored: dict) -> None:
    """Raise unless the reduced basis ``T`` (n_q, n_b) is, at the skin (``P`` of
    :func:`skin_operators`), the stored skin basis (``shapes`` (n_b, n_s, 3)) whose band ATVs
    the study reuses, to :data:`BASIS_TOLERANCE`."""
    ref = np.asarray(stored["shapes"]).transpose(1, 2, 0).reshape(-1, np.shape(stored["shapes"])[0])
    if T.shape[0] != P.shape[1] or ref.shape != (P.shape[0], T.shape[1]):
        raise ValueError(
            f"housing reanalysis: the reduced basis {T.shape} and the skin basis {ref.shape} do "
            f"not fit the mesh ({P.shape[1]} DOF, {P.shape[0] // 3} skin points): rerun rule housing_modes"
        )
    own = times(P, T)
    scale = np.linalg.norm(ref, axis=0)
    error = (np.linalg.norm(own - ref, axis=0) / scale).max()
    if not error <= BASIS_TOLERANCE:
        raise ValueError(
            f"housing reanalysis: the reduced basis differs at the skin from the stored skin "
            f"basis by {error:.2e}, expected {BASIS_TOLERANCE}: cannot reuse the band ATVs "
            "(rerun rule housing_modes)"
        )


def skin_fit_errors(N_T: np.ndarray, N_E: np.ndarray, left: np.ndarray, coordinates: np.ndarray, areas) -> np.ndarray:
    """Per reanalysed basis vector, the area-weighted norm of the skin normal displacement the
    stored skin basis cannot express (``left`` (n_s, n_e) per enrichment vector, of
    :func:`~axlewhine.fem.reanalysis.output_fit`) relative to its whole skin normal
    displacement [-], for ``coordinates`` (n_b + n_e, k) in the enriched basis."""
    w = np.sqrt(np.asarray(areas))[:, None]
    n_b = N_T.shape[1]
    whole = w * (N_T @ coordinates[:n_b] + N_E @ coordinates[n_b:])
    return np.linalg.norm(w * (left @ coordinates[n_b:]), axis=0) / np.linalg.norm(whole, axis=0)


def reanalyse(
    params: dict, model: HousingModel, T: np.ndarray, eigenvalues: np.ndarray, keys: tuple[str, ...], steps
) -> tuple[dict, list[dict]]:
    """The reanalysed basis of every (key, factor) of :func:`entries`, each on the baseline
    basis enriched with its own perturbation's shapes (one factorisation of the baseline K, one
    projection off the baseline basis).

    Parameters
    ----------
    params : dict
        The study's first case (housing keys: ``response_cutoff_hz`` [Hz], the geometry [m]).
    model : HousingModel
        The baseline FE model (its mesh [m]).
    T : numpy.ndarray
        Baseline basis in the reduced coordinates, (n_q, n_b): the modes [kg^-1/2], then the
        residual shapes of the 24 sleeve DOFs (rule housing_modes' reduced basis).
    eigenvalues : numpy.ndarray
        The modes' eigenvalues [rad^2/s^2], (n_b - 24,).
    keys : tuple of str
        Housing morph keys.
    steps : sequence of float
        Relative steps [-].

    Returns
    -------
    arrays : dict
        NPZ arrays: ``keys``, ``factors`` and per entry e ``frequencies_hz_e``,
        ``master_shapes_e``, ``basis_map_e`` (:class:`~axlewhine.fem.reanalysis.ReanalysedBasis`).
    summary : list of dict
        Per entry: key, factor, the first ten frequencies [Hz], the number of enrichment
        vectors, the skin fit's error (largest and median over the modes, largest over the
        residual shapes) [-], the smallest element volume ratio of the morphed mesh [-] and the
        time [s].
    """
    mesh = model.mesh
    g = housing_geometry(params)
    cutoff = params["housing"]["response_cutoff_hz"]
    masters = model.master_dofs.ravel()
    n_modes = np.asarray(eigenvalues).size
    _, N, areas = skin_operators(model)
    N_T = times(N, T)
    solve = spd_solver(model.K)
    off = off_basis(T, model.M)
    fields = {k: morph_field(mesh, g, k) for k in keys}
    todo = entries(keys, steps)
    arrays = {"keys": np.array([k for k, _ in todo]), "factors": np.array([f for _, f in todo])}
    summary = []
    for e, (key, factor) in enumerate(todo):
        t0 = time.perf_counter()
        moved = morphed(mesh, fields[key], factor - 1.0)
        quality = float(volume_ratios(mesh, moved).min())
        if not quality > 0.0:
            raise ValueError(
                f"housing reanalysis: {key} x {factor}: the morph inverts an element "
                f"(volume ratio {quality:.3f}); expected smaller steps"
            )
        m = housing_fe_model(moved, params)
        E = enrichment(solve, T, n_modes, eigenvalues, masters, model.M, m.K - model.K, m.M - model.M, off)
        N_E = times(N, E)
        A, left = output_fit(N_T, N_E, areas)
        r = reanalysed_basis(np.hstack([T, E]), masters, m.K, m.M, cutoff, np.hstack([np.eye(T.shape[1]), A]))
        n_k = r.frequencies_hz.size
        errors = skin_fit_errors(N_T, N_E, left, r.coordinates, areas)
        arrays |= {
            f"frequencies_hz_{e}": r.frequencies_hz,
            f"master_shapes_{e}": r.master_shapes,
            f"basis_map_{e}": r.basis_map,
        }
        summary.append(
            {
                "key": key,
                "factor": factor,
                "first_ten_hz": r.frequencies_hz[:10],
                "n_enrichment": E.shape[1],
                "skin_fit_error_max": float(errors[:n_k].max()),
                "skin_fit_error_median": float(np.median(errors[:n_k])),
                "skin_fit_error_residual_max": float(errors[n_k:].max()),
                "min_volume_ratio": quality,
                "seconds": time.perf_counter() - t0,
            }
        )
        log.info(
            "%s x %.3f: %d Ritz modes to %.0f Hz on %d + %d vectors, skin fit %.2e (median %.2e), "
            "min volume ratio %.3f, %.1f s",
            key,
            factor,
            n_k,
            cutoff,
            T.shape[1],
            E.shape[1],
            summary[-1]["skin_fit_error_max"],
            summary[-1]["skin_fit_error_median"],
            quality,
            summary[-1]["seconds"],
        )
    return arrays, summary
