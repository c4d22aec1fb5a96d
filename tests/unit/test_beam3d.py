"""Static 3-D Timoshenko frame: closed-form cantilever, simply supported, bar and torsion cases."""

import numpy as np
import pytest

from axlewhine.fem.beam3d import (
    ShaftSegment,
    assemble_beam,
    beam_element_stiffness,
    circular_section,
)

E, NU = 2.1e11, 0.3
G = E / (2 * (1 + NU))


def _solve(k, fixed, load):
    free = np.setdiff1d(np.arange(k.shape[0]), fixed)
    u = np.zeros(k.shape[0])
    u[free] = np.linalg.solve(k[np.ix_(free, free)], load[free])
    return u


@pytest.mark.parametrize("bore", [0.0, 0.03])
def test_cantilever_tip_deflection_and_slope(bore):
    """Tip load: w = P L^3/(3EI) + P L/(kappa G A), slope P L^2/(2EI), in both bending planes."""
    length, d, p = 0.3, 0.045, 1.0e4
    sec = circular_section(d, bore, NU)
    nodes = np.linspace(0.0, length, 4)
    k = assemble_beam(nodes, [ShaftSegment(0.0, length, d, bore)], E, NU)
    w_exact = p * length**3 / (3 * E * sec.second_moment) + p * length / (
        sec.shear_coefficient * G * sec.area)
    slope = p * length**2 / (2 * E * sec.second_moment)
    tip = 6 * (nodes.size - 1)
    for direction, rot, sign in ((0, 5, -1.0), (2, 3, 1.0)):
        f = np.zeros(k.shape[0])
        f[tip + direction] = p
        u = _solve(k, np.arange(6), f)
        assert u[tip + direction] == pytest.approx(w_exact, rel=1e-12)
        assert u[tip + rot] == pytest.approx(sign * slope, rel=1e-12)


def test_simply_supported_midspan_deflection():
    """Central load on a pinned-pinned beam: P L^3/(48EI) + P L/(4 kappa G A)."""
    length, d, p = 0.22, 0.06, 2.0e4
    sec = circular_section(d, 0.0, NU)
    nodes = np.linspace(0.0, length, 5)
    k = assemble_beam(nodes, [ShaftSegment(0.0, length, d, 0.0)], E, NU)
    last = 6 * (nodes.size - 1)
    fixed = [0, 1, 2, 4, last + 0, last + 2]      # pins, axial and torsion at one end
    f = np.zeros(k.shape[0])
    mid = 6 * 2
    f[mid + 2] = p
    u = _solve(k, fixed, f)
    exact = p * length**3 / (48 * E * sec.second_moment) + p * length / (
        4 * sec.shear_coefficient * G * sec.area)
    assert u[mid + 2] == pytest.approx(exact, rel=1e-12)
    # shear adds a measurable share for this stocky beam: the test separates Timoshenko from EB
    assert p * length / (4 * sec.shear_coefficient * G * sec.area) / exact > 0.01


def test_stepped_cantilever_axial_and_torsion():
    """Series bars: u = P sum L_i/(E A_i), twist = T sum L_i/(G J_i)."""
    segs = [ShaftSegment(0.0, 0.1, 0.05, 0.0), ShaftSegment(0.1, 0.25, 0.04, 0.02)]
    nodes = np.array([0.0, 0.05, 0.1, 0.2, 0.25])
    k = assemble_beam(nodes, segs, E, NU)
    s1, s2 = circular_section(0.05, 0.0, NU), circular_section(0.04, 0.02, NU)
    f = np.zeros(k.shape[0])
    tip = 6 * 4
    f[tip + 1], f[tip + 4] = 5.0e4, 300.0
    u = _solve(k, np.arange(6), f)
    assert u[tip + 1] == pytest.approx(5e4 * (0.1 / (E * s1.area) + 0.15 / (E * s2.area)), rel=1e-12)
    assert u[tip + 4] == pytest.approx(
        300.0 * (0.1 / (G * s1.polar_moment) + 0.15 / (G * s2.polar_moment)), rel=1e-12)


def test_rigid_body_motions_carry_no_force():
    """K annihilates the 6 rigid-body motions u = t + th x r of a 3-D frame element."""
    k = beam_element_stiffness(0.08, E, NU, circular_section(0.05, 0.01, NU))
    r = np.array([[0.0, 0.0, 0.0], [0.0, 0.08, 0.0]])
    rng = np.random.default_rng(1)
    for _ in range(3):
        t, th = rng.normal(size=3), rng.normal(size=3)
        u = np.concatenate([np.concatenate([t + np.cross(th, ri), th]) for ri in r])
        assert np.abs(k @ u).max() <= 1e-6 * np.abs(k).max() * np.abs(u).max()
    assert np.allclose(k, k.T, rtol=0, atol=1e-9 * np.abs(k).max())


def test_cowper_shear_coefficient_limits():
    """Cowper: 6(1+nu)/(7+6nu) solid; 2(1+nu)/(4+3nu) thin tube."""
    assert circular_section(0.05, 0.0, NU).shear_coefficient == pytest.approx(6 * 1.3 / 8.8)
    assert circular_section(0.05, 0.04999, NU).shear_coefficient == pytest.approx(
        2 * 1.3 / 4.9, rel=1e-3)


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="inner_diameter"):
        circular_section(0.04, 0.05, NU)
    with pytest.raises(ValueError, match="not a node"):
        assemble_beam(np.array([0.0, 0.2]), [ShaftSegment(0.0, 0.1, 0.04, 0.0),
                                              ShaftSegment(0.1, 0.2, 0.03, 0.0)], E, NU)
