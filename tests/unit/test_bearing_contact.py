"""Roller slice law (rigid and ring in series), Hertz line contact, ring-bending compliance."""

import numpy as np
import pytest

from axlewhine.bearings.flexible_ring import winkler_point_compliance
from axlewhine.bearings.roller_contact import hertz_line_contact, roller_stiffness, slice_load


def test_roller_stiffness_reproduces_palmgren_deflection():
    """Q = K_n delta^(10/9) inverts delta = 2 x 3.84e-5 Q^0.9 / l^0.8 (mm, N), both contacts."""
    length, load = 0.019, 2500.0
    kn = roller_stiffness(length, 2.07e11, 0.3)
    delta_mm = 2 * 3.84e-5 * load**0.9 / (length * 1e3) ** 0.8
    assert kn * (delta_mm * 1e-3) ** (10 / 9) == pytest.approx(load, rel=1e-12)
    # stiffer material, proportionally stiffer contact
    assert roller_stiffness(length, 4.14e11, 0.3) == pytest.approx(2 * kn, rel=1e-12)


def test_rigid_slice_law_load_tangent_energy():
    delta = np.array([-1e-6, 0.0, 1e-6, 5e-6])
    q, kt, e = slice_load(delta, 1e11, 0.0)
    assert np.allclose(q, 1e11 * np.maximum(delta, 0) ** (10 / 9), rtol=1e-14, atol=0)
    assert q[0] == 0.0 and kt[0] == 0.0 and e[0] == 0.0
    assert kt[3] == pytest.approx(10 / 9 * q[3] / delta[3], rel=1e-12)
    assert e[3] == pytest.approx(9 / 19 * q[3] * delta[3], rel=1e-12)


def test_series_ring_law_is_consistent():
    """delta = x + c q with q = k x^(10/9); tangent = 1/(1/k_c + c); dE/d delta = q."""
    k, c = 5e10, 2e-8
    delta = np.linspace(1e-7, 2e-5, 7)
    q, kt, e = slice_load(delta, k, c)
    x = (q / k) ** 0.9
    assert np.allclose(x + c * q, delta, rtol=1e-12, atol=0)
    h = 1e-11
    qp, _, ep = slice_load(delta + h, k, c)
    qm, _, em = slice_load(delta - h, k, c)
    assert np.allclose((qp - qm) / (2 * h), kt, rtol=1e-5)
    assert np.allclose((ep - em) / (2 * h), q, rtol=1e-6)
    q_rigid, kt_rigid, _ = slice_load(delta, k, 0.0)
    assert np.all(q < q_rigid) and np.all(kt < kt_rigid)


def test_hertz_line_contact_relations():
    """p0 = 2 q / (pi b) and b^2 = 4 q R / (pi E*) (Johnson 1985, eq 4.43-4.45)."""
    q, r, e, nu = 1.5e5, 0.006, 2.08e11, 0.3
    p0, b = hertz_line_contact(np.array([q]), np.array([r]), e, nu)
    e_star = e / (2 * (1 - nu**2))
    assert p0[0] == pytest.approx(2 * q / (np.pi * b[0]), rel=1e-12)
    assert b[0] ** 2 == pytest.approx(4 * q * r / (np.pi * e_star), rel=1e-12)
    # pressure grows as sqrt(load): log-log slope 1/2
    loads = np.array([1e4, 1e5, 1e6])
    slope = np.polyfit(np.log(loads), np.log(hertz_line_contact(loads, r, e, nu)[0]), 1)[0]
    assert slope == pytest.approx(0.5, abs=1e-12)


def test_winkler_compliance_scaling_laws():
    """beta/(2k): slope -3/4 in the foundation modulus and -3/4 in the ring thickness."""
    ks = np.array([1e10, 3e10, 1e11])
    c = [winkler_point_compliance(0.008, 0.02, 2.08e11, k) for k in ks]
    assert np.polyfit(np.log(ks), np.log(c), 1)[0] == pytest.approx(-0.75, abs=1e-12)
    hs = np.array([0.003, 0.006, 0.012])
    c = [winkler_point_compliance(h, 0.02, 2.08e11, 3e10) for h in hs]
    assert np.polyfit(np.log(hs), np.log(c), 1)[0] == pytest.approx(-0.75, abs=1e-12)
    with pytest.raises(ValueError, match="thickness"):
        winkler_point_compliance(-0.001, 0.02, 2.08e11, 3e10)
