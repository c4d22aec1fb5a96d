"""Housing stage 2: coupled FE model (tube ends fixed, seats tied to the bearing-sleeve centres),
normal modes and the response basis of the forced response (modes to the response cut-off plus
the residual flexibility of the 24 sleeve DOFs), so the FE model is solved once per housing
geometry. The Craig-Bampton model of a flexible housing is rule housing_cb.

Outputs: the coupled-housing frequencies to ``cutoff_hz`` (CSV), a JSON summary, a VTU of the
first mode shapes, the skin basis NPZ (:func:`axlewhine.housing.modes.skin_basis_arrays`), the
modal inputs NPZ (:func:`axlewhine.housing.modes.modal_input_arrays`) and the basis in the FE's
reduced coordinates (:func:`axlewhine.housing.modes.write_reduced_basis`, the housing
reanalysis's).
"""

import logging
import time

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.fem.eigen import Modes
from axlewhine.housing.geometry import tet_mesh_from_arrays
from axlewhine.housing.modes import (
    housing_modes,
    modal_input_arrays,
    response_basis,
    skin_basis_arrays,
    write_reduced_basis,
    write_vtu,
)

log = logging.getLogger("housing_modes")

N_VTU_MODES = 6


def main(config: dict, mesh_path: str, out: dict[str, str]) -> None:
    """Modes and response basis of the housing.

    Parameters
    ----------
    config : dict
        Merged case parameters; uses ``housing`` (``youngs_modulus`` [Pa], ``poisson_ratio``,
        ``density`` [kg/m^3], ``cutoff_hz`` [Hz], ``response_cutoff_hz`` [Hz],
        ``modal_damping_ratio``) and the geometry keys.
    mesh_path : str
        FE mesh NPZ.
    out : dict of str
        Output paths ``modes``, ``summary``, ``vtu``, ``skin_basis``, ``modal_inputs``,
        ``reduced_basis`` (CSV, JSON, VTU, NPZ, NPZ, NPY).
    """
    h = config["housing"]
    t0 = time.perf_counter()
    model = housing_fe_model(tet_mesh_from_arrays(io.read_npz(mesh_path)), config)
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
    write_reduced_basis(out["reduced_basis"], basis)
    log.info("housing: %d DOF, %d modes below %.0f Hz", model.K.shape[0],
             modes.frequencies_hz.size, h["cutoff_hz"])
    io.write_csv(out["modes"], pd.DataFrame({"mode": np.arange(1, modes.frequencies_hz.size + 1),
                                             "frequency_hz": modes.frequencies_hz}))
    write_vtu(out["vtu"], model.mesh, {f"mode_{k + 1}_{modes.frequencies_hz[k]:.0f}Hz":
                                       model.point_displacements(modes.shapes[:, k])
                                       for k in range(min(N_VTU_MODES, modes.frequencies_hz.size))})
    io.write_json(out["summary"], {
        "n_dofs": model.K.shape[0], "n_modes_below_cutoff": modes.frequencies_hz.size,
        "cutoff_hz": h["cutoff_hz"], "first_ten_hz": modes.frequencies_hz[:10],
        "assembly_s": t_asm, "response_cutoff_hz": h["response_cutoff_hz"],
        "response_modes": basis.n_modes, "response_basis_s": t_basis})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config, sm.input.mesh, dict(sm.output))
