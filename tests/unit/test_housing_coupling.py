"""Gear-housing coupling (eq 7.14): rigid limit, interlacing, kinematic maps, modal damping."""

import numpy as np
import pytest
import scipy.linalg as sla
from test_substructures import matrices_rotor

from axlewhine.dynamics.axle_substructures import flexible_housing
from axlewhine.dynamics.substructures import Link, attach, grounded_stiffness
from axlewhine.fem.modal_damping import modal_damping_matrix
from axlewhine.frames import frame_rotation_map, rigid_point_map

GEAR_FRAME = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # cols X_g, Y_g, Z_g
FIVE = [0, 1, 2, 3, 5]  # (x, y, z, th_x, th_z): no stiffness about the spin axis


def couple_gear_housing(M1, K1, links, M_h, K_h):
    """The gear model on the undamped housing through ``links``."""
    return attach(matrices_rotor(M1, K1), flexible_housing(M_h, K_h, 0.0, links))


def gear_model():
    """A 14-DOF model shaped like the lumped geared rotor (masses of Table 6.1, mesh spring
    along an arbitrary unit line of action, torsional shaft springs) and 4 bearings."""
    M1 = np.diag([2.613, 24.71, 24.71, 24.71, 0.496, 0.0585, 0.496,
                  122.67, 122.67, 122.67, 2.07, 1.91, 2.07, 5.16])
    h = np.zeros(14)
    h[1:7] = [0.3, -0.2, 0.9, 0.01, 0.045, -0.02]
    h[7:13] = [-0.5, 0.1, -0.8, 0.03, -0.16, 0.01]
    K1 = 2e8 * np.outer(h, h)
    for a, b, k in ((0, 5, 1.2e4), (11, 13, 7.4e4)):
        K1[[a, b, a, b], [a, b, b, a]] += [k, k, -k, -k]
    rng = np.random.default_rng(3)
    links, n_h = [], 24 + 6
    # bearings 1, 2 on the pinion (axes = fixed axes), 3, 4 on the gear (gear frame)
    for j, (body, offset, R) in enumerate([(1, [0, 0.06, 0], np.eye(3)),
                                           (1, [0, 0.16, 0], np.eye(3)),
                                           (7, [0, -0.125, 0], GEAR_FRAME),
                                           (7, [0, 0.095, 0], GEAR_FRAME)]):
        S = np.zeros((6, 14))
        S[:, body:body + 6] = np.eye(6)
        A = (rigid_point_map(offset) @ S)[FIVE]
        H = np.zeros((6, n_h))
        H[:, 6 * j:6 * j + 6] = np.eye(6)
        B = (frame_rotation_map(R) @ H)[FIVE]
        L = rng.standard_normal((5, 5)) * 0.1 + np.eye(5)
        Kb = L @ np.diag([1e9, 3e8, 1e9, 2e6, 2e6]) @ L.T
        links.append(Link(Kb, A, -B))  # v = A x1 - B q_h
    return M1, K1, links


def housing(scale: float, n_h: int = 30):
    rng = np.random.default_rng(7)
    X = rng.standard_normal((n_h, n_h))
    K_h = scale * 1e9 * (X @ X.T / n_h + np.eye(n_h))
    M_h = np.diag(rng.uniform(0.5, 3.0, n_h))
    return M_h, K_h


def frequencies(M, K):
    return np.sqrt(np.abs(sla.eigh(K, M, eigvals_only=True))) / (2 * np.pi)


def test_infinitely_stiff_housing_recovers_rigid_model():
    M1, K1, links = gear_model()
    rigid = frequencies(M1, K1 + grounded_stiffness(links, 14))
    M_h, K_h = housing(1e6)
    coupled = couple_gear_housing(M1, K1, links, M_h, K_h)
    f = frequencies(coupled.M, coupled.K)[:14]
    assert rigid[0] < 1e-3  # rigid-body torsion (driver - pinion - gear - load)
    np.testing.assert_allclose(f[1:], rigid[1:], rtol=5e-5)  # stiffness ratio 1e6, round-off


def test_flexible_housing_lowers_every_frequency():
    """The rigid model is the coupled one with q_h = 0: by interlacing, f_k(coupled) <= f_k."""
    M1, K1, links = gear_model()
    rigid = frequencies(M1, K1 + grounded_stiffness(links, 14))
    M_h, K_h = housing(0.5)
    f = frequencies(*(lambda c: (c.M, c.K))(couple_gear_housing(M1, K1, links, M_h, K_h)))
    assert np.all(f[1:14] <= rigid[1:] * (1 + 1e-9))  # f[0]: the 0 Hz torsional mode
    assert np.any(f[1:14] < 0.99 * rigid[1:])


def test_kinematic_maps():
    th = np.array([0.0, 0.0, 1e-3])
    u = rigid_point_map([1.0, 0.0, 0.0]) @ np.concatenate([np.zeros(3), th])
    np.testing.assert_allclose(u[:3], [0.0, 1e-3, 0.0], atol=1e-15)
    # a fixed-frame +x translation is a gear-frame +y (spin-axis) translation
    v = frame_rotation_map(GEAR_FRAME) @ np.array([1.0, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(v[:3], [0.0, 1.0, 0.0], atol=1e-15)
    with pytest.raises(ValueError, match="rotation"):
        frame_rotation_map(2 * np.eye(3))


def test_modal_damping_matrix_is_diagonal_in_modes():
    M_h, K_h = housing(1.0, 12)
    C = modal_damping_matrix(M_h, K_h, 0.02)
    lam, psi = sla.eigh(K_h, M_h)
    np.testing.assert_allclose(psi.T @ C @ psi, np.diag(0.04 * np.sqrt(lam)),
                               atol=1e-9 * np.sqrt(lam.max()))


def test_bad_bearing_stiffness_rejected():
    M1, K1, links = gear_model()
    with pytest.raises(ValueError, match="stiffness"):
        Link(-links[0].stiffness, links[0].model_map, links[0].sub_map)


def test_two_port_link_matches_its_port_energy():
    """A two-port link stores 1/2 v^T K v with v = [A x1; B q_h]."""
    from axlewhine.dynamics.substructures import two_port_link
    rng = np.random.default_rng(4)
    L = rng.standard_normal((6, 6))
    K2 = L @ L.T
    A, B = rng.standard_normal((2, 14)), rng.standard_normal((4, 30))
    link = two_port_link(K2, A, B, damping=0.1 * K2)
    M1, K1, _ = gear_model()
    M_h, K_h = housing(1.0)
    c = couple_gear_housing(M1, K1, [link], M_h, K_h)
    x = rng.standard_normal(44)
    v = np.r_[A @ x[:14], B @ x[14:]]
    added = c.K - sla.block_diag(K1, K_h)
    assert x @ added @ x == pytest.approx(v @ K2 @ v, rel=1e-6)   # beside entries of 1e9
    assert x @ c.C @ x == pytest.approx(0.1 * v @ K2 @ v, rel=1e-12)
