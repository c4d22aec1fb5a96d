"""Bearing model against published closed forms.

References
----------
- Harris, T. A., Kotzalas, M. N., *Rolling Bearing Analysis*, 5th ed., CRC Press, 2006:
  radial load distribution of a roller bearing with zero clearance, F_r = Z Q_max / 4.08
  (Stribeck's constant for line contact), and the load-deflection law Q = K_n delta^(10/9).
- Johnson, K. L., *Contact Mechanics*, Cambridge University Press, 1985, section 4.3 and fig 4.7:
  Hertz line contact, maximum von Mises stress 0.56 p0 at depth 0.70 b for nu = 0.3.
"""

from dataclasses import replace

import numpy as np
import pytest
from scipy.special import gamma

from axlewhine.bearings.geometry import TaperedRollerBearing
from axlewhine.bearings.roller_contact import roller_stiffness, von_mises_peak
from axlewhine.bearings.tapered_roller import bearing_response, mount_bearing

CYLINDRICAL = TaperedRollerBearing(
    rollers=16, roller_length=0.019, roller_large_diameter=0.016, cup_angle=0.0, width=0.022,
    outer_raceway_diameter=0.110, inner_raceway_diameter=0.050, cup_inner_diameter=0.090,
    thrust_centre_distance=0.011, youngs_modulus=2.08e11, poisson_ratio=0.3, crown_drop=0.0,
    slices=6)


def _radial(bearing, delta_r, cage=0.0):
    mb = mount_bearing(bearing, "rigid_ring", 1, 0.0, 1.1e11, 0.28)
    return bearing_response(mb, np.array([delta_r, 0.0, 0.0, 0.0, 0.0]), cage)


@pytest.mark.parametrize("cage", [0.0, 0.1])
def test_cylindrical_limit_radial_stiffness_closed_form(cage):
    """alpha = 0, zero clearance: F_r = K_n d^(10/9) S1, K_rr = (10/9) K_n d^(1/9) S2 (exact sums)."""
    delta = 1.2e-5
    kn = roller_stiffness(CYLINDRICAL.roller_length, 2.08e11, 0.3)
    psi = cage + 2 * np.pi * np.arange(16) / 16
    c = np.maximum(np.cos(psi), 0.0)
    r = _radial(CYLINDRICAL, delta, cage)
    assert r.force[0] == pytest.approx(kn * delta ** (10 / 9) * np.sum(c ** (19 / 9)), rel=1e-12)
    k_rr = 10 / 9 * kn * delta ** (1 / 9) * np.sum(c ** (19 / 9))
    assert r.stiffness[0, 0] == pytest.approx(k_rr, rel=1e-12)
    # no axial force and no axial stiffness without a contact angle
    assert abs(r.force[1]) < 1e-12 * r.force[0] and r.stiffness[1, 1] == 0.0


def test_stribeck_constant_for_many_rollers():
    """Z -> large: F_r / Q_max -> Z / S, S = 2 pi / int cos^(19/9) = 4.08 (Harris & Kotzalas)."""
    p = 19 / 9
    integral = np.sqrt(np.pi) * gamma((p + 1) / 2) / gamma(p / 2 + 1)
    stribeck = 2 * np.pi / integral
    assert stribeck == pytest.approx(4.08, abs=0.02)
    many = replace(CYLINDRICAL, rollers=400)
    delta = 1e-5
    q_max = roller_stiffness(many.roller_length, 2.08e11, 0.3) * delta ** (10 / 9)
    ratio = _radial(many, delta).force[0] / q_max
    assert ratio == pytest.approx(400 / stribeck, rel=1e-4)


def test_von_mises_peak_of_line_contact():
    """Johnson (1985) fig 4.7: max von Mises 0.56 p0 at z = 0.70 b (nu = 0.3)."""
    ratio, depth = von_mises_peak(0.3)
    assert ratio == pytest.approx(0.56, abs=0.005)
    assert depth == pytest.approx(0.70, abs=0.01)
