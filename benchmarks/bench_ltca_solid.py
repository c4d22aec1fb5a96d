"""Benchmark of the solid-sector loaded contact (issue 16): influence matrices and LTCA.

For gear sets A and B with the baseline settings: the influence matrices of both bodies (solid
sectors, built afresh into a temporary cache: target <= 10 min and <= 8 GB peak per gear set on
2 cores), then the LTCA over one mesh cycle (21 roll angles, target <= 30 s per torque) at 100,
350, 700 and 2000 N m with both compliance models (``loaded_contact.compliance`` solid and
virtual_spur): mean mesh stiffness k_m, loaded TE peak-to-peak and the pairs in contact; then
the torque sweep of ``loaded_contact.sweep_torques`` (10 torques, target <= 5 min). Wall and
process CPU times (the machine is shared: the CPU time is the single process's own cost).
Gear sets and models from the command line (default all), and optionally ``cache=<dir>``: the
influence matrices from that cache instead of a fresh one (then not timed); writes
benchmarks/results/bench_ltca_solid[_<set>..][_<model>..].json (no suffix for all).
"""

import copy
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case.loaded_contact import ltca_case
from axlewhine.case.loading import load_yaml

ROOT = Path(__file__).resolve().parents[1]
TORQUES = (100.0, 350.0, 700.0, 2000.0)


def timed(fn):
    """``fn()`` with its wall and process CPU time [s]."""
    wall, cpu = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - wall, time.process_time() - cpu


def run(params: dict, cache: str) -> dict:
    """Setup time, peak memory, the per-torque summary and the sweep of one gear set and model."""
    method = params["tooth_contact"]["method"]
    case, wall, cpu = timed(lambda: ltca_case(params, method, cache))
    out = {"setup_s": wall, "setup_cpu_s": cpu, "torques": {},
           "peak_rss_GB": {"value": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6,
                           "target": 8.0}}
    if params["loaded_contact"]["compliance"] == "solid":
        # again, the influence matrices from the cache: the TCA alone
        case, again, again_cpu = timed(lambda: ltca_case(params, method, cache))
        out["influence_matrices_s"] = {"value": wall - again, "target": 600.0}
        out["influence_matrices_cpu_s"] = cpu - again_cpu
    for torque in TORQUES:
        res, wall, cpu = timed(lambda: case.solve(torque, progress=False))
        pairs = [r.loaded_pairs for r in res]
        out["torques"][f"{torque:g}"] = {
            "ltca_21_roll_angles_s": {"value": wall, "target": 30.0},
            "ltca_21_roll_angles_cpu_s": cpu,
            "max_loaded_approach_m": float(max(np.max(r.cells.arms) * r.solution.rotation
                                               for r in res)),
            "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
            "loaded_te_peak_to_peak_m": float(np.ptp([r.single.e_L for r in res])),
            "pairs_min": min(pairs), "pairs_max": max(pairs),
        }
    # the torque sweep on a fresh case (the TCA and cells again; influence matrices cached)
    torques = params["loaded_contact"]["sweep_torques"]
    sweep = ltca_case(params, method, cache)
    _, wall, cpu = timed(lambda: [sweep.solve(t, progress=False) for t in torques])
    out["sweep"] = {"torques": len(torques), "wall_s": {"value": wall, "target": 300.0},
                    "cpu_s": cpu}
    return out


def main(sets: list[str], models: list[str], cache_dir: str | None = None):
    """Run the gear ``sets`` with the compliance ``models`` (influence matrices into a fresh
    cache, or from ``cache_dir``); JSON named after them."""
    base = load_yaml(ROOT / "config/config.yaml")
    tags = () if (sets, models) == (["A", "B"], ["solid", "virtual_spur"]) else (*sets, *models)
    name = "bench_ltca_solid" + "".join(f"_{x}" for x in tags)
    result = {"note": "timings on a shared 2-core machine (load 10-16 when run); setup_s "
                      "includes the unloaded TCA, influence_matrices_s is setup_s less a second "
                      "setup from the cache; the first torque also assembles the cells' "
                      "compliance, which later torques reuse; peak RSS is the process's so far"}
    for gear_set in sets:
        for model in models:
            params = copy.deepcopy(base)
            params["gear_set"] = gear_set
            params["loaded_contact"]["compliance"] = model
            if cache_dir is not None:
                result[f"{gear_set}/{model}"] = run(params, cache_dir)
                result[f"{gear_set}/{model}"].pop("influence_matrices_s", None)
                result[f"{gear_set}/{model}"].pop("influence_matrices_cpu_s", None)
            else:
                with tempfile.TemporaryDirectory() as cache:
                    result[f"{gear_set}/{model}"] = run(params, cache)
            write_result(name, result)


if __name__ == "__main__":
    # arguments: gear sets and models to run (default A B solid virtual_spur)
    args = sys.argv[1:]
    main([a for a in args if a in ("A", "B")] or ["A", "B"],
         [a for a in args if a in ("solid", "virtual_spur")] or ["solid", "virtual_spur"],
         next((a.split("=", 1)[1] for a in args if a.startswith("cache=")), None))
