"""Monte-Carlo robustness of a case over assembly tolerances, through the system-deflection
contact: each sample adds its drawn offsets to the baseline (assembly errors
``tooth_contact.misalignment.*``, the preload ``bearings.axial_clearance_mm``, ...), solves the
loaded contact on its mounting at each torque (:func:`axlewhine.case.system_contact.system_contact`,
the fixed point started from the baseline's deflection), condenses its mesh table and runs the
per-case chain (:func:`axlewhine.case.evaluate.evaluate`) to the overall L_WA.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from axlewhine.acoustics.sound_power import total_level_db
from axlewhine.gears.mesh_table import excitation_from_table
from axlewhine.housing.forced_response import static_flexibility

from .contact_table import contact_mesh_table
from .design_study import Robustness
from .evaluate import ChainInputs, evaluate
from .monte_carlo import draw_offsets, offset_params, percentiles_with_error
from .rotor import N_HARMONICS
from .sensitivity import with_leaf
from .system_contact import system_contact

#: TE harmonics reported per sample (orders 1..TE_ORDERS).
TE_ORDERS = 3


def sample_outputs(params: dict, method: str, cache_dir: str, torque: float,
                   cached: ChainInputs, start: np.ndarray | None = None
                   ) -> tuple[dict[str, float], np.ndarray]:
    """Outputs of one sample at ``torque`` [N m]: overall L_WA [dB(A)] and |TE| of orders
    1..TE_ORDERS [m]; and the deflection misalignment of the mounting's fixed point [m, rad]."""
    seat = None
    if params["system"]["housing"] == "flexible":
        m = cached.modal_inputs
        seat = static_flexibility(m["master_shapes"], m["mode_frequencies_hz"],
                                  m["master_residual"])
    system = system_contact(params, method, cache_dir, torque, seat, start)
    table = contact_mesh_table(system, params)
    teeth = params["gear_sets"][params["gear_set"]]["pinion"]["teeth"]
    te = excitation_from_table(table, teeth, N_HARMONICS)[2].te_harmonics
    result = evaluate(params, replace(cached, contact=table))
    out = {"overall_lwa_dba": float(total_level_db(result.lwa_dba)),
           **{f"te_order{n}_m": float(abs(te[n - 1])) for n in range(1, TE_ORDERS + 1)}}
    fixed = system.fixed_point
    return out, (np.zeros(4) if fixed is None else fixed.misalignment)


def monte_carlo(params: dict, spec: Robustness, method: str, cache_dir: str,
                cached: ChainInputs, progress: Callable[[str], None] | None = None
                ) -> tuple[list[dict], list[dict], dict]:
    """Every sample at every torque, the percentiles with their bootstrap errors, and timings.

    Parameters
    ----------
    params : dict
        Merged case parameters (``mesh.model: ltca``: the samples' own contact tables).
    spec : Robustness
        The study's ``robustness`` entry.
    method : str
        Gear cutting method.
    cache_dir : str
        Tooth-compliance cache folder.
    cached : ChainInputs
        The housing's modal inputs and band ATVs (the contact table is the sample's).
    progress : callable, optional
        Called with a progress message every tenth sample.

    Returns
    -------
    samples : list of dict
        ``torque``, ``sample``, the drawn offsets by key, and the outputs.
    percentiles : list of dict
        ``torque``, ``output``, ``percentile``, ``value``, ``standard_error``.
    timing : dict
        ``seconds_per_sample`` and ``elapsed_s``.
    """
    if params["mesh"]["model"] != "ltca":
        raise ValueError(f"mesh.model = {params['mesh']['model']!r}: the robustness study needs "
                         "'ltca' (each sample's loaded contact gives its mesh table)")
    rng = np.random.default_rng(spec.seed)
    offsets = draw_offsets(spec.tolerances, spec.samples, rng)
    keys = [t.key for t in spec.tolerances]
    t0 = time.perf_counter()
    samples = []
    for torque in spec.torques:
        at_torque = with_leaf(params, "operating.torque", torque)
        _, start = sample_outputs(at_torque, method, cache_dir, torque, cached)
        for i, o in enumerate(offsets):
            p = offset_params(at_torque, keys, o)
            out, _ = sample_outputs(p, method, cache_dir, torque, cached, start)
            samples.append({"torque": torque, "sample": i, **dict(zip(keys, o)), **out})
            if progress is not None and (i + 1) % 10 == 0:
                progress(f"{torque:g} N m: {i + 1}/{spec.samples} samples "
                         f"({time.perf_counter() - t0:.0f} s)")
    elapsed = time.perf_counter() - t0
    names = [k for k in samples[0] if k not in ("torque", "sample", *keys)]
    rows = []
    for torque in spec.torques:
        mine = [s for s in samples if s["torque"] == torque]
        for name in names:
            est, err = percentiles_with_error(np.array([s[name] for s in mine]),
                                              spec.percentiles, spec.bootstrap, rng)
            rows += [{"torque": torque, "output": name, "percentile": q, "value": v,
                      "standard_error": e} for q, v, e in zip(spec.percentiles, est, err)]
    runs = len(spec.torques) * (spec.samples + 1)
    return samples, rows, {"elapsed_s": elapsed, "seconds_per_sample": elapsed / runs}
