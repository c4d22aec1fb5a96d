"""Ring-bending compliance of the bearing rings on their seats (the flexible-ring model).

Open counterpart of the source's finite-element/contact-mechanics bearing result: the roller
loads bend the cup and the cone. Each ring is modelled as a beam of the ring's cross-section
(width B, radial thickness h, E I = E B h^3 / 12) bending radially on a Winkler foundation formed
by its seat, unrolled along the raceway circle of radius R. A point load P at arc position 0
deflects it by (Hetenyi, *Beams on Elastic Foundation*, 1946, ch. 2)

    w(x) = P beta / (2 k_f) exp(-beta |x|) (cos beta|x| + sin beta|x|),
    beta = (k_f / (4 E I))^(1/4),

so the rollers interact through the ring: roller i's load deflects the ring under roller j by
G(x_ij) Q_i, with x_ij the arc distance, plus the image load around the ring at 2 pi R - x_ij
(beta R is 3 to 12 for the bearings of Table 4.2, so further images are below 1e-8). The
foundation modulus k_f (force per unit circumferential length per unit radial deflection) is the
Lame radial stiffness of the seat under a uniform pressure on the width B:

- cup in the housing bore, a hole in a large body: u = p R (1 + nu_h) / E_h, k_f = E_h B / (R (1 + nu_h));
- cone on a solid shaft: u = p R (1 - nu_s) / E_s, k_f = E_s B / (R (1 - nu_s)).

Cup and cone deflections add along the roller normal, so the roller-level ring compliance
matrix is C = C_cup + C_cone (Z x Z, circulant, symmetric positive definite). Neglected
(documented limits): ring curvature in the bending law (beta R >= 3), twisting of the ring
cross-section (the ring deflection is uniform along a roller) and the axial ring compliance.
"""

from __future__ import annotations

import numpy as np

from axlewhine.bearings.geometry import TaperedRollerBearing


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not value > 0.0:
            raise ValueError(f"{name} = {value!r}: expected > 0")


def foundation_beta(thickness: float, width: float, youngs_modulus: float,
                    foundation_modulus: float) -> float:
    """Hetenyi's characteristic wavenumber beta = (k_f / (4 E I))^(1/4) of a ring on its seat.

    Parameters
    ----------
    thickness : float
        Radial ring thickness h [m].
    width : float
        Ring width B [m].
    youngs_modulus : float
        Ring Young's modulus [Pa].
    foundation_modulus : float
        Seat modulus k_f [N/m^2] (force per length per deflection).

    Returns
    -------
    float
        beta [1/m].
    """
    _check_positive(thickness=thickness, width=width, youngs_modulus=youngs_modulus,
                    foundation_modulus=foundation_modulus)
    bending = youngs_modulus * width * thickness**3 / 12.0
    return float((foundation_modulus / (4.0 * bending)) ** 0.25)


def hetenyi_influence(distance: np.ndarray, beta: float, foundation_modulus: float) -> np.ndarray:
    """Deflection per unit point load of an infinite beam on a Winkler foundation.

    Parameters
    ----------
    distance : ndarray
        Distance from the load [m].
    beta : float
        Characteristic wavenumber [1/m].
    foundation_modulus : float
        Foundation modulus k_f [N/m^2].

    Returns
    -------
    ndarray
        w / P [m/N]; beta / (2 k_f) under the load.
    """
    x = beta * np.abs(distance)
    return beta / (2.0 * foundation_modulus) * np.exp(-x) * (np.cos(x) + np.sin(x))


def ring_influence_matrix(radius: float, rollers: int, thickness: float, width: float,
                          youngs_modulus: float, foundation_modulus: float) -> np.ndarray:
    """Ring deflection under each roller per unit load at each roller, with the ring image.

    Parameters
    ----------
    radius : float
        Raceway radius R [m].
    rollers : int
        Number of equally spaced rollers Z [-].
    thickness, width, youngs_modulus, foundation_modulus : float
        As in :func:`foundation_beta` [m, m, Pa, N/m^2].

    Returns
    -------
    ndarray, shape (Z, Z)
        C_ij [m/N], symmetric circulant.
    """
    _check_positive(radius=radius)
    beta = foundation_beta(thickness, width, youngs_modulus, foundation_modulus)
    index = np.arange(rollers)
    steps = np.abs(index[:, None] - index[None, :])
    arc = 2.0 * np.pi * radius * np.minimum(steps, rollers - steps) / rollers
    circumference = 2.0 * np.pi * radius
    return (hetenyi_influence(arc, beta, foundation_modulus)
            + hetenyi_influence(circumference - arc, beta, foundation_modulus))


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
    cup = ring_influence_matrix(b.cup_raceway_radius, b.rollers, b.cup_thickness, width,
                                b.youngs_modulus, bore_seat)
    cone = ring_influence_matrix(b.cone_raceway_radius, b.rollers, b.cone_thickness, width,
                                 b.youngs_modulus, shaft_seat)
    return cup + cone
