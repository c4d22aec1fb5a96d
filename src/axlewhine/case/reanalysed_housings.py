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

from .housing import housing_geometry
from .housing_fe import housing_fe_model
from .housing_reanalysis import entries

log = logging.getLogger(__name__)

#: Agreement of the recomputed baseline basis with the stored modal inputs, whose band ATVs the
#: reanalysis reuses: frequencies and master values to this relative tolerance (the same code on
#: the same mesh; only the eigen-solver's round-off and the modes' signs differ).
BASIS_TOLERANCE = 1e-5


def aligned_basis(model: HousingModel, basis: ResponseBasis, stored: dict) -> np.ndarray:
    """The basis [modes, residual shapes] in the reduced coordinates, (n_q, n_b), each mode's
    sign that of the stored modal inputs (whose ATVs the study reuses); raises when the
    recomputed basis is not the stored one."""
    masters = model.master_dofs.ravel()
    freqs, ref = np.asarray(stored["mode_frequencies_hz"]), np.asarray(stored["master_shapes"])
    f = basis.modes.frequencies_hz
    if f.shape != freqs.shape or np.abs(f / freqs - 1.0).max() > BASIS_TOLERANCE:
        raise ValueError(
            f"housing reanalysis: the recomputed basis has {f.size} modes, the stored "
            f"modal inputs {freqs.size} (or their frequencies differ by more than "
            f"{BASIS_TOLERANCE}): rerun rule housing_modes"
        )
    shapes = basis.modes.shapes
    mine = shapes[masters].T  # (n_modes, 24)
    sign = np.where(np.einsum("ij,ij->i", mine, ref) < 0.0, -1.0, 1.0)
    err = np.linalg.norm(sign[:, None] * mine - ref, axis=1) / np.linalg.norm(ref, axis=1)
    res = basis.transfer.residual
    err_r = np.abs(res[masters] - stored["master_residual"]).max() / np.abs(res[masters]).max()
    if err.max() > BASIS_TOLERANCE or err_r > BASIS_TOLERANCE:
        raise ValueError(
            f"housing reanalysis: recomputed modes differ from the stored ones at the "
            f"sleeve DOFs by {err.max():.2e} (residual {err_r:.2e}) > "
            f"{BASIS_TOLERANCE} (a repeated frequency?): cannot reuse the band ATVs"
        )
    return np.hstack([shapes * sign, res])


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
