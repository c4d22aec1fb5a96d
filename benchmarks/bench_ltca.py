"""Benchmark of the loaded tooth contact analysis (issue 5).

Targets on 2 cores: influence matrices of one gear geometry (pinion + gear tooth FE) < 300 s;
LTCA of one torque over one mesh cycle (21 roll angles) < 60 s once the matrices are cached.
Geometries: the spur-gear limit set of the unit tests (20/40 teeth, module 4 mm, 20 mm face) and
gear set A (hypoid, virtual normal-section teeth, production settings of scripts/loaded_tca.py;
the unloaded TCA is timed apart). Writes benchmarks/results/bench_ltca.json.
"""

import tempfile
import time
from pathlib import Path

import numpy as np
from bench_record import timed, write_result

from axlewhine.case.loading import load_yaml
from axlewhine.case.tooth_contact import tca_case
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import loaded_tca, roll_angle_cells
from axlewhine.gears.spur_limit import SpurGear, SpurPair, virtual_pair
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles
from axlewhine.gears.tooth_compliance import tooth_compliance

ROOT = Path(__file__).resolve().parents[1]
E, NU = 2.06e11, 0.3


def hypoid_a(cache):
    """Gear set A at its rated torque: FE matrices, unloaded TCA, LTCA (scripts' defaults)."""
    params = load_yaml(ROOT / "config/config.yaml")
    case = tca_case(params)
    blank = case.blank
    vp, vg = virtual_pair(blank, params["gear_sets"]["A"]["pinion"]["spiral_angle"],
                          blank.pressure_angle_concave)
    build = lambda: [tooth_compliance(g.section(), g.flank_radii, 6, 10, E, NU, 4e-3, 2e-3,  # noqa: E731
                                      cache_dir=cache) for g in (vp, vg)]
    teeth, t_fe = timed(build)
    rolls = mesh_cycle_roll_angles(blank.pinion_teeth, 21)
    tca, t_tca = timed(lambda: unloaded_tca(blank, case.side, rolls, case.ease_off,
                                            case.misalignment, case.pairs, 41, 17))
    cells = roll_angle_cells(tca, 10, vp.pitch_radius, vg.pitch_radius, 120e-6)
    res, t_ltca = timed(lambda: loaded_tca(cells, rolls, *teeth, contact_modulus(E, NU, E, NU),
                                           350.0, progress=False))
    return {
        "geometry": "gear set A, 350 N m",
        "influence_matrices_s": {"value": t_fe, "target": 300.0, "dofs": [t.n_dofs for t in teeth],
                                 "load_cases": 60},
        "unloaded_tca_41x17_s": t_tca,
        "ltca_21_roll_angles_s": {"value": t_ltca, "target": 60.0,
                                  "cells_per_roll_angle_max": max(r.cells.separation.size for r in res)},
        "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
    }


def main():
    alpha = np.radians(20.0)
    pair = SpurPair(SpurGear(20, 4e-3, alpha, 0.02, 0.01), SpurGear(40, 4e-3, alpha, 0.02, 0.01))
    ranges = pair.flank_radii()
    with tempfile.TemporaryDirectory() as cache:
        start = time.perf_counter()
        teeth = [tooth_compliance(g.section(), r, 6, 8, E, NU, 3e-3, 1.5e-3, cache_dir=cache)
                 for g, r in zip((pair.pinion, pair.gear), ranges)]
        t_matrices = time.perf_counter() - start
        start = time.perf_counter()
        cached = [tooth_compliance(g.section(), r, 6, 8, E, NU, 3e-3, 1.5e-3, cache_dir=cache)
                  for g, r in zip((pair.pinion, pair.gear), ranges)]
        t_cache = time.perf_counter() - start
    phis = np.arange(21) / 21 * pair.mesh_cycle
    start = time.perf_counter()
    res = loaded_tca(lambda p: pair.contact_cells(p, 16, 9, 0.4e-3), phis, *cached,
                     contact_modulus(E, NU, E, NU), 200.0, progress=False)
    t_ltca = time.perf_counter() - start
    k = np.array([r.single.k_m for r in res])
    with tempfile.TemporaryDirectory() as cache:
        hypoid = hypoid_a(cache)
    spur = {
        "geometry": "spur limit 20/40, m 4 mm, b 20 mm",
        "influence_matrices_s": {"value": t_matrices, "target": 300.0,
                                 "dofs": [t.n_dofs for t in teeth], "load_cases": 48},
        "cache_load_s": t_cache,
        "ltca_21_roll_angles_s": {"value": t_ltca, "target": 60.0,
                                  "cells_per_roll_angle_max": max(r.cells.separation.size for r in res),
                                  "active_set_iterations_max": max(r.solution.iterations for r in res)},
        "mean_mesh_stiffness_N_per_mm_um": float(k.mean() / 0.02 / 1e9),
    }
    result = {"spur_limit": spur, "gear_set_A": hypoid}
    write_result("bench_ltca", result)


if __name__ == "__main__":
    main()
