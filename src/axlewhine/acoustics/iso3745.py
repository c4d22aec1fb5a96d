"""The 20 microphone positions of ISO 3745 on a sphere enclosing the source (free field).

The array is the classic one of ISO 3745 Annex D (and of ISO 3744 for the upper hemisphere):
each position stands for an equal area of the sphere, three per zone at heights z/r = 0.15,
0.45, 0.75 and one at the pole in each hemisphere, the lower hemisphere being the point
reflection of the upper one. The tabulated two-digit direction cosines are normalised to the
unit sphere here.
"""

from __future__ import annotations

import numpy as np

_UPPER = np.array(
    [
        [-0.99, 0.00, 0.15],
        [0.50, -0.86, 0.15],
        [0.50, 0.86, 0.15],
        [-0.45, 0.77, 0.45],
        [-0.45, -0.77, 0.45],
        [0.89, 0.00, 0.45],
        [0.33, 0.57, 0.75],
        [-0.66, 0.00, 0.75],
        [0.33, -0.57, 0.75],
        [0.00, 0.00, 1.00],
    ]
)
UNIT_DIRECTIONS = np.vstack([_UPPER, -_UPPER]) / np.linalg.norm(np.vstack([_UPPER, -_UPPER]), axis=1)[:, None]


def microphone_positions(radius: float = 1.0, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """ISO 3745 microphone positions on a sphere.

    Parameters
    ----------
    radius : float
        Radius r of the measurement sphere in m (> 0; 1 m in the source).
    centre : tuple of float
        Centre of the sphere (the acoustic centre of the source) [m].

    Returns
    -------
    numpy.ndarray
        Positions [m], shape (20, 3).
    """
    if not radius > 0.0:
        raise ValueError(f"radius: expected > 0 m, got {radius}")
    return np.asarray(centre, dtype=float)[None, :] + radius * UNIT_DIRECTIONS
