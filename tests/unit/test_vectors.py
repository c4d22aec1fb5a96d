"""The contact kernels' vector algebra (axlewhine.gears.vectors) against numpy's general forms:
equal bitwise (the flank grids key the solid-compliance cache by their bytes), and a rotation
checked against its geometric definition (right-handed, length preserving)."""

import numpy as np
import pytest

from axlewhine.gears import vectors as vec
from axlewhine.gears.gear_flank import _wrap

RNG = np.random.default_rng(22)
V = RNG.normal(size=(4, 50, 3)) * RNG.lognormal(size=(4, 50, 1))
W = RNG.normal(size=(4, 50, 3))
ANGLE = RNG.uniform(-4.0, 4.0, (4, 50))


def reference_rotate(v, axis, angle):
    """Rodrigues' formula as written before the kernels' forms (np.stack, general axis)."""
    c, s = np.cos(angle), np.sin(angle)
    ax, ay, az = (np.asarray(axis)[..., k] for k in range(3))
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    dot = (ax * vx + ay * vy + az * vz) * (1.0 - c)
    return np.stack([vx * c + (ay * vz - az * vy) * s + ax * dot,
                     vy * c + (az * vx - ax * vz) * s + ay * dot,
                     vz * c + (ax * vy - ay * vx) * s + az * dot], axis=-1)


def test_rotate_is_rodrigues_bitwise():
    axis = np.array([0.3, -0.5, 0.2])
    axis /= np.linalg.norm(axis)
    assert np.array_equal(vec.rotate(V, axis, ANGLE), reference_rotate(V, axis, ANGLE))
    stacked = np.stack([V, W])  # two vector sets turned by the same angles
    assert np.array_equal(vec.rotate(stacked, axis, ANGLE), reference_rotate(stacked, axis, ANGLE))


@pytest.mark.parametrize("k", [0, 1, 2])
def test_coordinate_rotation_is_rodrigues_about_the_axis_bitwise(k):
    assert np.array_equal(vec.rotate_coordinate(V, k, ANGLE), reference_rotate(V, np.eye(3)[k], ANGLE))
    fixed = reference_rotate(V, np.eye(3)[k], np.full(ANGLE.shape, 0.7))
    assert np.array_equal(vec.rotate_coordinate(V, k, 0.7), fixed)


def test_coordinate_rotation_is_right_handed_and_keeps_lengths():
    e = np.eye(3)
    for k in range(3):
        # a quarter turn about e_k takes e_(k+1) to e_(k+2)
        turned = vec.rotate_coordinate(e[(k + 1) % 3], k, np.pi / 2)
        assert np.allclose(turned, e[(k + 2) % 3], atol=1e-15)
    lengths = np.linalg.norm(vec.rotate_coordinate(V, 1, ANGLE), axis=-1)
    assert np.allclose(lengths, np.linalg.norm(V, axis=-1), rtol=1e-14)


def test_cross_dot_norm_max_equal_numpy_bitwise():
    assert np.array_equal(vec.cross(V, W), np.cross(V, W))
    assert np.array_equal(vec.cross([0.0, 1.0, 0.0], V), np.cross([0.0, 1.0, 0.0], V))
    assert np.array_equal(vec.dot(V, W), np.sum(V * W, axis=-1))
    assert np.array_equal(vec.norm(V), np.linalg.norm(V, axis=-1))
    with_nan = V.copy()
    with_nan[0, 3, 1] = np.nan
    assert np.array_equal(vec.max_abs(with_nan), np.max(np.abs(with_nan), axis=-1), equal_nan=True)


def test_component_forms_equal_the_array_forms_bitwise():
    comps = tuple(np.moveaxis(V, -1, 0))
    c, s = np.cos(ANGLE), np.sin(ANGLE)
    axis = np.array([0.6, 0.0, -0.8])
    for k in range(3):
        assert np.array_equal(np.stack(vec.turn_coordinate(comps, k, c, s), -1),
                              reference_rotate(V, np.eye(3)[k], ANGLE))
    assert np.array_equal(np.stack(vec.turn_axis(comps, axis, c, s), -1), reference_rotate(V, axis, ANGLE))
    assert np.array_equal(np.stack(vec.cross_components(comps, tuple(np.moveaxis(W, -1, 0))), -1),
                          np.cross(V, W))


def test_root_wrap_equals_the_remainder_bitwise():
    q = np.concatenate([RNG.uniform(-2.0 * np.pi, 2.0 * np.pi, 10000),
                        [-2.0 * np.pi, -np.pi, 0.0, np.pi, 2.0 * np.pi, np.nan],
                        np.nextafter(np.pi, [0.0, 4.0]), np.nextafter(-np.pi, [-4.0, 0.0])])
    assert np.array_equal(_wrap(q), (q + np.pi) % (2.0 * np.pi) - np.pi, equal_nan=True)
