"""Geared rotor on a flexible housing (eq 7.14): stiff-housing limit and its rate, symmetry and
reciprocity of the coupled matrices, strain-energy split with the housing group."""

import copy
import importlib.util
from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine import io
from axlewhine.bearings.axle_layout import GEAR_CARRIER, PINION_SHAFT
from axlewhine.bearings.bearing_forces import BODIES, body_bearing_forces, lti_bearing_forces
from axlewhine.case import rotor as case_rotor
from axlewhine.dynamics.forced import dynamic_stiffness, te_response
from axlewhine.dynamics.modal import ENERGY_GROUPS, strain_energy_split, undamped_modes

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
# The fixtures keep the chosen layout these tests' tolerances and test_substructures' recorded
# values were set on (before the layout was identified from Table 6.1): they test the coupling,
# not the baseline.
CONFIG["layout"].update(pinion_body_centre_y=0.175, pinion_bearing_y=[0.235, 0.335],
                        gear_body_centre_x=0.03, gear_bearing_x=[-0.095, 0.125])
CONFIG["shaft_bearing"].update(pinion_shaft=[list(r) for r in PINION_SHAFT],
                               gear_carrier=[list(r) for r in GEAR_CARRIER])
CONFIG["bearings"]["axial_clearance_mm"] = 0.0
CONFIG["propeller_shaft"]["coupling_lever"] = 0.245
N_H = 24 + 8   # housing: 4 bearing-sleeve centres x 6 DOF, 8 fixed-interface modes


def load_script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def case(housing: str) -> dict:
    params = copy.deepcopy(CONFIG)
    params["system"]["support_model"] = "shaft_bearing"
    params["system"]["housing"] = housing
    return params


@pytest.fixture(scope="module")
def shaft_bearing(tmp_path_factory):
    """The shaft-bearing stage of the baseline on its pitch-cone mesh point."""
    tmp = tmp_path_factory.mktemp("sb")
    mesh, _ = case_rotor.pitch_cone(CONFIG)
    io.write_json(tmp / "mesh.json", {"mesh_point_fixed_m": mesh.point,
                                      "line_of_action_fixed": mesh.line_of_action})
    load_script("shaft_bearing").main(case("rigid"), str(tmp / "mesh.json"), str(tmp / "sb.npz"),
                                      str(tmp / "sb.json"))
    return io.read_npz(tmp / "sb.npz")


def housing_cb(scale: float, sleeve_shift: float = 0.004) -> dict:
    """A Craig-Bampton-shaped housing: SPD boundary block of bearing-housing stiffness
    ~1e9 N/m x ``scale``, mass-normalised modes of 300-2500 Hz x sqrt(scale), boundary-modal
    mass coupling; sleeve centres a few mm off the bearing load centres (exercises the offsets)."""
    rng = np.random.default_rng(7)
    x = rng.standard_normal((N_H, N_H))
    m = 0.02 * (x @ x.T) / N_H
    m[:24, :24] += np.diag(np.tile([5.0, 5.0, 5.0, 0.01, 0.01, 0.01], 4))
    m[24:, 24:] = np.eye(8)
    lengths = np.tile([1.0, 1.0, 1.0, 0.05, 0.05, 0.05], 4)   # rotation DOFs on a 5 cm lever
    y = rng.standard_normal((24, 24))
    k_b = 1e9 * (y @ y.T / 24 + np.eye(24)) * np.outer(lengths, lengths)
    k = np.zeros((N_H, N_H))
    k[:24, :24] = k_b
    k[24:, 24:] = np.diag((2 * np.pi * np.linspace(300.0, 2500.0, 8)) ** 2)
    layout = CONFIG["layout"]
    centres = np.array([[0.0, layout["pinion_bearing_y"][0], 0.0],
                        [0.0, layout["pinion_bearing_y"][1], 0.0],
                        [layout["gear_bearing_x"][0], 0.0, CONFIG["gear_sets"]["A"]["offset"]],
                        [layout["gear_bearing_x"][1], 0.0, CONFIG["gear_sets"]["A"]["offset"]]])
    return {"M": m, "K": scale * k, "n_boundary": np.array(24),
            "sleeve_centres": centres + sleeve_shift * rng.standard_normal((4, 3))}


def rotors(shaft_bearing, scale, **kw):
    table = case_rotor.case_mesh_table(CONFIG)
    rigid, _ = case_rotor.rotor(case("rigid"), table, {"shaft_bearing": shaft_bearing})
    flexible, _ = case_rotor.rotor(case("flexible"), table, {"shaft_bearing": shaft_bearing,
                                                         "housing_cb": housing_cb(scale, **kw)})
    return rigid, flexible


def test_stiff_housing_converges_to_the_rigid_one_at_rate_one(shaft_bearing):
    """K_h x s: the coupled modes and LTI response tend to the rigid-housing ones with error
    ~ 1/s (the housing deflection under the bearing forces); at s = 1e6 the frequencies within
    1e-6 and DTE, DMF and support forces within 3e-5 (gear support force, 15/s)."""
    freqs = np.linspace(20.0, 2000.0, 60)
    scales, err_f, err_x = np.array([1e2, 1e3, 1e4, 1e6]), [], []
    for s in scales:
        rigid, flexible = rotors(shaft_bearing, s)
        f_r, f_c = undamped_modes(rigid).frequencies_hz, undamped_modes(flexible).frequencies_hz
        err_f.append(np.abs(f_c[1:14] / f_r[1:14] - 1).max())   # mode 0: free drivetrain rotation
        lti_r, lti_c = te_response(rigid, freqs, 1e-6), te_response(flexible, freqs, 1e-6)
        err_x.append(max(np.abs(getattr(lti_c, q) - getattr(lti_r, q)).max()
                         / np.abs(getattr(lti_r, q)).max()
                         for q in ("dte", "dmf", "pinion_support", "gear_support")))
    for err, tol in ((err_f, 1e-6), (err_x, 3e-5)):
        slope = np.polyfit(np.log(scales[:3]), np.log(err[:3]), 1)[0]
        assert slope == pytest.approx(-1.0, abs=0.1)
        assert err[-1] < tol
    assert err_f[0] > 1e-4   # the softest housing does move the modes


def test_coupled_matrices_symmetric_and_receptance_reciprocal(shaft_bearing):
    _, rotor = rotors(shaft_bearing, 1.0)
    for name in ("M", "K", "C"):
        a = getattr(rotor, name)
        assert np.abs(a - a.T).max() <= 1e-12 * np.abs(a).max(), name
    assert np.abs(rotor.G + rotor.G.T).max() == 0.0
    assert np.abs(rotor.G).max() > 0.0
    omega, spin = np.array([2 * np.pi * 700.0]), np.array([rotor.spin_speed])
    h = np.linalg.inv(dynamic_stiffness(rotor, omega, 0 * spin)[0])
    assert np.abs(h - h.T).max() <= 1e-9 * np.abs(h).max()          # Maxwell-Betti
    h_plus = np.linalg.inv(dynamic_stiffness(rotor, omega, spin)[0])
    h_minus = np.linalg.inv(dynamic_stiffness(rotor, omega, -spin)[0])
    assert np.abs(h_plus - h_minus.T).max() <= 1e-9 * np.abs(h_plus).max()   # gyroscopic
    assert np.abs(h_plus - h_plus.T).max() > 1e-6 * np.abs(h_plus).max()
    assert [link.ports.shape for link in rotor.support_links] == [(15, 14 + N_H)] * 2


def test_strain_energy_split_sums_to_one_with_a_housing_group(shaft_bearing):
    rigid, flexible = rotors(shaft_bearing, 1.0)
    modes = undamped_modes(flexible)
    nh = N_H
    k_h = housing_cb(1.0)["K"]
    fractions, lowest = [], []
    for i in range(1, 30):
        phi = modes.shapes[:, i]
        split = strain_energy_split(flexible, phi)
        assert set(split) == set(ENERGY_GROUPS)
        assert sum(split.values()) == pytest.approx(1.0, abs=1e-9)
        q = phi[-nh:]
        coupling = 0.0   # shaft and bearings strained by the seats moving against each other
        for link in flexible.support_links:
            v, k = link.ports @ phi, link.stiffness
            s_oo = k[5:, 5:] - k[5:, :5] @ np.linalg.solve(k[:5, :5], k[:5, 5:])
            coupling += 0.5 * v[5:] @ s_oo @ v[5:]
            assert 0.5 * v[5:] @ s_oo @ v[5:] >= -1e-12 * abs(0.5 * phi @ flexible.K @ phi)
        expected = (0.5 * q @ k_h @ q + coupling) / (0.5 * phi @ flexible.K @ phi)
        assert split["substructure"] == pytest.approx(expected, rel=1e-6, abs=1e-9)
        fractions.append(split["substructure"])
        lowest.append(min(split.values()))
    assert max(fractions) > 0.5            # housing modes are in the band
    assert min(lowest) > -0.05   # rows of the whole two-port: -0.07 here, -0.45 on ch7
    # a stiff housing stores almost nothing and leaves the rigid-housing split
    rigid, stiff = rotors(shaft_bearing, 1e6)
    for i in range(1, 14):
        a = strain_energy_split(rigid, undamped_modes(rigid).shapes[:, i])
        b = strain_energy_split(stiff, undamped_modes(stiff).shapes[:, i])
        assert b["substructure"] < 1e-5
        for g in ENERGY_GROUPS[:-1]:
            assert b[g] == pytest.approx(a[g], abs=1e-4)


def test_flexible_housing_needs_the_shaft_bearing_supports(shaft_bearing):
    params = case("flexible")
    params["system"]["support_model"] = "table"
    with pytest.raises(ValueError, match="support_model"):
        case_rotor.rotor(params, case_rotor.case_mesh_table(CONFIG), {"housing_cb": housing_cb(1.0)})
    with pytest.raises(ValueError, match="housing_cb"):
        case_rotor.rotor(case("flexible"), case_rotor.case_mesh_table(CONFIG), {"shaft_bearing": shaft_bearing})


def lti_arrays(rotor, freqs):
    r = te_response(rotor, freqs, 1e-6)
    out = {"pinion_support": r.pinion_support[None], "gear_support": r.gear_support[None]}
    if r.pinion_ports is not None:
        out.update(pinion_ports=r.pinion_ports[None], gear_ports=r.gear_ports[None])
    return out


def test_bearing_forces_on_a_stiff_housing_tend_to_the_grounded_ones(shaft_bearing):
    """The bearing forces (rule bearing_forces): K_b (inner - outer) on the flexible housing;
    K_h x 1e6 gives the rigid-housing distribution within 3e-5, a real housing changes it."""
    freqs = np.linspace(20.0, 2000.0, 40)

    def forces(rotor):
        return lti_bearing_forces(lti_arrays(rotor, freqs), shaft_bearing)

    rigid, stiff = rotors(shaft_bearing, 1e6)
    f_r, f_s = forces(rigid), forces(stiff)
    assert f_s.shape == f_r.shape == (1, freqs.size, 4, 6)
    assert np.abs(f_s - f_r).max() <= 3e-5 * np.abs(f_r).max()
    _, soft = rotors(shaft_bearing, 1.0)
    assert np.abs(forces(soft) - f_r).max() > 0.1 * np.abs(f_r).max()


@pytest.mark.parametrize("scale", [1.0, 1e6])
def test_gyroscopic_modes_one_per_coordinate(shaft_bearing, scale):
    """The state-space modes count one per coordinate (the free drivetrain rotation once,
    however round-off splits its double zero) and at zero speed equal the undamped modes."""
    from axlewhine.dynamics.modal import gyroscopic_modes
    _, rotor = rotors(shaft_bearing, scale)
    f0 = undamped_modes(rotor).frequencies_hz
    g0 = gyroscopic_modes(rotor, speed=0.0).frequencies_hz
    assert g0.size == f0.size == rotor.M.shape[0]
    np.testing.assert_allclose(g0[1:], f0[1:], rtol=1e-6)   # stiff housing: condition ~1e10
    assert g0[0] < 1e-3 * f0[1]
    assert gyroscopic_modes(rotor).frequencies_hz.size == f0.size


def test_time_integration_on_the_flexible_housing_matches_lti(shaft_bearing):
    """Linear mesh, no backlash: started on the LTI orbit, the time response of the coupled
    model keeps its DMF and two-port support forces (first harmonic, 1 %)."""
    from axlewhine.dynamics.nonlinear import MeshLaw, integrate, static_equilibrium
    from axlewhine.gears.excitation import MeshExcitation
    _, rotor = rotors(shaft_bearing, 1.0)
    teeth = CONFIG["gear_sets"]["A"]["pinion"]["teeth"]
    f_mesh, amp = teeth * rotor.spin_speed / (2 * np.pi), 1e-6
    lti = te_response(rotor, np.array([f_mesh]), amp)
    w = 2 * np.pi * f_mesh
    law = MeshLaw(linear=True)
    x0 = static_equilibrium(rotor, law, rotor.static_load) + np.real(lti.displacement[0])
    steps = 200
    tr = integrate(rotor, MeshExcitation(teeth, rotor.k_mesh, np.zeros(0), np.array([amp])), law,
                   mesh_cycles=30, steps_per_cycle=steps, x0=x0,
                   v0=np.real(1j * w * lti.displacement[0]))
    tail = slice(-10 * steps - 1, -1)
    phase = np.exp(-1j * w * tr.time[tail])
    for series, expected in ((tr.dmf, lti.dmf[0]), (tr.pinion_support[:, 0], lti.pinion_support[0, 0]),
                             (tr.gear_support[:, 2], lti.gear_support[0, 2])):
        x = series[tail]
        first = 2 * np.mean((x - x.mean()) * phase)
        assert abs(first) == pytest.approx(abs(expected), rel=0.01)
        assert abs(np.angle(first / expected)) < 0.02
    # the bearing forces of the run from its two-port motion (as nonlinear_bearing_forces forms
    # them) carry the LTI two-port bearing forces (1 % of the largest), not the rigid-housing
    # spread (here, on a stiff ~1e9 N/m housing, 0.25 % of the largest, 7 % of bearing 2's)
    for body, k in BODIES:
        history = body_bearing_forces(shaft_bearing, body, k, getattr(tr, f"{body}_support"),
                                      getattr(tr, f"{body}_ports"))[tail, :, :3]
        first = 2 * np.mean((history - history.mean(axis=0)) * phase[:, None, None], axis=0)
        expected = body_bearing_forces(shaft_bearing, body, k, getattr(lti, f"{body}_support")[:1],
                                       getattr(lti, f"{body}_ports")[:1])[0, :, :3]
        assert np.abs(first - expected).max() < 0.01 * np.abs(expected).max()


def test_rigid_motion_of_bodies_and_housing_strains_no_bearing(shaft_bearing):
    """Bodies and bearing-sleeve centres moving as one rigid body (fixed-frame translation t,
    rotation theta): every two-port is unstrained, which checks the sleeve-to-bearing offsets
    and the fixed-to-body-frame rotations of the outer-ring maps."""
    from axlewhine.frames import GEAR_AXES, gear_origin, pinion_origin, rigid_point_map
    _, rotor = rotors(shaft_bearing, 1.0)
    cb = housing_cb(1.0)
    lay = CONFIG["layout"]
    origins = {"pinion": (pinion_origin(lay["pinion_body_centre_y"]), np.eye(3), 1),
               "gear": (gear_origin(lay["gear_body_centre_x"], CONFIG["gear_sets"]["A"]["offset"]),
                        GEAR_AXES, 7)}
    rng = np.random.default_rng(2)
    for _ in range(3):
        rigid = np.r_[rng.normal(size=3) * 1e-6, rng.normal(size=3) * 1e-5]   # (t, theta) at 0
        x = np.zeros(rotor.M.shape[0])
        for origin, axes, first in origins.values():
            u = rigid_point_map(origin) @ rigid                  # (u, theta) at the body centre
            x[first:first + 6] = np.r_[axes @ u[:3], axes @ u[3:]]
        for j, centre in enumerate(cb["sleeve_centres"]):
            x[14 + 6 * j:20 + 6 * j] = rigid_point_map(centre) @ rigid
        for link in rotor.support_links:
            v = link.ports @ x
            force = link.stiffness @ v
            assert np.abs(force).max() <= 1e-9 * np.abs(link.stiffness).max() * np.abs(v).max()
        # the same motion with the housing held strains the bearings
        x[14:] = 0.0
        assert np.abs(rotor.support_links[0].stiffness @ (rotor.support_links[0].ports @ x)).max() > (
            1e-3 * np.abs(rotor.support_links[0].stiffness).max() * 1e-6)
