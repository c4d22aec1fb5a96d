"""Loaded TCA of one case over one mesh cycle: contact cells, forces and TE per roll angle (NPZ).

Inputs from the merged case parameters: the unloaded-TCA keys (``tooth_contact``, see
``axlewhine.case.loaded_contact``) and ``loaded_contact`` (documented in config/config.yaml).
On ``tooth_contact.mounting: system`` the contact runs at the position the axle's deflections
give it (:mod:`axlewhine.case.system_contact`), with the housing's static flexibility at the
seats from its modal inputs for a flexible housing; the JSON records the mounting loop.
"""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.case.loaded_contact import rest_cells
from axlewhine.case.system_contact import system_contact
from axlewhine.housing.forced_response import static_flexibility

log = logging.getLogger("loaded_tca")


def seat_flexibility(modal_inputs_path: str | None):
    """Housing static flexibility at the 24 sleeve DOFs from its modal inputs NPZ (None: rigid)."""
    if modal_inputs_path is None:
        return None
    d = io.read_npz(modal_inputs_path)
    return static_flexibility(d["master_shapes"], d["mode_frequencies_hz"], d["master_residual"])


def mounting_summary(fixed) -> dict:
    """JSON record of the mounting loop (rigid mounts: no iteration, no deflection)."""
    if fixed is None:
        return {"mounting": "rigid", "iterations": 0, "misalignment": np.zeros(4)}
    d = fixed.deflection
    return {"mounting": "system", "iterations": fixed.iterations,
            "misalignment": fixed.misalignment,
            "misalignment_keys": ["delta_e_m", "delta_h_m", "delta_q_m", "delta_sigma_rad"],
            "history": fixed.history, "seat_iterations": d.seat_iterations,
            "seat_motion_body_frames": d.seats,
            "equilibrium_residual_relative": d.equilibrium_residual,
            "bearing_loads_N": np.concatenate([d.pinion.bearing_loads, d.gear.bearing_loads]),
            "mesh_point_fixed_m": fixed.load.point,
            "line_of_action_fixed": fixed.load.line_of_action}


def main(params: dict, method: str, cells_path: str, cache_dir: str, torque: float | None = None,
         mounting_path: str | None = None, modal_inputs_path: str | None = None) -> None:
    """Run the loaded TCA of the case (gear cutting ``method``) on its mounting and write every
    roll angle's cells, forces and TE (and the mounting loop's record to ``mounting_path``)."""
    torque = float(params["operating"]["torque"] if torque is None else torque)
    system = system_contact(params, method, cache_dir, torque, seat_flexibility(modal_inputs_path))
    case, res = system.case, system.results
    tca, rolls, blank = case.tca, case.roll_angles, case.blank
    if mounting_path is not None:
        io.write_json(mounting_path, mounting_summary(system.fixed_point))
    sizes = [r.cells.separation.size for r in res]

    def cat(get):
        return np.concatenate([get(r) for r in res])

    rest = rest_cells(case, res)

    io.write_npz(
        cells_path,
        roll_angle=rolls, rotation=np.array([r.solution.rotation for r in res]),
        unloaded_te=np.array([r.cells.unloaded_te for r in res]),
        unloaded_angular_te=tca.transmission_error, torque=np.array(torque),
        pinion_teeth=np.array(blank.pinion_teeth), gear_teeth=np.array(blank.gear_teeth),
        offset=np.array(blank.offset), pair_offset=np.asarray(tca.pairs),
        cell_roll=np.repeat(np.arange(len(res)), sizes),
        pair=cat(lambda r: r.cells.pair), position=rest["position"],
        rest_position=rest["rest_position"], cone_distance=rest["cone_distance"],
        height=rest["height"],
        normal=cat(lambda r: r.cells.normals), force=cat(lambda r: r.solution.forces),
        separation=cat(lambda r: r.cells.separation), arm=cat(lambda r: r.cells.arms),
        cell_area=np.array(4.0 * np.prod(res[0].cells.half_size)),
    )
    log.info("loaded TCA at %g N m: mean k_m %.3e N/m, loaded TE p-p %.3e m, pairs %s", torque,
             np.mean([r.single.k_m for r in res]), np.ptp([r.single.e_L for r in res]),
             sorted({r.loaded_pairs for r in res}))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.wildcards.method, snakemake.output.cells,  # noqa: F821
         snakemake.params.cache_dir, mounting_path=snakemake.output.mounting,  # noqa: F821
         modal_inputs_path=snakemake.input.get("modal_inputs"))  # noqa: F821
