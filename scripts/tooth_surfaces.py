"""Tooth surfaces of one case: gear flank and conjugate pinion flank grids (VTU, CSV, figure)."""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.tooth_contact import tca_case
from axlewhine.gears.flank_vtu import write_flank_vtu
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import limit_pressure_angle, pinion_flank_grid, pinion_side_to_gear
from axlewhine.plots.tca import flank_grids

log = logging.getLogger("tooth_surfaces")


def main(params: dict, method: str, pinion_vtu: str, gear_vtu: str, grid_csv: str,
         figure_png: str) -> None:
    """Write the loaded pinion flank and its gear flank as VTU and CSV, and their figure."""
    case = tca_case(params, method)
    log.info("pitch apexes %s, mean point %s m, limit pressure angle of the %s flank %.2f deg",
             case.blank.pitch_apexes, case.blank.mean_point, case.side,
             np.degrees(limit_pressure_angle(case.blank, case.side)))
    pinion = pinion_flank_grid(case.blank, case.side, case.n_l, case.n_h)
    gear = gear_flank_grid(case.blank, pinion_side_to_gear(case.side), case.n_l, case.n_h)
    write_flank_vtu(pinion_vtu, pinion)
    write_flank_vtu(gear_vtu, gear)
    rows = []
    for g in (pinion, gear):
        p, n = g.points.reshape(-1, 3), g.normals.reshape(-1, 3)
        rows.append(pd.DataFrame({"member": g.member, "side": g.side,
                                  "cone_distance": g.cone_distance.ravel(),
                                  "height": g.height.ravel(), **{f"r_{a}": p[:, i] for i, a in
                                                                 enumerate("xyz")},
                                  **{f"n_{a}": n[:, i] for i, a in enumerate("xyz")}}))
    io.write_csv(grid_csv, pd.concat(rows, ignore_index=True))
    flank_grids({f"pinion {pinion.side}": pinion, f"gear {gear.side}": gear}, figure_png)
    log.info("%s flanks: pinion %s x %s, gear %s x %s points, max |n| - 1 = %.1e", method,
             *pinion.cone_distance.shape, *gear.cone_distance.shape,
             np.abs(np.linalg.norm(pinion.normals, axis=-1) - 1).max())


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.wildcards.method,  # noqa: F821
         snakemake.output.pinion_vtu, snakemake.output.gear_vtu,  # noqa: F821
         snakemake.output.grid, snakemake.output.figure)  # noqa: F821
