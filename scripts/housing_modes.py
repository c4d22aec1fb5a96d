"""Housing stage 2: coupled FE model (tube ends fixed, seats tied to the bearing-sleeve centres),
normal modes to the cut-off, and the Craig-Bampton model with modal damping for eq 7.14.

Outputs: CB NPZ (``M``, ``K``, ``C``, ``boundary_labels`` for bearings 1-4 x (ux, uy, uz, rx,
ry, rz) in the fixed frame, ``sleeve_centres``, ``modal_frequencies_hz``), the coupled-housing
frequencies (CSV), a JSON summary and a VTU of the first mode shapes.
"""

import logging
import time

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.housing.coupling import modal_damping_matrix
from axlewhine.housing.geometry import geometry_from_config, tet_mesh_from_arrays
from axlewhine.housing.modes import (
    housing_craig_bampton,
    housing_model,
    housing_modes,
    write_vtu,
)

log = logging.getLogger("housing_modes")

N_VTU_MODES = 6
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")


def main(config: dict, mesh_path: str, cb_path: str, modes_path: str, summary_path: str,
         vtu_path: str) -> None:
    """Modes and Craig-Bampton model of the housing.

    Parameters
    ----------
    config : dict
        Merged case parameters; uses ``housing`` (``youngs_modulus`` [Pa], ``poisson_ratio``,
        ``density`` [kg/m^3], ``cutoff_hz`` [Hz], ``modal_damping_ratio``) and the geometry keys.
    mesh_path : str
        FE mesh NPZ.
    cb_path, modes_path, summary_path, vtu_path : str
        Outputs (NPZ, CSV, JSON, VTU).
    """
    h = config["housing"]
    g = geometry_from_config(config)
    t0 = time.perf_counter()
    model = housing_model(tet_mesh_from_arrays(io.read_npz(mesh_path)), h["youngs_modulus"], h["poisson_ratio"],
                          h["density"], g.sleeve_centres)
    t_asm = time.perf_counter() - t0
    modes = housing_modes(model, h["cutoff_hz"])
    t_eig = time.perf_counter() - t0 - t_asm
    cb = housing_craig_bampton(model, h["cutoff_hz"])
    C = modal_damping_matrix(cb.M, cb.K, h["modal_damping_ratio"])
    log.info("housing: %d DOF, %d modes below %.0f Hz, CB %d + %d", model.K.shape[0],
             modes.frequencies_hz.size, h["cutoff_hz"], cb.n_boundary, cb.n_modes)
    labels = np.array([f"bearing_{j + 1}_{d}" for j in range(4) for d in DOF_NAMES])
    io.write_npz(cb_path, M=cb.M, K=cb.K, C=C, boundary_labels=labels,
                 n_boundary=np.array(cb.n_boundary), sleeve_centres=g.sleeve_centres,
                 modal_frequencies_hz=cb.modal_frequencies_hz)
    io.write_csv(modes_path, pd.DataFrame({"mode": np.arange(1, modes.frequencies_hz.size + 1),
                                           "frequency_hz": modes.frequencies_hz}))
    write_vtu(vtu_path, model.mesh, {f"mode_{k + 1}_{modes.frequencies_hz[k]:.0f}Hz":
                                     model.point_displacements(modes.shapes[:, k])
                                     for k in range(min(N_VTU_MODES, modes.frequencies_hz.size))})
    io.write_json(summary_path, {
        "n_dofs": model.K.shape[0], "n_modes_below_cutoff": modes.frequencies_hz.size,
        "cutoff_hz": h["cutoff_hz"], "first_ten_hz": modes.frequencies_hz[:10],
        "cb_fixed_interface_modes": cb.n_modes, "assembly_s": t_asm, "eigen_s": t_eig})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config, sm.input.mesh, sm.output.cb, sm.output.modes, sm.output.summary,
         sm.output.vtu)
