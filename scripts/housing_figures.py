"""Housing figures of one study: the natural frequencies of its housing."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import dynamics as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("housing_figures")


def main(modes: str, summary: str, out: dict[str, str]) -> None:
    """Draw the housing's natural frequencies below the cut-off."""
    plots.housing_modes(pd.read_csv(modes), io.read_json(summary), out["housing_modes"])
    log.info("housing modes figure from %s", modes)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.input.modes, sm.input.summary,
         figure_paths(sm.output))
