"""Ring-bending compliance of the bearing rings on their seats (the flexible-ring model).

Open counterpart of the source's finite-element/contact-mechanics bearing result: each roller
load bends the cup and the cone locally. Each ring is modelled as a straight beam of the ring's
cross-section (width B, radial thickness h, E I = E B h^3 / 12) bending radially on a Winkler
foundation formed by its seat; the deflection under a point load P is (Hetenyi, *Beams on Elastic
Foundation*, 1946)

    w0 = P beta / (2 k_f),   beta = (k_f / (4 E I))^(1/4),

so the local ring compliance under one roller is beta / (2 k_f). The foundation modulus k_f
(force per unit circumferential length per unit radial deflection) is the Lame radial
stiffness of the seat under a uniform pressure on the width B:

- cup in the housing bore, a hole in a large body: u = p R (1 + nu_h) / E_h, k_f = E_h B / (R (1 + nu_h));
- cone on a solid shaft: u = p R (1 - nu_s) / E_s, k_f = E_s B / (R (1 - nu_s)).

Cup and cone compliances add (in series) and the sum acts per roller in series with the
roller's Palmgren contact law; over the slices of a roller it is spread uniformly (each slice
carries l / w times the roller compliance), so a tilted roller also sees the ring bending.
Neglected (documented limits): the interaction of neighbouring roller loads through the ring
(the roller pitch is about 1.2/beta to 1.5/beta for the bearings of Table 4.2, so a neighbour
adds up to about a third of a roller's own ring deflection where both are loaded) and the ring
curvature (beta R is 3 to 20); both make the model a lower bound of the ring softening.
"""

from __future__ import annotations

import numpy as np

from axlewhine.bearings.geometry import TaperedRollerBearing


def winkler_point_compliance(thickness: float, width: float, youngs_modulus: float,
                             foundation_modulus: float) -> float:
    """Deflection per unit point load of a beam on a Winkler foundation.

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
        w0 / P = beta / (2 k_f) [m/N].
    """
    for name, value in (("thickness", thickness), ("width", width),
                        ("youngs_modulus", youngs_modulus),
                        ("foundation_modulus", foundation_modulus)):
        if not value > 0.0:
            raise ValueError(f"{name} = {value!r}: expected > 0")
    bending = youngs_modulus * width * thickness**3 / 12.0
    beta = (foundation_modulus / (4.0 * bending)) ** 0.25
    return float(beta / (2.0 * foundation_modulus))


def ring_compliance(bearing: TaperedRollerBearing, housing_youngs_modulus: float,
                    housing_poisson_ratio: float) -> float:
    """Cup plus cone bending compliance under one roller load [m/N].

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
    float
        Compliance along the roller normal [m/N].
    """
    if not -1.0 < housing_poisson_ratio < 0.5:
        raise ValueError(f"housing_poisson_ratio = {housing_poisson_ratio!r}: expected in (-1, 0.5)")
    if not housing_youngs_modulus > 0.0:
        raise ValueError(f"housing_youngs_modulus = {housing_youngs_modulus!r} Pa: expected > 0")
    width = bearing.width
    bore_seat = housing_youngs_modulus * width / (
        0.5 * bearing.outer_raceway_diameter * (1.0 + housing_poisson_ratio))
    shaft_seat = bearing.youngs_modulus * width / (
        0.5 * bearing.inner_raceway_diameter * (1.0 - bearing.poisson_ratio))
    cup = winkler_point_compliance(bearing.cup_thickness, width, bearing.youngs_modulus, bore_seat)
    cone = winkler_point_compliance(bearing.cone_thickness, width, bearing.youngs_modulus,
                                    shaft_seat)
    return cup + cone
