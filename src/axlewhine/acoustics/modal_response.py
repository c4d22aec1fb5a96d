"""Pressures and radiated power of cases from modal ATVs (:mod:`axlewhine.acoustics.atv`): a
case's modal velocities i w q applied to a band's transfer vectors and power matrices, dot
products only. A module of its own, with numpy only, so that the per-case sound power jobs do
not import the BEM (numba) that computed the ATVs."""

from __future__ import annotations

import numpy as np


def modal_pressure(transfer: np.ndarray, modal_velocity: np.ndarray) -> np.ndarray:
    """Pressures of one or many cases from modal ATVs: p = H (i w q) per frequency.

    Parameters
    ----------
    transfer : numpy.ndarray
        Modal ATVs, complex (n_f, n_p, n_b) in Pa s.
    modal_velocity : numpy.ndarray
        Complex modal velocities i w q in 1/s, shape (..., n_f, n_b) (leading axes are cases).

    Returns
    -------
    numpy.ndarray
        Complex pressure amplitudes [Pa], shape (..., n_f, n_p).
    """
    q = np.asarray(modal_velocity)
    n_f, _, n_b = transfer.shape
    if q.shape[-2:] != (n_f, n_b):
        raise ValueError(f"modal_velocity: expected trailing shape ({n_f}, {n_b}) (frequencies, modes), got {q.shape}")
    return np.einsum("fpb,...fb->...fp", transfer, q)


def modal_power(power: np.ndarray, modal_velocity: np.ndarray) -> np.ndarray:
    """Surface-intensity power 1/2 Re(qdot^H P qdot) per frequency.

    Parameters
    ----------
    power : numpy.ndarray
        Power matrices, complex (n_f, n_b, n_b) [W s^2], from `AcousticTransfer.power`.
    modal_velocity : numpy.ndarray
        Complex modal velocities in 1/s, shape (..., n_f, n_b).

    Returns
    -------
    numpy.ndarray
        Power [W], shape (..., n_f).
    """
    q = np.asarray(modal_velocity)
    return 0.5 * np.real(np.einsum("...fa,fab,...fb->...f", np.conj(q), power, q))
