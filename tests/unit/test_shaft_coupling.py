"""Propeller shaft CB model, universal joint and gear-shaft coupled system (eq 6.26-6.42)."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from test_substructures import matrices_rotor

from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.dynamics.axle_substructures import PINION_LATERAL, propeller_shaft
from axlewhine.dynamics.forced import harmonic_response
from axlewhine.dynamics.lumped import LABELS
from axlewhine.dynamics.modal import rotor_whirl_modes as coupled_modes
from axlewhine.dynamics.substructures import attach
from axlewhine.shafts.propeller import assemble_propeller_shaft, reduce_shaft
from axlewhine.shafts.ujoint import ujoint_kinematics, ujoint_stiffness
from axlewhine.shafts.whirl import whirl_modes

CONFIG = Path(__file__).resolve().parents[2] / "config" / "config.yaml"
SPIN = 3000 * np.pi / 30  # rad/s


@pytest.fixture(scope="module")
def shaft_cfg():
    return yaml.safe_load(CONFIG.read_text())["propeller_shaft"]


@pytest.fixture(scope="module")
def shaft(shaft_cfg):
    return assemble_propeller_shaft(tube_sections(shaft_cfg["sections"]), max_element_length=0.05,
                          far_end_stiffness=shaft_cfg["coupling_stiffness"])


@pytest.fixture(scope="module")
def shaft_cb(shaft, shaft_cfg):
    return reduce_shaft(shaft, shaft_cfg["cutoff_hz"])


def lumped_test_system(seed=0):
    """A random 14-DOF system with the lumped model's DOF meaning (SPD M, K; skew G)."""
    rng = np.random.default_rng(seed)
    m = np.array([0.06, 20, 20, 20, 0.5, 0.06, 0.5, 60, 60, 60, 2, 2, 2, 1.0])
    M = np.diag(m)
    A = rng.normal(size=(14, 14))
    K = 1e7 * (A @ A.T + 14 * np.eye(14)) * np.sqrt(np.outer(m, m))
    C = 1e-5 * K
    G = np.zeros((14, 14))
    for tx, tz, ip in ((4, 6, 0.06), (10, 12, 0.8)):  # pinion, gear (ratio folded into ip)
        G[tx, tz], G[tz, tx] = -ip, ip
    return M, K, C, G


def couple_propeller_shaft(M1, K1, C1, G1, shaft, k, lever, *, shaft_boundary_labels=None,
                           shaft_modal_damping_ratio=0.0):
    """The lumped matrices with the shaft attached (the former coupling function's arguments)."""
    return attach(matrices_rotor(M1, K1, C1, G1),
                  propeller_shaft(shaft, k, lever, boundary_labels=shaft_boundary_labels,
                                  modal_damping_ratio=shaft_modal_damping_ratio))


def test_ujoint_kinematics_and_moments():
    L, k = 0.245, 1e8
    Ku = ujoint_stiffness(k, L)
    np.testing.assert_allclose(Ku, Ku.T, atol=0)
    assert np.linalg.matrix_rank(Ku) == 2 and np.linalg.eigvalsh(Ku).min() > -1e-6 * k
    # a rigid rotation of pinion and shaft end together about the pinion centre: no force
    for th_x, th_z in ((1e-3, 0.0), (0.0, 1e-3)):
        # joint point r = L e_y moves by theta x r = L (th_x e_z - th_z e_x)
        q = np.array([-L * th_z, L * th_x, 0.0, 0.0, th_x, th_z])
        np.testing.assert_allclose(Ku @ q, 0.0, atol=1e-9 * k * L)
    # shaft end displaced by +1 mm in x: pinion pulled by +F_x, moment M_z = -L F_x = r x F
    f = -Ku @ np.array([1e-3, 0, 0, 0, 0, 0])
    assert f[2] == pytest.approx(k * 1e-3) and f[0] == pytest.approx(-k * 1e-3)
    assert f[5] == pytest.approx(-L * k * 1e-3) and f[4] == pytest.approx(0.0, abs=1e-9)
    # eq 6.26 z-equation: F_z = K (z_s - z_p - L th_x), and M_x = L F_z
    f = -Ku @ np.array([0, 0, 0, 0, 1e-3, 0])
    assert f[3] == pytest.approx(-k * L * 1e-3) and f[4] == pytest.approx(-k * L**2 * 1e-3)
    np.testing.assert_allclose(ujoint_kinematics(L)[:, 2:4], -np.eye(2))
    with pytest.raises(ValueError, match="coupling_stiffness"):
        ujoint_stiffness(-1.0, L)


def test_shaft_cb_reproduces_full_whirl_frequencies(shaft, shaft_cb, shaft_cfg):
    """Spinning shaft (3000 rpm, U-joint springs at both ends): CB vs full FE."""
    k = shaft_cfg["coupling_stiffness"]
    K_full = shaft.K.copy()
    K_full[0, 0] += k
    K_full[1, 1] += k
    K_red = shaft_cb.K.copy()
    K_red[0, 0] += k
    K_red[1, 1] += k
    nodes = np.arange(shaft.n_nodes)
    full = whirl_modes(shaft.M, K_full, shaft.G, SPIN, 4 * nodes, 4 * nodes + 1)
    red = whirl_modes(shaft_cb.M, K_red, shaft_cb.G, SPIN, [0, 2], [1, 3])
    assert shaft_cb.n_boundary == 4 and shaft_cb.modal_frequencies_hz.max() <= 4000.0
    band = full.frequencies_hz[full.frequencies_hz < shaft_cfg["cutoff_hz"] / 2]
    assert band.size >= 8
    np.testing.assert_allclose(red.frequencies_hz[:band.size], band, rtol=5e-3)
    np.testing.assert_array_equal(red.whirl[:band.size], full.whirl[:band.size])
    # gyroscopic matrix stays skew after the projection
    np.testing.assert_allclose(shaft_cb.G, -shaft_cb.G.T, atol=0)


def test_zero_coupling_reduces_to_uncoupled_systems(shaft, shaft_cb):
    M1, K1, C1, G1 = lumped_test_system()
    labels = [shaft.labels[i] for i in shaft_cb.boundary_dofs]
    ref = whirl_modes(M1, K1, G1, SPIN, [1, 7], [3, 9], C=C1)
    for k_coup, rtol in ((0.0, 1e-9), (1e-2, 1e-7)):
        sys_ = couple_propeller_shaft(M1, K1, C1, G1, shaft_cb, k_coup, 0.245,
                                      shaft_boundary_labels=labels)
        assert sys_.labels[:14] == LABELS and sys_.labels[14:16] == ("shaft_n0_x", "shaft_n0_z")
        got = coupled_modes(sys_, SPIN).frequencies_hz
        nearest = np.abs(got[None, :] - ref.frequencies_hz[:, None]).min(axis=1)
        assert np.all(nearest <= rtol * ref.frequencies_hz)
    # at the nominal joint stiffness the pinion modes move: the check above can fail
    nominal = couple_propeller_shaft(M1, K1, C1, G1, shaft_cb, 1e8, 0.245)
    got = coupled_modes(nominal, SPIN).frequencies_hz
    nearest = np.abs(got[None, :] - ref.frequencies_hz[:, None]).min(axis=1)
    assert nearest.max() > 1e-3 * ref.frequencies_hz.max()


def test_coupled_assembly_blocks(shaft_cb):
    M1, K1, C1, G1 = lumped_test_system(1)
    L, k = 0.245, 1e8
    sys_ = couple_propeller_shaft(M1, K1, C1, G1, shaft_cb, k, L, shaft_modal_damping_ratio=0.02)
    n = 14 + shaft_cb.M.shape[0]
    assert sys_.M.shape == (n, n) and len(sys_.labels) == n
    np.testing.assert_array_equal(sys_.M[:14, :14], M1)
    np.testing.assert_array_equal(sys_.G[14:, 14:], shaft_cb.G)
    np.testing.assert_array_equal(sys_.G[:14, 14:], 0.0)
    joint = np.r_[14, 15, PINION_LATERAL]
    np.testing.assert_allclose(sys_.K[np.ix_(joint, joint)]
                               - np.block([[shaft_cb.K[:2, :2], np.zeros((2, 4))],
                                           [np.zeros((4, 2)), K1[np.ix_(PINION_LATERAL,
                                                                        PINION_LATERAL)]]]),
                               ujoint_stiffness(k, L), rtol=1e-12, atol=1e-6)
    nb = shaft_cb.n_boundary
    w = 2 * np.pi * shaft_cb.modal_frequencies_hz
    np.testing.assert_allclose(np.diag(sys_.C[14 + nb:, 14 + nb:]), 0.04 * w, rtol=1e-12)
    with pytest.raises(ValueError, match="model"):
        couple_propeller_shaft(M1[:13, :13], K1, C1, G1, shaft_cb, k, L)


def test_harmonic_response_reciprocity_and_direct_solve(shaft_cb):
    """H(Omega)ᵀ = H(-Omega) for a gyroscopic system; batched solve equals a direct solve."""
    M1, K1, C1, G1 = lumped_test_system(2)
    sys_ = couple_propeller_shaft(M1, K1, C1, G1, shaft_cb, 1e8, 0.245,
                                  shaft_modal_damping_ratio=0.02)
    n = sys_.M.shape[0]
    i, j = 2, 15  # pinion y_p and the shaft joint z
    f_i, f_j = np.zeros(n), np.zeros(n)
    f_i[i], f_j[j] = 1.0, 1.0
    freqs = np.linspace(10.0, 2000.0, 7)
    X_i = harmonic_response(sys_, SPIN, freqs, f_i, chunk=3)
    X_j = harmonic_response(sys_, -SPIN, freqs, f_j)
    np.testing.assert_allclose(X_i[:, j], X_j[:, i], rtol=1e-9)
    w = 2 * np.pi * freqs[4]
    A = sys_.K - w**2 * sys_.M + 1j * w * (sys_.C + SPIN * sys_.G)
    np.testing.assert_allclose(X_i[4], np.linalg.solve(A, f_i), rtol=1e-10)
    # gyroscopic terms break plain symmetry at speed
    X_j_same = harmonic_response(sys_, SPIN, freqs, f_j)
    assert np.abs(X_i[:, j] - X_j_same[:, i]).max() > 1e-6 * np.abs(X_i[:, j]).max()


def test_shaft_cb_script_outputs(tmp_path, shaft_cfg):
    """scripts/shaft_cb.py writes a CB model that rebuilds and a consistent Campbell table."""
    import importlib.util

    import pandas as pd

    from axlewhine import io
    from axlewhine.fem.craig_bampton import CraigBamptonModel

    path = Path(__file__).resolve().parents[2] / "scripts" / "shaft_cb.py"
    spec = importlib.util.spec_from_file_location("shaft_cb", path)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    out = {k: str(tmp_path / f"{k}.{ext}") for k, ext in
           (("npz", "npz"), ("campbell", "csv"), ("summary", "json"))}
    script.main(shaft_cfg, [0.0, 3000.0], out["npz"], out["campbell"], out["summary"])
    data = io.read_npz(out["npz"])
    cb = CraigBamptonModel(M=data["M"], K=data["K"], G=data["G"], T=data["T"],
                           boundary_dofs=data["boundary_dofs"], n_boundary=int(data["n_boundary"]),
                           modal_frequencies_hz=data["modal_frequencies_hz"])
    last = cb.T.shape[0] // 4 - 1
    assert list(data["boundary_labels"]) == ["shaft_n0_x", "shaft_n0_z", f"shaft_n{last}_x",
                                             f"shaft_n{last}_z"]
    table = pd.read_csv(out["campbell"])
    assert len(table) == 2 * script.N_CAMPBELL_MODES
    np.testing.assert_allclose(table.frequency_cb_hz, table.frequency_hz, rtol=5e-3)
    at_speed = table[table.speed_rpm == 3000.0]
    assert list(at_speed.whirl[:4]) == ["backward", "forward", "backward", "forward"]
    assert io.read_json(out["summary"])["cb_max_relative_error"] < 5e-3


def test_shaft_cb_accuracy_up_to_its_cutoff_needs_modes_to_twice_the_band(shaft, shaft_cfg):
    """Craig-Bampton is a Rayleigh-Ritz model: system modes just below the fixed-interface cut-off
    are poor (24 % at 3.9 kHz with modes to 4 kHz). Modes kept to twice a band reproduce the
    full model's whirl frequencies in that band to 0.5 %, and the error falls as the cut-off rises."""
    k = shaft_cfg["coupling_stiffness"]
    K_full = shaft.K.copy()
    K_full[0, 0] += k
    K_full[1, 1] += k
    nodes = np.arange(shaft.n_nodes)
    full = whirl_modes(shaft.M, K_full, shaft.G, SPIN, 4 * nodes, 4 * nodes + 1)
    band = full.frequencies_hz[full.frequencies_hz < shaft_cfg["cutoff_hz"]]
    errors = []
    for factor in (1.0, 1.5, 2.0):
        cb = reduce_shaft(shaft, factor * shaft_cfg["cutoff_hz"])
        K_red = cb.K.copy()
        K_red[0, 0] += k
        K_red[1, 1] += k
        red = whirl_modes(cb.M, K_red, cb.G, SPIN, [0, 2], [1, 3])
        errors.append(np.abs(red.frequencies_hz[:band.size] / band - 1.0).max())
    assert errors[0] > 0.05                       # the truncated basis near its own cut-off
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 5e-3
