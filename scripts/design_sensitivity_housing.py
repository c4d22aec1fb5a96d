"""The housing parameters of a sensitivity study (wall thickness, rib height): the baseline
mesh morphed at each step and reanalysed on the baseline's response basis
(:mod:`axlewhine.case.housing_reanalysis`), so the design-sensitivity job reuses the baseline's
band ATVs. The baseline basis is recomputed here (one housing eigen-solve; rule housing_modes
stores only its values at the sleeves and the skin) and checked against the stored one."""

import logging
import time

from axlewhine import io, runlog
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.case.housing_reanalysis import morph_keys
from axlewhine.case.reanalysed_housings import aligned_basis, reanalyse
from axlewhine.housing.geometry import tet_mesh_from_arrays
from axlewhine.housing.modes import response_basis

log = logging.getLogger("design_sensitivity_housing")


def main(params: dict, design: dict, inputs: dict, out: dict) -> None:
    """Write the reanalysed housings (NPZ) and a JSON summary.

    Parameters
    ----------
    params : dict
        Merged parameters of the study's first case (``housing``: material, ``response_cutoff_hz``
        [Hz], ``modal_damping_ratio``, geometry [m]).
    design : dict
        The study's ``sensitivity`` entry (``parameters``, relative ``steps``).
    inputs : dict
        ``mesh`` (the baseline housing mesh NPZ) and ``skin_basis`` (its stored skin basis).
    out : dict
        ``reanalysis`` (NPZ) and ``summary`` (JSON) paths.
    """
    h = params["housing"]
    t0 = time.perf_counter()
    mesh = tet_mesh_from_arrays(io.read_npz(inputs["mesh"]))
    model = housing_fe_model(mesh, params)
    basis = response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"])
    T = aligned_basis(model, basis, io.read_npz(inputs["skin_basis"]))
    t_basis = time.perf_counter() - t0
    log.info(
        "baseline basis: %d modes + 24 residual shapes, %d DOF, in %.0f s", basis.n_modes, model.K.shape[0], t_basis
    )
    keys = morph_keys(design["parameters"])
    arrays, summary = reanalyse(params, mesh, model, T, keys, design["steps"])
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
