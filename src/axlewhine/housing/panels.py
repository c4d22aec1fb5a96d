"""Named skin panels of a differential carrier, from the skin's coordinates in the fixed frame.

The panels an NVH engineer names on a carrier, found from the carrier's axes and a few radii
(so they map onto any housing that has a pinion nose along +Y and a bowl and axle tubes about
the gear axis, parallel to X at height ``offset``), not from mesh tags:

- ``tubes``: the axle tubes and their mounting faces, beyond the bowl's end walls;
- ``ribs``: the flat end walls that carry the differential bearing bosses (ribbed on real
  carriers), inside the bowl's outer radius about the gear axis;
- ``nose``: the pinion nose and its flange: within the nose radius (flange or fillet included)
  of the pinion axis on the front of the bowl, and all of the skin in front of the bowl's shell
  (y > its outer radius);
- ``cover``: the rear half of the bowl's shell (y < 0), where a carrier's bolted cover sits;
- ``bowl``: the front half of the bowl's shell (y >= 0) outside the nose.
"""

from __future__ import annotations

import numpy as np

#: Panel names, in the order of their indices.
PANELS = ("nose", "bowl", "cover", "ribs", "tubes")


def skin_panels(points: np.ndarray, *, offset: float, bowl_centre_x: float, bowl_half_length: float,
                bowl_outer_radius: float, nose_radius: float, end_wall_thickness: float) -> np.ndarray:
    """Panel index (into :data:`PANELS`) of each skin point.

    Parameters
    ----------
    points : numpy.ndarray
        Skin points in the fixed frame [m], (n, 3).
    offset : float
        Height of the gear axis above the pinion axis [m].
    bowl_centre_x : float
        x of the bowl's centre on the gear axis [m].
    bowl_half_length : float
        Half the bowl's inner length between its end walls [m].
    bowl_outer_radius : float
        Outer radius of the bowl's shell about the gear axis [m].
    nose_radius : float
        Radius about the pinion axis within which the skin belongs to the nose (its outer radius,
        flange or fillet included) [m].
    end_wall_thickness : float
        Thickness of the end walls [m].

    Returns
    -------
    numpy.ndarray
        Integer labels, (n,).
    """
    p = np.asarray(points, dtype=float)
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    dx = np.abs(x - bowl_centre_x)
    r_gear = np.hypot(y, z - offset)
    r_pinion = np.hypot(x, z)
    tol = 1e-3 * bowl_outer_radius
    labels = np.where(y >= 0.0, PANELS.index("bowl"), PANELS.index("cover"))
    wall = (dx > bowl_half_length) & (r_gear < bowl_outer_radius - tol)
    labels[wall] = PANELS.index("ribs")
    labels[(dx > bowl_half_length + end_wall_thickness + tol)] = PANELS.index("tubes")
    nose = (y > 0.0) & (r_pinion <= nose_radius + tol) & (r_gear > bowl_outer_radius - tol)
    labels[nose | (y > bowl_outer_radius + tol)] = PANELS.index("nose")
    return labels.astype(int)
