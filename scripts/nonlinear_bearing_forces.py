"""Dynamic bearing forces at bearings 1-4 from the nonlinear time response (history, spectrum).

On a rigid housing the support forces of the nonlinear run are spread over the real bearings as
the shaft does, B_k K_SB^-1 F(t); on a flexible housing they come from the coupled model's
two-port motion (body centre and outer rings, ``<body>_ports`` of the run), K_b (inner - outer)
(``body_bearing_forces``; both maps are linear, so they apply sample by sample).
"""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.bearings.bearing_forces import BODIES, body_bearing_forces
from axlewhine.dynamics.spectra import amplitude_spectrum

log = logging.getLogger("nonlinear_bearing_forces")
DIRECTIONS = ("horizontal", "axial", "vertical")


def main(nonlinear_path: str, shaft_bearing_path: str, npz_path: str, csv_path: str,
         f_max_hz: float) -> None:
    """Write the bearing-force histories (NPZ) and their amplitude spectra to ``f_max_hz`` (CSV).

    NPZ: ``time`` [s], ``bearing_forces`` (nt, 4, 6: Fx horizontal, Fy axial, Fz vertical, Mx,
    My, Mz in body axes) [N, N m], ``mesh_frequency_hz``.
    """
    nl, sb = io.read_npz(nonlinear_path), io.read_npz(shaft_bearing_path)
    forces = np.concatenate([body_bearing_forces(sb, body, k, nl[f"{body}_support"], nl.get(f"{body}_ports"))
                             for body, k in BODIES], axis=1)
    t = nl["time"]
    io.write_npz(npz_path, time=t, bearing_forces=forces, mesh_frequency_hz=nl["mesh_frequency_hz"])
    freq, amp = amplitude_spectrum(forces[..., :3], t[1] - t[0])
    cols = {"frequency_hz": freq}
    for k in range(4):
        for j, name in enumerate(DIRECTIONS):
            cols[f"bearing{k + 1}_{name}_N"] = amp[:, k, j]
    frame = pd.DataFrame(cols)
    io.write_csv(csv_path, frame[frame.frequency_hz <= f_max_hz])
    f_mesh = float(nl["mesh_frequency_hz"])
    peak = freq[np.argmax(amp.max(axis=(1, 2)))]
    log.info("largest bearing-force line at %.1f Hz = %.2f x mesh frequency %.1f Hz", peak,
             peak / f_mesh, f_mesh)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.input.nonlinear, snakemake.input.shaft_bearing, snakemake.output.npz,  # noqa: F821
         snakemake.output.csv, snakemake.params.case["dynamics"]["spectrum_max_hz"])  # noqa: F821
