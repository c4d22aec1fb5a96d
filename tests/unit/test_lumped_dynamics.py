"""14-DOF geared rotor: matrix properties, modes, LTI vs time integration, energy, backlash."""

import numpy as np
import pytest
from scipy.linalg import eig

from axlewhine.dynamics.forced import te_response
from axlewhine.dynamics.lumped import PINION, Body, build_rotor, critical_damping, diagonal_support
from axlewhine.dynamics.modal import ENERGY_GROUPS, gyroscopic_modes, strain_energy_split, undamped_modes
from axlewhine.dynamics.nonlinear import MeshLaw, integrate, static_equilibrium
from axlewhine.frames import mesh_vector, to_body_frames
from axlewhine.gears.excitation import MeshExcitation
from axlewhine.gears.pitch_cone import pitch_cone_mesh

N_P = 10


def mesh_vectors():
    m = pitch_cone_mesh(0.0318, 0.168, 0.295, 1.269, 0.803, np.radians(20), np.radians(23))
    b = to_body_frames(m.point, m.line_of_action, 0.175, 0.03, 0.0318)
    return mesh_vector(b.r_pinion, b.l_pinion), mesh_vector(b.r_gear, b.l_gear)


def table_6_1_rotor(speed_rpm=3000.0, k_mesh=2e8, support_zeta=0.02, mesh_zeta=0.12, gyro=True):
    hp, hg = mesh_vectors()
    pinion = Body(24.71, 0.0585, 0.496, diagonal_support(8.8e9, 1.0e9, 3.1e7), 1.2e4)
    gear = Body(122.67, 1.91, 2.07, diagonal_support(1.3e10, 2.3e9, 9.8e7), 7.4e4)
    return build_rotor(pinion, gear, 2.613, 5.16, hp, hg, k_mesh, mesh_zeta, support_zeta,
                       speed_rpm * np.pi / 30, 350.0, gyroscopic=gyro)


def test_matrices_symmetric_and_mass_positive_definite():
    r = table_6_1_rotor()
    for mat in (r.M, r.K, r.C):
        np.testing.assert_allclose(mat, mat.T, rtol=0, atol=1e-9 * np.abs(mat).max())
    assert np.linalg.eigvalsh(r.M).min() > 0
    np.testing.assert_allclose(r.G, -r.G.T, atol=0)
    # K and C positive semi-definite with exactly one zero eigenvalue (free drivetrain rotation)
    k_eig = np.linalg.eigvalsh(r.K)
    assert k_eig[0] > -1e-6 * k_eig[-1] and k_eig[1] > 1.0


def test_one_rigid_body_torsional_mode_at_zero_hz():
    r = table_6_1_rotor()
    modes = undamped_modes(r)
    assert modes.frequencies_hz[0] < 1e-3
    assert modes.frequencies_hz[1] > 1.0
    rigid = modes.shapes[:, 0] / modes.shapes[0, 0]
    # the driver and pinion turn together, the gear and load together, at the mesh ratio
    assert rigid[5] == pytest.approx(1.0, rel=1e-6)
    assert rigid[13] == pytest.approx(r.gear_spin_ratio, rel=1e-6)
    assert abs(r.h @ rigid) < 1e-9


def test_static_load_balances_torque_through_the_mesh():
    r = table_6_1_rotor()
    x = static_equilibrium(r, MeshLaw(linear=True), r.static_load)
    np.testing.assert_allclose(r.K @ x, r.static_load, atol=1e-6)
    mesh_force = r.k_mesh * (r.h @ x)
    assert mesh_force == pytest.approx(350.0 / r.h[PINION[4]], rel=1e-9)


def test_spinning_free_rotor_whirl_split():
    """A rigid rotor on an isotropic tilt spring: I_d w^2 -/+ I_p W w - k = 0 (forward/backward)."""
    speed = 2000.0
    r = table_6_1_rotor(speed_rpm=speed * 30 / np.pi, k_mesh=1e-6)
    freqs = gyroscopic_modes(r).frequencies_hz * 2 * np.pi
    i_p, i_d, k = 0.0585, 0.496, 3.1e7
    root = np.sqrt((i_p * speed) ** 2 + 4 * i_d * k)
    forward, backward = (i_p * speed + root) / (2 * i_d), (-i_p * speed + root) / (2 * i_d)
    for target in (forward, backward):
        assert np.min(np.abs(freqs - target)) / target < 1e-6
    non_spinning = np.sqrt(k / i_d)
    assert forward > non_spinning > backward
    assert forward * backward == pytest.approx(non_spinning ** 2, rel=1e-6)


def test_critical_damping_gives_every_mode_the_ratio():
    rng = np.random.default_rng(1)
    a = rng.normal(size=(5, 5))
    k = a @ a.T + 5 * np.eye(5)
    m = np.diag(rng.uniform(1, 3, 5))
    c = critical_damping(k, m, 0.05)
    n = 5
    s = eig(np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]]), right=False)
    np.testing.assert_allclose(-s.real / np.abs(s), 0.05, rtol=1e-9)


def test_strain_energy_groups_add_up_and_identify_the_mesh_mode():
    r = table_6_1_rotor()
    modes = undamped_modes(r)
    fractions = [strain_energy_split(r, modes.shapes[:, i]) for i in range(1, 14)]
    for f in fractions:
        assert set(f) == set(ENERGY_GROUPS)
        assert sum(f.values()) == pytest.approx(1.0, abs=1e-9)
    # mode 0 is rigid: no strain energy to split
    assert np.isnan(strain_energy_split(r, modes.shapes[:, 0])["mesh"])
    assert max(f["mesh"] for f in fractions) > 0.5


def lti_state(r, freq, amplitude, t=0.0):
    resp = te_response(r, np.array([freq]), amplitude)
    x_hat = resp.displacement[0]
    w = 2 * np.pi * freq
    return (np.real(x_hat * np.exp(1j * w * t)), np.real(1j * w * x_hat * np.exp(1j * w * t)),
            resp.dmf[0])


@pytest.mark.parametrize("mesh_hz", [250.0, 700.0, 1500.0])
def test_lti_response_equals_time_integration_steady_state(mesh_hz):
    """Linear, no backlash: the time response started on the LTI orbit stays on it (1 %)."""
    r = table_6_1_rotor(speed_rpm=mesh_hz / N_P * 60)
    amp = 1e-6
    exc = MeshExcitation(N_P, r.k_mesh, np.zeros(0), np.array([amp]))
    law = MeshLaw(linear=True)
    x_dyn, v_dyn, dmf_lti = lti_state(r, mesh_hz, amp)
    x_static = static_equilibrium(r, law, r.static_load)
    steps = 200
    tr = integrate(r, exc, law, mesh_cycles=30, steps_per_cycle=steps,
                   x0=x_static + x_dyn, v0=v_dyn)
    tail = tr.dmf[-10 * steps - 1:-1]
    t = tr.time[-10 * steps - 1:-1]
    w = 2 * np.pi * mesh_hz
    # first-harmonic amplitude by projection over ten whole cycles
    amp_num = 2 * np.mean((tail - tail.mean()) * np.exp(-1j * w * t))
    assert abs(amp_num) == pytest.approx(abs(dmf_lti), rel=0.01)
    assert abs(np.angle(amp_num / dmf_lti)) < 0.02
    assert tail.mean() == pytest.approx(350.0 / r.h[PINION[4]], rel=1e-3)


def test_energy_conserved_in_undamped_free_response():
    """Trapezoidal rule on the undamped gyroscopic system: energy constant to round-off."""
    r = table_6_1_rotor(support_zeta=0.0, mesh_zeta=0.0)
    exc = MeshExcitation(N_P, r.k_mesh, np.zeros(0), np.zeros(0))
    rng = np.random.default_rng(0)
    v0 = rng.normal(size=14) * 1e-3
    tr = integrate(r, exc, MeshLaw(linear=True), mesh_cycles=20, steps_per_cycle=64,
                   x0=np.zeros(14), v0=v0, load=False)
    energy = 0.5 * np.einsum("ti,ij,tj->t", tr.velocity, r.M, tr.velocity) \
        + 0.5 * np.einsum("ti,ij,tj->t", tr.displacement, r.K, tr.displacement)
    assert np.ptp(energy) / energy[0] < 1e-10


def test_energy_nearly_conserved_through_backlash_impacts():
    r = table_6_1_rotor(support_zeta=0.0, mesh_zeta=0.0)
    exc = MeshExcitation(N_P, r.k_mesh, np.zeros(0), np.zeros(0))
    law = MeshLaw(backlash=1e-7)
    v0 = np.zeros(14)
    v0[PINION] = mesh_vectors()[0] * 5e-3   # push the pinion along the mesh: it rattles
    tr = integrate(r, exc, law, mesh_cycles=10, steps_per_cycle=2000, x0=np.zeros(14), v0=v0,
                   load=False)
    gap = tr.dte
    assert (np.abs(gap) < 1e-7).any() and (np.abs(gap) > 1e-7).any()   # contact and separation
    pen = np.where(gap > 1e-7, gap - 1e-7, np.where(gap < -1e-7, gap + 1e-7, 0.0))
    energy = (0.5 * np.einsum("ti,ij,tj->t", tr.velocity, r.M, tr.velocity)
              + 0.5 * np.einsum("ti,ij,tj->t", tr.displacement, r.K_structure, tr.displacement)
              + 0.5 * r.k_mesh * pen ** 2)
    assert np.ptp(energy) / energy[0] < 2e-3


def test_backlash_force_continuous_at_the_contact_boundary():
    law = MeshLaw(backlash=50e-6, damping_ramp=1e-8)
    k, c = 2e8, 3e3
    for side in (1.0, -1.0):
        for u_dot in (-0.05, 0.0, 0.05):
            inside = law.force(side * (50e-6 - 1e-13), u_dot, k, c)[0]
            outside = law.force(side * (50e-6 + 1e-13), u_dot, k, c)[0]
            # Lipschitz across the boundary (eq 3.5 unregularised would jump by c |u'| = 150 N)
            assert abs(outside - inside) <= (k + c * abs(u_dot) / 1e-8) * 1e-13 * 1.001
    # beyond the ramp it is eq 3.5 exactly
    u, u_dot = 50e-6 + 1e-6, 0.02
    assert law.force(u, u_dot, k, c)[0] == pytest.approx(k * 1e-6 + c * u_dot, rel=1e-12)
    assert law.force(-u, u_dot, k, c)[0] == pytest.approx(-k * 1e-6 + c * u_dot, rel=1e-12)
    assert law.force(10e-6, u_dot, k, c)[0] == 0.0


@pytest.mark.parametrize("kwargs,match", [
    (dict(driver_inertia=-1.0), "driver_inertia"),
    (dict(k_mesh=0.0), "k_mesh"),
])
def test_bad_rotor_input_rejected(kwargs, match):
    hp, hg = mesh_vectors()
    pinion = Body(24.71, 0.0585, 0.496, diagonal_support(8.8e9, 1.0e9, 3.1e7), 1.2e4)
    args = dict(pinion=pinion, gear=pinion, driver_inertia=2.6, load_inertia=5.2, h_pinion=hp,
                h_gear=hg, k_mesh=2e8, mesh_damping_ratio=0.1, support_damping_ratio=0.02,
                spin_speed=300.0, driver_torque=350.0)
    with pytest.raises(ValueError, match=match):
        build_rotor(**{**args, **kwargs})


def test_negative_support_stiffness_rejected():
    with pytest.raises(ValueError, match="positive definite"):
        Body(24.71, 0.0585, 0.496, diagonal_support(-8.8e9, 1.0e9, 3.1e7), 1.2e4)


def test_gyroscopic_modes_pair_with_undamped_modes_at_rest():
    """At zero speed the state-space modes are the undamped modes, one each, rigid one included."""
    r = table_6_1_rotor()
    gyro = gyroscopic_modes(r, speed=0.0).frequencies_hz
    undamped = undamped_modes(r).frequencies_hz
    assert len(gyro) == 14
    # The rigid mode's frequency is round-off: an eigenvalue known to eps * omega_max^2 gives a
    # frequency known to sqrt(eps) * f_max (4.5e-5 Hz here), whichever LAPACK computes it.
    floor = 10.0 * np.sqrt(np.finfo(float).eps) * undamped[-1]
    assert gyro[0] < floor and undamped[0] < floor
    np.testing.assert_allclose(gyro[1:], undamped[1:], rtol=1e-7)


@pytest.mark.slow
def test_support_stiffness_variation_puts_roller_pass_lines_and_mesh_sidebands_in_the_spectrum():
    """A support stiffness varying at f_rp under the static load forces the rotor at f_rp, and
    its product with the mesh response at f_m gives the sidebands f_m +- f_rp (parametric
    excitation); the mean support alone has none of them (100x its transient leakage there).
    Lines read on whole periods of both; the f_m line itself stays (to 5 %)."""
    from axlewhine.dynamics.lumped import PINION_SUPPORT
    from axlewhine.dynamics.roller_pass import support_variation
    from axlewhine.dynamics.spectra import amplitude_spectrum

    r = table_6_1_rotor(speed_rpm=600.0)
    mesh_hz = N_P * 600.0 / 60.0                     # 100 Hz
    exc = MeshExcitation(N_P, r.k_mesh, np.zeros(0), np.array([1e-6 + 0j]))
    steps, cycles = 32, 200
    f_rp = 0.3 * mesh_hz                             # 30 Hz: 3 periods every 10 mesh cycles
    # one bearing per body as the only varying one: +-10 % of the pinion support, sinusoidal
    k_p = np.asarray(r.K_structure)[np.ix_(PINION_SUPPORT, PINION_SUPPORT)]
    modes = np.stack([np.eye(5)] * 4)
    phase = np.arange(32) / 32
    passes = np.zeros((4, 32, 5, 5))
    passes[0] = k_p[None] * (1.0 + 0.1 * np.cos(2 * np.pi * phase))[:, None, None]
    variation = support_variation(modes, passes, np.array([f_rp, 1.0, 1.0, 1.0]), r.M.shape[0])
    # at t = 0 the variation is +10 % of the pinion block (the pitch mean of cos is 0)
    assert variation(0.0)[np.ix_(PINION_SUPPORT, PINION_SUPPORT)] == pytest.approx(
        0.1 * k_p, abs=1e-9 * np.abs(k_p).max())
    law = MeshLaw(linear=True)
    spectra = {}
    for name, var in (("mean", None), ("time_varying", variation)):
        tr = integrate(r, exc, law, cycles, steps, support_variation=var)
        keep = slice(100 * steps, 200 * steps)       # 100 mesh cycles = 30 roller passes
        f, amp = amplitude_spectrum(tr.pinion_support[keep, 0], tr.time[1] - tr.time[0])
        spectra[name] = (f, amp)
    f, mean = spectra["mean"]
    _, varied = spectra["time_varying"]
    line = lambda hz: int(np.argmin(np.abs(f - hz)))  # noqa: E731
    floor = np.median(varied)
    for hz in (f_rp, mesh_hz - f_rp, mesh_hz + f_rp):
        assert abs(f[line(hz)] - hz) < 1e-6 * hz
        assert varied[line(hz)] > 100 * max(mean[line(hz)], floor)
    assert varied[line(mesh_hz)] == pytest.approx(mean[line(mesh_hz)], rel=0.05)
