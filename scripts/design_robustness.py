"""Monte-Carlo robustness of a study's first case over its assembly tolerances, through the
system-deflection contact (:mod:`axlewhine.case.robustness`: the samples' mounting loop on
the mesh load linearised about the baseline): every sample (CSV), the P5/P50/P95
(the study's percentiles) of the overall L_WA and of the loaded (e_L) and unloaded (eps0) TE
harmonics per torque with their bootstrap standard errors (CSV, JSON), and a figure of the
L_WA and of each e_L harmonic."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.design_outputs import TE_ORDERS, te_output
from axlewhine.case.design_study import Robustness, Tolerance
from axlewhine.case.evaluate import ChainInputs
from axlewhine.case.robustness import monte_carlo
from axlewhine.plots.design import percentile_bands

log = logging.getLogger("design_robustness")
#: Output -> axis label of its percentile figure (the unloaded TE's are in the tables only).
LABELS = {
    "overall_lwa_dba": "overall $L_{WA}$ (dB(A))",
    **{te_output("loaded", n): f"loaded TE $e_L$, harmonic {n} (m)" for n in range(1, TE_ORDERS + 1)},
}


def main(params: dict, design: dict, method: str, cache_dir: str, inputs: dict, out: dict, workers: int = 1) -> None:
    """Run the Monte-Carlo and write ``samples`` and ``percentiles`` (CSV), ``summary`` (JSON)
    and one PNG per output of :data:`LABELS`.

    Parameters
    ----------
    params : dict
        Merged parameters of the study's first case.
    design : dict
        The study's ``robustness`` entry (fields of :class:`Robustness`).
    method : str
        Gear cutting method of the case.
    cache_dir : str
        Tooth-compliance cache folder.
    inputs : dict
        ``modal_inputs`` and ``bands`` paths of the case's housing.
    out : dict
        ``samples``, ``percentiles``, ``summary`` and the figure PNG paths.
    workers : int
        Processes the samples run on (the job's threads).
    """
    spec = Robustness(
        **{
            **design,
            "tolerances": tuple(Tolerance(**{**t, "limits": tuple(t["limits"])}) for t in design["tolerances"]),
        }
    )
    cached = ChainInputs(
        modal_inputs=io.read_npz(inputs["modal_inputs"]), bands=[io.read_npz(p) for p in inputs["bands"]]
    )
    samples, rows, timing = monte_carlo(
        params, spec, method, cache_dir, cached, progress=lambda m: log.info("%s", m), workers=workers
    )
    io.write_csv(out["samples"], pd.DataFrame(samples))
    table = pd.DataFrame(rows)
    io.write_csv(out["percentiles"], table)
    for name, label in LABELS.items():
        percentile_bands(table, name, label, out[name])
    io.write_json(
        out["summary"],
        {"samples": spec.samples, "seed": spec.seed, "torques": list(spec.torques), **timing, "percentiles": rows},
    )
    log.info(
        "%d samples x %d torques in %.0f s (%.1f s per sample)",
        spec.samples,
        len(spec.torques),
        timing["elapsed_s"],
        timing["seconds_per_sample"],
    )


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(
        sm.params.case,
        sm.params.design,
        sm.params.method,
        sm.params.cache_dir,
        dict(sm.input.items()),
        {k: v for k, v in sm.output.items() if k not in ("pdf", "csv")},
        sm.threads,
    )
