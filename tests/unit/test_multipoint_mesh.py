"""Multi-point mesh in the nonlinear dynamics: one spring per tooth pair (eq 5.1-5.5)."""

from dataclasses import replace

import numpy as np
import pytest
from test_lumped_dynamics import N_P, table_6_1_rotor

from axlewhine.dynamics.lumped import GEAR, PINION
from axlewhine.dynamics.nonlinear import MeshLaw, _mesh_matrix, integrate
from axlewhine.frames import to_body_frames
from axlewhine.gears.condensation import condense, condensed_mesh_table
from axlewhine.gears.contact_solver import solve_contact
from axlewhine.gears.excitation import SinglePointMesh
from axlewhine.gears.mesh_table import MeshTable, multi_point_mesh
from axlewhine.gears.pitch_cone import pitch_cone_mesh

N_ROLL = 12
PAIRS = np.arange(4)
ROLL = (np.arange(N_ROLL) / N_ROLL - 0.5) * 2 * np.pi / N_P
PINION_Y, GEAR_X, OFFSET = 0.175, 0.03, 0.0318


def pitch_cone_rows(table):
    """Single-point rows (pair -1) on the roll-angle grid of ``table``."""
    first = table.pair == table.pair.min()
    return replace(MeshTable(*(getattr(table, f)[first] for f in table.__dataclass_fields__)),
                   pair=np.full(first.sum(), -1))


def join(*tables):
    return MeshTable(*(np.concatenate([getattr(t, f) for t in tables])
                       for f in tables[0].__dataclass_fields__))


def tooth_table(k_tooth, eps0_tooth, point=None, direction=None):
    """Mesh table whose pairs tile one tooth's curves k(psi), eps0(psi); one R, L for all."""
    if point is None:
        m = pitch_cone_mesh(0.0318, 0.168, 0.295, 1.269, 0.803, np.radians(20), np.radians(23))
        point, direction = m.point, m.line_of_action
    phi = np.tile(ROLL, PAIRS.size)
    pair = np.repeat(PAIRS, N_ROLL)
    psi = phi + 2 * np.pi * pair / N_P
    body = to_body_frames(np.tile(point, (phi.size, 1)), np.tile(direction, (phi.size, 1)),
                          PINION_Y, GEAR_X, OFFSET)
    k = k_tooth(psi)
    t = MeshTable(phi, pair, body.r_pinion, body.l_pinion, body.r_gear, body.l_gear, k,
                  eps0_tooth(psi), np.full(phi.size, np.nan))
    return join(t, pitch_cone_rows(t))


def engagement(psi):
    """Tooth-pair stiffness over pairs 1 and 2: unequal ramps in and out [N/m]."""
    s = (psi - (ROLL[0] + 2 * np.pi / N_P)) / (4 * np.pi / N_P)   # 0..1 over the two blocks
    return np.where((s > 0) & (s < 1), 4.0e8 * np.sin(np.pi * s) ** 2 * (1.2 - 0.4 * s), 0.0)


def common_te(psi):
    """Unloaded TE periodic in the mesh cycle: equal for every pair at one instant [m]."""
    return 1.0e-6 * np.sin(N_P * psi) + 0.3e-6 * np.cos(2 * N_P * psi + 0.4)


class SummedSprings:
    """The single spring equivalent to pairs sharing R and L: k = sum k_j, eps0 (and its rate,
    which only the damping sees) the stiffness-weighted mean of the pairs'."""

    def __init__(self, mesh):
        self.mesh = mesh
        self.pinion_teeth = mesh.pinion_teeth

    def _state(self, theta):
        return self.mesh.at(theta)

    def stiffness(self, theta):
        return self._state(theta).k.sum()

    def te(self, theta):
        st = self._state(theta)
        return st.k @ st.eps0 / st.k.sum()

    def te_slope(self, theta):
        st = self._state(theta)
        return st.k @ st.eps0_slope / st.k.sum()


@pytest.mark.parametrize("law", [MeshLaw(linear=True), MeshLaw(backlash=2.0e-6)])
def test_multi_point_with_equal_pairs_equals_single_point(law):
    multi = multi_point_mesh(tooth_table(engagement, common_te), N_P)
    r = table_6_1_rotor(k_mesh=float(np.mean([multi.at(t).k.sum()
                                               for t in np.linspace(0, 2 * np.pi, 64)])))
    st = multi.at(0.0)
    single = SinglePointMesh(st.h_pinion[0], st.h_gear[0], SummedSprings(multi))
    a = integrate(r, multi, law, mesh_cycles=6, steps_per_cycle=96)
    b = integrate(r, single, law, mesh_cycles=6, steps_per_cycle=96)
    assert a.pair_dmf.shape[1] == multi.pairs.size and b.pair_dmf.shape[1] == 1
    assert np.ptp(a.dmf) > 0.05 * np.mean(a.dmf)       # the stiffness variation excites it
    np.testing.assert_allclose(a.dmf, b.dmf, rtol=0, atol=1e-9 * np.abs(b.dmf).max())
    np.testing.assert_allclose(a.displacement, b.displacement, rtol=0,
                               atol=1e-9 * np.abs(b.displacement).max())
    unloaded = ~np.isin(multi.pairs, [1, 2])
    assert (a.pair_dmf[:, unloaded] == 0.0).all()        # only pairs 1 and 2 carry load


def test_multi_point_mesh_is_periodic_over_one_mesh_cycle():
    multi = multi_point_mesh(tooth_table(engagement, common_te), N_P)
    for theta in (0.0, 0.7, 3.1, 2 * np.pi - 1e-9):
        a, b = multi.at(theta), multi.at(theta + 4 * np.pi)
        np.testing.assert_allclose(b.k, a.k, rtol=1e-9, atol=1e-6)
        # the springs are the tooth's engagement at the pairs' tooth coordinates
        psi = ROLL[0] + (theta + 2 * np.pi * multi.pairs) / N_P
        np.testing.assert_allclose(a.k, engagement(psi), rtol=0, atol=1e-2 * a.k.max())  # linear interp.
    # continuous across the cycle boundary (pair p's end is pair p + 1's start)
    assert multi.at(2 * np.pi - 1e-9).k.sum() == pytest.approx(multi.at(0.0).k.sum(), rel=1e-6)
    # sample points are reproduced exactly
    st = multi.at(N_P * (ROLL[5] - ROLL[0]))
    assert st.k[multi.pairs == 1][0] == pytest.approx(engagement(ROLL[5] + 2 * np.pi / N_P), rel=1e-12)


def test_pairs_left_out_of_reach_carry_no_load():
    """Rows the LTCA left out (pairs out of reach) are unloaded springs: same mesh as with them."""
    full = tooth_table(engagement, common_te)
    keep = (full.k_m > 0) | (full.pair == 1) | (full.pair == -1)
    cut = MeshTable(*(getattr(full, f)[keep] for f in full.__dataclass_fields__))
    a, b = (multi_point_mesh(t, N_P) for t in (full, cut))
    assert a.pairs.tolist() == [-1, 0, 1, 2, 3, 4] and b.pairs.tolist() == [0, 1, 2, 3]
    for theta in np.linspace(0, 2 * np.pi, 17):
        assert b.at(theta).k.sum() == pytest.approx(a.at(theta).k.sum(), rel=1e-12)


def test_multi_point_without_pair_rows_is_rejected():
    t = tooth_table(engagement, common_te)
    with pytest.raises(ValueError, match="no multi-point rows"):
        multi_point_mesh(replace(t, pair=np.full(t.pair.size, -1)), N_P)


def _ltca_states(torque):
    """Synthetic loaded contact of two loaded pairs per roll angle (diagonal compliance)."""
    m = pitch_cone_mesh(0.0318, 0.168, 0.295, 1.269, 0.803, np.radians(20), np.radians(23))
    rng = np.random.default_rng(3)
    states, rotations = [], []
    u = np.cross(m.line_of_action, [0.0, 0.0, 1.0])
    u /= np.linalg.norm(u)
    for i in range(N_ROLL):
        pos, nrm, sep, pair = [], [], [], []
        for p in PAIRS:
            n_c = 9
            shift = (p - 1.5) * 6e-3 + rng.normal(size=(n_c, 1)) * 1e-3
            pos.append(m.point + shift * u + rng.normal(size=(n_c, 3)) * 5e-4)
            tilt = m.line_of_action + rng.normal(size=(n_c, 3)) * 0.02
            nrm.append(tilt / np.linalg.norm(tilt, axis=1, keepdims=True))
            # pairs 1 and 2 share the load, their separations trade over the roll angle
            base = {0: 2e-4, 1: 2e-6 * i / N_ROLL, 2: 2e-6 * (1 - i / N_ROLL), 3: 2e-4}[int(p)]
            sep.append(base + rng.uniform(0, 1e-6, n_c))
            pair.append(np.full(n_c, p))
        pos, nrm, sep, pair = map(np.concatenate, (pos, nrm, sep, pair))
        arm = np.einsum("ij,ij->i", nrm, np.cross([0.0, 1.0, 0.0], pos))
        sol = solve_contact(sep, arm, np.diag(rng.uniform(2e-9, 4e-9, sep.size)), torque)
        states.append(condense(pos, nrm, sol.forces, sep, arm, pair, sol.rotation))
        rotations.append(sol.rotation)
    return states, np.array(rotations)


def test_pair_springs_give_back_the_ltca_pair_forces_and_single_resultant():
    """At the LTCA's static approach the pair springs carry the LTCA pair forces; their sum is
    the single-point resultant and balances the torque."""
    torque = 300.0
    states, rotations = _ltca_states(torque)
    table = condensed_mesh_table(ROLL, states, PINION_Y, GEAR_X, OFFSET)
    multi = multi_point_mesh(table, N_P)
    r = table_6_1_rotor()
    for i in (0, 4, 9):
        st = multi.at(N_P * (ROLL[i] - ROLL[0]))
        x = np.zeros(r.M.shape[0])
        x[PINION[4]] = rotations[i]                     # rigid pinion approach, gear held
        f = st.k * (_mesh_matrix(st, x.size, r.gear_spin_ratio) @ x - st.eps0)
        single, pairs = states[i]
        np.testing.assert_allclose(f, [pairs[p].force if p in pairs else 0.0 for p in multi.pairs],
                                   rtol=1e-9, atol=1e-9)
        lines = st.h_pinion[:, :3]
        np.testing.assert_allclose(f @ lines, single.force * single.direction, rtol=1e-9)
        # torque balance up to the couple along L that a point force cannot carry (the wrench's
        # pitch, dropped by eq 5.4): 0.02 % here
        assert f @ st.h_pinion[:, 4] == pytest.approx(torque, rel=1e-3)


def test_rigid_drivetrain_rotation_deflects_no_pair_spring():
    """The pairs' condensed arms are only nearly conjugate; the springs see relative rotation."""
    states, _ = _ltca_states(300.0)
    multi = multi_point_mesh(condensed_mesh_table(ROLL, states, PINION_Y, GEAR_X, OFFSET), N_P)
    r = table_6_1_rotor()
    x = np.zeros(r.M.shape[0])
    x[[0, PINION[4]]] = 0.05                       # a static wind-up sized rigid rotation
    x[[GEAR[4], 13]] = 0.05 * r.gear_spin_ratio
    for theta in (0.0, 2.0, 5.0):
        st = multi.at(theta)
        assert np.abs(_mesh_matrix(st, x.size, r.gear_spin_ratio) @ x).max() < 1e-15
