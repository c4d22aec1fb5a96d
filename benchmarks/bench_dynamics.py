"""Benchmark of the 14-DOF dynamics: LTI sweep of 4000 frequencies, 100 nonlinear mesh cycles.

Targets (issue 2): sweep < 0.2 s, nonlinear 100 mesh cycles < 30 s, on 2 cores.
Writes benchmarks/results/bench_dynamics.json.
"""

import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case import rotor as case_rotor
from axlewhine.case.loading import load_yaml
from axlewhine.dynamics.forced import te_response
from axlewhine.dynamics.nonlinear import MeshLaw, integrate

ROOT = Path(__file__).resolve().parents[1]


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times), float(np.median(times))


def main():
    params = load_yaml(ROOT / "config/config.yaml")
    rotor, excitation = case_rotor.rotor(params, case_rotor.case_mesh_table(params))
    freqs = np.linspace(0.5, 4000.0, 4000)
    sweep_best, sweep_median = best_of(lambda: te_response(rotor, freqs, 1e-6), 5)
    nl = params["dynamics"]["nonlinear"]
    law = MeshLaw(backlash=0.05e-3)
    nl_best, nl_median = best_of(lambda: integrate(rotor, excitation, law, 100,
                                                   nl["steps_per_cycle"]), 3)
    result = {
        "lti_sweep_4000_frequencies_s": {"best": sweep_best, "median": sweep_median, "target": 0.2},
        "nonlinear_100_mesh_cycles_s": {"best": nl_best, "median": nl_median, "target": 30.0,
                                        "steps_per_cycle": nl["steps_per_cycle"]},
    }
    write_result("bench_dynamics", result)


if __name__ == "__main__":
    main()
