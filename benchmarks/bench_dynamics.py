"""Benchmark of the 14-DOF dynamics: LTI sweep of 4000 frequencies, 100 nonlinear mesh cycles,
and the periodic steady state by shooting against the time integration (issue 22).

Targets (issue 2): sweep < 0.2 s, nonlinear 100 mesh cycles < 30 s, on 2 cores. The steady-state
comparison is on the baseline rotor and backlash with its TE scaled up until the mesh loses
contact: wall time of each method for the configured cycles, and the largest relative difference
of the mesh-harmonic DMF lines (those above 1 % of the largest) against the configured time
integration and against one settled over ten times as many cycles.
With ``--job CONFIGFILE TARGET`` it also reruns one dynamics_nonlinear job by each method (the
job's wall and CPU time from its benchmark record, start-up included).
Writes benchmarks/results/bench_dynamics.json.
"""

import argparse
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
from bench_record import write_result

from axlewhine.case import rotor as case_rotor
from axlewhine.case.loading import load_yaml
from axlewhine.dynamics.forced import te_response
from axlewhine.dynamics.nonlinear import MeshLaw, integrate
from axlewhine.dynamics.periodic import steady_state
from axlewhine.dynamics.spectra import amplitude_spectrum
from axlewhine.gears.excitation import MeshExcitation

ROOT = Path(__file__).resolve().parents[1]


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times), float(np.median(times))


def line_difference(reference, other):
    """Largest relative difference of the DMF lines above 1 % of the reference's largest."""
    dt = reference.time[1] - reference.time[0]
    _, a_ref = amplitude_spectrum(reference.dmf, dt)
    _, a = amplitude_spectrum(other.dmf, dt)
    lines = a_ref > 0.01 * a_ref.max()
    return float(np.max(np.abs(a[lines] / a_ref[lines] - 1.0)))


def steady_state_comparison(params, rotor, excitation, te_scale):
    """Shooting against time integration at the configured cycles (and ten times longer)."""
    nl = params["dynamics"]["nonlinear"]
    backlash = 0.5 * case_rotor.gear_set(params)["backlash_mm"] * 1e-3
    exc = MeshExcitation(excitation.pinion_teeth, excitation.k_mean, excitation.stiffness_harmonics,
                         te_scale * excitation.te_harmonics)
    law = MeshLaw(backlash=backlash)
    cycles, settle, steps = nl["mesh_cycles"], nl["settle_cycles"], nl["steps_per_cycle"]
    runs = {}
    for method in ("shooting", "time_integration"):
        t = time.perf_counter()
        runs[method] = steady_state(rotor, exc, law, method, cycles, settle, steps)
        runs[method + "_s"] = time.perf_counter() - t
    keep = cycles - settle
    long = steady_state(rotor, exc, law, "time_integration", 10 * cycles, 10 * cycles - keep, steps)
    shot = runs["shooting"]
    return {"te_scale": te_scale, "method_used": shot.method, "fallback_reason": shot.reason,
            "out_of_contact_fraction": float(np.mean(long.response.dmf == 0.0)),
            "shooting_s": runs["shooting_s"], "time_integration_s": runs["time_integration_s"],
            "speed_up": runs["time_integration_s"] / runs["shooting_s"],
            "mesh_cycles": cycles, "settle_cycles": settle, "steps_per_cycle": steps,
            "max_line_difference_vs_time_integration": line_difference(runs["time_integration"].response,
                                                                        shot.response),
            f"max_line_difference_vs_time_integration_{10 * cycles}_cycles":
                line_difference(long.response, shot.response),
            f"max_line_difference_time_integration_{cycles}_vs_{10 * cycles}_cycles":
                line_difference(long.response, runs["time_integration"].response)}


def job_times(configfile: str, target: str) -> dict:
    """Wall and CPU time of the dynamics_nonlinear job making ``target`` (a nonlinear_response.npz
    whose inputs exist), rerun with each steady-state method, from its benchmark record."""
    record = Path(target).parents[1] / "benchmarks" / "dynamics_nonlinear.tsv"
    out = {}
    for method in ("time_integration", "shooting"):
        extra = ROOT / "benchmarks" / "results" / f"steady_state_{method}.yaml"
        extra.parent.mkdir(parents=True, exist_ok=True)
        extra.write_text(f"dynamics: {{nonlinear: {{steady_state: {method}}}}}\n")
        subprocess.run([str(Path(sys.executable).parent / "snakemake"), "--cores", "1", "--configfile",
                        configfile, str(extra), "--forcerun", "dynamics_nonlinear", "--", target],
                       cwd=ROOT, check=True, capture_output=True)
        t = pd.read_csv(ROOT / record, sep="\t").iloc[-1]
        out[method] = {"wall_s": float(t["s"]), "cpu_s": float(t["cpu_time"]), "mean_load": float(t["mean_load"])}
    return {"configfile": configfile, "target": target, **out}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--job", nargs=2, metavar=("CONFIGFILE", "TARGET"),
                        help="also time the dynamics_nonlinear job of TARGET by each method")
    args = parser.parse_args()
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
        # the baseline TE, and scaled up 60 times: the mesh then loses contact (27 % of the time)
        "steady_state": [steady_state_comparison(params, rotor, excitation, scale)
                         for scale in (1.0, 60.0)],
    }
    if args.job:
        result["dynamics_nonlinear_job"] = job_times(*args.job)
    write_result("bench_dynamics", result)


if __name__ == "__main__":
    main()
