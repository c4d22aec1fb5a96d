"""Propeller-shaft figures of one study: the Campbell diagram of every case."""

import logging

import pandas as pd

from axlewhine import runlog
from axlewhine.plots import dynamics as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("shaft_figures")


def main(cases: list[str], campbell: list[str], out: dict[str, str]) -> None:
    """Draw the Campbell diagram of the cases' propeller shafts."""
    plots.campbell({c: pd.read_csv(p) for c, p in zip(cases, campbell)}, out["campbell"])
    log.info("Campbell diagram for cases %s", cases)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.input.campbell,
         figure_paths(sm.output))
