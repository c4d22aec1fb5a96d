"""Unloaded TCA of one case: mesh table, contact path and pattern, unloaded TE (with figures)."""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.tooth_contact import tca_case
from axlewhine.gears.flank_vtu import write_flank_vtu
from axlewhine.gears.mesh_table import write_mesh_table
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles, tca_mesh_table
from axlewhine.plots.tca import contact_pattern, unloaded_te

log = logging.getLogger("unloaded_tca")


def main(params: dict, method: str, table_path: str, path_csv: str, pattern_vtu: str,
         pattern_png: str, te_png: str) -> None:
    """Run the unloaded TCA over one mesh cycle and write the mesh table and figures."""
    case = tca_case(params, method)
    rolls = mesh_cycle_roll_angles(case.blank.pinion_teeth, case.n_roll)
    res = unloaded_tca(case.blank, case.side, rolls, case.ease_off, case.misalignment,
                       case.pairs, case.n_l, case.n_h, case.compound)
    layout = params["layout"]
    write_mesh_table(table_path, tca_mesh_table(res, layout["pinion_body_centre_y"],
                                                   layout["gear_body_centre_x"],
                                                   case.blank.offset))
    io.write_csv(path_csv, pd.DataFrame({
        "roll_angle": res.roll_angle, "pair": res.pair, "te_rad": res.transmission_error,
        "L": res.contact_blank[:, 0], "h": res.contact_blank[:, 1],
        **{f"r_{a}": res.contact_point[:, i] for i, a in enumerate("xyz")},
        **{f"n_{a}": res.contact_normal[:, i] for i, a in enumerate("xyz")}}))
    sep = np.where(np.isnan(res.separation), np.inf, res.separation)
    min_sep = np.min(sep, axis=(0, 1))          # inf: the cell never meets the gear flank
    write_flank_vtu(pattern_vtu, res.pinion, {"min_separation": min_sep,
                                              "pattern": res.pattern.astype(float)})
    label = f"{params['gear_set']} {method} {case.side}"
    contact_pattern(res, pattern_png, title=f"Unloaded contact, gear set {label}")
    unloaded_te({label: res}, case.blank.pinion_teeth, te_png)
    log.info("unloaded TE peak-to-peak %.3e rad over %d roll angles", np.ptp(res.transmission_error),
             len(rolls))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.wildcards.method,  # noqa: F821
         snakemake.output.table, snakemake.output.path, snakemake.output.pattern_vtu,  # noqa: F821
         snakemake.output.pattern, snakemake.output.te)  # noqa: F821
