"""Fused P1 Helmholtz assembly against bempp-cl's own operators (same rules: equal to rounding).

The reference matrices are bempp-cl 0.4.2's dense V, K, K', W (numba backend) on a small sphere
mesh, stored in tests/data/bempp_reference.npz by tests/data/make_bempp_reference.py (bempp-cl's
kernels cannot be cached on disk, and their JIT costs ~90 s per process).
"""

from pathlib import Path

import numpy as np
import pytest

from axlewhine.acoustics import assembly

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "bempp_reference.npz"


@pytest.fixture(scope="module")
def ref():
    """The stored bempp-cl matrices and their mesh."""
    with np.load(REFERENCE) as data:
        return {k: data[k] for k in data.files}


def test_matrices_equal_bempp_with_the_same_rule(ref):
    mesh = (ref["vertices"], ref["triangles"])
    ours = assembly.helmholtz_matrices(*mesh, float(ref["wavenumber"]), far_order=assembly.NEAR_ORDER)
    for name in ("single", "double", "hypersingular"):
        assert np.abs(getattr(ours, name) - ref[name]).max() / np.abs(ref[name]).max() < 1e-12, name
    # the cheaper rule on far pairs changes the matrices by far less than the discretisation error
    fast = assembly.helmholtz_matrices(*mesh, float(ref["wavenumber"]))
    for name in ("single", "double", "hypersingular"):
        assert np.abs(getattr(fast, name) - ref[name]).max() / np.abs(ref[name]).max() < 1e-4, name


def test_adjacency_matches_bempp_and_adjoint_double_layer_is_the_transpose(ref):
    edge, vertex = assembly.element_adjacency(ref["triangles"])
    assert sorted(map(tuple, edge.T)) == sorted(map(tuple, ref["edge_adjacency"].T))
    assert sorted(map(tuple, vertex.T)) == sorted(map(tuple, ref["vertex_adjacency"].T))
    # K' = K^T exactly in the continuum; bempp's K' differs from K^T only by its singular
    # quadrature error, 0.5 % of the largest entry at order 4 (7x less per two orders: 0.06 %
    # at 6, 0.01 % at 8, measured on a 101-vertex sphere)
    k = ref["double"]
    assert np.abs(ref["adjoint_double"] - k.T).max() / np.abs(k).max() < 0.01


def test_mass_matrix_integrates_linear_functions_exactly(ref):
    v, t = ref["vertices"], ref["triangles"]
    geo = assembly.p1_geometry(v, t)
    mass = assembly.p1_mass(geo, len(v))
    ones = np.ones(len(v))
    assert ones @ mass @ ones == pytest.approx(geo["areas"].sum(), rel=1e-12)
    # int x dS over the faceted sphere = sum of area * centroid x
    assert ones @ mass @ v[:, 0] == pytest.approx(
        np.sum(geo["areas"] * geo["corners"][:, :, 0].mean(axis=1)), rel=1e-12
    )


def test_colours_share_no_vertex(ref):
    t = ref["triangles"]
    colours = assembly.element_colours(t)
    assert sorted(np.concatenate(colours)) == list(range(len(t)))
    for c in colours:
        used = t[c].ravel()
        assert len(np.unique(used)) == len(used)


def test_element_chunks_cover_every_element_once_within_the_vertex_cap(ref):
    t = ref["triangles"]
    chunks = assembly.element_chunks(t, 20)
    assert np.array_equal(np.concatenate(chunks), np.arange(len(t)))
    assert all(len(np.unique(t[c])) <= 20 for c in chunks)
    # greedy: each run but the last would exceed the cap with the next element
    assert all(len(np.unique(t[np.append(c, c[-1] + 1)])) > 20 for c in chunks[:-1])


def test_regular_part_is_independent_of_element_order_and_swap_buffer(ref, monkeypatch):
    # each unordered pair is integrated once in one orientation that depends on the element
    # numbering; a pair missed or counted twice would change the matrices under a renumbering
    v, t, k = ref["vertices"], ref["triangles"], float(ref["wavenumber"])
    base = assembly.regular_part(assembly.p1_geometry(v, t), k)
    # an odd element count (no pair at exactly m/2): drop one triangle, then renumber
    for tri in (t, t[:-1]):
        first = assembly.regular_part(assembly.p1_geometry(v, tri), k) if tri is not t else base
        monkeypatch.setattr(assembly, "SWAP_ROWS_FRACTION", 0.02)  # many runs of elements
        perm = np.random.default_rng(1).permutation(len(tri))
        other = assembly.regular_part(assembly.p1_geometry(v, tri[perm]), k)
        monkeypatch.undo()
        for a, b in zip(first, other):
            assert np.linalg.norm(a - b) / np.linalg.norm(a) < 1e-13
    # V and W are symmetric by construction; K is not (its normal is the trial element's)
    single, double, hyper = base
    assert np.array_equal(single, single.T) and np.array_equal(hyper, hyper.T)
    assert np.linalg.norm(double - double.T) > 1e-3 * np.linalg.norm(double)


def _rule_points(rule_arrays, geo, entry):
    """Physical (test, trial) points and weights of one entry of bempp-cl's singular rule."""
    test_pts, trial_pts, weights, test_el, trial_el, test_off, trial_off, w_off, n_pts = rule_arrays
    n = n_pts[entry]
    out = []
    for pts, el, off in ((test_pts, test_el, test_off), (trial_pts, trial_el, trial_off)):
        c = geo["corners"][el[entry]]
        s, t = pts[:, off[entry] : off[entry] + n]
        out.append(c[0] + s[:, None] * (c[1] - c[0]) + t[:, None] * (c[2] - c[0]))
    return out[0], out[1], weights[w_off[entry] : w_off[entry] + n]


def test_vertex_adjacent_rule_of_the_swapped_pair_is_the_swapped_rule(ref):
    # the premise of integrating vertex-adjacent pairs once (singular_part); edge-adjacent rules
    # do not have it, so both their orders are integrated
    v, t = ref["vertices"], ref["triangles"]
    geo = assembly.p1_geometry(v, t)
    rule = assembly.singular_rule(t)
    arrays = rule.get_arrays()
    test_el, trial_el = arrays[3].astype(int), arrays[4].astype(int)
    entry_of = {(a, b): e for e, (a, b) in enumerate(zip(test_el, trial_el))}
    first_edge = rule.index_count["coincident"]
    first_vertex = first_edge + rule.index_count["edge_adjacent"]

    def swapped_is_mirror(entry):
        x, y, w = _rule_points(arrays, geo, entry)
        y2, x2, w2 = _rule_points(arrays, geo, entry_of[(trial_el[entry], test_el[entry])])
        key = [np.round(np.column_stack([p, q, u]), 12) for p, q, u in ((x, y, w), (x2, y2, w2))]
        return np.array_equal(*(k[np.lexsort(k.T[::-1])] for k in key))

    vertex = [e for e in range(first_vertex, len(test_el)) if test_el[e] < trial_el[e]]
    edge = [e for e in range(first_edge, first_vertex) if test_el[e] < trial_el[e]]
    assert len(vertex) > 100 and all(swapped_is_mirror(e) for e in vertex)
    assert not any(swapped_is_mirror(e) for e in edge)
