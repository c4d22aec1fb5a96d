"""Loaded TCA of one case over one mesh cycle: contact cells, forces and TE per roll angle (NPZ).

Inputs from the merged case parameters: the unloaded-TCA keys (``tooth_contact``, see
``axlewhine.gears.tca_case``) and ``loaded_contact`` (documented in config/config.yaml).
"""

import logging
from dataclasses import replace

import numpy as np

from axlewhine import io, runlog
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import hypoid_cells, loaded_tca
from axlewhine.gears.spur_limit import virtual_pair
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tca_case import tca_case
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles
from axlewhine.gears.tooth_compliance import tooth_compliance

log = logging.getLogger("loaded_tca")



def main(params: dict, cells_path: str, cache_dir: str, torque: float | None = None) -> None:
    """Run the loaded TCA of the case and write every roll angle's cells, forces and TE."""
    lc = params["loaded_contact"]
    fe = lc["fe"]
    case = tca_case(params)
    case = replace(case, n_l=lc["grid"]["lengthwise"], n_h=lc["grid"]["profile"])
    blank = case.blank
    gear_set = params["gear_sets"][params["gear_set"]]
    alpha = blank.pressure_angle_concave if case.side == "concave" else blank.pressure_angle_convex
    vp, vg = virtual_pair(blank, gear_set["pinion"]["spiral_angle"], alpha, fe["clearance"],
                          fe["rim_depth"])
    e, nu = lc["youngs_modulus"], lc["poisson_ratio"]
    teeth = [tooth_compliance(g.section(), g.flank_radii, fe["n_arc"], fe["n_face"], e, nu,
                              fe["mesh_size"], fe["flank_mesh_size"], cache_dir=cache_dir)
             for g in (vp, vg)]
    rolls = mesh_cycle_roll_angles(blank.pinion_teeth, case.n_roll)
    tca = unloaded_tca(blank, case.side, rolls, case.ease_off, case.misalignment, case.pairs,
                       case.n_l, case.n_h, case.compound)
    torque = float(params["operating"]["torque"] if torque is None else torque)
    index = {float(p): i for i, p in enumerate(rolls)}

    def cells(phi):
        return hypoid_cells(tca, index[float(phi)], blank.pinion_teeth, vp.pitch_radius,
                            vg.pitch_radius, lc["reach"], tuple(lc["refine"]))

    res = loaded_tca(cells, rolls, *teeth, contact_modulus(e, nu, e, nu), torque)
    sizes = [r.cells.separation.size for r in res]

    def cat(get):
        return np.concatenate([get(r) for r in res])

    io.write_npz(
        cells_path,
        roll_angle=rolls, rotation=np.array([r.solution.rotation for r in res]),
        unloaded_te=np.array([r.cells.unloaded_te for r in res]),
        unloaded_angular_te=tca.transmission_error, torque=np.array(torque),
        pinion_teeth=np.array(blank.pinion_teeth), gear_teeth=np.array(blank.gear_teeth),
        offset=np.array(blank.offset), cell_roll=np.repeat(np.arange(len(res)), sizes),
        pair=cat(lambda r: r.cells.pair), position=cat(lambda r: r.cells.positions),
        normal=cat(lambda r: r.cells.normals), force=cat(lambda r: r.solution.forces),
        separation=cat(lambda r: r.cells.separation), arm=cat(lambda r: r.cells.arms),
        cell_area=np.array(4.0 * np.prod(res[0].cells.half_size)),
    )
    log.info("loaded TCA at %g N m: mean k_m %.3e N/m, loaded TE p-p %.3e m, pairs %s", torque,
             np.mean([r.single.k_m for r in res]), np.ptp([r.single.e_L for r in res]),
             sorted({r.loaded_pairs for r in res}))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.output.cells, snakemake.params.cache_dir)  # noqa: F821
