"""Benchmark of the k_m(T) torque sweep of the loaded TCA (issue 5, ch2 mesh stiffness vs torque).

Gear set A with the baseline settings (the ``ltca_torque_sweep`` rule's), every torque of
``loaded_contact.sweep_torques``: LTCA over one mesh cycle (21 roll angles) per torque, target
< 60 s each on 2 cores once the influence matrices are cached. The matrices come from the
workflow's cache (results/cache/tooth_compliance) when present, else they are built first (timed
apart). Writes benchmarks/results/bench_ltca_sweep.json.
"""

import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case.loaded_contact import ltca_case
from axlewhine.case.loading import load_yaml

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "results/cache/tooth_compliance"


def main():
    params = load_yaml(ROOT / "config/config.yaml")
    start = time.perf_counter()
    case = ltca_case(params, params["tooth_contact"]["method"], str(CACHE))
    t_setup = time.perf_counter() - start
    per_torque = {}
    for torque in params["loaded_contact"]["sweep_torques"]:
        start = time.perf_counter()
        res = case.solve(torque, progress=False)
        per_torque[f"{torque:g}"] = {
            "ltca_21_roll_angles_s": time.perf_counter() - start,
            "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
            "pairs_in_contact_max": max(r.loaded_pairs for r in res),
        }
    worst = max(v["ltca_21_roll_angles_s"] for v in per_torque.values())
    result = {
        "geometry": "gear set A, baseline loaded_contact settings",
        "setup_s (unloaded TCA + cached or new influence matrices)": t_setup,
        "ltca_per_torque_max_s": {"value": worst, "target": 60.0},
        "sweep_total_s": sum(v["ltca_21_roll_angles_s"] for v in per_torque.values()),
        "torques": per_torque,
    }
    write_result("bench_ltca_sweep", result)


if __name__ == "__main__":
    main()
