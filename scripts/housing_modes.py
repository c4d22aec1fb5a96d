"""Housing stage 2: coupled FE model (tube ends fixed, seats tied to the bearing-sleeve centres),
normal modes, the Craig-Bampton model with modal damping for eq 7.14, and the response basis of
the forced response (modes to the response cut-off plus the residual flexibility of the 24
sleeve DOFs), so the FE model is solved once per housing geometry.

Outputs: CB NPZ (``M``, ``K``, ``C``, ``boundary_labels`` for bearings 1-4 x (ux, uy, uz, rx,
ry, rz) in the fixed frame, ``sleeve_centres``, ``modal_frequencies_hz``), the coupled-housing
frequencies to ``cutoff_hz`` (CSV), a JSON summary, a VTU of the first mode shapes, the skin
basis NPZ (:func:`axlewhine.housing.modes.skin_basis_arrays`) and the modal inputs NPZ
(:func:`axlewhine.housing.modes.modal_input_arrays`).
"""

import logging
import time

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.fem.eigen import Modes
from axlewhine.housing.coupling import modal_damping_matrix
from axlewhine.housing.geometry import geometry_from_config, tet_mesh_from_arrays
from axlewhine.housing.modes import (
    MASTER_LABELS,
    housing_craig_bampton,
    housing_model,
    housing_modes,
    modal_input_arrays,
    response_basis,
    skin_basis_arrays,
    write_vtu,
)

log = logging.getLogger("housing_modes")

N_VTU_MODES = 6


def main(config: dict, mesh_path: str, out: dict[str, str]) -> None:
    """Modes, Craig-Bampton model and response basis of the housing.

    Parameters
    ----------
    config : dict
        Merged case parameters; uses ``housing`` (``youngs_modulus`` [Pa], ``poisson_ratio``,
        ``density`` [kg/m^3], ``cutoff_hz`` [Hz], ``response_cutoff_hz`` [Hz],
        ``modal_damping_ratio``) and the geometry keys.
    mesh_path : str
        FE mesh NPZ.
    out : dict of str
        Output paths ``cb``, ``modes``, ``summary``, ``vtu``, ``skin_basis``, ``modal_inputs``
        (NPZ, CSV, JSON, VTU, NPZ, NPZ).
    """
    h = config["housing"]
    g = geometry_from_config(config)
    t0 = time.perf_counter()
    model = housing_model(tet_mesh_from_arrays(io.read_npz(mesh_path)), h["youngs_modulus"],
                          h["poisson_ratio"], h["density"], g.sleeve_centres)
    t_asm = time.perf_counter() - t0
    basis = response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"])
    t_basis = time.perf_counter() - t0 - t_asm
    if h["cutoff_hz"] <= h["response_cutoff_hz"]:
        keep = basis.modes.frequencies_hz <= h["cutoff_hz"]
        modes = Modes(basis.modes.frequencies_hz[keep], basis.modes.shapes[:, keep])
    else:
        modes = housing_modes(model, h["cutoff_hz"])
    log.info("response basis: %d modes to %.0f Hz + 24 residual shapes in %.1f s",
             basis.n_modes, h["response_cutoff_hz"], t_basis)
    io.write_npz(out["skin_basis"], **skin_basis_arrays(model, basis))
    io.write_npz(out["modal_inputs"], **modal_input_arrays(model, basis))
    t1 = time.perf_counter()
    cb = housing_craig_bampton(model, h["cutoff_hz"])
    t_cb = time.perf_counter() - t1
    C = modal_damping_matrix(cb.M, cb.K, h["modal_damping_ratio"])
    log.info("housing: %d DOF, %d modes below %.0f Hz, CB %d + %d", model.K.shape[0],
             modes.frequencies_hz.size, h["cutoff_hz"], cb.n_boundary, cb.n_modes)
    io.write_npz(out["cb"], M=cb.M, K=cb.K, C=C, boundary_labels=np.array(MASTER_LABELS),
                 n_boundary=np.array(cb.n_boundary), sleeve_centres=g.sleeve_centres,
                 modal_frequencies_hz=cb.modal_frequencies_hz)
    io.write_csv(out["modes"], pd.DataFrame({"mode": np.arange(1, modes.frequencies_hz.size + 1),
                                             "frequency_hz": modes.frequencies_hz}))
    write_vtu(out["vtu"], model.mesh, {f"mode_{k + 1}_{modes.frequencies_hz[k]:.0f}Hz":
                                       model.point_displacements(modes.shapes[:, k])
                                       for k in range(min(N_VTU_MODES, modes.frequencies_hz.size))})
    io.write_json(out["summary"], {
        "n_dofs": model.K.shape[0], "n_modes_below_cutoff": modes.frequencies_hz.size,
        "cutoff_hz": h["cutoff_hz"], "first_ten_hz": modes.frequencies_hz[:10],
        "cb_fixed_interface_modes": cb.n_modes, "assembly_s": t_asm,
        "response_cutoff_hz": h["response_cutoff_hz"], "response_modes": basis.n_modes,
        "response_basis_s": t_basis, "craig_bampton_s": t_cb})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config, sm.input.mesh, dict(sm.output))
