"""Pitch-cone mesh model (eq 2.1-2.4): mean mesh point and line of action from blank data.

Fixed frame f: Y_f along the pinion axis (the pinion spins about +Y_f in forward drive), the
gear axis parallel to X_f through (0, 0, E), Z_f along the common perpendicular.

The mesh point follows eq 2.2; the test checks its distances from both axes. The line of action
follows eq 2.4: a pressure-angle tilt ``sin(phi)`` along ``c``, the normal of the pitch plane of
the relative motion (the plane of both bodies' velocities at R, which holds the sliding velocity),
plus ``cos(phi)`` times an in-plane unit vector ``u`` perpendicular to the tooth's lengthwise
direction,

    n = sin(phi) c + cos(phi) (k1 cos(beta_P) a + k2 sin(beta_P) b),

with ``a`` the circumferential and ``b`` the cone-generator direction of the pinion at R.
Verified choice (the spec marks Table 2.1 as "verify"): the two flanks of one tooth differ by the
sign of ``u``, i.e. by flipping *both* k1 and k2; the transcribed LH rows, (1, 1) drive and
(1, -1) coast, flip only one and describe two different hands. The equation of meshing
n . v12 = 0 at the pitch point holds only for k1 k2 = -1 in this frame (pinion below the gear
axis, mean point at +x), the left-hand pinion of Gleason's below-centre layout; there the drive
flank is (k1, k2) = (-1, 1) with the concave pressure angle and the coast flank (1, -1) with the
convex one (the table's reverse row). A right-hand pinion is the mirror image x -> -x, in which
forward rotation loads the mirror of the left-hand coast flank (convex), as Table 2.1 says.
Tests check |n| = 1, the conjugacy (lambda_g / lambda_p equal for both flanks) and the cone radii.

Finding (recorded, not altered): eq 2.2 is the tangency branch whose two pitch apexes lie beyond
R (set A: pinion apex at y = 0.324 m, gear apex at x = 0.101 m) and whose outward cone normals
coincide at R; Gleason's layout has the apexes near the crossing point. The mesh point's radii
and the line of action (conjugate at R) are what the dynamics uses, and both check out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Tolerance (rad) on gamma_P + gamma_G = pi/2 for a zero-offset (spiral bevel) pair.
BEVEL_ANGLE_TOL = 1e-5


@dataclass(frozen=True)
class PitchConeMesh:
    """Mean mesh point and line of action in the fixed frame.

    Attributes
    ----------
    point : ndarray, shape (3,)
        Mean mesh point R [m].
    line_of_action : ndarray, shape (3,)
        Unit normal L at R, pointing from the pinion flank into the gear.
    pinion_radius : float
        Distance of R from the pinion axis [m] (the pinion mean pitch radius it implies).
    gear_radius : float
        Distance of R from the gear axis [m].
    pressure_angle : float
        Pressure angle of the loaded flank [rad].
    flank : str
        Loaded pinion flank, ``"concave"`` or ``"convex"``.
    """

    point: np.ndarray
    line_of_action: np.ndarray
    pinion_radius: float
    gear_radius: float
    pressure_angle: float
    flank: str


def mesh_point(offset: float, gear_pitch_radius: float, pinion_pitch_angle: float,
               gear_pitch_angle: float) -> np.ndarray:
    """Mean mesh point R of eq 2.2 in the fixed frame (left-hand pinion layout).

    Parameters
    ----------
    offset : float
        Hypoid offset E [m], >= 0 (gear axis above the pinion axis).
    gear_pitch_radius : float
        Gear mean pitch radius R_G [m].
    pinion_pitch_angle, gear_pitch_angle : float
        Pitch angles gamma_P, gamma_G [rad].

    Returns
    -------
    ndarray, shape (3,)
        R [m].
    """
    if offset < 0.0:
        raise ValueError(f"offset E = {offset} m: expected >= 0 (gear axis above the pinion)")
    if gear_pitch_radius <= 0.0:
        raise ValueError(f"gear pitch radius = {gear_pitch_radius} m: expected > 0")
    g_p, g_g = pinion_pitch_angle, gear_pitch_angle
    q = np.cos(g_p) ** 2 - np.sin(g_g) ** 2
    if offset == 0.0:
        if abs(g_p + g_g - np.pi / 2) > BEVEL_ANGLE_TOL:
            raise ValueError(
                f"pitch angles {g_p} + {g_g} rad with zero offset: a spiral bevel pair needs "
                f"gamma_P + gamma_G = pi/2 (within {BEVEL_ANGLE_TOL} rad)")
        # Limit E -> 0 of eq 2.2: both apexes at the origin.
        return np.array([gear_pitch_radius * np.tan(g_p), gear_pitch_radius, 0.0])
    if q <= 0.0:
        raise ValueError(
            f"pitch angles gamma_P = {g_p}, gamma_G = {g_g} rad: cos^2(gamma_P) - sin^2(gamma_G) "
            f"= {q:.3e} must be > 0 for an offset pair (pitch angles sum below pi/2)")
    s = np.sqrt(q)
    return np.array([
        gear_pitch_radius * np.tan(g_g) - offset * np.sin(g_g) / s,
        gear_pitch_radius * np.sin(g_p) / np.cos(g_g),
        offset - gear_pitch_radius * s / np.cos(g_g),
    ])


def _flank_normal(point: np.ndarray, pinion_pitch_angle: float, pinion_spiral_angle: float,
                  pressure_angle: float, k1: int, k2: int, apex_beyond: bool) -> np.ndarray:
    """Eq 2.4 normal for coefficients (k1, k2), pointing from the gear into the pinion.

    Eq 2.2 is the tangency of pitch cones whose apexes lie beyond R (set A: pinion apex at
    y = 0.324 m, gear apex at x = 0.101 m), and eq 2.4 is written for that orientation. The
    zero-offset limit of a spiral bevel pair has its apexes at the crossing point instead; there
    the cone normal and generator follow with gamma_P -> -gamma_P (``apex_beyond=False``).
    """
    r_p = np.hypot(point[0], point[2])
    cos_t, sin_t = -point[0] / r_p, -point[2] / r_p   # theta_P of eq 2.4, from R itself
    g_p = pinion_pitch_angle if apex_beyond else -pinion_pitch_angle
    b_p, phi = pinion_spiral_angle, pressure_angle
    cone = np.array([cos_t * np.cos(g_p), -np.sin(g_p), sin_t * np.cos(g_p)])
    circ = np.array([-sin_t, 0.0, cos_t])
    gen = np.array([np.sin(g_p) * cos_t, np.cos(g_p), np.sin(g_p) * sin_t])
    return np.sin(phi) * cone + np.cos(phi) * (k1 * np.cos(b_p) * circ + k2 * np.sin(b_p) * gen)


def pitch_cone_mesh(offset: float, gear_pitch_radius: float, pinion_pitch_angle: float,
                    gear_pitch_angle: float, pinion_spiral_angle: float,
                    pressure_angle_concave: float, pressure_angle_convex: float,
                    pinion_hand: str = "left", direction: str = "drive") -> PitchConeMesh:
    """Mean mesh point and line of action of a hypoid pair from its blank data.

    Parameters
    ----------
    offset : float
        Hypoid offset E [m].
    gear_pitch_radius : float
        Gear mean pitch radius [m].
    pinion_pitch_angle, gear_pitch_angle : float
        Pitch angles [rad].
    pinion_spiral_angle : float
        Pinion mean spiral angle beta_P [rad].
    pressure_angle_concave, pressure_angle_convex : float
        Pressure angles of the pinion concave and convex flanks [rad].
    pinion_hand : {"left", "right"}
        Pinion hand of spiral.
    direction : {"drive", "coast"}
        Forward (drive) or reverse (coast) loading at forward rotation (+Y_f).

    Returns
    -------
    PitchConeMesh
    """
    if pinion_hand not in ("left", "right"):
        raise ValueError(f"pinion hand = {pinion_hand!r}: expected 'left' or 'right'")
    if direction not in ("drive", "coast"):
        raise ValueError(f"direction = {direction!r}: expected 'drive' or 'coast'")
    for name, phi in (("concave", pressure_angle_concave), ("convex", pressure_angle_convex)):
        if not 0.0 < phi < np.pi / 2:
            raise ValueError(f"pressure angle ({name}) = {phi} rad: expected in (0, pi/2)")
    point = mesh_point(offset, gear_pitch_radius, pinion_pitch_angle, gear_pitch_angle)
    # Left-hand layout: drive loads the concave flank (-1, 1), coast the convex one (1, -1).
    # The right-hand pinion is the mirror x -> -x (concavity is kept by a mirror): forward drive
    # there loads the mirror of the left-hand coast flank, the convex one (Table 2.1).
    lh_direction = direction if pinion_hand == "left" else ("coast" if direction == "drive" else "drive")
    if lh_direction == "drive":
        flank, phi, k1, k2 = "concave", pressure_angle_concave, -1, 1
    else:
        flank, phi, k1, k2 = "convex", pressure_angle_convex, 1, -1
    loa = -_flank_normal(point, pinion_pitch_angle, pinion_spiral_angle, phi, k1, k2,
                         apex_beyond=offset > 0.0)
    if pinion_hand == "right":
        mirror = np.array([-1.0, 1.0, 1.0])
        point, loa = point * mirror, loa * mirror
    return PitchConeMesh(
        point=point,
        line_of_action=loa,
        pinion_radius=float(np.hypot(point[0], point[2])),
        gear_radius=float(np.hypot(point[1], point[2] - offset)),
        pressure_angle=float(phi),
        flank=flank,
    )
