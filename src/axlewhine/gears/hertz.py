"""Hertz line contact of two cylinders and the Boussinesq half-space compliance of contact cells.

The line-contact formulas are those of Johnson, *Contact Mechanics* (1985), section 4.3 (half-width,
peak pressure) and eq 5.36 (approach of the cylinder axes). The cell compliance is Love's (1929)
closed-form surface displacement of an elastic half-space under a uniform pressure on a rectangle;
it is the near-field term of the loaded tooth contact analysis (open-models.md section 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LineContact:
    """Hertz line contact of two parallel cylinders.

    Attributes
    ----------
    half_width : float
        Half-width a of the contact strip [m].
    peak_pressure : float
        Maximum contact pressure p0 [Pa].
    approach : float
        Approach of the two cylinder axes (Johnson eq 5.36) [m].
    effective_radius : float
        R = (1/R1 + 1/R2)^-1 [m].
    contact_modulus : float
        E* = ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)^-1 [Pa].
    """

    half_width: float
    peak_pressure: float
    approach: float
    effective_radius: float
    contact_modulus: float


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not np.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} = {value!r}: expected a finite positive number")
    return value


def _poisson(name: str, value: float) -> float:
    value = float(value)
    if not -1.0 < value < 0.5:
        raise ValueError(f"{name} = {value!r}: expected a Poisson ratio in (-1, 0.5)")
    return value


def contact_modulus(youngs_1: float, poisson_1: float, youngs_2: float, poisson_2: float) -> float:
    """Plane-strain contact modulus E* of two bodies.

    Parameters
    ----------
    youngs_1, youngs_2 : float
        Young's moduli [Pa].
    poisson_1, poisson_2 : float
        Poisson ratios [-].

    Returns
    -------
    float
        E* = ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)^-1 [Pa].
    """
    e1, e2 = _positive("youngs_1", youngs_1), _positive("youngs_2", youngs_2)
    n1, n2 = _poisson("poisson_1", poisson_1), _poisson("poisson_2", poisson_2)
    return 1.0 / ((1.0 - n1**2) / e1 + (1.0 - n2**2) / e2)


def line_contact(
    load_per_length: float,
    radius_1: float,
    radius_2: float,
    youngs_1: float,
    poisson_1: float,
    youngs_2: float,
    poisson_2: float,
) -> LineContact:
    """Hertz contact of two parallel cylinders pressed together by a line load.

    Parameters
    ----------
    load_per_length : float
        Normal load per unit contact length P [N/m].
    radius_1, radius_2 : float
        Cylinder radii [m] (convex; use ``numpy.inf`` for a flat).
    youngs_1, youngs_2 : float
        Young's moduli [Pa].
    poisson_1, poisson_2 : float
        Poisson ratios [-].

    Returns
    -------
    LineContact
        a = sqrt(4 P R / (pi E*)), p0 = 2 P / (pi a), and the axis approach
        delta = (P/pi) sum_k (1 - nu_k^2)/E_k (2 ln(4 R_k / a) - 1) (Johnson eq 5.36; a flat
        body contributes nothing to it, its depth being unbounded).
    """
    load = _positive("load_per_length", load_per_length)
    r1, r2 = _positive("radius_1", radius_1), _positive("radius_2", radius_2)
    if np.isinf(r1) and np.isinf(r2):
        raise ValueError("radius_1 = radius_2 = inf: expected at least one finite radius")
    e_star = contact_modulus(youngs_1, poisson_1, youngs_2, poisson_2)
    radius = 1.0 / (1.0 / r1 + 1.0 / r2)
    a = np.sqrt(4.0 * load * radius / (np.pi * e_star))
    approach = 0.0
    for r, e, nu in ((r1, youngs_1, poisson_1), (r2, youngs_2, poisson_2)):
        if np.isfinite(r):
            approach += (1.0 - nu**2) / e * (2.0 * np.log(4.0 * r / a) - 1.0)
    return LineContact(
        half_width=float(a),
        peak_pressure=float(2.0 * load / (np.pi * a)),
        approach=float(load * approach / np.pi),
        effective_radius=float(radius),
        contact_modulus=float(e_star),
    )


def _log_sum(a: np.ndarray, b: np.ndarray, r: np.ndarray) -> np.ndarray:
    """b ln(a + r) with r = sqrt(a^2 + b^2), without cancellation for a < 0 and zero at b = 0."""
    s = np.where(a >= 0.0, a + r, b**2 / np.where(a >= 0.0, 1.0, r - a))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(b == 0.0, 0.0, b * np.log(np.where(b == 0.0, 1.0, s)))


def _love_primitive(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Antiderivative of 1/sqrt(u^2 + v^2) in u and v: u ln(v + r) + v ln(u + r)."""
    r = np.hypot(u, v)
    return _log_sum(v, u, r) + _log_sum(u, v, r)


def halfspace_compliance(
    points: np.ndarray,
    centres: np.ndarray,
    half_sizes: np.ndarray,
    contact_modulus: float,
) -> np.ndarray:
    """Normal surface displacement at points per unit force spread uniformly over rectangles.

    Love's closed form: w(x, y) = 1/(pi E*) (1/A_j) int_{cell j} dA / |x - xi|, with 1/E* the
    combined plane-strain compliance of the two contacting surfaces, so ``w`` is their approach.

    Parameters
    ----------
    points : numpy.ndarray
        (M, 2) evaluation points in the tangent plane [m].
    centres : numpy.ndarray
        (N, 2) rectangle centres in the same plane [m].
    half_sizes : numpy.ndarray
        (N, 2) or (2,) half side lengths of the rectangles along the two plane axes [m].
    contact_modulus : float
        E* [Pa] (see :func:`contact_modulus`).

    Returns
    -------
    numpy.ndarray
        (M, N) compliance [m/N]: entry (i, j) is the approach at point i per newton on cell j.
    """
    points = np.atleast_2d(np.asarray(points, dtype=float))
    centres = np.atleast_2d(np.asarray(centres, dtype=float))
    half = np.broadcast_to(np.asarray(half_sizes, dtype=float), centres.shape)
    if np.any(half <= 0.0):
        raise ValueError(f"half_sizes min = {half.min()!r}: expected positive half side lengths [m]")
    e_star = _positive("contact_modulus", contact_modulus)
    dx = points[:, None, 0] - centres[None, :, 0]
    dy = points[:, None, 1] - centres[None, :, 1]
    hx, hy = half[None, :, 0], half[None, :, 1]
    integral = (
        _love_primitive(dx + hx, dy + hy)
        - _love_primitive(dx - hx, dy + hy)
        - _love_primitive(dx + hx, dy - hy)
        + _love_primitive(dx - hx, dy - hy)
    )
    return integral / (np.pi * e_star * 4.0 * hx * hy)


def cell_compliance(centres: np.ndarray, half_sizes: np.ndarray, contact_modulus: float) -> np.ndarray:
    """Near-field (half-space) compliance matrix of a set of rectangular contact cells.

    Parameters
    ----------
    centres : numpy.ndarray
        (N, 2) cell centres in the local tangent plane of the contact [m].
    half_sizes : numpy.ndarray
        (N, 2) or (2,) cell half side lengths [m].
    contact_modulus : float
        E* [Pa].

    Returns
    -------
    numpy.ndarray
        (N, N) compliance [m/N] at the cell centres (see :func:`halfspace_compliance`).
    """
    return halfspace_compliance(centres, centres, half_sizes, contact_modulus)
