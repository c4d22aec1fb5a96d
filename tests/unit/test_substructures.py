"""Generic substructure attachment: the propeller shaft and the housing in either order, and the
coupled rotor against the values of the former two coupling paths."""

import copy

import numpy as np
import pytest
from test_flexible_housing import CONFIG, case, housing_cb, shaft_bearing  # noqa: F401 (fixture)

from axlewhine.case import rotor as case_rotor
from axlewhine.case.case import substructure_roles
from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.dynamics.forced import te_response
from axlewhine.dynamics.lumped import N_DOF, GearedRotor
from axlewhine.dynamics.modal import rotor_whirl_modes, undamped_modes
from axlewhine.dynamics.substructures import Link, Substructure, attach
from axlewhine.shafts.propeller import assemble_propeller_shaft, reduce_shaft


def matrices_rotor(M, K, C=None, G=None) -> GearedRotor:
    """A GearedRotor of plain matrices: no mesh spring (h = 0), at rest."""
    n = M.shape[0]
    zero = np.zeros((n, n))
    return GearedRotor(M=M, K_structure=K, C_structure=zero if C is None else C,
                       G=zero if G is None else G, h=np.zeros(n), k_mesh=0.0, c_mesh=0.0,
                       spin_speed=0.0, gear_spin_ratio=1.0, driver_torque=0.0)


@pytest.fixture(scope="module")
def shaft_cb():
    """The shaft stage's arrays for the config shaft (0.05 m elements, modes to 2 kHz)."""
    ps = CONFIG["propeller_shaft"]
    model = assemble_propeller_shaft(tube_sections(ps["sections"]), max_element_length=0.05,
                           far_end_stiffness=ps["coupling_stiffness"])
    cb = reduce_shaft(model, 2000.0)
    return dict(M=cb.M, K=cb.K, G=cb.G, T=cb.T, boundary_dofs=cb.boundary_dofs,
                boundary_labels=np.array([model.labels[i] for i in cb.boundary_dofs]),
                n_boundary=np.array(cb.n_boundary), modal_frequencies_hz=cb.modal_frequencies_hz)


def coupled_case(shaft: bool, housing: bool) -> dict:
    params = copy.deepcopy(case("flexible" if housing else "rigid"))
    params["propeller_shaft"]["coupled"] = shaft
    return params


def both_orders(shaft_bearing, shaft_cb):
    """[14 | shaft | housing] as the case layer builds it, and [14 | housing | shaft]."""
    table = case_rotor.case_mesh_table(CONFIG)
    params = coupled_case(True, True)
    first, _ = case_rotor.rotor(params, table, {"shaft_bearing": shaft_bearing, "shaft_cb": shaft_cb,
                                            "housing_cb": housing_cb(1.0)})
    on_housing, _ = case_rotor.rotor(coupled_case(False, True), table,
                                 {"shaft_bearing": shaft_bearing, "housing_cb": housing_cb(1.0)})
    return first, case_rotor.with_propeller_shaft(params, on_housing, shaft_cb)


def test_shaft_and_housing_attach_in_either_order(shaft_bearing, shaft_cb):
    """The same system up to the permutation of the appended blocks: matrices, eigenvalues, the
    forced response at the 14 lumped DOFs and the bearing forces."""
    a, b = both_orders(shaft_bearing, shaft_cb)
    n_s, n_h = shaft_cb["M"].shape[0], housing_cb(1.0)["M"].shape[0]
    perm = np.r_[np.arange(N_DOF), N_DOF + n_h + np.arange(n_s), N_DOF + np.arange(n_h)]
    assert b.labels == tuple(a.labels[i] for i in np.argsort(perm))
    for name in ("M", "K", "C", "G"):
        x, y = getattr(a, name), getattr(b, name)[np.ix_(perm, perm)]
        assert np.abs(x - y).max() <= 1e-12 * np.abs(x).max(), name
    np.testing.assert_array_equal(b.h[perm], a.h)
    for la, lb in zip(a.support_links, b.support_links):
        assert la.body == lb.body
        np.testing.assert_array_equal(lb.ports[:, perm], la.ports)
    fa, fb = rotor_whirl_modes(a).frequencies_hz, rotor_whirl_modes(b).frequencies_hz
    np.testing.assert_allclose(fb, fa, rtol=1e-10)
    freqs = np.linspace(20.0, 2000.0, 40)
    ra, rb = te_response(a, freqs, 1e-6), te_response(b, freqs, 1e-6)
    for q in ("dmf", "pinion_support", "gear_support"):
        x, y = getattr(ra, q), getattr(rb, q)
        assert np.abs(x - y).max() <= 1e-10 * np.abs(x).max(), q
    x, y = ra.displacement[:, :N_DOF], rb.displacement[:, :N_DOF]
    assert np.abs(x - y).max() <= 1e-10 * np.abs(x).max()


#: Recorded from the former coupling paths (dynamics.shaft_coupling.couple_propeller_shaft and
#: housing.coupling.couple_gear_housing via case.rotor at commit 69e5671), on the fixtures above:
#: undamped frequencies 1-8 [Hz], and te_response (1 um TE) at 20, 1010, 2000 Hz: the gear
#: support force Fx [N] and the pinion x_p [m]. The generic attach reproduced their M, K, C, G
#: bit for bit (K of the housing to 1e-17 relative: symmetrised per link).
REFERENCE = {
    (True, False): ([16.79573517619909, 50.59745444850456, 116.32997453976374, 116.47925925977688,
                     151.34865874129557, 156.4988324542894, 302.1029771164784, 428.25247792930503],
                    [-5.658815873960056 - 0.38893302168861293j, -37.82950657530554 + 51.852277625824584j,
                     5.5727162027983255 + 16.40570543685839j],
                    [1.2598019705103351e-08 + 6.078078477945803e-10j,
                     5.649867007654606e-07 - 4.0095325377276086e-07j,
                     -2.581104359554694e-08 - 5.3064428762751775e-08j]),
    (False, True): ([16.732952244681886, 50.46697777640175, 140.4183561799646, 146.7930250264751,
                     264.4015511090637, 299.9591173497766, 367.34998164593605, 394.46081719005434],
                    [-5.536924155295531 - 0.371860785045452j, 5.7078320371261855 + 67.08802443485038j,
                     2.149510035633959 + 2.9432941841377125j],
                    [1.9282655698078617e-08 + 9.87472920317773e-10j,
                     -4.685452488010069e-08 - 4.6759786231078836e-07j,
                     -2.3431810080753454e-08 - 4.4957648153946304e-08j]),
    (True, True): ([16.73288007378696, 50.46511891766281, 115.78814582280934, 115.85674128127143,
                    144.43855784849652, 150.9193445655635, 264.2353669046245, 299.9591164587939],
                   [-5.536712583767166 - 0.3718344539628971j, 8.554531622966334 + 60.52896212524669j,
                    2.1581417674826886 + 2.940789606305446j],
                   [1.9286928029409284e-08 + 9.867569284142505e-10j,
                    -5.288747025442833e-08 - 3.970628055914797e-07j,
                    -2.3362683834699797e-08 - 4.4945998920608086e-08j]),
}


@pytest.mark.parametrize("shaft, housing", list(REFERENCE))
def test_coupled_rotor_reproduces_the_former_coupling(shaft_bearing, shaft_cb, shaft, housing):
    params = coupled_case(shaft, housing)
    given = {"shaft_bearing": shaft_bearing, "shaft_cb": shaft_cb, "housing_cb": housing_cb(1.0)}
    model, _ = case_rotor.rotor(params, case_rotor.case_mesh_table(CONFIG),
                            {r: given[r] for r in substructure_roles(params)})
    freqs, gear_fx, x_p = REFERENCE[shaft, housing]
    np.testing.assert_allclose(undamped_modes(model).frequencies_hz[1:9], freqs, rtol=1e-9)
    lti = te_response(model, np.array([20.0, 1010.0, 2000.0]), 1e-6)
    np.testing.assert_allclose(lti.gear_support[:, 0], gear_fx, rtol=1e-9)
    np.testing.assert_allclose(lti.displacement[:, 1], x_p, rtol=1e-9)
    assert len(model.support_links) == 2 * housing
    assert model.h.size == model.M.shape[0] and not model.h[N_DOF:].any()


def test_attach_pads_maps_and_records_supports():
    """A link's model map may cover only the model's first coordinates; support links are
    recorded with their ports over the whole model and padded when more is attached."""
    rng = np.random.default_rng(0)
    base = matrices_rotor(np.eye(N_DOF), np.eye(N_DOF))
    k = np.eye(2)
    sub = Substructure(np.eye(3), np.eye(3), np.zeros((3, 3)), np.zeros((3, 3)),
                       (Link(k, rng.normal(size=(2, 5)), rng.normal(size=(2, 3)), 0.1 * k,
                             support="pinion"),), ("a", "b", "c"), whirl_pairs=((0, 1),))
    one = attach(base, sub)
    two = attach(one, sub)
    assert two.M.shape == (N_DOF + 6, N_DOF + 6) and two.labels[-3:] == ("a", "b", "c")
    assert two.whirl_pairs == (one.whirl_pairs[0], (N_DOF, N_DOF + 1), (N_DOF + 3, N_DOF + 4))
    assert [s.ports.shape for s in two.support_links] == [(2, N_DOF + 6)] * 2
    np.testing.assert_array_equal(two.support_links[0].ports[:, :N_DOF + 3],
                                  one.support_links[0].ports)
    P = two.support_links[1].ports
    n = N_DOF + 3
    added = two.K - np.pad(one.K, ((0, 3), (0, 3))) - np.pad(np.eye(3), ((n, 0), (n, 0)))
    np.testing.assert_allclose(added, P.T @ k @ P, atol=1e-15)
    np.testing.assert_allclose(two.C - np.pad(one.C, ((0, 3), (0, 3))), 0.1 * P.T @ k @ P,
                               atol=1e-15)
    with pytest.raises(ValueError, match="model_map"):
        attach(base, Substructure(np.eye(3), np.eye(3), np.zeros((3, 3)), np.zeros((3, 3)),
                                  (Link(k, np.ones((2, N_DOF + 1)), np.ones((2, 3))),), ("a", "b", "c")))
