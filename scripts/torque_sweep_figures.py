"""Torque-sweep figures of one study: mean mesh stiffness and pairs in contact vs pinion torque,
and where the mesh compliance is stored (contact, teeth, rim, web/blank) vs torque, from the loaded
TCA sweep of the study's first loaded-TCA case."""

import logging

import pandas as pd

from axlewhine import runlog
from axlewhine.plots import mesh as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("torque_sweep_figures")


def main(sweep: str, out: dict[str, str]) -> None:
    """Draw both figures from the sweep CSV ``sweep`` into ``out`` (figure name -> PNG path)."""
    table = pd.read_csv(sweep)
    plots.stiffness_torque(table, out["stiffness_torque"])
    plots.compliance_split(table, out["compliance_split"])
    log.info("torque-sweep figures from %s (%d torques)", sweep, len(table))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.input.sweep, figure_paths(snakemake.output))  # noqa: F821
