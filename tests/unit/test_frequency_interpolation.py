"""Adaptive frequency interpolation of ATVs: analytic functions, node refinement, and the BEM of a
sphere splined between nodes against the BEM solved at every line."""

import numpy as np
import pytest

from axlewhine.acoustics.frequency_interpolation import interpolate_adaptively, propagation_delay
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import sphere_mesh
from axlewhine.acoustics.radiation import band_transfer
from axlewhine.acoustics.sphere_grid import sphere_grid

RHO, C, A = 1.21, 343.0, 0.1


def counted(fun, x):
    """evaluate(i) = fun(x[i]), counting the calls per index."""
    calls = {}

    def evaluate(i):
        calls[i] = calls.get(i, 0) + 1
        return fun(x[i])

    return evaluate, calls


def test_smooth_function_within_tolerance_from_few_nodes():
    x = np.linspace(100.0, 2000.0, 96)
    fun = lambda t: np.array([np.exp(1j * t / 400.0), (t / 1000.0) ** 2 + 1j])  # noqa: E731
    evaluate, calls = counted(fun, x)
    values, nodes, loo = interpolate_adaptively(x, evaluate, required=np.zeros(96, bool), spacing=200.0, tolerance=1e-3)
    exact = np.array([fun(t) for t in x])
    err = np.linalg.norm(values - exact, axis=1) / np.linalg.norm(exact, axis=1)
    # the leave-one-out test sees twice the spacing: the final error is far below it
    assert err.max() < 1e-4
    assert nodes.sum() <= 24  # a quarter of the lines
    assert set(calls) == set(np.flatnonzero(nodes)) and set(calls.values()) == {1}
    np.testing.assert_array_equal(values[nodes], exact[nodes])
    assert np.nanmax(loo) <= 1e-3 and np.isnan(loo[0]) and np.isnan(loo[-1])


def test_refines_where_the_function_changes_fast():
    x = np.linspace(0.0, 1000.0, 201)
    fun = lambda t: np.array([1.0 + 1.0 / (1.0 + ((t - 700.0) / 10.0) ** 2)])  # noqa: E731 (a narrow peak)
    evaluate, _ = counted(fun, x)
    values, nodes, _ = interpolate_adaptively(x, evaluate, required=np.zeros(201, bool), spacing=100.0, tolerance=1e-2)
    near = np.abs(x - 700.0) <= 50.0
    # nodes gather round the peak: most lines there, a fifth elsewhere
    assert nodes[near].mean() > 0.75 and nodes[~near].mean() < 0.2
    exact = np.array([fun(t) for t in x])
    assert np.max(np.abs(values - exact)) < 0.01


def test_required_points_are_nodes_and_zero_tolerance_evaluates_all():
    x = np.linspace(0.0, 10.0, 11)
    required = np.zeros(11, bool)
    required[[3, 7]] = True
    evaluate, _ = counted(lambda t: np.array([t]), x)
    _, nodes, _ = interpolate_adaptively(x, evaluate, required=required, spacing=5.0, tolerance=0.5)
    assert nodes[3] and nodes[7]
    evaluate, calls = counted(lambda t: np.array([t]), x)
    _, nodes, _ = interpolate_adaptively(x, evaluate, required=np.zeros(11, bool), spacing=5.0, tolerance=0.0)
    assert nodes.all() and len(calls) == 11


def test_bad_input_is_named():
    ok = np.zeros(5, bool)
    with pytest.raises(ValueError, match="x: expected strictly increasing"):
        interpolate_adaptively(
            np.array([1.0, 1.0, 2.0, 3.0, 4.0]), lambda i: np.ones(1), required=ok, spacing=1.0, tolerance=0.1
        )
    with pytest.raises(ValueError, match="spacing"):
        interpolate_adaptively(np.arange(5.0), lambda i: np.ones(1), required=ok, spacing=0.0, tolerance=0.1)
    with pytest.raises(ValueError, match="tolerance"):
        interpolate_adaptively(np.arange(5.0), lambda i: np.ones(1), required=ok, spacing=1.0, tolerance=-1.0)


def test_propagation_delay_removes_a_monopoles_phase():
    f = np.array([100.0, 1000.0, 3000.0])
    centre = np.array([0.1, -0.2, 0.05])
    mics = centre + microphone_positions(1.3)
    k = 2.0 * np.pi * f / C
    r = np.linalg.norm(mics - centre, axis=1)
    monopole = np.exp(-1j * k[:, None] * r[None, :]) / (4.0 * np.pi * r[None, :])  # outgoing, e^{+i w t}
    np.testing.assert_allclose(monopole / propagation_delay(f, mics, centre, C), 1.0 / (4.0 * np.pi * 1.3), rtol=1e-12)


@pytest.fixture(scope="module")
def sphere_band():
    """A sphere's breathing and translation ATVs at 41 lines, solved at every line and splined."""
    v, t = sphere_mesh(A, 0.03)
    shapes = np.stack([np.ones(len(v)), v[:, 2] / A], axis=1)
    f = np.concatenate([np.arange(300.0, 1301.0, 25.0), [1200.0]])  # one repeated line (two orders)
    f.sort()
    grid = sphere_grid(1.0, 6, 12)
    mics = microphone_positions(1.0) + np.array([0.03, 0.0, 0.0])  # off-centre: the delay matters
    args = (v, t, shapes, f, np.array([800.0]), mics, grid.points, RHO, C)
    return f, band_transfer(*args), band_transfer(*args, node_spacing_hz=200.0, tolerance=0.02)


def test_sphere_atvs_splined_between_bem_nodes_match_every_line_solved(sphere_band):
    f, full, fast = sphere_band
    assert full["solved"].all()
    assert fast["solved"].sum() <= 12 and fast["solved"][f == 800.0].all()
    err = np.linalg.norm((fast["microphone_atv"] - full["microphone_atv"]).reshape(f.size, -1), axis=1)
    err /= np.linalg.norm(full["microphone_atv"].reshape(f.size, -1), axis=1)
    assert err.max() < 5e-3  # 0.04 dB, as on the housing's bands (0.35 % at most)
    np.testing.assert_array_equal(fast["grid_atv"], full["grid_atv"])
    # the repeated line is solved once and copied
    twice = np.flatnonzero(f == 1200.0)
    np.testing.assert_array_equal(full["microphone_atv"][twice[0]], full["microphone_atv"][twice[1]])
    assert np.count_nonzero(full["seconds"][twice]) == 1
