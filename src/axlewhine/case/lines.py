"""Frequencies of one case: its mesh frequency, the LTI grid and its sound-power spectrum lines.

The housing response and the BEM stage both read the lines from here, so their frequency lists
agree by construction.
"""

from __future__ import annotations

import numpy as np

from axlewhine.acoustics.lines import SpectrumLines, spectrum_lines


def mesh_frequency(params: dict) -> float:
    """Mesh frequency N_p Omega / 2 pi [Hz]."""
    return params["gear_sets"][params["gear_set"]]["pinion"]["teeth"] * params["operating"]["speed_rpm"] / 60.0


def mesh_frequency_grid(dynamics: dict) -> np.ndarray:
    """Mesh frequencies of the LTI sweep [Hz]: k f_max / n for k = 1..n (``dynamics`` section)."""
    return np.linspace(0.0, dynamics["frequency_max_hz"], dynamics["n_frequencies"] + 1)[1:]


def case_lines(params: dict) -> SpectrumLines:
    """Spectrum lines of one case from its merged parameters (dynamics grid, operating speed;
    an order map's speeds ``acoustics.spectrum.speeds_rpm``)."""
    spectrum = params["acoustics"]["spectrum"]
    teeth = params["gear_sets"][params["gear_set"]]["pinion"]["teeth"]
    return spectrum_lines(mesh_frequency_grid(params["dynamics"]), mesh_frequency(params),
                          orders=spectrum["orders"], band_hz=spectrum["band_hz"],
                          step_hz=spectrum["step_hz"],
                          at_operating_speed=spectrum["at_operating_speed"],
                          map_mesh_hz=[teeth * n / 60.0 for n in spectrum.get("speeds_rpm", [])])
