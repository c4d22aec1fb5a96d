"""Universal-joint coupling of the propeller shaft end to the pinion (eq 6.26-6.27).

The joint is a translational spring K_coup in the two lateral directions between the shaft end
node and the pinion point at the joint, a lever L along the pinion axis from the pinion mass
centre; it passes no bending moment (the joint's hinges). In the project's right-handed frame a
small pinion rotation moves that point by theta x (L e_y) = L (theta_x e_z - theta_z e_x), so

    F_x = K_coup (x_s - x_p + L th_pz),   F_z = K_coup (z_s - z_p - L th_px)

are the forces on the pinion at the joint (opposite on the shaft), and r x F gives the moments
about the pinion centre M_x = L F_z, M_z = -L F_x.

Eq 6.26-6.27 print -L theta_z in F_x and M_z = F_x L: the same joint with theta_z measured the
other way; the z-equation is identical. The stiffness is K_coup Bᵀ B of the relative motion B q.
"""

from __future__ import annotations

import numpy as np

__all__ = ["UJOINT_DOFS", "ujoint_kinematics", "ujoint_stiffness"]

#: Coordinate order of the 6 x 6 joint matrices.
UJOINT_DOFS = ("x_s", "z_s", "x_p", "z_p", "th_px", "th_pz")


def ujoint_kinematics(lever: float) -> np.ndarray:
    """Relative joint motion [dx, dz] = B q for q in :data:`UJOINT_DOFS` order.

    Parameters
    ----------
    lever : float
        Signed distance L [m] along +y from the pinion mass centre to the joint (positive when
        the shaft leaves the pinion towards +y, as in the project's layout).

    Returns
    -------
    numpy.ndarray
        B, shape (2, 6) [-, m].
    """
    if not np.isfinite(lever):
        raise ValueError(f"lever must be a finite distance [m], got {lever}")
    return np.array([[1.0, 0.0, -1.0, 0.0, 0.0, lever],
                     [0.0, 1.0, 0.0, -1.0, -lever, 0.0]])


def ujoint_stiffness(coupling_stiffness: float, lever: float) -> np.ndarray:
    """Stiffness K_coup Bᵀ B of the universal joint in :data:`UJOINT_DOFS` order.

    Parameters
    ----------
    coupling_stiffness : float
        Lateral joint stiffness K_coup [N/m], >= 0.
    lever : float
        Joint position along +y from the pinion mass centre [m].

    Returns
    -------
    numpy.ndarray
        Symmetric positive semi-definite (6, 6) [N/m, N, N m/rad].
    """
    if not (np.isfinite(coupling_stiffness) and coupling_stiffness >= 0):
        raise ValueError(f"coupling_stiffness must be a finite stiffness >= 0 N/m, got "
                         f"{coupling_stiffness}")
    B = ujoint_kinematics(lever)
    return coupling_stiffness * B.T @ B
