"""Dynamic bearing forces at bearings 1-4 from the LTI response (rigid or flexible housing)."""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.bearings.bearing_forces import BODIES, lti_bearing_forces

log = logging.getLogger("bearing_forces")
DIRECTIONS = ("horizontal", "axial", "vertical")


def main(lti_path: str, shaft_bearing_path: str, npz_path: str, csv_path: str) -> None:
    """Bearing forces of every TE order; on a flexible housing also the outer-ring motion.

    NPZ: ``orders``, ``mesh_frequency_hz``, ``bearing_forces`` (orders, frequencies, 4, 6:
    Fx horizontal, Fy axial, Fz vertical, Mx, My, Mz in body axes) [N, N m]; flexible housing:
    ``outer_ring_displacement`` (orders, frequencies, 4, 5: x, y, z, th_x, th_z) [m, rad].
    """
    lti, sb = io.read_npz(lti_path), io.read_npz(shaft_bearing_path)
    forces = lti_bearing_forces(lti, sb)
    extra = {}
    if "pinion_ports" in lti:
        rings = [lti[f"{body}_ports"][..., 5:] for body, _ in BODIES]
        extra["outer_ring_displacement"] = np.concatenate(
            [r.reshape(r.shape[:2] + (-1, 5)) for r in rings], axis=2)
    io.write_npz(npz_path, mesh_frequency_hz=lti["mesh_frequency_hz"], orders=lti["orders"],
                 bearing_forces=forces, **extra)
    cols = {"mesh_frequency_hz": lti["mesh_frequency_hz"]}
    for k in range(4):
        for j, name in enumerate(DIRECTIONS):
            cols[f"bearing{k + 1}_{name}_N"] = np.abs(forces[0, :, k, j])
    io.write_csv(csv_path, cols)
    log.info("peak first-order bearing forces [N]: %s",
             ", ".join(f"{name} {np.max(col):.4g}" for name, col in cols.items() if name != "mesh_frequency_hz"))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.input.lti, snakemake.input.shaft_bearing, snakemake.output.npz,  # noqa: F821
         snakemake.output.csv)  # noqa: F821
