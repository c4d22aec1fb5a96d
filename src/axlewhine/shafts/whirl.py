"""Whirl modes of a spinning system M q'' + (C + Omega G) q' + K q = 0 and its Campbell diagram.

The spin axis is +y and every body or shaft node carries lateral DOFs x and z; a mode's whirl
direction follows from the orbit of those DOFs: the orbit turns about +y (forward, with the
spin) when sum_n Im(conj(Z_n) X_n) < 0 for the complex amplitudes X_n, Z_n of e^{i w t}.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

__all__ = ["WhirlModes", "whirl_modes", "campbell"]


@dataclass(frozen=True)
class WhirlModes:
    """Modes at one spin speed, ascending in damped natural frequency.

    Attributes
    ----------
    frequencies_hz : numpy.ndarray
        Damped natural frequencies [Hz], shape (n_modes,).
    damping_ratios : numpy.ndarray
        Modal damping ratios -Re(s)/|s| [-].
    whirl : numpy.ndarray
        +1 forward, -1 backward, 0 no lateral orbit (planar or torsional modes, or at rest).
    shapes : numpy.ndarray
        Complex mode shapes (n_dof, n_modes), each scaled to unit max amplitude.
    """

    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    whirl: np.ndarray
    shapes: np.ndarray


def _whirl_direction(shapes: np.ndarray, x_dofs: np.ndarray, z_dofs: np.ndarray) -> np.ndarray:
    """Whirl sign from the orbit of the (x, z) DOF pairs; 0 below a relative threshold."""
    X, Z = shapes[x_dofs], shapes[z_dofs]
    orbit = -np.sum(np.imag(np.conj(Z) * X), axis=0)
    size = np.sum(np.abs(X) ** 2 + np.abs(Z) ** 2, axis=0)
    sign = np.sign(orbit)
    sign[np.abs(orbit) <= 1e-6 * np.maximum(size, np.finfo(float).tiny)] = 0
    return sign.astype(int)


def whirl_modes(M: np.ndarray, K: np.ndarray, G: np.ndarray, spin_speed: float,
                x_dofs, z_dofs, *, C: np.ndarray | None = None,
                n_modes: int | None = None) -> WhirlModes:
    """Complex modes of M q'' + (C + Omega G) q' + K q = 0 by the dense state-space eigenproblem.

    Parameters
    ----------
    M, K : numpy.ndarray
        Mass [kg, kg m²] and stiffness [N/m, N m/rad] matrices, n x n.
    G : numpy.ndarray
        Gyroscopic matrix per unit spin speed [kg m²], n x n, skew-symmetric.
    spin_speed : float
        Spin speed Omega [rad/s] about +y.
    x_dofs, z_dofs : array_like of int
        Indices of the lateral x DOFs and the matching z DOFs (same length, same nodes).
    C : numpy.ndarray, optional
        Viscous damping matrix [N s/m, ...]; zero if omitted.
    n_modes : int, optional
        Number of lowest modes with positive frequency to return (all if omitted).

    Returns
    -------
    WhirlModes
        Modes with frequency > 0 (rigid-body zero roots dropped), ascending.
    """
    M, K, G = (np.asarray(a, dtype=float) for a in (M, K, G))
    n = M.shape[0]
    if M.shape != (n, n) or K.shape != (n, n) or G.shape != (n, n):
        raise ValueError(f"M, K, G must be equal square matrices, got {M.shape}, {K.shape}, "
                         f"{G.shape}")
    D = spin_speed * G + (0.0 if C is None else np.asarray(C, dtype=float))
    x_dofs, z_dofs = np.asarray(x_dofs, dtype=int), np.asarray(z_dofs, dtype=int)
    if x_dofs.shape != z_dofs.shape:
        raise ValueError(f"x_dofs and z_dofs must pair up, got {x_dofs.size} and {z_dofs.size}")
    try:
        cho = sla.cho_factor(M)
    except np.linalg.LinAlgError as exc:
        raise ValueError("M must be symmetric positive definite for the whirl modes") from exc
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-sla.cho_solve(cho, K), -sla.cho_solve(cho, D)]])
    s, vec = sla.eig(A, overwrite_a=True)
    vec = vec[:n]
    scale = np.max(np.abs(s)) if s.size else 1.0
    keep = s.imag > 1e-6 * scale  # zero (rigid-body) and overdamped roots have no frequency
    s, vec = s[keep], vec[:, keep]
    order = np.argsort(s.imag)
    if n_modes is not None:
        order = order[:n_modes]
    s, vec = s[order], vec[:, order]
    peak = vec[np.argmax(np.abs(vec), axis=0), np.arange(vec.shape[1])]
    shapes = vec / peak
    # at rest there is no spin to whirl against, and degenerate pairs mix arbitrarily
    whirl = (np.zeros(s.size, dtype=int) if spin_speed == 0
             else _whirl_direction(shapes, x_dofs, z_dofs))
    return WhirlModes(frequencies_hz=s.imag / (2 * np.pi), damping_ratios=-s.real / np.abs(s),
                      whirl=whirl, shapes=shapes)


def campbell(M: np.ndarray, K: np.ndarray, G: np.ndarray, speeds_rpm, x_dofs, z_dofs,
             n_modes: int, *, C: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Campbell diagram: the lowest whirl frequencies and directions over spin speed.

    Parameters
    ----------
    M, K, G, x_dofs, z_dofs, C
        As in :func:`whirl_modes`.
    speeds_rpm : array_like
        Spin speeds [rpm].
    n_modes : int
        Modes per speed.

    Returns
    -------
    frequencies_hz : numpy.ndarray
        (n_speeds, n_modes) damped natural frequencies [Hz], ascending at each speed.
    whirl : numpy.ndarray
        (n_speeds, n_modes) +1 forward, -1 backward, 0 planar or at rest.
    """
    speeds = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    freqs = np.empty((speeds.size, n_modes))
    whirl = np.empty((speeds.size, n_modes), dtype=int)
    for i, rpm in enumerate(speeds):
        modes = whirl_modes(M, K, G, rpm * np.pi / 30.0, x_dofs, z_dofs, C=C, n_modes=n_modes)
        if modes.frequencies_hz.size < n_modes:
            raise ValueError(f"n_modes={n_modes} exceeds the {modes.frequencies_hz.size} "
                             f"oscillating modes at {rpm} rpm")
        freqs[i], whirl[i] = modes.frequencies_hz, modes.whirl
    return freqs, whirl
