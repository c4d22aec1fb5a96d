"""Benchmark of the propeller shaft stage: FE assembly, Craig-Bampton, coupled LTI sweep.

Target (issue 6): shaft FE + CB + coupled sweep of 2000 frequencies (0-2 kHz) under 5 s on
2 cores. The 14-DOF matrices come from the baseline configuration's lumped model; the sweep
solves (K - w² M + i w (C + Omega G)) x = f for a unit TE harmonic on the mesh vector.
Writes benchmarks/results/bench_shaft.json.
"""

import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case import rotor as case_rotor
from axlewhine.case.loading import load_yaml
from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.dynamics.axle_substructures import propeller_shaft
from axlewhine.dynamics.forced import harmonic_response
from axlewhine.dynamics.modal import rotor_whirl_modes
from axlewhine.dynamics.substructures import attach
from axlewhine.shafts.propeller import assemble_propeller_shaft, reduce_shaft

ROOT = Path(__file__).resolve().parents[1]
ELEMENT_LENGTH = 0.025  # m, the stage default (mesh-converged to < 0.5 % below 2 kHz)


def stage(params, rotor, freqs):
    """The timed work: returns the coupled system and the sweep, with per-step times."""
    ps = params["propeller_shaft"]
    times = {}
    t = time.perf_counter()
    shaft = assemble_propeller_shaft(tube_sections(ps["sections"]), max_element_length=ELEMENT_LENGTH,
                           far_end_stiffness=ps["coupling_stiffness"])
    times["shaft_fe_s"] = time.perf_counter() - t
    t = time.perf_counter()
    cb = reduce_shaft(shaft, ps["cutoff_hz"])
    times["craig_bampton_s"] = time.perf_counter() - t
    t = time.perf_counter()
    coupled = attach(rotor, propeller_shaft(
        cb, ps["coupling_stiffness"], ps["coupling_lever"],
        boundary_labels=[shaft.labels[i] for i in cb.boundary_dofs]))
    force = coupled.k_mesh * coupled.h * 1e-6  # 1 um TE harmonic, mesh spring part
    response = harmonic_response(coupled, rotor.spin_speed, freqs, force)
    times["coupling_and_sweep_s"] = time.perf_counter() - t
    times["total_s"] = sum(times.values())
    return shaft, cb, coupled, response, times


def main():
    params = load_yaml(ROOT / "config/config.yaml")
    rotor, _ = case_rotor.rotor(params, case_rotor.case_mesh_table(params))
    freqs = np.linspace(1.0, 2000.0, 2000)
    runs = [stage(params, rotor, freqs) for _ in range(5)]
    shaft, cb, coupled, response, _ = runs[0]
    totals = [r[4]["total_s"] for r in runs]
    best = runs[int(np.argmin(totals))][4]
    t = time.perf_counter()
    modes = rotor_whirl_modes(coupled)
    modal_s = time.perf_counter() - t
    result = {
        "shaft_fe_cb_coupled_sweep_s": {"best": min(totals), "median": float(np.median(totals)),
                                        "target": 5.0, "best_breakdown": best},
        "coupled_modes_s": modal_s,
        "sizes": {"shaft_fe_dof": int(shaft.M.shape[0]), "cb_modes": cb.n_modes,
                  "cb_boundary_dof": cb.n_boundary, "coupled_dof": int(coupled.M.shape[0]),
                  "frequencies": int(freqs.size)},
        "coupled_modes_below_2khz": int(np.count_nonzero(modes.frequencies_hz < 2000.0)),
        "finite_response": bool(np.all(np.isfinite(response))),
    }
    write_result("bench_shaft", result)


if __name__ == "__main__":
    main()
