"""The contact solve's warm start and lazily read compliance columns (issue 21's robustness
samples): the programme's unique minimum is found from any starting active set, a start at the
loaded cells reads fewer columns, and the columns equal the compliance assembled by hand."""

import numpy as np
import pytest

from axlewhine.gears.contact_solver import solve_contact
from axlewhine.gears.hertz import cell_compliance as halfspace_matrix
from axlewhine.gears.ltca import ComplianceColumns, ContactCells, cells_near

E_STAR = 1.13e11


def _problem(n, seed):
    """A random SPD compliance [m/N], separations [m] and arms [m/rad] of n cells."""
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n)) / np.sqrt(n)
    return rng.uniform(0.0, 20e-6, n), rng.uniform(0.03, 0.06, n), (a @ a.T + np.eye(n)) * 1e-9


class _Counted:
    """A matrix read by columns, counting the distinct columns read."""

    def __init__(self, c):
        self.c, self.read = c, set()

    def __call__(self, idx):
        self.read |= set(np.asarray(idx).tolist())
        return self.c[:, idx]


@pytest.mark.parametrize("seed", [0, 1])
def test_any_start_gives_the_cold_solution_and_a_good_one_reads_fewer_columns(seed):
    s, lam, c = _problem(150, seed)
    cold_c = _Counted(c)
    cold = solve_contact(s, lam, cold_c, 300.0)
    loaded = np.flatnonzero(cold.loaded)
    assert 3 < loaded.size < 100
    rng = np.random.default_rng(seed + 10)
    wrong = np.concatenate([loaded[::2], rng.choice(np.flatnonzero(~cold.loaded), 10, replace=False)])
    for start in (loaded, wrong, np.arange(s.size)):
        warm_c = _Counted(c)
        warm = solve_contact(s, lam, warm_c, 300.0, start=start)
        assert np.array_equal(warm.loaded, cold.loaded)
        assert warm.forces == pytest.approx(cold.forces, rel=1e-9, abs=1e-9 * cold.forces.max())
        assert warm.rotation == pytest.approx(cold.rotation, rel=1e-12)
        assert warm.unloaded_rotation == cold.unloaded_rotation
    warm_c = _Counted(c)
    solve_contact(s, lam, warm_c, 300.0, start=loaded)
    assert warm_c.read == set(loaded.tolist()) and len(cold_c.read) > loaded.size
    # the matrix and its column function give the same solution
    assert solve_contact(s, lam, c, 300.0).forces == pytest.approx(cold.forces, rel=1e-12, abs=0.0)
    with pytest.raises(ValueError, match="start cells"):
        solve_contact(s, lam, c, 300.0, start=[s.size])


class _Spur:
    """A far-field model of random weights (N, 6) by cell and a random far field [m/N]."""

    def __init__(self, n, seed):
        rng = np.random.default_rng(seed)
        self.w = rng.uniform(0.0, 1.0, (n, 6))
        self.far_field = rng.normal(size=(6, 6)) * 1e-10  # not symmetric: the columns use (F + F^T)/2

    def weights(self, radius, face):
        return self.w[np.asarray(radius, int)]


def _cells(n_l, n_h, pairs):
    """Cells of a regular (across, face) grid per pair, pinion_radius holding the cell index."""
    across, face = np.meshgrid(np.arange(n_h) * 2e-4, np.arange(n_l) * 3e-4)
    n = n_l * n_h * pairs
    plane = np.tile(np.column_stack([across.ravel(), face.ravel()]), (pairs, 1))
    return ContactCells(
        positions=np.column_stack([plane, np.repeat(np.arange(pairs) * 1e-2, n_l * n_h)]),
        normals=np.tile([0.0, 0.0, 1.0], (n, 1)),
        separation=np.zeros(n),
        pair=np.repeat(np.arange(pairs), n_l * n_h),
        pinion_radius=np.arange(n, dtype=float),
        gear_radius=np.arange(n, dtype=float),
        face=plane[:, 1],
        across=plane[:, 0],
        half_size=np.array([1e-4, 1.5e-4]),
    )


def test_columns_are_the_compliance_assembled_by_hand_read_in_any_order():
    cells = _cells(6, 5, 3)
    n = cells.separation.size
    pinion, gear = _Spur(n, 1), _Spur(n, 2)
    cols = ComplianceColumns(cells, pinion, gear, E_STAR)
    order = np.random.default_rng(3).permutation(n)
    pieces = np.empty((n, n))
    for part in np.array_split(order, 7):
        pieces[:, part] = cols(part)
    expected = np.zeros((n, n))
    for p in range(3):
        idx = np.flatnonzero(cells.pair == p)
        block = halfspace_matrix(np.column_stack([cells.across, cells.face])[idx], cells.half_size, E_STAR)
        for m in (pinion, gear):
            block = block + m.w[idx] @ m.far_field @ m.w[idx].T
        expected[np.ix_(idx, idx)] = 0.5 * (block + block.T)
    assert pieces == pytest.approx(expected, rel=1e-12, abs=1e-12 * np.abs(expected).max())
    assert np.abs(pieces - pieces.T).max() <= 1e-14 * np.abs(pieces).max()  # symmetric to round-off
    assert np.array_equal(cols(np.arange(n)), pieces)  # kept: the same numbers on a second read


def test_cells_near_finds_the_same_grid_cells_only():
    cells = _cells(6, 5, 2)
    pick = np.array([0, 7, 33, 59])
    near = cells_near(cells, cells.positions[pick] + 1e-9)
    assert np.array_equal(near, pick)
    # a point half a cell away from every centre belongs to none
    assert cells_near(cells, cells.positions[[7]] + [1e-4, 0.0, 0.0]).size == 0
    assert cells_near(cells, np.zeros((0, 3))).size == 0
