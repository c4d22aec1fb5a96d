"""The housing parameters of a sensitivity study (wall thickness, rib height): the baseline
mesh morphed at each step and reanalysed on the baseline's response basis, enriched with each
morph's own shapes (:mod:`axlewhine.case.reanalysed_housings`), so the design-sensitivity job
reuses the baseline's band ATVs. The baseline basis is rule housing_modes' reduced basis
(memory-mapped, checked against its skin basis): no baseline eigen-solve here."""

import logging
import time

import numpy as np

from axlewhine import io, runlog
from axlewhine.case.design_study import morph_keys
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.case.reanalysed_housings import check_stored_basis, reanalyse, skin_operators
from axlewhine.housing.geometry import tet_mesh_from_arrays
from axlewhine.housing.modes import read_reduced_basis

log = logging.getLogger("design_sensitivity_housing")


def main(params: dict, design: dict, inputs: dict, out: dict) -> None:
    """Write the reanalysed housings (NPZ) and a JSON summary.

    Parameters
    ----------
    params : dict
        Merged parameters of the study's first case (``housing``: material, ``response_cutoff_hz``
        [Hz], geometry [m]).
    design : dict
        The study's ``sensitivity`` entry (``parameters``, relative ``steps``).
    inputs : dict
        ``mesh`` (the baseline housing mesh NPZ), ``skin_basis`` (its stored skin basis NPZ) and
        ``reduced_basis`` (the same basis in the FE's reduced coordinates, NPY).
    out : dict
        ``reanalysis`` (NPZ) and ``summary`` (JSON) paths.
    """
    t0 = time.perf_counter()
    model = housing_fe_model(tet_mesh_from_arrays(io.read_npz(inputs["mesh"])), params)
    stored = io.read_npz(inputs["skin_basis"])
    T = read_reduced_basis(inputs["reduced_basis"])
    check_stored_basis(skin_operators(model)[0], T, stored)
    eigenvalues = (2.0 * np.pi * stored["mode_frequencies_hz"]) ** 2
    t_basis = time.perf_counter() - t0
    log.info(
        "baseline basis: %d modes + %d residual shapes, %d DOF, read and checked in %.0f s",
        eigenvalues.size,
        T.shape[1] - eigenvalues.size,
        model.K.shape[0],
        t_basis,
    )
    keys = morph_keys(design["parameters"])
    arrays, summary = reanalyse(params, model, T, eigenvalues, keys, design["steps"])
    io.write_npz(out["reanalysis"], **arrays)
    io.write_json(
        out["summary"],
        {
            "baseline_basis_s": t_basis,
            "reanalysis_s": time.perf_counter() - t0 - t_basis,
            "n_dofs": model.K.shape[0],
            "entries": summary,
        },
    )


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.case, sm.params.design, dict(sm.input.items()), dict(sm.output.items()))
