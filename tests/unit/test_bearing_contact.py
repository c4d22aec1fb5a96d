"""Roller slice law, Hertz line contact, ring bending on the seat (Hetenyi influence)."""

import numpy as np
import pytest

from scipy.integrate import quad

from axlewhine.bearings.flexible_ring import (
    foundation_beta,
    hetenyi_influence,
    ring_influence_matrix,
)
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
    q, kt, e = slice_load(delta, 1e11)
    assert np.allclose(q, 1e11 * np.maximum(delta, 0) ** (10 / 9), rtol=1e-14, atol=0)
    assert q[0] == 0.0 and kt[0] == 0.0 and e[0] == 0.0
    assert kt[3] == pytest.approx(10 / 9 * q[3] / delta[3], rel=1e-12)
    assert e[3] == pytest.approx(9 / 19 * q[3] * delta[3], rel=1e-12)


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


def test_point_compliance_scaling_laws():
    """w0/P = beta/(2k): log-log slope -3/4 in the foundation modulus and in the ring thickness."""
    def w0(h, k):
        return hetenyi_influence(np.array(0.0), foundation_beta(h, 0.02, 2.08e11, k), k)

    ks, hs = np.array([1e10, 3e10, 1e11]), np.array([0.003, 0.006, 0.012])
    assert np.polyfit(np.log(ks), np.log([w0(0.008, k) for k in ks]), 1)[0] == pytest.approx(
        -0.75, abs=1e-12)
    assert np.polyfit(np.log(hs), np.log([w0(h, 3e10) for h in hs]), 1)[0] == pytest.approx(
        -0.75, abs=1e-12)
    with pytest.raises(ValueError, match="thickness"):
        foundation_beta(-0.001, 0.02, 2.08e11, 3e10)


def test_foundation_carries_the_whole_load():
    """Equilibrium of the beam on its foundation: integral of k_f w(x) dx equals P."""
    beta, k = 70.0, 3e10
    half, _ = quad(lambda x: hetenyi_influence(np.array(x), beta, k), 0.0, 40.0 / beta,
                   epsabs=0.0, epsrel=1e-12, limit=200)
    assert 2.0 * k * half == pytest.approx(1.0, rel=1e-9)


def test_ring_matrix_uniform_load_limit_and_symmetry():
    """Many equal roller loads act as a uniform pressure: row sum -> Z / (2 pi R k_f)."""
    radius, z, h, width, e, k = 0.045, 400, 0.01, 0.022, 2.08e11, 3e10
    c = ring_influence_matrix(radius, z, h, width, e, k)
    assert np.allclose(c, c.T, rtol=0, atol=1e-15 * c.max())
    assert np.allclose(c.sum(axis=1), z / (2 * np.pi * radius * k), rtol=1e-4)
    c16 = ring_influence_matrix(radius, 16, h, width, e, k)
    assert np.linalg.eigvalsh(c16).min() > 0.0
    assert np.allclose(np.roll(c16[0], 3), c16[3], rtol=1e-12)      # circulant
