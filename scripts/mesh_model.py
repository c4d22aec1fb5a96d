"""Mesh model of one case: the condensed mesh table and a summary of the mean mesh geometry."""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.case import lines
from axlewhine.case import rotor as case_rotor
from axlewhine.frames import mesh_vector
from axlewhine.gears.mesh_table import read_mesh_table, write_mesh_table

log = logging.getLogger("mesh_model")


def main(params: dict, table_path: str, summary_path: str, contact_path: str | None = None,
         ltca_path: str | None = None) -> None:
    """Write the mesh table (CSV) and the mesh summary (JSON) of the case's mesh model.

    ``contact_path`` is the contact stage's mesh table, for the TCA-based mesh models;
    ``ltca_path`` the loaded-TCA table for ``mesh.excitation: ltca``. The summary always
    reports the pitch-cone mean point beside it for comparison.
    """
    mesh, body = case_rotor.pitch_cone(params)
    table = case_rotor.case_mesh_table(params, *(read_mesh_table(p) if p else None
                                        for p in (contact_path, ltca_path)))
    h_p, h_g = mesh_vector(body.r_pinion, body.l_pinion), mesh_vector(body.r_gear, body.l_gear)
    summary = {
        "model": params["mesh"]["model"],
        "mesh_point_fixed_m": mesh.point, "line_of_action_fixed": mesh.line_of_action,
        "pinion_radius_m": mesh.pinion_radius, "gear_radius_m": mesh.gear_radius,
        "loaded_flank": mesh.flank, "pressure_angle_rad": mesh.pressure_angle,
        "h_pinion": h_p, "h_gear": h_g, "kinematic_ratio": abs(h_g[4] / h_p[4]),
        "mean_mesh_stiffness_N_per_m": float(np.mean(table.rows().k_m)),   # single-point rows
        "mean_mesh_force_N": params["operating"]["torque"] / abs(h_p[4]),
        "mesh_frequency_hz": lines.mesh_frequency(params),
    }
    write_mesh_table(table_path, table)
    io.write_json(summary_path, summary)
    log.info("mesh point %s m, L %s, ratio %.4f", mesh.point, mesh.line_of_action,
             summary["kinematic_ratio"])


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.output.table, snakemake.output.summary,  # noqa: F821
         snakemake.input.get("contact"), snakemake.input.get("ltca"))  # noqa: F821
