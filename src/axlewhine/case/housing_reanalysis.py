"""Housing parameters in a sensitivity study: morph the baseline mesh, reanalyse on the baseline
response basis, keep the baseline's BEM.

For each housing key of :data:`axlewhine.housing.morph.MORPH_KEYS` and each relative step, the
baseline mesh is morphed (same topology), K and M are assembled on it and projected onto the
baseline's response basis (:func:`axlewhine.fem.reanalysis.reanalysed_basis`). The new basis
vectors are combinations of the baseline's, so the band ATVs and power matrices of the baseline
skin basis carry over by the same combination (:func:`reanalysed_inputs`): no new eigen-solve,
no new BEM (the FE side, rule design_housing_reanalysis, is
:mod:`axlewhine.case.reanalysed_housings`). The acoustic geometry is held at the baseline: the
wall-thickness morph keeps the outer skin, the rib-height morph moves the rib tips by h x rib
height (1.2 mm at 10 %): a change of the radiating surface of k x 1.2 mm <= 0.09 at 4 kHz, which
enters the radiation impedance only (the surface velocity, which dominates, the reanalysis
carries to first order); it is neglected.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .evaluate import ChainInputs
from .leaves import get


def entries(keys: tuple[str, ...], steps) -> list[tuple[str, float]]:
    """(key, factor) of every reanalysed housing: x (1 - h) and x (1 + h) per step."""
    return [(k, 1.0 + s * h) for k in keys for h in steps for s in (-1.0, 1.0)]


def changed_morph(base: dict, p: dict, keys: tuple[str, ...]) -> tuple[str, float] | None:
    """(key, factor) of the housing key ``p`` changes against ``base`` (None if none)."""
    changed = [(k, float(get(p, k)) / float(get(base, k))) for k in keys if get(p, k) != get(base, k)]
    if len(changed) > 1:
        raise ValueError(f"housing reanalysis: one housing key at a time, got {changed}")
    return changed[0] if changed else None


def reanalysed_inputs(cached: ChainInputs, arrays: dict, key: str, factor: float) -> ChainInputs:
    """``cached`` with the housing of ``key`` x ``factor``: its modal inputs (Ritz modes at the
    sleeve DOFs, baseline damping) and the baseline bands' skin shapes, ATVs and power matrices
    carried to its basis (A S, S^T W S for the basis map S)."""
    hit = np.flatnonzero((arrays["keys"] == key) & np.isclose(arrays["factors"], factor, rtol=0.0, atol=1e-12))
    if hit.size != 1:
        raise KeyError(f"housing reanalysis: no reanalysed housing for {key} x {factor!r}")
    e = int(hit[0])
    S = arrays[f"basis_map_{e}"]
    modal = {
        "master_shapes": arrays[f"master_shapes_{e}"],
        "mode_frequencies_hz": arrays[f"frequencies_hz_{e}"],
        "damping_ratio": cached.modal_inputs["damping_ratio"],
    }
    bands = [
        {
            **b,
            "microphone_atv": b["microphone_atv"] @ S,
            "grid_atv": b["grid_atv"] @ S,
            "surface_atv": b["surface_atv"] @ S,
            "normal_shapes": b["normal_shapes"] @ S,
            "power_matrix": np.einsum("ia,mij,jb->mab", S, b["power_matrix"], S),
        }
        for b in cached.bands
    ]
    return replace(cached, modal_inputs=modal, bands=bands)
