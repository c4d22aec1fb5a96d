"""Closed-form radiation of a sphere vibrating in mode n (pulsating n = 0, oscillating n = 1).

With u(t) = Re(U e^{+i w t}) the outgoing radial function is the spherical Hankel function of
the second kind h_n = j_n - i y_n. A sphere of radius a with normal velocity v_n = U P_n(cos t)
radiates p(r, t) = -i rho c U h_n(kr) / h_n'(ka) P_n(cos t), from dp/dr = -i w rho v_r.
For n = 0 this is rho c U (ika / (1 + ika)) (a / r) e^{-ik(r-a)}. Used as references for the BEM.
"""

from __future__ import annotations

import numpy as np
from scipy.special import eval_legendre, spherical_jn, spherical_yn


def _hankel2(n: int, x: np.ndarray, derivative: bool = False) -> np.ndarray:
    """Spherical Hankel function of the second kind h_n(x) = j_n(x) - i y_n(x) (or its derivative)."""
    return spherical_jn(n, x, derivative) - 1j * spherical_yn(n, x, derivative)


def sphere_mode_pressure(
    order: int,
    radius: float,
    velocity: complex,
    wavenumber: float,
    density: float,
    sound_speed: float,
    points: np.ndarray,
) -> np.ndarray:
    """Pressure of a sphere centred at the origin with normal velocity U P_n(cos theta).

    Parameters
    ----------
    order : int
        Legendre order n (0 pulsating, 1 oscillating rigid sphere moving along +z).
    radius : float
        Sphere radius a [m].
    velocity : complex
        Velocity amplitude U in m/s (e^{+i w t}).
    wavenumber : float
        k in rad/m.
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].
    points : numpy.ndarray
        Points with |x| >= a, shape (n, 3), in m.

    Returns
    -------
    numpy.ndarray
        Complex pressure amplitude [Pa], shape (n,).
    """
    pts = np.asarray(points, dtype=float)
    r = np.linalg.norm(pts, axis=1)
    cos_t = pts[:, 2] / r
    ratio = _hankel2(order, wavenumber * r) / _hankel2(order, wavenumber * radius, derivative=True)
    return -1j * density * sound_speed * velocity * ratio * eval_legendre(order, cos_t)


def sphere_mode_power(
    order: int, radius: float, velocity: complex, wavenumber: float, density: float, sound_speed: float
) -> float:
    """Radiated power of the sphere mode n, 1/2 Re int p v^* dS, in W.

    Parameters
    ----------
    order : int
        Legendre order n.
    radius : float
        Sphere radius [m].
    velocity : complex
        Velocity amplitude U [m/s].
    wavenumber : float
        k in rad/m.
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].

    Returns
    -------
    float
        Power [W], 1/2 |U|^2 rho c Re(-i h_n(ka)/h_n'(ka)) 4 pi a^2 / (2n + 1).
    """
    x = wavenumber * radius
    impedance = -1j * _hankel2(order, x) / _hankel2(order, x, derivative=True)
    area = 4.0 * np.pi * radius**2 / (2 * order + 1)
    return float(0.5 * abs(velocity) ** 2 * density * sound_speed * np.real(impedance) * area)
