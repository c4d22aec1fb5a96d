"""Acoustics figures of one study: sound power spectra (dB(A)) of its cases and SPL maps."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import acoustics as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("acoustics_figures")


def main(spectra: dict[str, str], maps: dict[str, str], out: dict[str, str]) -> None:
    """Draw the acoustics figures.

    Parameters
    ----------
    spectra : dict of str to str
        Case name -> sound_power.csv.
    maps : dict of str to str
        Case name -> maps.npz.
    out : dict of str to str
        Figure name -> PNG path.
    """
    plots.sound_power_spectra({c: pd.read_csv(p) for c, p in spectra.items()}, out["sound_power"])
    plots.spl_maps({c: io.read_npz(p) for c, p in maps.items()}, out["spl_maps"])
    log.info("acoustics figures of %d cases", len(spectra))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(
        dict(zip(sm.params.cases, sm.input.spectra)), dict(zip(sm.params.cases, sm.input.maps)), figure_paths(sm.output)
    )
