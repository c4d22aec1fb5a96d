"""Amplitude spectra of steady periodic time histories."""

from __future__ import annotations

import numpy as np


def amplitude_spectrum(signal: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided peak-amplitude spectrum of a record of whole periods (mean removed).

    Parameters
    ----------
    signal : ndarray (nt, ...)
        Samples along axis 0.
    dt : float
        Sampling interval [s].

    Returns
    -------
    frequency : ndarray (nt // 2 + 1,)
        [Hz].
    amplitude : ndarray (nt // 2 + 1, ...)
        Peak amplitude of each harmonic, in the signal's unit.
    """
    x = np.asarray(signal, float)
    n = x.shape[0]
    spec = np.abs(np.fft.rfft(x - x.mean(axis=0), axis=0)) * 2.0 / n
    spec[0] = 0.0
    return np.fft.rfftfreq(n, dt), spec


def rms_of_harmonics(amplitudes: np.ndarray, axis: int = 0) -> np.ndarray:
    """RMS of a sum of harmonics of distinct frequencies from their peak amplitudes."""
    return np.sqrt(0.5 * np.sum(np.abs(amplitudes) ** 2, axis=axis))
