"""Dynamics figures of one study: every case side by side."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import dynamics as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("dynamics_figures")


def main(cases: list[str], modes: list[str], lti: list[str], nonlinear: list[str],
         spectra: list[str], bearing_forces: list[str], out: dict[str, str]) -> None:
    """Draw the study's figures; ``out`` maps figure name -> PNG path."""
    m = {c: pd.read_csv(p) for c, p in zip(cases, modes)}
    d = {c: pd.read_csv(p) for c, p in zip(cases, lti)}
    plots.modal_frequencies(m, out["modal_frequencies"])
    plots.mode_shapes(m[cases[0]], cases[0], out["mode_shapes"])
    plots.strain_energy(m, out["strain_energy"])
    plots.dte_dmf(d, out["dte_dmf"])
    plots.support_forces(d, out["support_forces"])
    plots.bearing_forces({c: pd.read_csv(p) for c, p in zip(cases, bearing_forces)},
                         out["bearing_forces"])
    plots.nonlinear_response({c: io.read_npz(p) for c, p in zip(cases, nonlinear)},
                             {c: pd.read_csv(p) for c, p in zip(cases, spectra)},
                             out["nonlinear_dmf"])
    log.info("figures for cases %s", cases)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.cases, sm.input.modes, sm.input.lti, sm.input.nonlinear, sm.input.spectra,
         sm.input.bearing_forces, figure_paths(sm.output))
