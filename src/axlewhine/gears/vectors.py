"""Vector algebra of the tooth-contact kernels on stacks of 3-vectors (last axis), without numpy's
generic overhead (axis normalization, moveaxis, stacking): Rodrigues' rotation, the plane
rotation about a coordinate axis and the cross product, each with the same floating-point
operations as the general form, so that the flank grids (whose bytes key the solid-compliance
cache) and the TCA stay bitwise equal."""

from __future__ import annotations

import numpy as np


def rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotate vectors about a unit axis through the origin (Rodrigues).

    Parameters
    ----------
    v : ndarray, shape (..., 3)
        Vectors.
    axis : ndarray, shape (3,) or (..., 3)
        Unit rotation axis.
    angle : ndarray, shape (...)
        Right-handed rotation angle [rad].
    """
    c, s = np.cos(angle), np.sin(angle)
    axis = np.asarray(axis)
    out = np.empty(np.broadcast_shapes(v.shape, axis.shape, np.shape(c) + (3,)))
    out[..., 0], out[..., 1], out[..., 2] = turn_axis((v[..., 0], v[..., 1], v[..., 2]), axis, c, s)
    return out


def rotate_coordinate(v: np.ndarray, k: int, angle: np.ndarray) -> np.ndarray:
    """``rotate(v, e_k, angle)`` about the coordinate axis k (0, 1, 2: x, y, z) as a plane
    rotation of the other two components: the same arithmetic as Rodrigues' formula without
    its zero terms (equal to it bitwise, but for the sign of an exact zero).

    Parameters
    ----------
    v : ndarray, shape (..., 3)
        Vectors.
    k : int
        Index of the rotation axis.
    angle : ndarray, shape (...)
        Right-handed rotation angle [rad].
    """
    c, s = np.cos(angle), np.sin(angle)
    out = np.empty(np.broadcast_shapes(v.shape, np.shape(c) + (3,)))
    out[..., 0], out[..., 1], out[..., 2] = turn_coordinate((v[..., 0], v[..., 1], v[..., 2]), k, c, s)
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``numpy.cross`` of 3-vectors on the last axis (broadcast), without its axis handling
    (the same products and differences: equal bitwise)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``numpy.sum(a * b, axis=-1)`` of 3-vectors, the products summed in its order (equal
    bitwise) without the reduction's per-row overhead."""
    return (a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]) + a[..., 2] * b[..., 2]


def norm(v: np.ndarray) -> np.ndarray:
    """``numpy.linalg.norm(v, axis=-1)`` of 3-vectors (equal bitwise: the squares summed in
    its order)."""
    return np.sqrt(dot(v, v))


def max_abs(v: np.ndarray) -> np.ndarray:
    """``numpy.max(numpy.abs(v), axis=-1)`` of 3-vectors (NaN where a component is NaN)."""
    return np.maximum(np.maximum(np.abs(v[..., 0]), np.abs(v[..., 1])), np.abs(v[..., 2]))


# Component forms: a vector field as its (x, y, z) arrays, each contiguous, the cosine and sine
# of the angle given (shared by the vectors turned together); the arithmetic of the forms above.


def turn_coordinate(v: tuple, k: int, c: np.ndarray, s: np.ndarray) -> tuple:
    """The plane rotation of the components v = (x, y, z) about the coordinate axis k (0, 1,
    2: x, y, z), c and s the cosine and sine of the angle (the arithmetic of
    :func:`rotate_coordinate`)."""
    i, j = (k + 1) % 3, (k + 2) % 3
    out = [None] * 3
    out[i] = v[i] * c - v[j] * s
    out[j] = v[j] * c + v[i] * s
    out[k] = v[k] * c + v[k] * (1.0 - c)
    return tuple(out)


def turn_axis(v: tuple, axis: np.ndarray, c: np.ndarray, s: np.ndarray) -> tuple:
    """The rotation of the components v = (x, y, z) about a unit axis (3,) or (..., 3), c and s
    the cosine and sine of the angle (Rodrigues, the arithmetic of :func:`rotate`)."""
    ax, ay, az = axis[..., 0], axis[..., 1], axis[..., 2]
    vx, vy, vz = v
    dot = (ax * vx + ay * vy + az * vz) * (1.0 - c)
    return (vx * c + (ay * vz - az * vy) * s + ax * dot,
            vy * c + (az * vx - ax * vz) * s + ay * dot,
            vz * c + (ax * vy - ay * vx) * s + az * dot)


def cross_components(a: tuple, b: tuple) -> tuple:
    """``cross(a, b)`` of the components a = (x, y, z), b = (x, y, z)."""
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
