"""Ring-bending compliance of the bearing rings on their seats (the flexible-ring model).

Open counterpart of the source's finite-element/contact-mechanics bearing result: the roller
loads bend the cup and the cone. Each ring is a thin curved beam (Euler-Bernoulli, mean radius
R, width B, radial thickness h, E I = E B h^3 / 12, E A = E B h) resting on a radial Winkler
foundation formed by its seat. Expanded in circumferential harmonics cos(n theta), a radial line
load q_n on the ring gives w_n = q_n / k_n with

    k_0 = k_f + E A / R^2                       (uniform expansion: hoop stretch + seat),
    k_n = k_f + E I (n^2 - 1)^2 / R^4,  n >= 1  (inextensional bending; n = 1 is the rigid
                                                 shift of the ring against its seat),

so a point load P at theta = 0 deflects the ring by
w(theta) = P / (2 pi R) [1 / k_0 + 2 sum_n cos(n theta) / k_n], and the rollers interact through
the ring: C_ij = w(psi_i - psi_j) / P. For large R this tends to Hetenyi's beam on an elastic
foundation, w(0) = P beta / (2 k_f), beta = (k_f / (4 E I))^(1/4) (a unit test checks the limit).
The foundation modulus k_f (force per unit circumferential length per unit radial deflection)
is the Lame radial stiffness of the seat under a uniform pressure on the width B:

- cup in the housing bore, a hole in a large body: u = p R (1 + nu_h) / E_h, k_f = E_h B / (R (1 + nu_h));
- cone on a solid shaft: u = p R (1 - nu_s) / E_s, k_f = E_s B / (R (1 - nu_s)).

Cup and cone deflections add along the roller normal, so the roller-level ring compliance is
C = C_cup + C_cone (Z x Z, circulant, symmetric positive definite). Checked against a
plane-stress finite-element model (scikit-fem) of the pinion-head cup in a cast-iron housing
annulus: within -19 % to +23 % for one roller load, uniform loads and a cosine load zone
(tests/validation/test_bearing_ring_fe.py). Neglected: twisting of the ring cross-section (the
ring deflection is uniform along a roller), the axial ring compliance and shear in the ring.
"""

from __future__ import annotations

import numpy as np

from axlewhine.bearings.geometry import TaperedRollerBearing


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not value > 0.0:
            raise ValueError(f"{name} = {value!r}: expected > 0")


def ring_influence_matrix(radius: float, rollers: int, thickness: float, width: float,
                          youngs_modulus: float, foundation_modulus: float,
                          harmonics: int = 4000) -> np.ndarray:
    """Ring deflection under each roller per unit load at each roller (curved ring on a seat).

    Parameters
    ----------
    radius : float
        Mean ring radius R [m].
    rollers : int
        Number of equally spaced rollers Z [-].
    thickness : float
        Radial ring thickness h [m].
    width : float
        Ring width B [m].
    youngs_modulus : float
        Ring Young's modulus [Pa].
    foundation_modulus : float
        Seat modulus k_f [N/m^2] (force per circumferential length per radial deflection).
    harmonics : int
        Harmonics kept; the series converges as n^-3 (4000 leaves < 1e-9 relative).

    Returns
    -------
    ndarray, shape (Z, Z)
        C_ij [m/N], symmetric circulant.
    """
    _check_positive(radius=radius, thickness=thickness, width=width,
                    youngs_modulus=youngs_modulus, foundation_modulus=foundation_modulus)
    bending = youngs_modulus * width * thickness**3 / 12.0
    n = np.arange(1, harmonics + 1)
    k_n = foundation_modulus + bending * (n**2 - 1.0) ** 2 / radius**4
    k_0 = foundation_modulus + youngs_modulus * width * thickness / radius**2
    angles = 2.0 * np.pi * np.arange(rollers) / rollers
    row = (1.0 / k_0 + 2.0 * np.cos(np.outer(angles, n)) @ (1.0 / k_n)) / (2.0 * np.pi * radius)
    index = np.arange(rollers)
    return row[(index[None, :] - index[:, None]) % rollers]


def ring_compliance_matrix(bearing: TaperedRollerBearing, housing_youngs_modulus: float,
                           housing_poisson_ratio: float) -> np.ndarray:
    """Cup plus cone ring compliance between the rollers of a bearing.

    Parameters
    ----------
    bearing : TaperedRollerBearing
        Bearing geometry; its modulus is used for the rings and the (solid) shaft seat.
    housing_youngs_modulus : float
        Young's modulus of the housing around the cup [Pa].
    housing_poisson_ratio : float
        Poisson ratio of the housing [-].

    Returns
    -------
    ndarray, shape (Z, Z)
        C = C_cup + C_cone along the roller normals [m/N].
    """
    if not -1.0 < housing_poisson_ratio < 0.5:
        raise ValueError(f"housing_poisson_ratio = {housing_poisson_ratio!r}: expected in (-1, 0.5)")
    _check_positive(housing_youngs_modulus=housing_youngs_modulus)
    b, width = bearing, bearing.width
    bore_seat = housing_youngs_modulus * width / (
        0.5 * b.outer_raceway_diameter * (1.0 + housing_poisson_ratio))
    shaft_seat = b.youngs_modulus * width / (0.5 * b.inner_raceway_diameter * (1.0 - b.poisson_ratio))
    cup = ring_influence_matrix(b.cup_raceway_radius + 0.5 * b.cup_thickness, b.rollers,
                                b.cup_thickness, width, b.youngs_modulus, bore_seat)
    cone = ring_influence_matrix(b.cone_raceway_radius - 0.5 * b.cone_thickness, b.rollers,
                                 b.cone_thickness, width, b.youngs_modulus, shaft_seat)
    return cup + cone
