"""Condensation: synthetic cell sets with known resultants, multi-point sums, TE harmonics."""

import numpy as np
import pytest

from axlewhine.gears.condensation import condense, condensed_mesh_table, mesh_state, resultant
from axlewhine.gears.mesh_table import mesh_table_frame

COLUMNS = [
    "roll_angle", "pair", "Rp_x", "Rp_y", "Rp_z", "Lp_x", "Lp_y", "Lp_z",
    "Rg_x", "Rg_y", "Rg_z", "Lg_x", "Lg_y", "Lg_z", "k_m", "eps0", "e_L",
]

RNG = np.random.default_rng(11)


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _parallel_cells(point, direction, n=12):
    """Cells with normals along `direction` whose forces resolve through `point`."""
    u = _unit(np.cross(direction, [0.3, 0.1, 1.0]))
    w = np.cross(direction, u)
    f = RNG.uniform(10.0, 100.0, n)
    a, b, c = RNG.normal(size=(3, n)) * 3e-3
    # Remove the force-weighted means so the resultant passes through `point` exactly.
    a, b, c = (x - (f @ x) / f.sum() for x in (a, b, c))
    r = point + np.outer(a, u) + np.outer(b, w) + np.outer(c, direction)
    return r, np.tile(direction, (n, 1)), f


def test_parallel_cells_give_back_point_and_direction():
    point = np.array([0.04837, 0.16433, -0.00313])
    direction = _unit(np.array([0.3, -0.5, 0.8]))
    r, n, f = _parallel_cells(point, direction)
    res = resultant(r, n, f)
    assert res.point == pytest.approx(point, abs=1e-15)
    assert res.direction == pytest.approx(direction, abs=1e-15)
    assert res.force == pytest.approx(f.sum(), rel=1e-14)
    # Eq 5.4 literally: y_m the force-weighted mean y, x_m and z_m from the moments.
    force = n.T @ f
    y_m = (r[:, 1] @ f) / f.sum()
    x_m = (res.moment[2] + force[0] * y_m) / force[1]
    z_m = (res.moment[1] + force[2] * x_m) / force[0]
    assert res.point == pytest.approx([x_m, y_m, z_m], abs=1e-14)


def test_general_cells_keep_force_and_moment():
    """Random normals: F and the moment about R are reproduced; R lies on the central axis."""
    r = RNG.normal(size=(30, 3)) * 0.01 + [0.05, 0.16, 0.0]
    n = _unit(RNG.normal(size=(30, 3)) * 0.2 + [0.3, -0.5, 0.8])
    f = RNG.uniform(0.0, 50.0, 30)
    res = resultant(r, n, f)
    force = n.T @ f
    assert res.force * res.direction == pytest.approx(force, rel=1e-12)
    couple = res.moment - np.cross(res.point, force)  # must be parallel to F (pure couple along L)
    assert np.linalg.norm(np.cross(couple, res.direction)) <= 1e-12 * np.linalg.norm(res.moment)
    assert res.point[1] == pytest.approx((r[:, 1] @ f) / f.sum(), rel=1e-12)


def test_multi_point_sum_equals_single_point():
    pts = [np.array([0.05, 0.15, -0.004]), np.array([0.047, 0.17, 0.002])]
    dirs = [_unit(np.array([-0.3, 0.5, -0.8])), _unit(np.array([-0.28, 0.52, -0.79]))]
    cells = [_parallel_cells(p, d) for p, d in zip(pts, dirs)]
    r = np.vstack([c[0] for c in cells])
    n = np.vstack([c[1] for c in cells])
    f = np.concatenate([c[2] for c in cells])
    pair = np.repeat([0, 1], 12)
    lam = np.einsum("ij,ij->i", n, np.cross([0.0, 1.0, 0.0], r))
    single, pairs = condense(r, n, f, np.zeros_like(f), lam, pair, 1e-4)
    f_sum = sum(p.force * p.direction for p in pairs.values())
    m_sum = sum(np.cross(p.point, p.force * p.direction) for p in pairs.values())
    assert f_sum == pytest.approx(single.force * single.direction, rel=1e-12)
    assert m_sum == pytest.approx(resultant(r, n, f).moment, rel=1e-12)
    for p, pt in zip(pairs.values(), pts):
        assert p.point == pytest.approx(pt, abs=1e-15)


def test_stiffness_of_parallel_springs():
    """Spur-like cells with springs k_i: k_m = sum k_i, eps0 from the first contact."""
    rb = 0.04
    k = np.array([1e8, 2e8, 3e8])
    s = np.array([0.0, 0.0, 0.0])
    r = np.array([[0.0, y, -rb] for y in (0.0, 0.01, 0.02)])
    n = np.tile([-1.0, 0.0, 0.0], (3, 1))
    lam = np.einsum("ij,ij->i", n, np.cross([0.0, 1.0, 0.0], r))
    assert lam == pytest.approx(rb)
    theta = 2e-4
    f = k * (lam * theta - s)
    st = mesh_state(r, n, f, s, lam, theta)
    assert st.k_m == pytest.approx(k.sum(), rel=1e-12)
    assert st.e_L == pytest.approx(rb * theta, rel=1e-12)
    assert st.eps0 == 0.0
    # A pair out of contact: zero stiffness, closest cell as its point, eps0 from its gap.
    off = mesh_state(r, n, np.zeros(3), [3e-6, 1e-6, 2e-6], lam, theta)
    assert off.k_m == 0.0 and off.force == 0.0
    assert off.point == pytest.approx(r[1]) and off.eps0 == pytest.approx(1e-6)


def test_table_frames_put_pitch_point_on_both_pitch_radii():
    """Gear set A pitch-cone point: 0.048 m from the pinion axis, 0.168 m from the gear axis."""
    point = np.array([0.04837, 0.16433, -0.00313])
    st = mesh_state(point[None], [[0.0, 0.0, -1.0]], [100.0], [0.0], [0.05], 1e-4)
    table = mesh_table_frame(condensed_mesh_table([0.0], [(st, {0: st})], 0.175, 0.03, 0.0318))
    assert list(table.columns) == COLUMNS
    assert table["pair"].tolist() == [-1, 0]
    row = table.iloc[0]
    assert np.hypot(row.Rp_x, row.Rp_z) == pytest.approx(0.0485, abs=2e-4)
    assert np.hypot(row.Rg_x, row.Rg_z) == pytest.approx(0.168, abs=2e-4)
    assert row.Rp_y == pytest.approx(0.16433 - 0.175)
    assert [row.Lg_x, row.Lg_y, row.Lg_z] == pytest.approx([0.0, 0.0, -1.0])
    assert row.k_m == pytest.approx(100.0 / (row.e_L - row.eps0))


def test_bad_cells_raise():
    with pytest.raises(ValueError, match="forces"):
        resultant([[0, 0, 0]], [[0, 0, 1.0]], [-1.0])
    with pytest.raises(ValueError, match="unit"):
        resultant([[0, 0, 0]], [[0, 0, 2.0]], [1.0])
