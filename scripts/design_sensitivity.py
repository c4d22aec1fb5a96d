"""Design sensitivities of a study's first case: normalised central differences of the overall
L_WA, the three largest L_WA lines, the peak DTE and each bearing's peak force with respect to
the study's parameters, by the in-process case chain (:mod:`axlewhine.case.evaluate`) on the
cached contact table, housing modal inputs and band ATVs; a housing parameter's evaluations take
their housing from rule design_housing_reanalysis (:mod:`axlewhine.case.housing_reanalysis`)."""

import logging
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from contextlib import nullcontext

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.design_outputs import OUTPUTS
from axlewhine.case.design_study import morph_keys
from axlewhine.case.evaluate import ChainInputs, evaluate
from axlewhine.case.sensitivity import sensitivity_table
from axlewhine.case.sensitivity_steps import outputs, share
from axlewhine.case.stages import stage_leaves
from axlewhine.gears.mesh_table import read_mesh_table
from axlewhine.plots.design import tornado

log = logging.getLogger("design_sensitivity")


def chain_inputs(inputs: dict) -> ChainInputs:
    """The cached stage results from the job's named input paths (``modal_inputs``, ``bands``,
    and the contact tables and substructures the case needs)."""
    return ChainInputs(
        modal_inputs=io.read_npz(inputs["modal_inputs"]),
        bands=[io.read_npz(p) for p in inputs["bands"]],
        **{r: read_mesh_table(inputs[r]) for r in ("contact", "ltca") if r in inputs},
        **{r: io.read_npz(inputs[r]) for r in ("shaft_cb", "housing_cb") if r in inputs})


def contact_leaves(params: dict) -> tuple[str, ...]:
    """The leaves the contact stages of the case read (a change needs its own loaded contact)."""
    return tuple({leaf for stage in ("unloaded_tca", "loaded_tca", "mesh_condensation")
                  for leaf in stage_leaves(stage, params)})


def main(params: dict, design: dict, inputs: dict, out: dict, method: str = "",
         cache_dir: str = "", workers: int = 1) -> None:
    """Write the ranked sensitivity table (CSV), a JSON summary and a tornado figure per output.

    Parameters
    ----------
    params : dict
        Merged parameters of the study's first case.
    design : dict
        The study's ``sensitivity`` entry (parameters, steps, relative/absolute tolerances).
    inputs : dict
        Named input paths (:func:`chain_inputs`), and ``housing_reanalysis`` (the reanalysed
        housings' NPZ) when the study steps a housing parameter.
    out : dict
        ``table``, ``summary`` and one PNG path per output (:data:`OUTPUTS`).
    method, cache_dir : str
        Gear cutting method and tooth-compliance cache folder, for the evaluations that step a
        contact parameter: they solve their own loaded contact
        (:func:`axlewhine.case.robustness.own_contact`), both steps alike.
    workers : int
        Processes the evaluations run on (the job's threads; the table does not depend on it).
    """
    cached = chain_inputs(inputs)
    t0 = time.perf_counter()
    base = evaluate(params, cached)
    peaks = base.peak_lines(3)
    t_eval = time.perf_counter() - t0
    log.info("baseline evaluation in %.2f s: %s", t_eval, base.outputs(peaks))
    leaves = contact_leaves(params)
    housing_keys = morph_keys(design["parameters"])
    share(params, cached, leaves, housing_keys,
          io.read_npz(inputs["housing_reanalysis"]) if housing_keys else {}, peaks, method,
          cache_dir)
    pool = (nullcontext() if workers <= 1 else
            ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")))
    n = len(design["parameters"])
    with pool:
        rows = sensitivity_table(
            outputs, params, tuple(design["parameters"]), tuple(design["steps"]), OUTPUTS,
            design["relative_tolerance"], design["absolute_tolerance"],
            progress=lambda i, key: log.info("parameter %d/%d: %s (%.0f s)", i + 1, n, key,
                                             time.perf_counter() - t0),
            absolute_steps=design.get("absolute"), run=map if workers <= 1 else pool.map)
    own_steps = design.get("absolute") or {}
    evaluations = 1 + sum(2 * len(own_steps.get(k, {}).get("steps", design["steps"]))
                          for k in design["parameters"])
    table = pd.DataFrame(rows).sort_values(["output", "rank"]).reset_index(drop=True)
    io.write_csv(out["table"], table)
    for name in OUTPUTS:
        tornado(table, name, out[name])
    elapsed = time.perf_counter() - t0
    disagree = table.loc[~table["steps_agree"], ["parameter", "output"]]
    io.write_json(out["summary"], {
        "baseline": base.outputs(peaks),
        "peak_line_frequencies_hz": base.frequency_hz[peaks],
        "steps": design["steps"], "evaluations": evaluations, "elapsed_s": elapsed,
        "seconds_per_evaluation": elapsed / evaluations,
        "steps_disagree": disagree.to_dict("records"),
        "top_overall_lwa": table[table["output"] == "overall_lwa_dba"].head(5)[
            ["parameter", "slope", "per", "steps_agree"]].to_dict("records")})
    log.info("%d evaluations in %.0f s; %d of %d slopes with disagreeing steps", evaluations,
             elapsed, len(disagree), len(table))
    if not np.isfinite(table["slope"]).all():
        raise ValueError("a sensitivity is not finite: an output vanished at a step")


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.case, sm.params.design, dict(sm.input.items()),
         {k: v for k, v in sm.output.items() if k not in ("pdf", "csv")}, sm.params.method,
         sm.params.cache_dir, sm.threads)
