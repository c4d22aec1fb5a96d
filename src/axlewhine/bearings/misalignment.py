"""Mesh misalignments from the static shaft-bearing deflections (the seam to the contact stage).

The tooth contact analysis takes assembly errors of the gear pair as Gleason-type misalignments:
Delta E (offset), Delta H (pinion axial), Delta Q (gear axial) and Delta Sigma (shaft angle).
They follow from the static motion of each body's axis at the axial position of the mesh point
(the beam node under the mesh load, which includes shaft bending), expressed in the fixed frame:

- Delta E = t_g,z - t_p,z: the gear axis rising relative to the pinion axis enlarges the offset;
- Delta H = t_p,y - t_g,y: the pinion moving along +Y_f, away from the gear axis;
- Delta Q = t_g,x - t_p,x: the gear moving along +X_f, the side of gear set A's mesh point;
- Delta Sigma = th_p,z - th_g,z: the shaft angle between +Y_f and +X_f grows (the rotated axes
  are Y - th_p,z X and X + th_g,z Y, whose angle is pi/2 + th_p,z - th_g,z to first order).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from axlewhine.frames import GEAR_AXES


@dataclass(frozen=True)
class MeshMisalignment:
    """Mesh misalignments.

    Attributes
    ----------
    delta_e : float
        Offset change [m].
    delta_h : float
        Pinion axial displacement [m].
    delta_q : float
        Gear axial displacement [m].
    delta_sigma : float
        Shaft angle change [rad].
    """

    delta_e: float
    delta_h: float
    delta_q: float
    delta_sigma: float


def mesh_misalignments(pinion_axis_motion: np.ndarray, gear_axis_motion: np.ndarray) -> MeshMisalignment:
    """Misalignments from the axis motion of both bodies at their mesh-point nodes.

    Parameters
    ----------
    pinion_axis_motion : ndarray, shape (6,)
        (u_x, u_y, u_z, th_x, th_y, th_z) of the pinion axis at the mesh node, pinion frame
        [m, rad].
    gear_axis_motion : ndarray, shape (6,)
        The same for the gear axis, gear frame [m, rad].

    Returns
    -------
    MeshMisalignment
    """
    p = np.asarray(pinion_axis_motion, dtype=float)
    g = np.asarray(gear_axis_motion, dtype=float)
    if p.shape != (6,) or g.shape != (6,):
        raise ValueError(f"axis motions of shapes {p.shape}, {g.shape}: expected (6,) each")
    t_g, th_g = GEAR_AXES.T @ g[:3], GEAR_AXES.T @ g[3:]
    return MeshMisalignment(delta_e=float(t_g[2] - p[2]), delta_h=float(p[1] - t_g[1]),
                        delta_q=float(t_g[0] - p[0]), delta_sigma=float(p[5] - th_g[2]))
