"""Tapered roller bearing: equilibrium, analytic vs central-difference stiffness, model ordering."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.bearings.tapered_roller import (
    bearing_response,
    cage_sweep,
    central_difference_stiffness,
    mount_bearing,
    roller_stress,
    solve_bearing_equilibrium,
)
from axlewhine.case.bearings import tapered_roller_bearing

CONFIG = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())
BEARINGS = CONFIG["bearings"]
HOUSING_E, HOUSING_NU = 1.1e11, 0.28
# A pinion-head-like operating load (Fx, Fy, Fz, Mx, Mz) [N, N m]
LOAD = np.array([-5800.0, 6800.0, 11800.0, 40.0, -25.0])


def head(model="rigid_ring", clearance=0.0, crown=5e-6, slices=10, name="pinion_head"):
    b = tapered_roller_bearing(BEARINGS[name], 2.08e11, 0.3, crown, slices)
    return mount_bearing(b, model, 1, clearance, HOUSING_E, HOUSING_NU)


@pytest.mark.parametrize("model", ["rigid_ring", "flexible_ring"])
def test_equilibrium_carries_the_load_and_stiffness_is_symmetric(model):
    mb = head(model)
    eq = solve_bearing_equilibrium(mb, LOAD)
    assert np.abs(eq.force - LOAD).max() <= 1e-9 * np.abs(LOAD).max()
    assert 1 <= eq.iterations <= 30
    k = eq.stiffness
    assert np.abs(k - k.T).max() <= 1e-12 * np.abs(k).max()
    assert np.all(np.linalg.eigvalsh(k) > 0.0)


@pytest.mark.parametrize("model", ["rigid_ring", "flexible_ring"])
@pytest.mark.parametrize("name", ["pinion_head", "pinion_tail", "gear"])
def test_central_difference_equals_analytic_jacobian(model, name):
    """eq 4.3 (adaptive step) agrees with the analytic Jacobian to 1e-4 (relative)."""
    mb = head(model, name=name)
    eq = solve_bearing_equilibrium(mb, LOAD * np.array([0.5, 1.0, 0.5, 0.5, 0.5]), 0.1)
    kcd = central_difference_stiffness(mb, eq.displacement, 0.1)
    assert np.abs(kcd - eq.stiffness).max() <= 1e-4 * np.abs(eq.stiffness).max()
    # every diagonal term on its own
    d = np.diag(eq.stiffness)
    assert np.all(np.abs(np.diag(kcd) - d) <= 1e-4 * d)


def test_central_difference_error_falls_as_step_squared():
    """Second-order differences: the error of K_yy falls with slope ~2 in log-log."""
    mb = head(crown=0.0, slices=1)
    q0 = solve_bearing_equilibrium(mb, np.array([0.0, 8000.0, 0.0, 0.0, 0.0])).displacement
    exact = bearing_response(mb, q0).stiffness[1, 1]
    steps = np.array([4e-7, 2e-7, 1e-7])
    err = [abs(central_difference_stiffness(mb, q0, step=h)[1, 1] - exact) for h in steps]
    slope = np.polyfit(np.log(steps), np.log(err), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.1)


def test_flexible_ring_is_softer_than_rigid_ring():
    kr = solve_bearing_equilibrium(head("rigid_ring"), LOAD).stiffness
    kf = solve_bearing_equilibrium(head("flexible_ring"), LOAD).stiffness
    ratio = np.diag(kf) / np.diag(kr)
    assert np.all(ratio < 0.95) and np.all(ratio > 0.3)


def test_stiffness_rises_with_load_and_with_preload():
    """Hardening contacts: K grows with load; axial interference (preload) stiffens at fixed q."""
    mb = head()
    k_low = solve_bearing_equilibrium(mb, 0.5 * LOAD).stiffness
    k_high = solve_bearing_equilibrium(mb, 2.0 * LOAD).stiffness
    assert np.all(np.diag(k_high) > np.diag(k_low))
    q = np.array([0.0, 1.0e-5, 0.0, 0.0, 0.0])
    kyy = [bearing_response(head(clearance=c), q).stiffness[1, 1]
           for c in (2e-5, 0.0, -2e-5, -5e-5, -1e-4)]
    assert np.all(np.diff(kyy) > 0.0)


def test_time_variation_over_roller_pass_periods_is_periodic():
    mb = head(name="pinion_tail")
    load = np.array([900.0, -1500.0, -4800.0, 0.0, 0.0])
    mb = mount_bearing(mb.bearing, "rigid_ring", -1, 0.0, HOUSING_E, HOUSING_NU)
    table = cage_sweep(mb, load, periods=2, steps_per_period=7)
    assert len(table) == 14
    first, second = table.iloc[:7].reset_index(drop=True), table.iloc[7:].reset_index(drop=True)
    for col in ("k_x", "k_y", "k_z", "loaded_rollers", "max_pressure"):
        assert np.allclose(first[col], second[col], rtol=1e-7)
    # a partly loaded zone: fewer rollers than the bearing has, and K_x varies with cage angle
    assert table["loaded_rollers"].max() < mb.bearing.rollers
    assert table["k_x"].max() / table["k_x"].min() > 1.001


def test_roller_loads_sum_to_the_bearing_load():
    mb = head(crown=0.0)
    eq = solve_bearing_equilibrium(mb, np.array([0.0, 6000.0, 0.0, 0.0, 0.0]))
    st = roller_stress(mb, eq.displacement)
    assert st.roller_loads.sum() * np.sin(mb.bearing.cup_angle) == pytest.approx(6000.0, rel=1e-9)
    assert st.loaded_rollers == mb.bearing.rollers
    assert np.allclose(st.roller_loads, st.roller_loads.mean(), rtol=1e-9)


def test_bad_input_is_reported():
    with pytest.raises(ValueError, match="bearings.model"):
        head("elastic")
    with pytest.raises(ValueError, match="thrust along its sense"):
        solve_bearing_equilibrium(head(), np.array([0.0, -100.0, 1000.0, 0.0, 0.0]))
    with pytest.raises(RuntimeError, match="no convergence"):
        solve_bearing_equilibrium(head(), LOAD, max_iter=1)
    with pytest.raises(ValueError, match="cup_angle_deg"):
        tapered_roller_bearing({"rollers": 16}, 2.08e11, 0.3, 0.0, 4)
