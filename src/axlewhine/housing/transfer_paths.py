"""Transfer paths into the housing: each bearing's force components, one path each.

The housing response is linear in the 24 loads of the four bearing seats, so splitting the
bearing forces into parts that sum to them splits every response (basis coordinates, nose
acceleration, microphone pressures) into parts that sum to the whole. A path is one bearing and
one direction of its body axes (horizontal Fx, axial Fy, vertical Fz: the 12 paths of 4 bearings
x 3 directions), and a thirteenth to sixteenth path holds each bearing's moments (Mx, My, Mz),
which the bearings also pass to their seats; together the 16 paths are the whole load.
"""

from __future__ import annotations

import numpy as np

#: Force directions of a path, body axes (as the bearing forces' first three components).
DIRECTIONS = ("horizontal", "axial", "vertical")
#: Path names: bearing k and direction, then each bearing's moments.
PATHS = tuple(f"bearing{k + 1}_{d}" for k in range(4) for d in DIRECTIONS) + tuple(
    f"bearing{k + 1}_moment" for k in range(4))


def path_forces(bearing_forces: np.ndarray) -> np.ndarray:
    """The bearing forces split into the :data:`PATHS`: path k keeps only its components.

    Parameters
    ----------
    bearing_forces : numpy.ndarray
        Complex (..., 4, 6) forces and moments of bearings 1-4, body axes [N, N m].

    Returns
    -------
    numpy.ndarray
        Complex (16, ..., 4, 6); the sum over the first axis is ``bearing_forces``.
    """
    f = np.asarray(bearing_forces)
    if f.shape[-2:] != (4, 6):
        raise ValueError(f"bearing_forces: expected shape (..., 4, 6), got {f.shape}")
    masks = np.zeros((len(PATHS), 4, 6))
    for k in range(4):
        for j in range(3):
            masks[3 * k + j, k, j] = 1.0
        masks[12 + k, k, 3:] = 1.0
    return masks.reshape((len(PATHS),) + (1,) * (f.ndim - 2) + (4, 6)) * f[None]
