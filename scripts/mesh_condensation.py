"""Mesh condensation of a loaded TCA (eq 2.6-2.10, 5.1-5.5): mesh table and summary.

Reads the cells NPZ of scripts/loaded_tca.py; writes the condensed mesh table (single-point rows
pair = -1, multi-point rows per tooth pair), a JSON summary with the mean mesh stiffness, TE
and stiffness harmonics 1-3, the pairs in contact and the mean mesh point, and the loaded
contact pattern: the largest contact pressure of every pinion cell over the mesh cycle, as a
figure on the flank (blank coordinates) and as a VTU point cloud on the pinion at rest.
"""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.gears.condensation import condense, condensed_mesh_table
from axlewhine.gears.excitation import harmonics_from_samples
from axlewhine.gears.flank_vtu import write_point_vtu
from axlewhine.gears.mesh_table import write_mesh_table
from axlewhine.plots.tca import loaded_pattern

log = logging.getLogger("mesh_condensation")


def main(params: dict, cells_path: str, table_path: str, summary_path: str, pattern_path: str,
         pattern_vtu: str) -> None:
    """Condense every roll angle of the loaded TCA and write the mesh table, summary and the
    loaded pattern."""
    d = io.read_npz(cells_path)
    # pair labels: tooth offsets from the first pair in reach, so that consecutive teeth differ
    # by 1 (the multi-point mesh tiles one tooth's engagement with them)
    label = d["pair_offset"][d["pair"]] - d["pair_offset"].min()
    states = []
    for i in range(len(d["roll_angle"])):
        m = d["cell_roll"] == i
        states.append(condense(d["position"][m], d["normal"][m], d["force"][m],
                               d["separation"][m], d["arm"][m], label[m], d["rotation"][i],
                               float(d["unloaded_te"][i])))
    layout = params["layout"]
    table = condensed_mesh_table(d["roll_angle"], states, layout["pinion_body_centre_y"],
                       layout["gear_body_centre_x"], float(d["offset"]))
    single = [s for s, _ in states]
    k = np.array([s.k_m for s in single])
    e_l = np.array([s.e_L for s in single])
    eps0 = np.array([s.eps0 for s in single])
    k_mean, k_h = harmonics_from_samples(k, 3)
    _, e_h = harmonics_from_samples(e_l, 3)
    _, u_h = harmonics_from_samples(eps0, 3)
    loaded = [sum(p.force > 0.0 for p in pairs.values()) for _, pairs in states]
    area = [d["cell_area"] * np.count_nonzero(d["force"][d["cell_roll"] == i] > 0.0)
            for i in range(len(single))]
    summary = {
        "torque_N_m": float(d["torque"]),
        "mean_mesh_stiffness_N_per_m": k_mean,
        "mesh_stiffness_harmonics_N_per_m": {"amplitude": np.abs(k_h), "phase": np.angle(k_h)},
        "loaded_te_peak_to_peak_m": float(np.ptp(e_l)),
        "loaded_te_harmonics_m": {"amplitude": np.abs(e_h), "phase": np.angle(e_h)},
        "unloaded_te_peak_to_peak_m": float(np.ptp(eps0)),
        "unloaded_te_harmonics_m": {"amplitude": np.abs(u_h), "phase": np.angle(u_h)},
        "loaded_pairs_min_max": [int(min(loaded)), int(max(loaded))],
        "contact_area_mean_m2": float(np.mean(area)),
        "mean_mesh_point_fixed_m": np.mean([s.point for s in single], axis=0),
        "mean_line_of_action_fixed": np.mean([s.direction for s in single], axis=0),
    }
    write_mesh_table(table_path, table)
    io.write_json(summary_path, summary)
    pressure = d["force"] / d["cell_area"]
    loaded_pattern(d["cone_distance"], d["height"], pressure, float(d["torque"]), pattern_path)
    write_point_vtu(pattern_vtu, d["rest_position"],
                    {"pressure_Pa": pressure, "roll_index": d["cell_roll"]})
    log.info("k_m mean %.3e N/m, TE p-p %.3e m, pairs %s", k_mean, np.ptp(e_l),
             summary["loaded_pairs_min_max"])


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.input.cells, snakemake.output.table,  # noqa: F821
         snakemake.output.summary, snakemake.output.pattern,  # noqa: F821
         snakemake.output.pattern_vtu)  # noqa: F821
