"""Far-field sphere grid for SPL maps, with quadrature weights to integrate the radiated power.

Polar angles are Gauss-Legendre nodes in cos(theta), azimuths are uniform, so the weights
integrate spherical harmonics up to degree 2 n_polar - 1 exactly; sum |p|^2 / (2 rho c) w gives
the radiated power when the grid lies in the far field.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SphereGrid:
    """Points on a sphere on a (polar x azimuth) tensor grid.

    Attributes
    ----------
    points : numpy.ndarray
        Positions [m], shape (n_polar * n_azimuth, 3), polar index slowest.
    polar : numpy.ndarray
        Polar angles in rad from +z, shape (n_polar,).
    azimuth : numpy.ndarray
        Azimuth angles in rad from +x, shape (n_azimuth,).
    weights : numpy.ndarray
        Area weights [m^2], shape (n_polar * n_azimuth,), summing to 4 pi r^2.
    """

    points: np.ndarray
    polar: np.ndarray
    azimuth: np.ndarray
    weights: np.ndarray


def sphere_grid(
    radius: float, n_polar: int, n_azimuth: int, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> SphereGrid:
    """Gauss-Legendre x uniform grid on a sphere.

    Parameters
    ----------
    radius : float
        Sphere radius [m].
    n_polar : int
        Number of polar angles (>= 2).
    n_azimuth : int
        Number of azimuths (>= 3).
    centre : tuple of float
        Centre [m].

    Returns
    -------
    SphereGrid
        Points, angles and area weights.
    """
    if not radius > 0.0:
        raise ValueError(f"radius: expected > 0 m, got {radius}")
    if n_polar < 2 or n_azimuth < 3:
        raise ValueError(f"n_polar, n_azimuth: expected >= 2 and >= 3, got {n_polar}, {n_azimuth}")
    mu, w_mu = np.polynomial.legendre.leggauss(n_polar)
    polar = np.arccos(mu[::-1])
    w_mu = w_mu[::-1]
    azimuth = 2.0 * np.pi * np.arange(n_azimuth) / n_azimuth
    th, ph = np.meshgrid(polar, azimuth, indexing="ij")
    unit = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], axis=-1).reshape(-1, 3)
    weights = (radius**2 * w_mu[:, None] * (2.0 * np.pi / n_azimuth) * np.ones((1, n_azimuth))).ravel()
    return SphereGrid(np.asarray(centre, dtype=float) + radius * unit, polar, azimuth, weights)


def far_field_power(pressure: np.ndarray, weights: np.ndarray, density: float, sound_speed: float) -> np.ndarray:
    """Radiated power from far-field pressures on a sphere, sum |p|^2 / (2 rho c) w.

    Parameters
    ----------
    pressure : numpy.ndarray
        Complex pressure amplitudes [Pa], shape (..., n_points).
    weights : numpy.ndarray
        Area weights [m^2], shape (n_points,).
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].

    Returns
    -------
    numpy.ndarray
        Power [W], shape (...).
    """
    return np.sum(np.abs(np.asarray(pressure)) ** 2 * weights, axis=-1) / (2.0 * density * sound_speed)
