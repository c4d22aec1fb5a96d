"""Hypoid blank data and the derived cone geometry used to cut and mesh the tooth flanks.

Fixed frame f (shared by all stages): the pinion spins about +Y_f through the origin, the gear axis
runs through (0, 0, E) along ``a_g = (sin S, cos S, 0)`` (S the shaft angle; S = pi/2 puts it along
+X_f as in the project layout) and the gear turns about ``-a_g`` when the pinion turns about +Y_f.
Blank coordinates of a flank point: cone distance ``L`` (along the pitch-cone generator from the
apex) and height ``h`` above the pitch cone (positive toward the tooth tip).

Choices where the source is silent (documented defaults, proposed as config keys):
working depth 1.7 mean normal modules, gear addendum 0.22 of the working depth (hypoid gears carry
a short gear addendum; Gleason's ``c1 = 0.21 + 0.29 (N1/N2)^2`` gives 0.226 for 10x43), face-milled
cutter radius 0.1143 m (a 9-inch cutter), face-hobbed cutter radius 0.088 m with 5 blade groups.
Face-milled teeth have tapered depth (all cones through the apex, depth proportional to ``L``),
face-hobbed teeth uniform depth.

Pitch cones of an offset pair (``pitch_apexes``): the mean point R is where both pitch cones touch
the plane of the two bodies' velocities, and with the table's radii there are two such points,
about 3 deg either side of the plane through the pinion axis parallel to the gear axis. Eq 2.2
gives the one whose apexes lie beyond R (``"beyond"``: set A's pinion apex at y = 0.324 m, gear
apex at x = 0.101 m, the gear cone of internal type); Gleason's axle layout has both apexes near
the crossing point (``"crossing"``: y = 0.0075 m and x = -0.004 m). The same relative motion, but a
different contact geometry: at R the limit normal of the relative motion (``n . K = 0``,
``K = w1 x v2 - w2 x v1``, where the two roots of the equation of meshing merge) makes 24.8 deg with
the pitch plane on the beyond branch, within 2 deg of a 23 deg coast flank, and 1.2 deg on the
crossing branch, where both flanks of 20-23 deg are regular. Closed form (from the cone data)::

    tan(alpha_lim) = -tan(d1) tan(d2) (A1 sin(b1) - s A2 sin(b2))
                     / (cos(zeta) (A2 tan(d2) + s A1 tan(d1)))

(s = +1 crossing, -1 beyond; d pitch angles, A mean cone distances, b spiral angles, zeta the
angle between the generators; Litvin & Fuentes' envelope of contact lines on the generating
surface, ``f_phi = 0``). With s = +1 it is the limit pressure angle of ISO 23509 (tests check
both); set A there: -1.18 deg, and ISO's limit radius of curvature 0.140 m against the 0.1143 m
face-milling cutter. The crossing point is solved at the table's pitch radii of both members
and the pinion pitch angle; the gear pitch angle follows from the tangency.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

import numpy as np

from axlewhine.gears.pitch_cone import mesh_point
from axlewhine.gears.vectors import norm

METHODS = ("face_milled", "face_hobbed")
#: Tangency branches of the pitch cones of an offset pair (see the module docstring).
PITCH_APEXES = ("beyond", "crossing")


@dataclass(frozen=True)
class HypoidBlank:
    """Blank data of a hypoid (or spiral bevel) pair and the cutting choices of its gear.

    Attributes
    ----------
    pinion_teeth, gear_teeth : int
        Tooth numbers N1, N2.
    offset : float
        Hypoid offset E [m] (gear axis above the pinion axis), >= 0.
    gear_pitch_radius : float
        Gear mean pitch radius R_G [m].
    pinion_pitch_angle, gear_pitch_angle : float
        Pitch angles [rad].
    gear_spiral_angle : float
        Gear mean spiral angle [rad] (the pinion's follows from the conjugate pinion).
    pinion_face_width, gear_face_width : float
        Face widths [m].
    pressure_angle_concave, pressure_angle_convex : float
        Pressure angles of the pinion concave and convex flanks [rad] (the mating gear flanks,
        convex and concave, carry the same angles).
    method : {"face_milled", "face_hobbed"}
        Gear cutting method.
    cutter_radius : float
        Cutter (blade) radius at the mean point [m].
    blade_groups : int
        Blade groups of the face-hobbing cutter (unused for face milling).
    working_depth : float
        Working depth at the mean point [m].
    gear_addendum : float
        Gear addendum at the mean point [m].
    shaft_angle : float
        Shaft angle S [rad] (pi/2 for the axle layout).
    pitch_apexes : {"beyond", "crossing"}
        Tangency branch of the pitch cones of an offset pair: eq 2.2's (apexes beyond R) or
        Gleason's layout (apexes near the crossing point); unused at zero offset.
    pinion_pitch_radius : float or None
        Pinion mean pitch radius [m]; needed for ``"crossing"`` with an offset.
    """

    pinion_teeth: int
    gear_teeth: int
    offset: float
    gear_pitch_radius: float
    pinion_pitch_angle: float
    gear_pitch_angle: float
    gear_spiral_angle: float
    pinion_face_width: float
    gear_face_width: float
    pressure_angle_concave: float
    pressure_angle_convex: float
    method: str = "face_milled"
    cutter_radius: float = 0.1143
    blade_groups: int = 5
    working_depth: float = 0.011
    gear_addendum: float = 0.0024
    shaft_angle: float = np.pi / 2
    pitch_apexes: str = "beyond"
    pinion_pitch_radius: float | None = None

    def __post_init__(self) -> None:
        positive = ("gear_pitch_radius", "pinion_face_width", "gear_face_width", "cutter_radius",
                    "working_depth", "gear_addendum")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} = {getattr(self, name)}: expected > 0 (SI units)")
        if self.pinion_teeth < 1 or self.gear_teeth < 1:
            raise ValueError(f"tooth numbers {self.pinion_teeth}, {self.gear_teeth}: expected >= 1")
        if self.offset < 0.0:
            raise ValueError(f"offset = {self.offset} m: expected >= 0")
        if self.method not in METHODS:
            raise ValueError(f"method = {self.method!r}: expected one of {METHODS}")
        if self.gear_addendum >= self.working_depth:
            raise ValueError(f"gear_addendum = {self.gear_addendum} m: expected below the working "
                             f"depth {self.working_depth} m")
        for name in ("pressure_angle_concave", "pressure_angle_convex"):
            if not 0.0 < getattr(self, name) < np.pi / 2:
                raise ValueError(f"{name} = {getattr(self, name)} rad: expected in (0, pi/2)")
        if self.offset > 0.0 and abs(self.shaft_angle - np.pi / 2) > 1e-12:
            raise ValueError(f"shaft_angle = {self.shaft_angle} rad with offset {self.offset} m: "
                             "offset pairs are supported at pi/2 only")
        if self.offset == 0.0 and abs(self.pinion_pitch_angle + self.gear_pitch_angle
                                      - self.shaft_angle) > 1e-5:
            raise ValueError(f"pitch angles {self.pinion_pitch_angle} + {self.gear_pitch_angle} "
                             f"rad with zero offset: expected their sum = shaft angle "
                             f"{self.shaft_angle} rad (within 1e-5)")
        if self.pitch_apexes not in PITCH_APEXES:
            raise ValueError(f"pitch_apexes = {self.pitch_apexes!r}: expected one of "
                             f"{PITCH_APEXES}")
        if (self.offset > 0.0 and self.pitch_apexes == "crossing"
                and not (self.pinion_pitch_radius or 0.0) > 0.0):
            raise ValueError(f"pinion_pitch_radius = {self.pinion_pitch_radius}: expected > 0 m "
                             "for pitch_apexes 'crossing' with an offset")
        if self.method == "face_hobbed" and self.blade_groups < 1:
            raise ValueError(f"blade_groups = {self.blade_groups}: expected >= 1 for face hobbing")

    @property
    def ratio(self) -> float:
        """Gear turns per pinion turn, N1/N2 [-]."""
        return self.pinion_teeth / self.gear_teeth

    @property
    def gear_axis(self) -> np.ndarray:
        """Unit gear axis a_g in the fixed frame (the gear turns about -a_g)."""
        return np.array([np.sin(self.shaft_angle), np.cos(self.shaft_angle), 0.0])

    @property
    def gear_axis_point(self) -> np.ndarray:
        """Point (0, 0, E) of the gear axis [m]."""
        return np.array([0.0, 0.0, self.offset])

    @property
    def mean_normal_module(self) -> float:
        """Mean normal module of the gear, 2 R_G cos(beta_G) / N2 [m]."""
        return 2.0 * self.gear_pitch_radius * np.cos(self.gear_spiral_angle) / self.gear_teeth

    @property
    def pinion_spiral_cosine(self) -> float:
        """cos(beta_P) the tooth numbers need at the mean point [-].

        The pair's normal modules are equal, ``N1 m_n = 2 r_P cos(beta_P)`` with r_P the mean
        point's distance from the pinion axis (Y_f); above 1, the tooth numbers do not fit the
        pitch geometry (set A: 0.67, B: 0.89).
        """
        r = self.mean_point
        return self.pinion_teeth * self.mean_normal_module / (2.0 * float(np.hypot(r[0], r[2])))

    @functools.cached_property
    def mean_point(self) -> np.ndarray:
        """Mean point R of the pitch cones in the fixed frame [m] (eq 2.2, or the crossing-point
        branch ``crossing_mean_point``; apexes at 0 if E = 0)."""
        if self.offset > 0.0 and self.pitch_apexes == "crossing":
            return crossing_mean_point(self.offset, self.gear_pitch_radius,
                                       self.pinion_pitch_radius, self.pinion_pitch_angle)
        if self.offset > 0.0:
            return mesh_point(self.offset, self.gear_pitch_radius, self.pinion_pitch_angle,
                              self.gear_pitch_angle)
        cone = self.gear_pitch_radius / np.sin(self.gear_pitch_angle)
        g_p = self.pinion_pitch_angle
        return cone * np.array([np.sin(g_p), np.cos(g_p), 0.0])

    @property
    def pitch_plane_normal(self) -> np.ndarray:
        """Unit normal c of the pitch plane at R, pointing from the pinion toward the gear.

        For an offset pair the plane of both bodies' velocities at R (eq 2.4's plane of the
        relative motion); at zero offset the common tangent plane of the pitch cones, whose apexes
        are at the crossing point of the axes. Pressure angles are measured from this plane.
        """
        rm = self.mean_point
        radial = np.array([rm[0], 0.0, rm[2]])
        if self.offset > 0.0:
            c = np.cross(self.sliding_velocity(rm) + self.ratio * np.cross(
                -self.gear_axis, rm - self.gear_axis_point), np.cross(-self.gear_axis,
                                                                      rm - self.gear_axis_point))
        else:
            g_p = self.pinion_pitch_angle
            c = np.cos(g_p) * radial / np.linalg.norm(radial) - np.sin(g_p) * np.array([0, 1.0, 0])
        c = c / np.linalg.norm(c)
        return c if c @ radial > 0.0 else -c

    def gear_cone(self) -> "Cone":
        """Gear pitch cone: apex where the pitch plane meets the gear axis, normal -c at R."""
        return self._tangent_cone(self.gear_axis_point, self.gear_axis, -1.0)

    def pinion_cone(self) -> "Cone":
        """Pinion pitch cone: apex where the pitch plane meets the pinion axis, normal c at R."""
        return self._tangent_cone(np.zeros(3), np.array([0.0, 1.0, 0.0]), 1.0)

    def _tangent_cone(self, axis_point: np.ndarray, axis: np.ndarray, sign: float) -> "Cone":
        """Cone through R tangent to the pitch plane, outward normal ``sign * c`` at R.

        With the rounded table angles of an offset pair the cone angles differ slightly from the
        tabulated pitch angles (and the gear's may exceed pi/2: an internal-type cone).
        """
        rm, c = self.mean_point, self.pitch_plane_normal
        apex = axis_point + ((rm - axis_point) @ c) / (axis @ c) * axis
        d = rm - apex
        for direction in (axis, -axis):
            angle = np.arccos(np.clip(d @ direction / np.linalg.norm(d), -1.0, 1.0))
            radial = d - (d @ direction) * direction
            normal = np.cos(angle) * radial / np.linalg.norm(radial) - np.sin(angle) * direction
            if normal @ c * sign > 0.0:
                return Cone(apex=apex, axis=direction, angle=float(angle),
                            mean_cone_distance=float(np.linalg.norm(d)))
        raise RuntimeError("no pitch cone tangent to the pitch plane at R")

    def sliding_velocity(self, point: np.ndarray) -> np.ndarray:
        """Relative velocity v12 = v_pinion - v_gear per unit pinion speed at points [m/rad]."""
        point = np.asarray(point, float)
        v_p = np.cross([0.0, 1.0, 0.0], point)
        v_g = self.ratio * np.cross(-self.gear_axis, point - self.gear_axis_point)
        return v_p - v_g

    def depth_scale(self, cone_distance: np.ndarray, mean_cone_distance: float) -> np.ndarray:
        """Tooth depth relative to the mean point: L / A_m (tapered) or 1 (uniform) [-]."""
        if self.method == "face_milled":
            return np.asarray(cone_distance) / mean_cone_distance
        return np.ones_like(np.asarray(cone_distance, float))

    def depth_scale_slope(self, mean_cone_distance: float) -> float:
        """Derivative of ``depth_scale`` by the cone distance: 1 / A_m or 0 [1/m]."""
        return 1.0 / mean_cone_distance if self.method == "face_milled" else 0.0

    @classmethod
    def from_depth_factors(cls, *, method: str = "face_milled", cutter_radius: float | None = None,
                           working_depth_factor: float = 1.7, gear_addendum_fraction: float = 0.22,
                           **data) -> "HypoidBlank":
        """Blank whose tooth depths follow from its mean normal module.

        Parameters
        ----------
        method : {"face_milled", "face_hobbed"}
            Gear cutting method.
        cutter_radius : float, optional
            Cutter radius [m]; 0.1143 (face milled) or 0.088 (face hobbed) if None.
        working_depth_factor : float
            Working depth in mean normal modules [-].
        gear_addendum_fraction : float
            Gear addendum as a fraction of the working depth [-].
        **data
            The other fields of ``HypoidBlank`` (SI units, angles in rad) but ``working_depth``
            and ``gear_addendum``.
        """
        if cutter_radius is None:
            cutter_radius = 0.1143 if method == "face_milled" else 0.088
        blank = cls(method=method, cutter_radius=cutter_radius, **data)
        depth = working_depth_factor * blank.mean_normal_module
        return dataclasses.replace(blank, working_depth=depth,
                                   gear_addendum=gear_addendum_fraction * depth)


def crossing_mean_point(offset: float, gear_radius: float, pinion_radius: float,
                        pinion_pitch_angle: float) -> np.ndarray:
    """Mean point R of an offset pair whose pitch cones have their apexes near the crossing point.

    R lies at ``pinion_radius`` from the pinion axis and ``gear_radius`` from the gear axis, at
    the azimuth psi about the pinion axis where the plane of both velocities makes the pinion
    pitch angle with the pinion axis; of the two such azimuths (either side of psi = 0) the one
    whose pinion apex is nearer the crossing point.

    Parameters
    ----------
    offset : float
        Hypoid offset E [m], > 0.
    gear_radius, pinion_radius : float
        Mean pitch radii [m].
    pinion_pitch_angle : float
        Pinion pitch angle [rad].
    """
    from scipy.optimize import brentq  # here: most jobs read blanks but never solve for a mesh point

    e_y, e_x, g0 = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0]), np.array([0, 0, offset])

    def point(psi):
        z = pinion_radius * np.sin(psi)
        if gear_radius ** 2 <= (z - offset) ** 2:
            raise ValueError(f"pinion radius {pinion_radius} m, gear radius {gear_radius} m, "
                             f"offset {offset} m: expected the gear radius to exceed |z - E| at R")
        y = np.sqrt(gear_radius ** 2 - (z - offset) ** 2)
        r = np.array([pinion_radius * np.cos(psi), y, z])
        c = np.cross(np.cross(e_y, r), np.cross(e_x, r - g0))
        return r, c / np.linalg.norm(c)

    def excess(psi):
        return np.arcsin(abs(point(psi)[1][1])) - pinion_pitch_angle

    best = None
    for lo, hi in ((1e-9, np.pi / 3), (-np.pi / 3, -1e-9)):
        if excess(lo) * excess(hi) > 0.0:
            continue
        r, c = point(brentq(excess, lo, hi, xtol=1e-15, rtol=1e-15))
        apex = abs((r @ c) / c[1])
        if best is None or apex < best[0]:
            best = (apex, r)
    if best is None:
        raise ValueError(f"pinion pitch angle = {pinion_pitch_angle} rad: no mean point at radii "
                         f"{pinion_radius}, {gear_radius} m with offset {offset} m has it")
    return best[1]


@dataclass(frozen=True)
class Cone:
    """A pitch cone: apex, unit axis, half angle, and the mean point's cone distance.

    ``apex_radius`` generalises the cone to the pitch surface whose generator passes at that
    radius through the apex plane: zero for a cone; with a zero angle it is the pitch cylinder
    of a spur gear (L the axial coordinate, h the radius above the pitch radius), the spur limit
    of the solid sectors.

    Attributes
    ----------
    apex : ndarray, shape (3,)
        Apex [m] (on the axis).
    axis : ndarray, shape (3,)
        Unit axis from the apex into the cone.
    angle : float
        Half angle (pitch angle) [rad].
    mean_cone_distance : float
        Cone distance A_m of the mean point [m].
    apex_radius : float
        Radius of the pitch generator in the apex plane [m] (0 for a cone).
    """

    apex: np.ndarray
    axis: np.ndarray
    angle: float
    mean_cone_distance: float
    apex_radius: float = 0.0

    def blank_coordinates(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cone distance L and height h above the pitch cone of points [m] (body at rest)."""
        d = np.asarray(points) - self.apex
        axial = d @ self.axis
        radial = norm(d - axial[..., None] * self.axis) - self.apex_radius
        c, s = np.cos(self.angle), np.sin(self.angle)
        return axial * c + radial * s, radial * c - axial * s
