"""Fused P1 Helmholtz assembly against bempp-cl's own operators (same rules: equal to rounding)."""

import numpy as np
import pytest

from axlewhine.acoustics import assembly
from axlewhine.acoustics.meshes import sphere_mesh

K = 12.0  # rad/m


@pytest.fixture(scope="module")
def mesh():
    """Coarse sphere, about 100 vertices."""
    return sphere_mesh(0.1, 0.04, centre=(0.01, 0.0, -0.02))


@pytest.fixture(scope="module")
def bempp_reference(mesh):
    """bempp-cl's dense V, K, K', W (numba backend) and its P1 grid."""
    import bempp_cl.api as bempp
    from bempp_cl.api.operators.boundary import helmholtz

    v, t = mesh
    grid = bempp.Grid(v.T.copy(), t.T.astype(np.uint32).copy())
    p1 = bempp.function_space(grid, "P", 1)
    assert np.array_equal(p1.local2global, t)  # P1 DOF i = vertex i
    ops = (helmholtz.single_layer, helmholtz.double_layer, helmholtz.adjoint_double_layer, helmholtz.hypersingular)
    return grid, [bempp.as_matrix(op(p1, p1, p1, K).weak_form()) for op in ops]


@pytest.mark.slow
def test_matrices_equal_bempp_with_the_same_rule(mesh, bempp_reference):
    _, (v_ref, k_ref, _, w_ref) = bempp_reference
    ours = assembly.helmholtz_matrices(*mesh, K, far_order=assembly.NEAR_ORDER)
    for mine, ref in ((ours.single, v_ref), (ours.double, k_ref), (ours.hypersingular, w_ref)):
        assert np.abs(mine - ref).max() / np.abs(ref).max() < 1e-12
    # the cheaper rule on far pairs changes the matrices by far less than the discretisation error
    fast = assembly.helmholtz_matrices(*mesh, K)
    for mine, ref in ((fast.single, v_ref), (fast.double, k_ref), (fast.hypersingular, w_ref)):
        assert np.abs(mine - ref).max() / np.abs(ref).max() < 1e-4


@pytest.mark.slow
def test_adjacency_matches_bempp_and_adjoint_double_layer_is_the_transpose(mesh, bempp_reference):
    grid, (_, k_ref, adjoint_ref, _) = bempp_reference
    edge, vertex = assembly.element_adjacency(mesh[1])
    assert sorted(map(tuple, edge.T)) == sorted(map(tuple, grid.edge_adjacency.T))
    assert sorted(map(tuple, vertex.T)) == sorted(map(tuple, grid.vertex_adjacency.T))
    # K' = K^T exactly in the continuum; bempp's K' differs from K^T only by its singular
    # quadrature error, 0.5 % of the largest entry at order 4 (it falls 7x per two orders)
    assert np.abs(adjoint_ref - k_ref.T).max() / np.abs(k_ref).max() < 0.01


def test_mass_matrix_integrates_linear_functions_exactly(mesh):
    v, t = mesh
    geo = assembly.p1_geometry(v, t)
    mass = assembly.p1_mass(geo, len(v))
    area = geo["areas"].sum()
    ones = np.ones(len(v))
    assert ones @ mass @ ones == pytest.approx(area, rel=1e-12)
    # int x dS over the faceted sphere = sum of area * centroid x
    assert ones @ mass @ v[:, 0] == pytest.approx(np.sum(geo["areas"] * geo["corners"][:, :, 0].mean(axis=1)), rel=1e-12)


def test_colours_share_no_vertex(mesh):
    t = mesh[1]
    colours = assembly.element_colours(t)
    assert sorted(np.concatenate(colours)) == list(range(len(t)))
    for c in colours:
        used = t[c].ravel()
        assert len(np.unique(used)) == len(used)
