"""Sphere grid quadrature and far-field power against closed forms."""

import numpy as np
import pytest

from axlewhine.acoustics.sphere_grid import far_field_power, sphere_grid
from axlewhine.acoustics.sphere_solutions import sphere_mode_power, sphere_mode_pressure


def test_weights_integrate_low_degree_harmonics_exactly():
    g = sphere_grid(2.0, 8, 16, centre=(1.0, 0.0, 0.0))
    z = g.points[:, 2] / 2.0
    x = (g.points[:, 0] - 1.0) / 2.0
    area = 4.0 * np.pi * 4.0
    assert g.weights.sum() == pytest.approx(area, rel=1e-13)
    assert np.sum(g.weights * z**2) == pytest.approx(area / 3.0, rel=1e-12)
    assert np.sum(g.weights * x**2 * z**2) == pytest.approx(area / 15.0, rel=1e-12)
    np.testing.assert_allclose(np.linalg.norm(g.points - [1.0, 0.0, 0.0], axis=1), 2.0, rtol=1e-13)


@pytest.mark.parametrize("order", [0, 1])
def test_far_field_power_of_sphere_modes(order):
    rho, c, a, f = 1.21, 343.0, 0.05, 1000.0
    k = 2.0 * np.pi * f / c
    g = sphere_grid(1.0, 12, 24)
    p = sphere_mode_pressure(order, a, 0.1, k, rho, c, g.points)
    # kr = 18: the 1/(kr)^2 near-field part of a dipole's |p|^2 is 0.3 %
    assert far_field_power(p, g.weights, rho, c) == pytest.approx(
        sphere_mode_power(order, a, 0.1, k, rho, c), rel=0.005
    )


def test_grid_rejects_bad_sizes():
    with pytest.raises(ValueError, match="n_polar"):
        sphere_grid(1.0, 1, 8)
