"""Acoustic transfer vectors: reciprocity and modal ATVs equal the direct BEM solve."""

import numpy as np
import pytest

import axlewhine.acoustics.atv as atv
import axlewhine.acoustics.modal_response as modal_response
from axlewhine.acoustics.bem import assemble_exterior_problem, solve_radiation
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import sphere_mesh

RHO, C = 1.21, 343.0


@pytest.fixture(scope="module")
def problem():
    """A coarse sphere of radius 0.1 m off the origin (about 100 vertices) at 700 Hz."""
    vertices, triangles = sphere_mesh(0.1, 0.04, centre=(0.02, -0.01, 0.03))
    return assemble_exterior_problem(vertices, triangles, 700.0, RHO, C)


def random_complex(shape, seed=7):
    """Reproducible complex array."""
    rng = np.random.default_rng(seed)
    return rng.normal(size=shape) + 1j * rng.normal(size=shape)


def test_reciprocal_atv_equals_direct_solve(problem):
    mics = microphone_positions(1.0)
    v = random_complex(problem.n_vertices)
    direct = solve_radiation(problem, v, mics).field_pressure
    h = atv.transfer_matrix(problem, mics)
    assert np.max(np.abs(h @ v - direct)) / np.max(np.abs(direct)) < 1e-6
    # complex-linear in v (the e^{+iwt} conversion conjugates twice)
    np.testing.assert_allclose(h @ (1j * v), 1j * (h @ v), rtol=1e-12)


def test_modal_atvs_equal_direct_solves_of_each_case(problem):
    mics = microphone_positions(1.0)
    shapes = np.real(random_complex((problem.n_vertices, 4), seed=3))
    modal = atv.acoustic_transfer(problem, shapes, [mics, mics[:3]])
    # reciprocity (adjoint) and modal (direct) forms agree
    np.testing.assert_allclose(
        modal.field[0],
        atv.transfer_matrix(problem, mics) @ shapes,
        rtol=1e-8,
        atol=1e-10 * np.abs(modal.field[0]).max(),
    )
    qdot = random_complex((2, 1, 4), seed=5)  # two cases, one frequency
    p = modal_response.modal_pressure(modal.field[0][None], qdot)
    w = modal_response.modal_power(modal.power[None], qdot)
    for case in range(2):
        direct = solve_radiation(problem, shapes @ qdot[case, 0], mics)
        assert np.max(np.abs(p[case, 0] - direct.field_pressure)) / np.max(np.abs(direct.field_pressure)) < 1e-8
        assert w[case, 0] == pytest.approx(direct.power, rel=1e-8)
        np.testing.assert_allclose(modal.surface @ qdot[case, 0], direct.surface_pressure, rtol=1e-8)
    np.testing.assert_allclose(modal.field[1], modal.field[0][:3])


def test_shapes_are_checked(problem):
    with pytest.raises(ValueError, match="normal_velocity"):
        solve_radiation(problem, np.ones(problem.n_vertices + 1), microphone_positions())
    with pytest.raises(ValueError, match="shapes"):
        atv.acoustic_transfer(problem, np.ones((problem.n_vertices + 1, 2)), [microphone_positions()])
    with pytest.raises(ValueError, match="modal_velocity"):
        modal_response.modal_pressure(np.zeros((1, 20, 3), complex), np.ones((2, 3)))
