"""Body frames of the pinion and the gear, and the mesh-coupling vectors h (eq 6.17-6.18).

Pinion frame: the fixed axes, origin on the pinion axis at y = y_pc. Gear frame:
X_g = -Y_f, Y_g = +X_f (spin axis), Z_g = +Z_f, origin on the gear axis at (x_gc, 0, E).
In both frames y is the spin axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Rows are the gear frame's unit vectors in fixed coordinates.
GEAR_AXES = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class BodyMesh:
    """Mesh point and line of action in each body's frame.

    Attributes
    ----------
    r_pinion, l_pinion : ndarray, shape (..., 3)
        Mesh point [m] and unit line of action in the pinion frame.
    r_gear, l_gear : ndarray, shape (..., 3)
        The same in the gear frame.
    """

    r_pinion: np.ndarray
    l_pinion: np.ndarray
    r_gear: np.ndarray
    l_gear: np.ndarray


def pinion_origin(pinion_centre_y: float) -> np.ndarray:
    """Pinion body centre in the fixed frame [m]."""
    return np.array([0.0, pinion_centre_y, 0.0])


def gear_origin(gear_centre_x: float, offset: float) -> np.ndarray:
    """Gear body centre in the fixed frame [m]."""
    return np.array([gear_centre_x, 0.0, offset])


def to_body_frames(point: np.ndarray, line_of_action: np.ndarray, pinion_centre_y: float,
                   gear_centre_x: float, offset: float) -> BodyMesh:
    """Express fixed-frame mesh points and lines of action in both body frames.

    Parameters
    ----------
    point : ndarray, shape (..., 3)
        Mesh point(s) in the fixed frame [m].
    line_of_action : ndarray, shape (..., 3)
        Unit line(s) of action in the fixed frame, from the pinion into the gear.
    pinion_centre_y : float
        Axial position of the pinion body centre on the pinion axis [m].
    gear_centre_x : float
        Axial position of the gear body centre on the gear axis [m].
    offset : float
        Hypoid offset E [m].
    """
    point, loa = np.asarray(point, float), np.asarray(line_of_action, float)
    return BodyMesh(
        r_pinion=point - pinion_origin(pinion_centre_y),
        l_pinion=loa.copy(),
        r_gear=(point - gear_origin(gear_centre_x, offset)) @ GEAR_AXES.T,
        l_gear=loa @ GEAR_AXES.T,
    )


def mesh_vector(r_body: np.ndarray, l_body: np.ndarray) -> np.ndarray:
    """Mesh-coupling vector h_l = {L, R x L} of eq 6.17-6.18 in a body frame.

    ``lambda_j = L . (e_j x R) = e_j . (R x L)``: the displacement of the body's mesh point along
    L per unit rotation about axis j.

    Parameters
    ----------
    r_body : ndarray, shape (..., 3)
        Mesh point in the body frame [m].
    l_body : ndarray, shape (..., 3)
        Unit line of action in the body frame.

    Returns
    -------
    ndarray, shape (..., 6)
        h in the body DOF order (x, y, z, th_x, th_y, th_z) [-, -, -, m, m, m].
    """
    return np.concatenate([l_body, np.cross(r_body, l_body)], axis=-1)


def rigid_point_map(offset: np.ndarray) -> np.ndarray:
    """6x6 map from (u, theta) at a reference point to (u, theta) at reference + offset.

    Small rotations: u_p = u + theta x r = u - [r]x theta.

    Parameters
    ----------
    offset : ndarray, shape (3,)
        Vector r from the reference point to the point [m].

    Returns
    -------
    ndarray, shape (6, 6)
        [-] on the translations and rotations, [m] in the rotation-to-translation block.
    """
    rx, ry, rz = np.asarray(offset, dtype=float)
    skew = np.array([[0.0, -rz, ry], [rz, 0.0, -rx], [-ry, rx, 0.0]])
    out = np.eye(6)
    out[:3, 3:] = -skew
    return out


def frame_rotation_map(rotation: np.ndarray) -> np.ndarray:
    """6x6 map of (u, theta) from the fixed frame into a body frame.

    Parameters
    ----------
    rotation : ndarray, shape (3, 3)
        Columns are the body axes expressed in the fixed frame (e.g. the gear frame
        X_g = -Y_f, Y_g = X_f, Z_g = Z_f, which is ``GEAR_AXES.T``) [-].

    Returns
    -------
    ndarray, shape (6, 6)
        blockdiag(R^T, R^T) [-].
    """
    R = np.asarray(rotation, dtype=float)
    if R.shape != (3, 3) or not np.allclose(R.T @ R, np.eye(3), atol=1e-10):
        raise ValueError(f"rotation: expected an orthonormal 3x3 matrix, got {R}")
    out = np.zeros((6, 6))
    out[:3, :3] = out[3:, 3:] = R.T
    return out
