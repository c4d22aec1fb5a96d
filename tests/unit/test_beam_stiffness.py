"""Beam-scaling mesh stiffness (eq 2.11-2.14) against Euler-Bernoulli beam theory."""

import pytest

from axlewhine.gears.beam_stiffness import (
    ToothBeam,
    beam_factor,
    mesh_stiffness,
    scaled_mesh_stiffness,
    tooth_stiffness,
)

E = 2.07e11


def test_tooth_is_an_euler_bernoulli_cantilever():
    tooth = ToothBeam(width=0.05, height=0.012, load_arm=0.009)
    inertia = tooth.width * tooth.height ** 3 / 12.0
    assert tooth_stiffness(E, tooth) == pytest.approx(3 * E * inertia / tooth.load_arm ** 3, rel=1e-14)


def test_mesh_is_the_two_teeth_in_series():
    p, g = ToothBeam(0.052, 0.011, 0.008), ToothBeam(0.048, 0.014, 0.010)
    series = 1.0 / (1.0 / tooth_stiffness(E, p) + 1.0 / tooth_stiffness(E, g))
    assert mesh_stiffness(E, p, g) == pytest.approx(series, rel=1e-14)


def test_scaling_identities():
    p, g = ToothBeam(0.052, 0.011, 0.008), ToothBeam(0.048, 0.014, 0.010)
    b1 = beam_factor(p, g)
    assert scaled_mesh_stiffness(2e8, b1, b1) == pytest.approx(2e8)
    # doubling every face width doubles the stiffness; the scaling reproduces the direct estimate
    p2, g2 = ToothBeam(0.104, 0.011, 0.008), ToothBeam(0.096, 0.014, 0.010)
    k1 = mesh_stiffness(E, p, g)
    assert scaled_mesh_stiffness(k1, b1, beam_factor(p2, g2)) == pytest.approx(2 * k1, rel=1e-12)
    assert mesh_stiffness(E, p2, g2) == pytest.approx(2 * k1, rel=1e-12)
    # eq 2.14: the load correction multiplies
    assert scaled_mesh_stiffness(k1, b1, b1, load_correction=0.8) == pytest.approx(0.8 * k1)


def test_bad_beam_rejected():
    with pytest.raises(ValueError, match="load_arm"):
        ToothBeam(0.05, 0.01, 0.0)
    with pytest.raises(ValueError, match="known_stiffness"):
        scaled_mesh_stiffness(-1.0, 1.0, 1.0)
