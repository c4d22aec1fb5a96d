"""Acoustic transfer vectors: equal to the direct BEM solve, cached, and reused across cases."""

import numpy as np
import pytest

import axlewhine.acoustics.atv as atv
from axlewhine.acoustics.bem import assemble_exterior_problem, solve_radiation
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import sphere_mesh

RHO, C = 1.21, 343.0


@pytest.fixture(scope="module")
def skin():
    """A coarse sphere of radius 0.1 m off the origin (about 100 vertices)."""
    vertices, triangles = sphere_mesh(0.1, 0.04, centre=(0.02, -0.01, 0.03))
    return vertices, triangles


def velocity_cases(vertices, n_cases, n_f):
    """Reproducible complex normal velocities, shape (n_cases, n_f, n_vertices), in m/s."""
    rng = np.random.default_rng(7)
    return rng.normal(size=(n_cases, n_f, len(vertices))) + 1j * rng.normal(size=(n_cases, n_f, len(vertices)))


def test_atv_equals_direct_solve_for_vertex_velocity(skin):
    vertices, triangles = skin
    mics = microphone_positions(1.0)
    problem = assemble_exterior_problem(vertices, triangles, 700.0, RHO, C)
    v = velocity_cases(vertices, 1, 1)[0, 0]
    direct = solve_radiation(problem, v, mics, tol=1e-10).field_pressure
    h = atv.transfer_matrix(problem, mics)
    assert np.max(np.abs(h @ v - direct)) / np.max(np.abs(direct)) < 1e-6
    # the ATV is complex-linear in v (the e^{+iwt} conversion conjugates twice)
    np.testing.assert_allclose(h @ (1j * v), 1j * (h @ v), rtol=1e-12)


def test_cache_reuses_solves_and_detects_a_new_geometry(skin, tmp_path, monkeypatch):
    vertices, triangles = skin
    mics = microphone_positions(1.0)
    calls = []
    original = atv.transfer_matrix
    monkeypatch.setattr(atv, "transfer_matrix", lambda problem, points: calls.append(problem.frequency) or original(problem, points))
    path = tmp_path / "atv.npz"
    first = atv.cached_transfer_vectors(path, vertices, triangles, [400.0, 800.0], mics, RHO, C)
    assert calls == [400.0, 800.0]
    again = atv.cached_transfer_vectors(path, vertices, triangles, [800.0, 400.0, 600.0], mics, RHO, C)
    assert calls == [400.0, 800.0, 600.0]
    np.testing.assert_array_equal(again.matrices[1], first.matrices[0])
    assert atv.load_transfer_vectors(path).matrices.shape == (3, 20, len(vertices))

    # three study cases cost one einsum; each equals its own dot products
    v = velocity_cases(vertices, 3, 2)
    p = atv.apply_transfer_vectors(first, v)
    assert p.shape == (3, 2, 20)
    np.testing.assert_allclose(p[2, 1], first.matrices[1] @ v[2, 1], rtol=1e-12)

    moved = vertices + np.array([0.001, 0.0, 0.0])
    atv.cached_transfer_vectors(path, moved, triangles, [400.0], mics, RHO, C)
    assert calls[-1] == 400.0 and len(calls) == 4


def test_velocity_shape_is_checked(skin):
    vertices, triangles = skin
    problem = assemble_exterior_problem(vertices, triangles, 500.0, RHO, C)
    with pytest.raises(ValueError, match="normal_velocity"):
        solve_radiation(problem, np.ones(len(vertices) + 1), microphone_positions())
    tv = atv.TransferVectors(np.array([500.0]), microphone_positions(), np.zeros((1, 20, len(vertices)), complex), "k")
    with pytest.raises(ValueError, match="velocities"):
        atv.apply_transfer_vectors(tv, np.ones((2, len(vertices))))
