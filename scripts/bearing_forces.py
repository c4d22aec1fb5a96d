"""Dynamic bearing forces at bearings 1-4 from the lumped support forces of the LTI response."""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.bearings.bearing_forces import distribute_support_force

log = logging.getLogger("bearing_forces")
DIRECTIONS = ("horizontal", "axial", "vertical")


def main(lti_path: str, shaft_bearing_path: str, npz_path: str, csv_path: str) -> None:
    """Spread each body's support force over its real bearings (B_k K_SB^-1 F), every TE order."""
    lti, sb = io.read_npz(lti_path), io.read_npz(shaft_bearing_path)
    maps = sb["force_maps"]
    forces = np.concatenate([
        np.stack([distribute_support_force(maps[:2], sb["support_stiffness_pinion"], f)
                  for f in lti["pinion_support"]]),
        np.stack([distribute_support_force(maps[2:], sb["support_stiffness_gear"], f)
                  for f in lti["gear_support"]]),
    ], axis=2)                                   # (orders, frequencies, 4 bearings, 6)
    io.write_npz(npz_path, mesh_frequency_hz=lti["mesh_frequency_hz"], orders=lti["orders"],
                 bearing_forces=forces)
    cols = {"mesh_frequency_hz": lti["mesh_frequency_hz"]}
    for k in range(4):
        for j, name in enumerate(DIRECTIONS):
            cols[f"bearing{k + 1}_{name}_N"] = np.abs(forces[0, :, k, j])
    frame = pd.DataFrame(cols)
    io.write_csv(csv_path, frame)
    log.info("peak first-order bearing forces [N]:\n%s", frame.drop(columns="mesh_frequency_hz").max())


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.input.lti, snakemake.input.shaft_bearing, snakemake.output.npz,  # noqa: F821
         snakemake.output.csv)  # noqa: F821
