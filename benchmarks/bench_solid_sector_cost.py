"""Cost of one solid sector's influence matrices, by step (issue 16: <= 40 s per member on one
thread is the target; one gear set's two bodies <= 10 min, <= 8 GB on 2 cores).

For gear set A's baseline pinion (or the member named on the command line: ``pinion`` or
``gear``): the gmsh mesh, the assembly and the patch loads, the factorization and the solves of
the 160 load cases with the solver the influence matrices use (SuperLU in its symmetric mode,
:func:`axlewhine.fem.eigen.superlu_spd`) and, for comparison, the previous one
(:func:`axlewhine.fem.elasticity.solve_static`: SuperLU's default column ordering), with the
largest difference of their compliance matrices relative to its largest entry (expected at
round-off, <= 1e-9); then the whole :func:`~axlewhine.gears.solid_compliance.solid_compliance`
(no cache). Run it with one BLAS thread (OMP/OPENBLAS/MKL_NUM_THREADS=1); wall times on a shared
machine: the 1-minute load average is recorded before and after. Writes
benchmarks/results/bench_solid_sector_cost[_gear].json.
"""

import os
import resource
import sys
from pathlib import Path

import numpy as np
import yaml
from bench_record import timed, write_result

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.case.loaded_contact import sector_layout
from axlewhine.fem.eigen import superlu_spd
from axlewhine.fem.elasticity import expand, free_dofs, solve_static
from axlewhine.gears.solid_compliance import hypoid_members, sector_load_cases, solid_compliance

ROOT = Path(__file__).resolve().parents[1]


def main(member: str = "pinion") -> dict:
    """Step times of one member's influence matrices (see the module)."""
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    lc, tc = cfg["loaded_contact"], cfg["tooth_contact"]
    so = lc["solid"]
    blank = hypoid_blank(cfg["gear_sets"]["A"], method=tc["method"],
                         cutter_radius=tc["cutter_radius"][tc["method"]],
                         blade_groups=tc["blade_groups"],
                         working_depth_factor=tc["working_depth_factor"],
                         gear_addendum_fraction=tc["gear_addendum_fraction"],
                         pitch_apexes=tc["pitch_apexes"])
    side = "concave" if cfg["operating"]["direction"] == "drive" else "convex"
    m = hypoid_members(blank, side, sector_layout(so, blank, tuple(tc["pairs"])), so["stations"],
                       so["profile"], lc["fe"]["clearance"] * blank.mean_normal_module,
                       so["opposite_flank"])[("pinion", "gear").index(member)]
    args = (*m[:5], so["n_arc"], so["n_face"], lc["youngs_modulus"], lc["poisson_ratio"], m[5])
    load = [os.getloadavg()[0]]
    case, t_cases = timed(lambda: sector_load_cases(*args))
    free = free_dofs(case.model.n_dofs, case.fixed)
    reduced, t_reduce = timed(lambda: case.model.K[free][:, free])
    lu, t_factor = timed(lambda: superlu_spd(reduced))
    u_new, t_solve = timed(lambda: expand(lu.solve(case.loads[free]), free, case.model.n_dofs))
    u_old, t_old = timed(lambda: solve_static(case.model.K, case.loads, case.fixed))
    c_new, c_old = case.loads.T @ u_new, case.loads.T @ u_old
    _, t_total = timed(lambda: solid_compliance(*args[:9], None, args[9]))
    load.append(os.getloadavg()[0])
    return {
        "member": f"gear set A {member}, {cfg['operating']['direction']}, baseline",
        "dofs": int(case.model.n_dofs), "free_dofs": int(free.size),
        "load_cases": int(case.loads.shape[1]),
        "mesh_assembly_loads_s": t_cases, "reduce_s": t_reduce,
        "factorization_superlu_symmetric_s": t_factor, "solves_superlu_symmetric_s": t_solve,
        "factorization_and_solves_solve_static_s": t_old,
        "compliance_difference_relative": {
            "value": float(np.abs(c_new - c_old).max() / np.abs(c_old).max()), "target": 1e-9},
        "solid_compliance_s": {"value": t_total, "target": 40.0},
        "peak_rss_GB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6,
        "load_average_1min_before_after": load,
        "threads": {k: os.environ.get(k) for k in
                    ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")},
    }


if __name__ == "__main__":
    which = sys.argv[1] if len(sys.argv) > 1 else "pinion"
    write_result("bench_solid_sector_cost" + ("" if which == "pinion" else f"_{which}"),
                 main(which))
