"""Bearing figures of one study (ch4): stiffness and contact stress vs preload, K(t)."""

import logging

import pandas as pd

from axlewhine import runlog
from axlewhine.plots import bearings as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("bearing_figures")


def main(cases: list[str], clearance_mm: list[float], steps: list[str], summary: list[str],
         out: dict[str, str]) -> None:
    """Gather the cases' bearing tables and draw the study's figures."""
    s = pd.concat([pd.read_csv(p).assign(case=c) for c, p in zip(cases, summary)], ignore_index=True)
    t = pd.concat([pd.read_csv(p).assign(case=c) for c, p in zip(cases, steps)], ignore_index=True)
    plots.stiffness_vs_preload(s, out["bearing_stiffness_preload"])
    reference = 0.0 if 0.0 in clearance_mm else clearance_mm[0]
    plots.stiffness_over_time(t, reference, out["bearing_stiffness_time"])
    plots.contact_stress_vs_preload(s, out["contact_stress_preload"])
    log.info("bearing figures for clearances %s mm", clearance_mm)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.params.clearance_mm, sm.input.steps, sm.input.summary,
         figure_paths(sm.output))
