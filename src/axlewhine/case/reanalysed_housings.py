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
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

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
        time [s] from its morphed model's readiness (each model but the first is assembled on a
        second thread during the entry before).
    """
    mesh = model.mesh
    g = housing_geometry(params)
    cutoff = params["housing"]["response_cutoff_hz"]
    masters = model.master_dofs.ravel()
    _, N, areas = skin_operators(model)
    baseline = _Baseline(model, T, np.asarray(eigenvalues), masters, spd_solver(model.K), off_basis(T, model.M), N,
                         times(N, T), areas)
    fields = {k: morph_field(mesh, g, k) for k in keys}
    todo = entries(keys, steps)
    arrays = {"keys": np.array([k for k, _ in todo]), "factors": np.array([f for _, f in todo])}
    summary = []

    def assemble(e: int):
        key, factor = todo[e]
        return _morphed_model(params, mesh, fields[key], key, factor)

    # the next entry's morphed model is assembled on a second thread while this one is
    # reanalysed: the assembly (scikit-fem, scipy.sparse) runs on one core, the solve and the
    # products on both
    with ThreadPoolExecutor(max_workers=1) as pool:
        pending = pool.submit(assemble, 0)
        for e, (key, factor) in enumerate(todo):
            t0 = time.perf_counter()
            m, quality = pending.result()
            if e + 1 < len(todo):
                pending = pool.submit(assemble, e + 1)
            r, n_enrichment, errors = _reanalysed(baseline, m, cutoff)
            del m
            n_k = r.frequencies_hz.size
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
                    "n_enrichment": n_enrichment,
                    "skin_fit_error_max": float(errors[:n_k].max()),
                    "skin_fit_error_median": float(np.median(errors[:n_k])),
                    "skin_fit_error_residual_max": float(errors[n_k:].max()),
                    "min_volume_ratio": quality,
                    "seconds": time.perf_counter() - t0,
                }
            )
            log.info(
                "%s x %.3f: %d Ritz modes to %.0f Hz on %d + %d vectors, skin fit %.2e (median %.2e), "
                "min volume ratio %.3f, %.1f s (its model assembled beside the entry before)",
                key,
                factor,
                n_k,
                cutoff,
                T.shape[1],
                n_enrichment,
                summary[-1]["skin_fit_error_max"],
                summary[-1]["skin_fit_error_median"],
                quality,
                summary[-1]["seconds"],
            )
    return arrays, summary


@dataclass(frozen=True, eq=False)
class _Baseline:
    """What every entry of :func:`reanalyse` shares: the baseline model, its basis ``T`` and
    modes' ``eigenvalues`` [rad^2/s^2], the loaded DOFs, ``solve`` (K0^-1), ``off`` (the
    projection off the basis), the skin normal operator ``N``, ``N_T`` = N T and the skin's
    vertex ``areas`` [m^2]."""

    model: HousingModel
    T: np.ndarray
    eigenvalues: np.ndarray
    masters: np.ndarray
    solve: Callable
    off: Callable
    N: sp.csr_matrix
    N_T: np.ndarray
    areas: np.ndarray


def _morphed_model(params: dict, mesh, field: np.ndarray, key: str, factor: float) -> tuple[HousingModel, float]:
    """The FE model of the mesh morphed by ``field`` x (``factor`` - 1) [m] and its smallest
    element volume ratio [-]; raises when the morph inverts an element."""
    moved = morphed(mesh, field, factor - 1.0)
    quality = float(volume_ratios(mesh, moved).min())
    if not quality > 0.0:
        raise ValueError(
            f"housing reanalysis: {key} x {factor}: the morph inverts an element "
            f"(volume ratio {quality:.3f}); expected smaller steps"
        )
    return housing_fe_model(moved, params), quality


def _reanalysed(b: _Baseline, m: HousingModel, cutoff: float):
    """One morphed model ``m`` reanalysed on the enriched baseline basis: the
    :class:`~axlewhine.fem.reanalysis.ReanalysedBasis` (its map in the stored basis through the
    skin fit), the number of enrichment vectors and each new vector's skin fit error."""
    T = b.T
    E = enrichment(b.solve, T, b.eigenvalues.size, b.eigenvalues, b.masters, b.model.M, m.K - b.model.K,
                   m.M - b.model.M, b.off)
    N_E = times(b.N, E)
    A, left = output_fit(b.N_T, N_E, b.areas)
    r = reanalysed_basis(np.hstack([T, E]), b.masters, m.K, m.M, cutoff, np.hstack([np.eye(T.shape[1]), A]))
    return r, E.shape[1], skin_fit_errors(b.N_T, N_E, left, r.coordinates, b.areas)
