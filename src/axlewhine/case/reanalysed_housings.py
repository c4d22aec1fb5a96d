"""The FE side of the housing parameters of a sensitivity study (rule design_housing_reanalysis):
the baseline response basis checked against the stored one, then each morphed housing assembled
and reanalysed on it (:mod:`axlewhine.case.housing_reanalysis` carries the results to the
study's bands)."""

from __future__ import annotations

import logging
import time

import numpy as np

from axlewhine.fem.reanalysis import reanalysed_basis
from axlewhine.fem.tet_mesh import TetMesh
from axlewhine.housing.modes import HousingModel, ResponseBasis
from axlewhine.housing.morph import morph_field, morphed, volume_ratios
from axlewhine.housing.skin import fe_skin

from .housing import housing_geometry
from .housing_fe import housing_fe_model
from .housing_reanalysis import entries

log = logging.getLogger(__name__)

#: Agreement of the recomputed baseline basis with the stored skin basis, whose band ATVs the
#: reanalysis reuses, relative (the same code on the same mesh: only the eigen-solver's
#: round-off, the modes' signs and rotations within repeated frequencies differ).
BASIS_TOLERANCE = 1e-5


def basis_rotation(own: np.ndarray, stored: np.ndarray) -> np.ndarray:
    """The orthogonal R with own @ R = stored, for two mass-normalised sets of the same modes
    sampled at the same points, (n_out, n_m) each: signs, and rotations within repeated
    frequencies, are the eigen-solver's choice. Raises when no such R fits to
    :data:`BASIS_TOLERANCE` (the two are not the same modes)."""
    R = np.linalg.lstsq(own, stored, rcond=None)[0]
    fit = np.linalg.norm(own @ R - stored) / np.linalg.norm(stored)
    orthogonal = np.abs(R.T @ R - np.eye(R.shape[1])).max()
    if not (fit <= BASIS_TOLERANCE and orthogonal <= BASIS_TOLERANCE):
        raise ValueError(
            f"housing reanalysis: the recomputed modes fit the stored ones to {fit:.2e} "
            f"(orthogonality {orthogonal:.2e}), expected {BASIS_TOLERANCE}: cannot "
            "reuse the band ATVs (rerun rule housing_modes)"
        )
    return R


def aligned_basis(model: HousingModel, basis: ResponseBasis, stored: dict) -> np.ndarray:
    """The basis [modes, residual shapes] in the reduced coordinates, (n_q, n_b), with its modes
    turned onto those of the stored skin basis (:func:`basis_rotation` on the skin), whose band
    ATVs the study reuses; raises when the recomputed basis is not the stored one.

    Parameters
    ----------
    model, basis : HousingModel, ResponseBasis
        The baseline FE model and its recomputed response basis.
    stored : dict
        The skin basis NPZ of rule housing_modes (``shapes`` (n_b, n_s, 3) [m per coordinate]).
    """
    nodes, _ = fe_skin(model.mesh.points, model.mesh.tetra10, model.mesh.groups["skin"])
    own = basis.at(model.point_operator(nodes))  # (3 n_s, n_b), point by point
    ref = np.asarray(stored["shapes"]).transpose(1, 2, 0).reshape(own.shape)
    n = basis.n_modes
    if ref.shape != own.shape:
        raise ValueError(
            f"housing reanalysis: the stored skin basis has shape {ref.shape}, the "
            f"recomputed one {own.shape}: rerun rule housing_modes"
        )
    R = basis_rotation(own[:, :n], ref[:, :n])
    residual = np.linalg.norm(own[:, n:] - ref[:, n:]) / np.linalg.norm(ref[:, n:])
    if not residual <= BASIS_TOLERANCE:
        raise ValueError(
            f"housing reanalysis: the recomputed residual shapes differ from the "
            f"stored ones by {residual:.2e}: cannot reuse the band ATVs"
        )
    return np.hstack([basis.modes.shapes @ R, basis.transfer.residual])


def reanalyse(
    params: dict, mesh: TetMesh, model: HousingModel, T: np.ndarray, keys: tuple[str, ...], steps
) -> tuple[dict, list[dict]]:
    """The reanalysed basis of every (key, factor) of :func:`entries`.

    Parameters
    ----------
    params : dict
        The study's first case (housing keys: ``response_cutoff_hz`` [Hz], the geometry [m]).
    mesh, model : TetMesh, HousingModel
        The baseline mesh [m] and FE model.
    T : numpy.ndarray
        Baseline basis in the reduced coordinates (:func:`aligned_basis`).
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
        Per entry: key, factor, the first ten frequencies [Hz], the smallest element volume
        ratio of the morphed mesh [-] and the time [s].
    """
    g = housing_geometry(params)
    cutoff = params["housing"]["response_cutoff_hz"]
    masters = model.master_dofs.ravel()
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
        r = reanalysed_basis(T, masters, m.K, m.M, cutoff)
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
                "min_volume_ratio": quality,
                "seconds": time.perf_counter() - t0,
            }
        )
        log.info(
            "%s x %.3f: %d Ritz modes to %.0f Hz, min volume ratio %.3f, %.1f s",
            key,
            factor,
            r.frequencies_hz.size,
            cutoff,
            quality,
            summary[-1]["seconds"],
        )
    return arrays, summary
