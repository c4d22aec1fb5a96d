"""Contact solve: analytic spring sets, optimality conditions, an independent NNLS formulation."""

import numpy as np
import pytest
import scipy.optimize

from axlewhine.gears.contact_solver import solve_contact


def test_parallel_springs_closed_form():
    """Diagonal compliance: f_i = (lambda_i dtheta - s_i)/c_i on touching cells."""
    c = np.array([1e-9, 2e-9, 1e-9])
    s = np.array([0.0, 1e-6, 5e-6])
    lam = np.array([0.05, 0.05, 0.05])
    torque = 100.0
    sol = solve_contact(s, lam, np.diag(c), torque)
    # Two cells touch: lam * sum (lam th - s_i)/c_i = T.
    k = lam[:2] ** 2 / c[:2]
    theta = (torque + np.sum(lam[:2] * s[:2] / c[:2])) / np.sum(k)
    assert sol.rotation == pytest.approx(theta, rel=1e-12)
    assert sol.forces[:2] == pytest.approx((lam[:2] * theta - s[:2]) / c[:2], rel=1e-12)
    assert sol.forces[2] == 0.0
    assert sol.gaps[2] == pytest.approx(s[2] - lam[2] * theta, rel=1e-12)
    assert sol.unloaded_rotation == 0.0


def _random_problem(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n)) / np.sqrt(n)
    c = (a @ a.T + np.eye(n)) * 1e-9
    s = rng.uniform(0.0, 20e-6, n)
    lam = rng.uniform(0.03, 0.06, n)
    return s, lam, c


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_optimality_and_balance(seed):
    s, lam, c = _random_problem(60, seed)
    torque = 300.0
    sol = solve_contact(s, lam, c, torque)
    g = s - lam * sol.rotation + c @ sol.forces
    assert np.all(sol.forces >= 0.0)
    assert np.min(g) >= -1e-12
    assert np.max(np.abs(g[sol.loaded])) <= 1e-12
    assert np.sum(lam * sol.forces) == pytest.approx(torque, rel=1e-6)
    assert sol.torque_residual < 1e-9
    assert 1 < sol.loaded.sum() < 60


def test_agrees_with_nnls_and_root_find():
    """Independent route: for fixed dtheta the problem is an NNLS; find dtheta from the torque."""
    s, lam, c = _random_problem(40, 7)
    torque = 250.0
    sol = solve_contact(s, lam, c, torque)
    chol = np.linalg.cholesky(c)

    def forces(theta):
        q = s - lam * theta
        f, _ = scipy.optimize.nnls(chol.T, -np.linalg.solve(chol, q))
        return f

    theta = scipy.optimize.brentq(lambda t: lam @ forces(t) - torque, 0.0, 1e-2, xtol=1e-16)
    assert sol.rotation == pytest.approx(theta, rel=1e-8)
    assert sol.forces == pytest.approx(forces(theta), rel=1e-6, abs=1e-6 * sol.forces.max())


def test_more_torque_loads_more_cells():
    s, lam, c = _random_problem(50, 3)
    counts = [solve_contact(s, lam, c, t).loaded.sum() for t in (10.0, 100.0, 1000.0, 1e4)]
    assert counts == sorted(counts)
    assert counts[-1] > counts[0]


def test_bad_input_and_failure_are_reported():
    s, lam, c = _random_problem(20, 4)
    with pytest.raises(ValueError, match="torque"):
        solve_contact(s, lam, c, -1.0)
    with pytest.raises(ValueError, match="arm"):
        solve_contact(s, -lam, c, 1.0)
    c_bad = c.copy()
    c_bad[0, 1] += 1e-9
    with pytest.raises(ValueError, match="symmetric"):
        solve_contact(s, lam, c_bad, 1.0)
    with pytest.raises(RuntimeError, match="did not converge"):
        solve_contact(s, lam, c, 1e4, max_iter=1)
