"""Shooting for the periodic steady state: the discrete LTI solution, the time integration's
settled spectrum with contact loss, and the logged fall-back to time integration."""

import numpy as np
import pytest
from test_lumped_dynamics import N_P, table_6_1_rotor
from test_multipoint_mesh import common_te, engagement, tooth_table

from axlewhine.dynamics.nonlinear import MeshLaw
from axlewhine.dynamics.periodic import shoot, steady_state
from axlewhine.dynamics.spectra import amplitude_spectrum
from axlewhine.gears.excitation import MeshExcitation
from axlewhine.gears.mesh_table import multi_point_mesh


def discrete_lti_dmf(r, te, steps, t):
    """Mesh force of the trapezoidal rule's exact periodic solution under TE harmonics te.

    A harmonic e^{i w t_n} of the trapezoidal rule has x' = s x and x'' = s^2 x with
    s = (2 / dt) (z - 1) / (z + 1), z = e^{i w dt}: the LTI transfer function at s (Tustin).
    """
    w_mesh = 2 * np.pi / (t[1] - t[0]) / steps
    dt = t[1] - t[0]
    dmf = np.full(t.shape, r.k_mesh * (r.h @ np.linalg.lstsq(r.K, r.static_load, rcond=None)[0]))
    damping = r.C_structure + r.spin_speed * r.G + r.c_mesh * np.outer(r.h, r.h)
    for n, e_n in enumerate(te, start=1):
        w = n * w_mesh
        z = np.exp(1j * w * dt)
        s = 2 / dt * (z - 1) / (z + 1)
        x_hat = np.linalg.solve(s ** 2 * r.M + s * damping + r.K, r.h * (r.k_mesh + 1j * w * r.c_mesh) * e_n)
        f_hat = r.k_mesh * (r.h @ x_hat - e_n) + r.c_mesh * (s * (r.h @ x_hat) - 1j * w * e_n)
        dmf += np.real(f_hat * np.exp(1j * w * t))
    return dmf


def test_shooting_equals_the_discrete_lti_solution():
    """Linear mesh, constant k: the orbit is the trapezoidal rule's LTI solution to 1e-8."""
    r = table_6_1_rotor()
    te = np.array([2e-6, 0.7e-6 - 0.4e-6j])
    steps = 64
    orbit = shoot(r, MeshExcitation(N_P, r.k_mesh, np.zeros(0), te), MeshLaw(linear=True), steps)
    assert orbit.reason == ""
    resp = orbit.response
    ref = discrete_lti_dmf(r, te, steps, resp.time)
    assert np.max(np.abs(resp.dmf - ref)) <= 1e-8 * np.ptp(ref)


@pytest.mark.slow
def test_shooting_gives_the_settled_time_integration_spectrum_with_contact_loss():
    """Backlash with contact loss (dead-zone time > 15 %): the mesh harmonics of the shooting
    orbit equal those of a time integration settled over 280 cycles within 1 %. The rotor's
    supports are damped at 30 % so that its slowest mode (17 Hz) decays within the run."""
    r = table_6_1_rotor(support_zeta=0.3)
    exc = MeshExcitation(N_P, r.k_mesh, np.array([0.1]), np.array([5e-5]))
    law = MeshLaw(backlash=1e-4)
    cycles, settle, steps = 300, 280, 64
    shot = steady_state(r, exc, law, "shooting", cycles, settle, steps)
    ti = steady_state(r, exc, law, "time_integration", cycles, settle, steps)
    assert (shot.method, ti.method) == ("shooting", "time_integration")
    np.testing.assert_allclose(shot.response.time, ti.response.time, rtol=1e-12)
    assert np.mean(ti.response.dmf == 0.0) > 0.15
    dt = ti.response.time[1] - ti.response.time[0]
    freq, a_ti = amplitude_spectrum(ti.response.dmf, dt)
    _, a_sh = amplitude_spectrum(shot.response.dmf, dt)
    lines = np.flatnonzero(a_ti > 0.01 * a_ti.max())
    assert len(lines) >= 4
    order = freq[lines] / (r.spin_speed * N_P / (2 * np.pi))
    np.testing.assert_allclose(order, np.round(order), atol=1e-6)   # mesh harmonics only
    np.testing.assert_allclose(a_sh[lines], a_ti[lines], rtol=0.01)


def test_falls_back_to_time_integration_and_says_why():
    """Bearing K(t) is not mesh-periodic, a shooting that does not converge is not used."""
    r = table_6_1_rotor()
    exc = MeshExcitation(N_P, r.k_mesh, np.array([0.1]), np.array([1e-6]))
    out = steady_state(r, exc, MeshLaw(backlash=2e-5), "shooting", 3, 1, 16,
                       support_variation=lambda t: np.zeros((14, 14)))
    assert out.method == "time_integration" and "roller passes" in out.reason
    assert out.response.time.size == 2 * 16
    failed = shoot(r, exc, MeshLaw(backlash=2e-5), 16, max_iter=1)
    assert failed.response is None and "did not converge" in failed.reason
    with pytest.raises(ValueError, match="harmonic_balance"):
        steady_state(r, exc, MeshLaw(), "harmonic_balance", 3, 1, 16)


@pytest.mark.slow
def test_multi_point_mesh_shooting_equals_the_settled_time_integration():
    """One spring per tooth pair, whose stiffness jumps at the engagement limits: the settled
    time integration repeats the shooting orbit (every DMF line within 1e-4), which needs the
    step's mesh phase exactly periodic in the step count."""
    multi = multi_point_mesh(tooth_table(engagement, common_te), N_P)
    r = table_6_1_rotor(k_mesh=float(np.mean([multi.at(t).k.sum() for t in np.linspace(0, 2 * np.pi, 64)])),
                        support_zeta=0.3)
    law = MeshLaw(backlash=2e-6)
    shot = steady_state(r, multi, law, "shooting", 250, 230, 48)
    ti = steady_state(r, multi, law, "time_integration", 250, 230, 48)
    assert shot.method == "shooting"
    dt = ti.response.time[1] - ti.response.time[0]
    _, a_ti = amplitude_spectrum(ti.response.dmf, dt)
    _, a_sh = amplitude_spectrum(shot.response.dmf, dt)
    lines = a_ti > 0.01 * a_ti.max()
    assert lines.sum() >= 5
    np.testing.assert_allclose(a_sh[lines], a_ti[lines], rtol=1e-4)
