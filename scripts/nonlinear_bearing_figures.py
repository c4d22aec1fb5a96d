"""Nonlinear dynamic bearing-force figure of one study (ch3): history and spectrum."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import nonlinear as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("nonlinear_bearing_figures")


def main(cases: list[str], histories: list[str], spectra: list[str], out: dict[str, str]) -> None:
    """Draw the bearing-force history and spectra of the study's cases."""
    plots.nonlinear_bearing_forces({c: io.read_npz(p) for c, p in zip(cases, histories)},
                                   {c: pd.read_csv(p) for c, p in zip(cases, spectra)},
                                   out["nonlinear_bearing_forces"])
    log.info("nonlinear bearing-force figure for cases %s", cases)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.input.histories, sm.input.spectra, figure_paths(sm.output))
