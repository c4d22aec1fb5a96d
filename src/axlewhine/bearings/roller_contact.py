"""Roller-raceway line contact: sliced load-deflection law and Hertz stresses.

Load-deflection: Palmgren's empirical line-contact law for steel (Harris & Kotzalas, *Rolling
Bearing Analysis*, 5th ed., 2006, eq 7.2), delta = 3.84e-5 Q^0.9 / l^0.8 (mm, N) per contact,
i.e. Q = K_c delta^(10/9) with K_c = 8.06e4 l^(8/9) N/mm^(10/9). The inner and outer contacts of
a roller carry the same load in series, so the roller law is Q = K_n delta^(10/9) with
K_n = K_c 2^(-10/9). A roller cut into slices of width w carries q_s = K_n (w / l) delta_s^(10/9)
per slice (Harris' slicing), which sums to the roller law for a uniform deflection. Other
materials scale K_n with the plane-strain modulus E / (1 - nu^2) relative to Palmgren's steel.

Stresses: Hertz line contact of a slice (Johnson, *Contact Mechanics*, 1985, section 4.3), with
the subsurface stresses on the symmetry axis of McEwen (Johnson eq 4.75) for the von Mises peak.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

#: Palmgren's line-contact constant [mm N^-0.9 mm^0.8] for steel.
PALMGREN_CONSTANT = 3.84e-5
#: Reference steel of Palmgren's constant: Young's modulus [Pa] and Poisson ratio [-].
PALMGREN_YOUNGS_MODULUS = 2.07e11
PALMGREN_POISSON_RATIO = 0.3
#: Load-deflection exponent of a line contact.
LINE_EXPONENT = 10.0 / 9.0


def roller_stiffness(roller_length: float, youngs_modulus: float, poisson_ratio: float) -> float:
    """Roller load-deflection constant K_n of Q = K_n delta^(10/9), both contacts in series.

    Parameters
    ----------
    roller_length : float
        Effective contact length l [m].
    youngs_modulus : float
        Young's modulus of rollers and rings [Pa].
    poisson_ratio : float
        Poisson ratio [-].

    Returns
    -------
    float
        K_n [N m^(-10/9)].
    """
    if not roller_length > 0.0:
        raise ValueError(f"roller_length = {roller_length!r} m: expected > 0")
    if not youngs_modulus > 0.0:
        raise ValueError(f"youngs_modulus = {youngs_modulus!r} Pa: expected > 0")
    contact_mm = (1.0 / PALMGREN_CONSTANT) ** LINE_EXPONENT * (roller_length * 1e3) ** (8.0 / 9.0)
    contact_si = contact_mm * 1e3**LINE_EXPONENT
    modulus_ratio = (youngs_modulus / (1.0 - poisson_ratio**2)) / (
        PALMGREN_YOUNGS_MODULUS / (1.0 - PALMGREN_POISSON_RATIO**2))
    return float(contact_si * 2.0 ** (-LINE_EXPONENT) * modulus_ratio)


def slice_load(deflection: np.ndarray,
               stiffness: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Load, tangent stiffness and stored energy of compression-only slices q = k delta^(10/9).

    Parameters
    ----------
    deflection : ndarray
        Slice approach delta [m]; a negative value is a gap (no load).
    stiffness : float
        Slice contact constant k [N m^(-10/9)].

    Returns
    -------
    load : ndarray
        Slice load q [N].
    tangent : ndarray
        dq/d delta = (10/9) q / delta [N/m] (0 out of contact).
    energy : ndarray
        Stored energy, the integral of q over delta, (9/19) q delta [J].
    """
    delta = np.maximum(deflection, 0.0)
    root = stiffness * delta ** (LINE_EXPONENT - 1.0)
    return root * delta, LINE_EXPONENT * root, root * delta**2 / (LINE_EXPONENT + 1.0)


def hertz_line_contact(load_per_length: np.ndarray, effective_radius: np.ndarray,
                       youngs_modulus: float, poisson_ratio: float) -> tuple[np.ndarray, np.ndarray]:
    """Peak pressure and half-width of a Hertz line contact between two like bodies.

    Parameters
    ----------
    load_per_length : ndarray
        Normal load per unit length q [N/m].
    effective_radius : ndarray
        R' = (1/R1 + 1/R2)^-1 (a concave body has a negative radius) [m].
    youngs_modulus : float
        Young's modulus of both bodies [Pa].
    poisson_ratio : float
        Poisson ratio of both bodies [-].

    Returns
    -------
    peak_pressure : ndarray
        p0 = sqrt(q E* / (pi R')) [Pa], E* = E / (2 (1 - nu^2)).
    half_width : ndarray
        b = sqrt(4 q R' / (pi E*)) [m].
    """
    if np.any(np.asarray(effective_radius) <= 0.0):
        raise ValueError(f"effective_radius = {effective_radius!r} m: expected > 0")
    e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio**2))
    q = np.maximum(load_per_length, 0.0)
    return np.sqrt(q * e_star / (np.pi * effective_radius)), np.sqrt(
        4.0 * q * effective_radius / (np.pi * e_star))


def _axis_von_mises(depth: float, poisson_ratio: float) -> float:
    """Von Mises stress / p0 on the symmetry axis at depth z/b (McEwen, plane strain)."""
    root = np.sqrt(1.0 + depth**2)
    sx = -((1.0 + 2.0 * depth**2) / root - 2.0 * depth)
    sz = -1.0 / root
    sy = poisson_ratio * (sx + sz)
    return float(np.sqrt(0.5 * ((sx - sy) ** 2 + (sy - sz) ** 2 + (sz - sx) ** 2)))


def subsurface_von_mises(peak_pressure: np.ndarray, half_width: np.ndarray, depths: np.ndarray,
                         poisson_ratio: float) -> np.ndarray:
    """Von Mises stress on the symmetry axis of Hertz line contacts at the given depths.

    Parameters
    ----------
    peak_pressure : ndarray, shape (n,)
        p0 of each contact (e.g. slice) [Pa].
    half_width : ndarray, shape (n,)
        Half-width b of each contact [m].
    depths : ndarray, shape (m,)
        Depths below the surface [m].
    poisson_ratio : float
        Poisson ratio [-].

    Returns
    -------
    ndarray, shape (n, m)
        sigma_vM [Pa]; zero for an unloaded contact.
    """
    p0, b = np.asarray(peak_pressure, dtype=float), np.asarray(half_width, dtype=float)
    out = np.zeros((p0.size, np.size(depths)))
    for i in np.flatnonzero(b > 0.0):
        out[i] = p0[i] * np.array([_axis_von_mises(z / b[i], poisson_ratio) for z in depths])
    return out


@lru_cache(maxsize=16)
def von_mises_peak(poisson_ratio: float) -> tuple[float, float]:
    """Maximum subsurface von Mises stress of a Hertz line contact.

    Parameters
    ----------
    poisson_ratio : float
        Poisson ratio [-].

    Returns
    -------
    ratio : float
        max sigma_vM / p0 [-] (about 0.56 at nu = 0.3).
    depth : float
        Depth of the maximum over the half-width, z/b [-] (about 0.70 at nu = 0.3).
    """
    from scipy.optimize import minimize_scalar  # here: the shaft-bearing jobs never call this

    res = minimize_scalar(lambda z: -_axis_von_mises(z, poisson_ratio), bounds=(0.05, 3.0),
                          method="bounded", options={"xatol": 1e-10})
    return float(-res.fun), float(res.x)
