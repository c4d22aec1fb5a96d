"""Benchmark of the bearing stage: one bearing equilibrium + 5x5 stiffness, and the ch4 preload study.

Targets (issue 3): equilibrium + stiffness of one bearing under 50 ms; the full preload study
(5 clearances x 2 roller-pass periods x 21 steps, both bearing models) under 60 s on 2 cores.
Writes benchmarks/results/bench_bearings.json and prints it.
"""

import os
import platform
import time
from pathlib import Path

import numpy as np
import yaml
from bench_record import write_result

from axlewhine.bearings.axle_layout import (
    GEAR_CARRIER,
    PINION_SHAFT,
    body_mesh_loads,
    layout_model,
)
from axlewhine.bearings.preload_study import preload_study
from axlewhine.bearings.shaft_bearing import point_load, solve_shaft_bearing
from axlewhine.bearings.tapered_roller import (
    central_difference_stiffness,
    solve_bearing_equilibrium,
)
from axlewhine.case.bearings import shaft_layouts
from axlewhine.gears.pitch_cone import pitch_cone_mesh

ROOT = Path(__file__).resolve().parents[1]
#: Keys proposed for config/config.yaml (issue 3 report), used until the lead adds them.
PROPOSED = {
    "bearings": {"crown_drop_mm": 0.005, "slices": 10},
    "shaft_bearing": {
        "youngs_modulus": 2.1e11, "poisson_ratio": 0.3,
        "pinion_shaft": PINION_SHAFT, "gear_carrier": GEAR_CARRIER,
    },
}
TORQUE = 320.0          # N m, the chapter-4 load
CLEARANCES = [2e-5, 0.0, -2e-5, -5e-5, -1e-4]
MODELS = ["rigid_ring", "flexible_ring"]


def _params() -> dict:
    params = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    for section, values in PROPOSED.items():
        params.setdefault(section, {})
        for key, value in values.items():
            params[section].setdefault(key, value)
    return params


def _best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> dict:
    params = _params()
    gs = params["gear_sets"]["A"]
    mesh = pitch_cone_mesh(gs["offset"], gs["gear"]["pitch_radius"], gs["pinion"]["pitch_angle"],
                           gs["gear"]["pitch_angle"], gs["pinion"]["spiral_angle"],
                           np.radians(gs["pressure_angle_concave_deg"]),
                           np.radians(gs["pressure_angle_convex_deg"]))
    lay, h = params["layout"], params["housing"]
    loads = body_mesh_loads(mesh.point, mesh.line_of_action, TORQUE, lay["pinion_body_centre_y"],
                            lay["gear_body_centre_x"], gs["offset"])
    pinion, _ = shaft_layouts(params)
    results = {"machine": platform.processor() or platform.machine(), "cpus": os.cpu_count()}
    for model in MODELS:
        sb = layout_model(pinion, model, 0.0, h["youngs_modulus"], h["poisson_ratio"],
                          float(loads.pinion_point[1]))
        static = solve_shaft_bearing(sb, point_load(sb, loads.pinion_point, loads.pinion_force))
        head, head_load = sb.bearings[0], static.bearing_loads[0][[0, 1, 2, 3, 5]]

        def one_bearing():
            eq = solve_bearing_equilibrium(head, head_load)
            central_difference_stiffness(head, eq.displacement)

        eq = solve_bearing_equilibrium(head, head_load)
        results[f"{model}_bearing_equilibrium_and_stiffness_s"] = _best(one_bearing, 20)
        results[f"{model}_bearing_newton_iterations"] = eq.iterations
        results[f"{model}_head_bearing_diagonal_stiffness"] = np.diag(eq.stiffness).tolist()
        results[f"{model}_shaft_bearing_solve_s"] = _best(
            lambda: solve_shaft_bearing(sb, point_load(sb, loads.pinion_point,
                                                       loads.pinion_force)), 5)
        results[f"{model}_shaft_bearing_iterations"] = static.iterations
    t0 = time.perf_counter()
    study = preload_study(pinion, loads.pinion_point, loads.pinion_force, CLEARANCES, MODELS,
                          h["youngs_modulus"], h["poisson_ratio"], 2, 21)
    results["preload_study_s"] = time.perf_counter() - t0
    results["preload_study_system_solves"] = int(len(study.steps) / 2)
    results["targets_s"] = {"bearing_equilibrium_and_stiffness": 0.05, "preload_study": 60.0}
    write_result("bench_bearings", results)
    return results


if __name__ == "__main__":
    main()
