"""Hertz line contact: closed forms against a discretised half-space contact solve."""

import numpy as np
import pytest

from axlewhine.gears.contact_solver import solve_contact
from axlewhine.gears.hertz import cell_compliance, contact_modulus, halfspace_compliance, line_contact

E_STEEL, NU_STEEL = 2.06e11, 0.3


def test_contact_modulus_of_equal_bodies():
    assert contact_modulus(E_STEEL, NU_STEEL, E_STEEL, NU_STEEL) == pytest.approx(
        E_STEEL / (2.0 * (1.0 - NU_STEEL**2)), rel=1e-14
    )


def test_line_contact_matches_boussinesq_cell_solution():
    """Discrete half-space contact of two cylinders reproduces a and p0 within 2 %.

    A single row of long strips (length 400 a) approximates plane strain: the finite-strip kernel
    differs from the 2-D log kernel by a constant, which the rigid approach absorbs.
    """
    load, r1, r2 = 1.0e5, 0.02, 0.03
    hz = line_contact(load, r1, r2, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    a = hz.half_width
    length = 400.0 * a
    x = np.linspace(-1.4 * a, 1.4 * a, 81)
    dx = x[1] - x[0]
    centres = np.column_stack([x, np.zeros_like(x)])
    c = cell_compliance(centres, [dx / 2.0, length / 2.0], hz.contact_modulus)
    c = 0.5 * (c + c.T)
    sol = solve_contact(x**2 / (2.0 * hz.effective_radius), np.ones_like(x), c, load * length)
    p = sol.forces / (dx * length)
    on = p > 0.0
    # Hertz: p^2 = p0^2 (1 - x^2/a^2) -> straight line in x^2.
    slope, intercept = np.polyfit(x[on] ** 2, p[on] ** 2, 1)
    p0_num = np.sqrt(intercept)
    a_num = np.sqrt(-intercept / slope)
    assert p0_num == pytest.approx(hz.peak_pressure, rel=0.02)
    assert a_num == pytest.approx(a, rel=0.02)
    assert p.max() == pytest.approx(hz.peak_pressure, rel=0.02)
    assert np.sum(sol.forces) == pytest.approx(load * length, rel=1e-9)


def test_halfspace_far_field_is_point_load():
    """Far from the cell Love's solution tends to Boussinesq w = 1/(pi E* r)."""
    e_star = 1.0e11
    r = 0.05
    w = halfspace_compliance([[r, 0.0]], [[0.0, 0.0]], [1e-4, 2e-4], e_star)[0, 0]
    assert w == pytest.approx(1.0 / (np.pi * e_star * r), rel=1e-4)


def test_square_centre_displacement():
    """Centre of a uniformly loaded square of side b: w = (4 ln(1 + sqrt 2)/pi) p b / E*."""
    e_star, b = 1.0e11, 1e-3
    w = cell_compliance([[0.0, 0.0]], [b / 2, b / 2], e_star)[0, 0] * b**2  # per unit pressure
    assert w == pytest.approx(4.0 * np.log(1.0 + np.sqrt(2.0)) / np.pi * b / e_star, rel=1e-12)


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(load_per_length=-1.0),
        dict(radius_1=0.0),
        dict(poisson_1=0.6),
        dict(radius_1=np.inf, radius_2=np.inf),
    ],
)
def test_line_contact_rejects_bad_input(kwargs):
    args = dict(
        load_per_length=1e5, radius_1=0.02, radius_2=0.03,
        youngs_1=E_STEEL, poisson_1=NU_STEEL, youngs_2=E_STEEL, poisson_2=NU_STEEL,
    )
    args.update(kwargs)
    with pytest.raises(ValueError, match=list(kwargs)[0]):
        line_contact(**args)
