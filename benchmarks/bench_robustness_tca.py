"""Cost of a robustness sample before and after the unloaded-TCA cut (issue 21), and the check
that the cut leaves the samples' answers within the tolerance stated before measuring.

The cut (``gears/tca.py``): each ray cast onto the gear flank iterates only its own
unconverged rays (before: every ray until all had converged, or 12 steps); the final
separation field's rays start from the same cells' hits at zero gear rotation, and a sample's
first pass from its baseline's hits (before: both from the nearest gear-grid point); rays that
missed there are not cast. Not bitwise identical: converged rays stop at their 1e-14 m
residual instead of taking further round-off steps.

The ch8_robustness study's first case (production contact settings: solid tooth compliance,
41 x 17 LTCA grid, 21 roll angles, 5 per mounting iteration), at each ``--torques`` the exact
baseline, its mesh-load fit and the first ``--samples`` seeded draws, once with the TCA before
the cut (``slow``) and once after (``fast``), one process. With ``--housing`` (a results folder
holding ``housing/*/modal_inputs.npz``, ``housing/*/acoustics/ch8_robustness/band*.npz`` and
``ch8_robustness/baseline/params.json``, e.g. the tiny one of
tests/integration/test_robustness_job.py) each sample's overall L_WA on that housing and its
acoustic lines (the contact settings stay the production ones).

Criterion, stated before measuring: per sample, |e_L| and |eps0| of orders 1-3 within 0.1 % of
the slow path, the same number of valid contact-cell separations, the overall L_WA within
0.01 dB. CPU seconds per process are recorded (the machine is shared); the projection to 2 idle
cores is every run's CPU time over 2. Writes benchmarks/results/bench_robustness_tca.json.
"""

import argparse
import json
import os
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from bench_record import write_result
from bench_robustness_sample import CACHE, case_params

from axlewhine.acoustics.sound_power import total_level_db
from axlewhine.case import robustness as rb
from axlewhine.case.contact_table import contact_mesh_table
from axlewhine.case.evaluate import ChainInputs, evaluate
from axlewhine.case.monte_carlo import draw_offsets, offset_params
from axlewhine.case.rotor import N_HARMONICS
from axlewhine.case.sensitivity import with_leaf
from axlewhine.gears import tca
from axlewhine.gears.mesh_table import excitation_from_table
from axlewhine.io import read_npz

ORDERS = 3
FAST_CAST, FAST_GAP = tca._Mesh._ray_cast, tca._Mesh.gap


def slow_cast(self, q, m, guess, max_iter: int = 12):
    """_Mesh._ray_cast as before the cut (the reference of the check)."""
    x = np.array(guess, float)
    t = np.sum((self.gear.points(x) - q) * m, axis=-1)
    steps = (1e-7, 1e-6)
    for _ in range(max_iter):
        r = self.gear.points(x)
        res = r - q - t[..., None] * m
        if np.max(np.abs(res)) < 1e-14 * self.scale:
            break
        jac = np.empty(res.shape + (3,))
        for k in range(2):
            dx = np.zeros(2)
            dx[k] = steps[k]
            jac[..., k] = (self.gear.points(x + dx) - r) / steps[k]
        jac[..., 2] = -m
        step = np.linalg.solve(jac, -res[..., None])[..., 0]
        step = np.where(np.isfinite(step), step, 0.0)
        step[..., 0] = np.clip(step[..., 0], -2e-3, 2e-3)
        step[..., 1] = np.clip(step[..., 1], -0.05, 0.05)
        x, t = x + step[..., :2], t + step[..., 2]
    r, n_g = self.gear.surface(x)
    res = r - q - t[..., None] * m
    t = t + np.sum(res * n_g, axis=-1) / np.sum(m * n_g, axis=-1)
    return x, t, np.max(np.abs(res), axis=-1) < 1e-10 * self.scale, r


def slow_gap(self, p, n, phi1, delta, inside_only=True, start=None):
    """_Mesh.gap as before the cut: every ray from the nearest gear-grid point."""
    return FAST_GAP(self, p, n, phi1, delta, inside_only)


def use(path: str) -> None:
    """Switch the TCA to the ``slow`` or ``fast`` path."""
    tca._Mesh._ray_cast, tca._Mesh.gap = (slow_cast, slow_gap) if path == "slow" else (FAST_CAST, FAST_GAP)


def outputs(system, params, cached):
    """|e_L| and |eps0| of orders 1..ORDERS [m], valid separations, overall L_WA [dB(A)]."""
    table = contact_mesh_table(system, params)
    teeth = params["gear_sets"][params["gear_set"]]["pinion"]["teeth"]
    ex = excitation_from_table(table, teeth, N_HARMONICS)[2]
    lwa, t0 = None, time.process_time()
    if cached is not None:
        lwa = float(total_level_db(evaluate(params, replace(cached, contact=table)).lwa_dba))
    return {
        "e_L_m": np.abs(ex.loaded_te_harmonics[:ORDERS]).tolist(),
        "eps0_m": np.abs(ex.te_harmonics[:ORDERS]).tolist(),
        "valid_cells": int(np.isfinite(system.case.tca.separation).sum()),
        "lwa_dba": lwa,
        "evaluate_cpu_s": time.process_time() - t0,
    }


def run(path: str, params: dict, method: str, keys, offsets, cached, switch=None, starts=None, extra=None) -> dict:
    """Baseline, fit and samples on one code path; outputs and CPU seconds. ``switch(path)``
    selects the path (default: this benchmark's TCA paths), ``starts(path, start)`` the
    baseline start the samples get (default: all of it), ``extra(system)`` more outputs."""
    (switch or use)(path)
    t0 = time.process_time()
    start = rb.baseline(params, method, CACHE, cached)
    t_base = time.process_time() - t0
    (fit,) = rb.mesh_load_fits([params], [start], method, CACHE)
    t_fit = time.process_time() - t0 - t_base
    rows = []
    for o in offsets:
        p = offset_params(params, keys, o)
        t1 = time.process_time()
        given = start if starts is None else starts(path, start)
        system = rb.lm.sample_contact(p, method, CACHE, p["operating"]["torque"], fit, None, *given)
        cpu = time.process_time() - t1
        rows.append({**outputs(system, p, cached), **({} if extra is None else extra(system)), "contact_cpu_s": cpu})
    return {"baseline_cpu_s": t_base, "fit_cpu_s": t_fit, "samples": rows}


def housing_inputs(root: Path | None, params: dict) -> tuple[dict, ChainInputs | None]:
    """The tiny housing's chain inputs and the params with its acoustic lines, if given."""
    if root is None:
        return params, None
    (modal,) = root.glob("housing/*/modal_inputs.npz")
    bands = sorted(
        root.glob("housing/*/acoustics/ch8_robustness/band*.npz"), key=lambda p: int(p.stem.removeprefix("band"))
    )
    tiny = json.loads((root / "ch8_robustness/baseline/params.json").read_text())
    params = {**params, "acoustics": tiny["acoustics"], "housing": tiny["housing"]}
    return params, ChainInputs(modal_inputs=read_npz(modal), bands=[read_npz(b) for b in bands])


def compare(s: dict, f: dict, equal: tuple[str, ...] = ("valid_cells",)) -> dict:
    """Differences of a sample's fast outputs ``f`` from its slow ones ``s``, and the criterion:
    |e_L|, |eps0| within 0.1 %, the ``equal`` counts equal, L_WA within 0.01 dB."""
    d = {
        "e_L_relative": float(np.max(np.abs(np.subtract(f["e_L_m"], s["e_L_m"]) / s["e_L_m"]))),
        "eps0_relative": float(np.max(np.abs(np.subtract(f["eps0_m"], s["eps0_m"]) / s["eps0_m"]))),
        **{f"{key}_equal": f[key] == s[key] for key in equal},
        "lwa_db": None if s["lwa_dba"] is None else abs(f["lwa_dba"] - s["lwa_dba"]),
    }
    d["agree"] = bool(
        d["e_L_relative"] <= 1e-3
        and d["eps0_relative"] <= 1e-3
        and all(d[f"{key}_equal"] for key in equal)
        and (d["lwa_db"] is None or d["lwa_db"] <= 0.01)
    )
    return d


def main(torques: list[float], samples: int, housing: str | None) -> dict:
    params, method, spec = case_params()
    params, cached = housing_inputs(Path(housing) if housing else None, params)
    keys = [t.key for t in spec.tolerances]
    offsets = draw_offsets(spec.tolerances, spec.samples, np.random.default_rng(spec.seed))[:samples]
    out, agree, cpu = {}, True, {"slow": [], "fast": []}
    for torque in torques:
        p = with_leaf(params, "operating.torque", torque)
        res = {path: run(path, p, method, keys, offsets, cached) for path in ("slow", "fast")}
        diffs = [compare(s, f) for s, f in zip(res["slow"]["samples"], res["fast"]["samples"])]
        agree &= all(d["agree"] for d in diffs)
        for path in cpu:
            cpu[path] += [r["contact_cpu_s"] for r in res[path]["samples"]]
        out[f"{torque:g}"] = {**res, "differences": diffs}
    runs = len(spec.torques) * spec.samples
    per = {k: float(np.mean(v)) for k, v in cpu.items()}
    fixed = {
        k: sum(out[f"{t:g}"][k]["baseline_cpu_s"] + out[f"{t:g}"][k]["fit_cpu_s"] for t in torques)
        for k in ("slow", "fast")
    }
    return {
        "case": "ch8_robustness first case, production contact settings"
        + (f", L_WA on the housing of {housing}" if housing else ""),
        "torques": torques,
        "samples_per_torque": samples,
        "cpu_s_per_sample": per,
        "baseline_and_fit_cpu_s": fixed,
        # 2 idle cores: every run's CPU over 2 (the chain's evaluate() per sample not included)
        "projected_study_s_idle_2_cores": {k: (fixed[k] + runs * per[k]) / 2.0 for k in per},
        "target_s": 600.0,
        "criterion": "|e_L|, |eps0| orders 1-3 within 0.1 %, valid cells equal, L_WA within 0.01 dB",
        "agree": bool(agree),
        "load_average_1min": os.getloadavg()[0],
        "by_torque": out,
    }


def command_line(name: str, description: str, bench) -> None:
    """Run a robustness benchmark ``bench(torques, samples, housing)`` from the command line and
    write its result as ``name`` (both robustness benchmarks take the same arguments)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--torques", type=float, nargs="+", default=[160.0, 320.0])
    ap.add_argument("--samples", type=int, default=4)
    ap.add_argument("--housing", default=None)
    a = ap.parse_args()
    write_result(name, bench(a.torques, a.samples, a.housing))


if __name__ == "__main__":
    command_line("bench_robustness_tca", __doc__, main)
