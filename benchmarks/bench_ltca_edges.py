"""Edge contact of the solid-sector loaded contact (issue 16: points up to the tooth edges).

Per gear set (A, B) and mounting (aligned; the pinion moved 0.2 mm along its axis, Delta H),
the baseline loaded-contact settings at 100 N m up to 5 kN m of pinion torque, 21 roll angles:
mean k_m [N/m], loaded TE peak-to-peak [m], pairs in contact (mean, max), and where the edge
cells (within one TCA cell of an edge, ``ContactCells.edge``) carry load: the share of the
load on each edge of the pinion flank grid (toe, heel, pinion tip, the gear-tip reach row) and
on the gear flank's edge inside it, the largest pressure on an edge cell and overall, and the
largest loaded approach as a share of ``loaded_contact.reach``. Influence matrices from
results/cache/tooth_compliance (built first when missing). Gear sets from the command line
(default A B); writes benchmarks/results/bench_ltca_edges[_<set>..].json.
"""

import copy
import sys
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case.loaded_contact import ltca_case, rest_cells
from axlewhine.case.loading import load_yaml

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "results/cache/tooth_compliance"
TORQUES = (100.0, 350.0, 700.0, 2000.0, 3500.0, 5000.0)
MOUNTINGS = {"aligned": {}, "delta_H_0.2mm": {"pinion_axial": 2e-4}}
EDGES = ("toe", "heel", "tip", "gear_tip_reach", "gear_flank_edge")


def edge_of(case, cone_distance: np.ndarray, height: np.ndarray) -> np.ndarray:
    """The edge each cell is nearest to within one TCA cell, by its pinion blank coordinates:
    toe, heel, pinion tip, gear-tip reach row, else the gear flank's edge inside the grid."""
    g = case.tca.pinion
    stations = g.cone_distance[:, 0]
    step = np.diff(stations).mean() * (1.0 + 1e-6)
    low = np.interp(cone_distance, stations, g.height[:, 0])
    high = np.interp(cone_distance, stations, g.height[:, -1])
    row = np.interp(cone_distance, stations, np.diff(g.height, axis=1).mean(axis=1)) * (1.0 + 1e-6)
    return np.select([cone_distance < stations[0] + step, cone_distance > stations[-1] - step,
                      height > high - row, height < low + row],
                     ["toe", "heel", "tip", "gear_tip_reach"], "gear_flank_edge")


def run(params: dict) -> dict:
    """The summary of every torque of TORQUES for one gear set and mounting."""
    case = ltca_case(params, params["tooth_contact"]["method"], str(CACHE))
    out = {"opposite_flank": {"pinion": case.pinion.opposite_flank,
                              "gear": case.gear.opposite_flank}}
    for torque in TORQUES:
        res = case.solve(torque, progress=False)
        cells = rest_cells(case, res)
        force = np.concatenate([r.solution.forces for r in res])
        edge = np.concatenate([r.cells.edge for r in res]) & (force > 0.0)
        where = edge_of(case, cells["cone_distance"], cells["height"])
        pairs = np.array([r.loaded_pairs for r in res])
        out[f"{torque:g}"] = {
            "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
            "loaded_te_peak_to_peak_m": float(np.ptp([r.single.e_L for r in res])),
            "pairs_mean": float(pairs.mean()),
            "pairs_max": int(pairs.max()),
            "edge_load_share": {e: float(force[edge & (where == e)].sum() / force.sum())
                                for e in EDGES},
            "max_edge_pressure_Pa": float(cells["pressure"][edge].max()) if edge.any() else 0.0,
            "max_pressure_Pa": float(cells["pressure"].max()),
            "torque_residual_max": float(max(r.solution.torque_residual for r in res)),
            "approach_over_reach_max": float(max(np.max(r.cells.arms) * r.solution.rotation
                                                 / r.cells.reach for r in res)),
        }
        print(params["gear_set"], torque, out[f"{torque:g}"], flush=True)
    return out


def main(sets: list[str]):
    base = load_yaml(ROOT / "config/config.yaml")
    result = {"note": "shared 2-core machine", "torques_N_m": list(TORQUES), "sets": {}}
    for gear_set in sets:
        result["sets"][gear_set] = {}
        for name, misalignment in MOUNTINGS.items():
            params = copy.deepcopy(base)
            params["gear_set"] = gear_set
            params["tooth_contact"]["misalignment"].update(misalignment)
            result["sets"][gear_set][name] = run(params)
    suffix = "" if sets == ["A", "B"] else "_" + "_".join(sets)
    write_result(f"bench_ltca_edges{suffix}", result)


if __name__ == "__main__":
    main(sys.argv[1:] or ["A", "B"])
