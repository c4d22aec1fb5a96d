"""Frequency weighting A of IEC 61672-1:2013 (closed form of its Annex E)."""

from __future__ import annotations

import numpy as np

# Pole frequencies in Hz of IEC 61672-1 Annex E (f1, f2, f3, f4) and the 1 kHz normalisation A1000.
_F1, _F2, _F3, _F4 = 20.598997, 107.65265, 737.86223, 12194.217
_A1000 = -2.000


def a_weighting_db(frequency: np.ndarray | float) -> np.ndarray:
    """A-weighting in dB at the given frequencies (0 dB at 1 kHz).

    A(f) = 20 lg[f4^2 f^4 / ((f^2 + f1^2) sqrt((f^2 + f2^2)(f^2 + f3^2)) (f^2 + f4^2))] - A1000.

    Parameters
    ----------
    frequency : numpy.ndarray or float
        Frequencies in Hz (> 0).

    Returns
    -------
    numpy.ndarray
        Weighting [dB], same shape as `frequency`.
    """
    f = np.asarray(frequency, dtype=float)
    if np.any(f <= 0.0):
        raise ValueError(f"frequency: expected > 0 Hz, got minimum {f.min()}")
    f2 = f**2
    gain = _F4**2 * f2**2 / ((f2 + _F1**2) * np.sqrt((f2 + _F2**2) * (f2 + _F3**2)) * (f2 + _F4**2))
    return 20.0 * np.log10(gain) - _A1000
