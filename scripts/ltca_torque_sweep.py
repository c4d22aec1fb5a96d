"""Loaded TCA of one case over one mesh cycle at each torque of ``loaded_contact.sweep_torques``.

Writes one row per torque: mean mesh stiffness, its first harmonic, loaded TE peak-to-peak,
tooth pairs in contact (min, mean, max over the cycle), mean contact area, the compliance
split over the cycle (``split_<share>``: contact, each body's teeth, rim and web/blank, of the
mesh compliance; :func:`axlewhine.gears.ltca.cycle_split`) and the solve time (the influence matrices
come from the shared cache); and the loaded pattern at every torque:
the largest contact pressure of each cell over the mesh cycle (figure, one panel per torque),
and the cells of every roll angle on the pinion at rest with one pressure field per torque (VTU).
"""

import logging
import time

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.loaded_contact import ltca_case, rest_cells
from axlewhine.gears.excitation import harmonics_from_samples
from axlewhine.gears.flank_vtu import write_point_vtu
from axlewhine.gears.ltca import SPLIT_SHARES, cycle_split
from axlewhine.plots.tca import sweep_patterns

log = logging.getLogger("ltca_torque_sweep")


def main(params: dict, method: str, csv_path: str, cache_dir: str, pattern_path: str,
         pattern_vtu: str) -> None:
    """Solve the loaded TCA (gear cutting ``method``) at every sweep torque and write the
    per-torque summary and loaded patterns."""
    case = ltca_case(params, method, cache_dir)
    rows, pressures = [], {}
    for torque in params["loaded_contact"]["sweep_torques"]:
        start = time.perf_counter()
        res = case.solve(torque)
        wall = time.perf_counter() - start
        cells = rest_cells(case, res)  # the same cells at every torque
        pressures[float(torque)] = cells["pressure"]
        k = np.array([r.single.k_m for r in res])
        k_mean, k_h = harmonics_from_samples(k, 1)
        pairs = np.array([r.loaded_pairs for r in res])
        split = cycle_split(res, case.pinion, case.gear, case.modulus, case.compliance_at)
        rows.append({
            "torque_N_m": float(torque), "mean_mesh_stiffness_N_per_m": k_mean,
            "mesh_stiffness_order1_N_per_m": float(np.abs(k_h[0])),
            "loaded_te_peak_to_peak_m": float(np.ptp([r.single.e_L for r in res])),
            "pairs_min": int(pairs.min()), "pairs_mean": float(pairs.mean()),
            "pairs_max": int(pairs.max()),
            "contact_area_mean_m2": float(np.mean([r.contact_area for r in res])),
            **{f"split_{k}": split[k] for k in SPLIT_SHARES},
            "roll_angles": len(res), "wall_time_s": wall,
        })
        log.info("%g N m: k_m %.3e N/m, pairs %d-%d, contact share %.3f, %.1f s", torque, k_mean,
                 pairs.min(), pairs.max(), split["contact"], wall)
    io.write_csv(csv_path, pd.DataFrame(rows))
    sweep_patterns(cells["cone_distance"], cells["height"], pressures, pattern_path)
    write_point_vtu(pattern_vtu, cells["rest_position"],
                    {f"pressure_Pa_{t:g}_N_m": p for t, p in pressures.items()})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.wildcards.method, snakemake.output.csv,  # noqa: F821
         snakemake.params.cache_dir, snakemake.output.pattern,  # noqa: F821
         snakemake.output.pattern_vtu)  # noqa: F821
