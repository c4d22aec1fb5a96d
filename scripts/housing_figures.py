"""Housing figures of one study: the natural frequencies of its housing, the pinion-nose
accelerance FRF with the mesh harmonics marked, the housing's modal density against those
harmonics, and each case's nose acceleration at its spectrum lines."""

import logging

import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import dynamics as plots
from axlewhine.plots import housing as housing_plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("housing_figures")


def main(modes: str, summary: str, frf: str, responses: dict[str, str], mesh_frequency_hz: float,
         out: dict[str, str]) -> None:
    """Draw the housing figures.

    Parameters
    ----------
    modes, summary, frf : str
        Housing modes CSV, modes JSON and nose FRF NPZ of the study's (first case's) housing.
    responses : dict of str to str
        Case name -> ``response.npz``.
    mesh_frequency_hz : float
        Mesh frequency at the study's operating speed (Hz).
    out : dict of str to str
        Figure name -> PNG path.
    """
    plots.housing_modes(pd.read_csv(modes), io.read_json(summary), out["housing_modes"])
    data = io.read_npz(frf)
    housing_plots.nose_frf(data["frequencies_hz"], data["accelerance"],
                           [str(v) for v in data["input_labels"]], data["mode_frequencies_hz"],
                           mesh_frequency_hz, out["nose_frf"])
    housing_plots.modal_density(data["mode_frequencies_hz"], float(data["frequencies_hz"][-1]),
                                mesh_frequency_hz, out["housing_modal_density"])
    housing_plots.nose_acceleration({case: io.read_npz(path) for case, path in responses.items()},
                                    data["mode_frequencies_hz"], out["nose_acceleration"])
    log.info("housing figures of %d cases from %s", len(responses), frf)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.input.modes, sm.input.summary, sm.input.frf,
         dict(zip(sm.params.cases, sm.input.responses)), sm.params.mesh_frequency_hz,
         figure_paths(sm.output))
