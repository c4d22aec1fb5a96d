"""Modal analysis of one case: undamped and gyroscopic modes, shapes, strain-energy split."""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.case import rotor as case_rotor
from axlewhine.case.case import substructure_files
from axlewhine.dynamics.lumped import LABELS
from axlewhine.dynamics.modal import gyroscopic_modes, strain_energy_split, undamped_modes
from axlewhine.gears.mesh_table import read_mesh_table

log = logging.getLogger("dynamics_modes")


def main(params: dict, table_path: str, output: str,
         substructures: dict[str, str] | None = None) -> None:
    """Write one row per mode: frequencies, the shape (max |.| = 1) and the energy fractions."""
    rotor, _ = case_rotor.rotor(params, read_mesh_table(table_path),
                           io.read_npz_inputs(substructures or {}))
    modes = undamped_modes(rotor)
    gyro = gyroscopic_modes(rotor)
    lumped = modes.shapes[:len(LABELS)]   # the 14 lumped coordinates (shafts append theirs)
    peak = np.abs(lumped).max(axis=0)
    shapes = lumped / np.where(peak > 0, peak, 1.0)
    # every mode of the 14-DOF model; with substructures, all modes to 1.5 x the sweep's top, or
    # to dynamics.modes_max_hz when higher (an operating map's highest order line)
    d = params["dynamics"]
    f_keep = max(1.5 * d["frequency_max_hz"], d.get("modes_max_hz", 0.0))
    n_keep = max(len(LABELS), int(np.sum(modes.frequencies_hz <= f_keep)))
    rows = []
    for i, f in enumerate(modes.frequencies_hz[:n_keep]):
        row = {"mode": i + 1, "frequency_hz": f, "gyroscopic_frequency_hz": gyro.frequencies_hz[i]}
        row.update({f"shape_{label}": shapes[j, i] for j, label in enumerate(LABELS)})
        row.update({f"energy_{g}": e for g, e in strain_energy_split(rotor, modes.shapes[:, i]).items()})
        rows.append(row)
    io.write_csv(output, {name: [row[name] for row in rows] for name in rows[0]})
    log.info("modes [Hz]: %s", np.round(modes.frequencies_hz, 1))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.input.table, snakemake.output[0],  # noqa: F821
         substructure_files(snakemake.input))  # noqa: F821
