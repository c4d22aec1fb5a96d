"""Pinion flank as the conjugate envelope of the gear flank, ease-off and assembly errors.

Relative motion of the offset axes (fixed frame): the pinion turns ``phi1`` about +Y_f, the gear
``phi2 = (N1/N2) phi1`` about ``u = -a_g`` through (0, 0, E). A gear flank point (rest position
``G0 + rho``, normal ``nu``) meets the pinion when the equation of meshing ``n . v12 = 0`` holds,
with ``v12 = e_y x r - (N1/N2) u x (r - G0)``. Written with Rodrigues' formula it is
``c1 cos(phi2) + c2 sin(phi2) + c0 = 0`` and is solved in closed form; the pinion point is the
contact point turned back by ``-phi1`` (Litvin & Fuentes, ch. 6: envelope to a family of surfaces).

Ease-off (pinion material removed along the normal, as a function of the pinion blank coordinates
``xi = L - A_m`` and ``eta = h``): ``delta = c_l xi^2 + c_p eta^2 + c_b xi eta``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.flank_grid import FlankGrid, blank_targets, solve_blank_points
from axlewhine.gears.gear_flank import (
    RIGHT_HAND,
    GearGenerator,
    _nearest_root,
    gear_generator,
    gear_side_sign,
    mean_normal_basis,
    parameter_spans,
)
from axlewhine.gears.vectors import cross, dot, rotate, rotate_coordinate

E_Y = np.array([0.0, 1.0, 0.0])
#: Fraction of the gear addendum that reaches the pinion flank (chosen: the last 15 % of the gear
#: tooth is taken by the tip edge break, which keeps the pinion grid off the undercut fold).
GEAR_TIP_REACH = 0.85
#: Largest meshing root ratio (see ``PinionGenerator.limit_ratio``) accepted at the mean point.
LIMIT_RATIO_MAX = 0.95


@dataclass(frozen=True)
class EaseOff:
    """Pinion ease-off ``delta = c_l xi^2 + c_p eta^2 + c_b xi eta`` [m].

    Attributes
    ----------
    lengthwise : float
        Lengthwise crowning coefficient c_l [1/m] (>= 0).
    profile : float
        Profile crowning coefficient c_p [1/m] (>= 0).
    bias : float
        Bias (twist) coefficient c_b [1/m].
    """

    lengthwise: float = 0.0
    profile: float = 0.0
    bias: float = 0.0

    def __post_init__(self) -> None:
        for name in ("lengthwise", "profile"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"ease-off {name} crowning = {getattr(self, name)} 1/m: "
                                 "expected >= 0 (material removed)")

    def __call__(self, xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """Material removed normal to the flank [m] at lengthwise xi and height eta [m]."""
        return self.lengthwise * xi ** 2 + self.profile * eta ** 2 + self.bias * xi * eta

    def gradient(self, xi: np.ndarray, eta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Derivatives d delta / d xi and d delta / d eta [-]."""
        return (2.0 * self.lengthwise * xi + self.bias * eta,
                2.0 * self.profile * eta + self.bias * xi)


@dataclass(frozen=True)
class Misalignment:
    """Assembly errors of the pair (Gleason's V-H-G-Sigma checks).

    Attributes
    ----------
    offset : float
        Delta E, gear axis moved along +Z_f (offset increase) [m].
    pinion_axial : float
        Delta H, pinion moved along +Y_f [m]. With the eq 2.2 mean point the pinion apex lies
        beyond R at +y, so +Y_f moves the pinion into mesh (mounting distance decrease); on the
        crossing branch (``HypoidBlank.pitch_apexes``) the apex lies below R and +Y_f moves it out.
    gear_axial : float
        Delta Q (Gleason G), gear moved along +a_g [m].
    shaft_angle : float
        Delta Sigma, shaft angle increase [rad] (gear turned about Z_f through (0, 0, E)).
    """

    offset: float = 0.0
    pinion_axial: float = 0.0
    gear_axial: float = 0.0
    shaft_angle: float = 0.0


def pinion_side_to_gear(side: str) -> str:
    """Gear flank mating a pinion flank: concave <-> convex."""
    if side not in ("concave", "convex"):
        raise ValueError(f"pinion flank side = {side!r}: expected 'concave' or 'convex'")
    return "convex" if side == "concave" else "concave"


@dataclass(frozen=True)
class PinionGenerator:
    """Conjugate pinion flank of one gear flank in the relative motion of the offset axes.

    Attributes
    ----------
    gear : GearGenerator
        Generator of the mating gear flank.
    ratio : float
        N1/N2 [-].
    gear_axis_point : ndarray, shape (3,)
        (0, 0, E) [m].
    spin : ndarray, shape (3,)
        Gear rotation axis u = -a_g.
    """

    gear: GearGenerator
    ratio: float
    gear_axis_point: np.ndarray
    spin: np.ndarray

    def contact_angle(self, params: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Gear rotation phi2 [rad] at which gear points meet the pinion; the gear point, normal."""
        c0, c1, c2, rho, nu = self._meshing_coefficients(params)
        return _nearest_root(c1, c2, c0), rho, nu

    def limit_ratio(self, params: np.ndarray) -> np.ndarray:
        """``|c0| / hypot(c1, c2)`` of the equation of meshing [-]: 1 where its two roots merge.

        There ``d(n . v12)/dphi = 0``: the normal is the limit normal of the relative motion and
        the envelope has an edge of regression (at zero offset the limit normal at the pitch
        point lies in the pitch plane, pressure angle 0).
        """
        c0, c1, c2, _, _ = self._meshing_coefficients(params)
        return np.abs(c0) / np.hypot(c1, c2)

    def _meshing_coefficients(self, params):
        r, nu = self.gear.surface(params)
        rho = r - self.gear_axis_point
        u, w2 = self.spin, self.ratio
        q = np.cross(E_Y, self.gear_axis_point)
        m0 = cross(rho, nu)
        u_nu, u_m0 = nu @ u, m0 @ u
        c0 = (q @ u) * u_nu + (E_Y @ u) * u_m0 - w2 * dot(nu, cross(u, rho))
        c1 = nu @ q - (q @ u) * u_nu + m0 @ E_Y - (E_Y @ u) * u_m0
        c2 = cross(u, nu) @ q + cross(u, m0) @ E_Y
        return c0, c1, c2, rho, nu

    def surface(self, params: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pinion flank points [m] and unit normals out of the pinion, pinion at rest."""
        phi2, rho, nu = self.contact_angle(params)
        turned = rotate(np.stack([rho, nu]), self.spin, phi2)
        turned[0] += self.gear_axis_point
        r, n = rotate_coordinate(turned, 1, -phi2 / self.ratio)
        return r, -n

    def points(self, params: np.ndarray) -> np.ndarray:
        """Pinion flank points only [m]."""
        return self.surface(params)[0]


def pinion_generator(blank: HypoidBlank, side: str, hand: float = RIGHT_HAND) -> PinionGenerator:
    """Generator of the pinion flank ``side`` conjugate to its mating gear flank.

    Parameters
    ----------
    blank : HypoidBlank
        Blank data.
    side : {"concave", "convex"}
        Pinion flank.
    hand : float
        Spiral direction sign of the gear at zero offset (see ``gear_generator``).
    """
    gear = gear_generator(blank, pinion_side_to_gear(side), hand)
    return PinionGenerator(gear=gear, ratio=blank.ratio, gear_axis_point=blank.gear_axis_point,
                           spin=-blank.gear_axis)


def pinion_flank_grid(blank: HypoidBlank, side: str, n_l: int = 21, n_h: int = 11,
                      hand: float = RIGHT_HAND) -> FlankGrid:
    """Conjugate pinion flank grid over the active flank (gear tip reach to pinion tip).

    Parameters
    ----------
    blank : HypoidBlank
        Blank data.
    side : {"concave", "convex"}
        Pinion flank.
    n_l, n_h : int
        Grid points lengthwise and in profile.
    hand : float
        Spiral direction sign of the gear at zero offset.
    """
    gen = pinion_generator(blank, side, hand)
    margin = float(gen.limit_ratio(np.zeros((1, 2)))[0])
    if margin > LIMIT_RATIO_MAX:
        raise _uncovered(blank, side, hand, f"its normal at the mean point is too close to the "
                         f"limit normal (meshing root ratio {margin:.3f} > {LIMIT_RATIO_MAX})")
    cone = blank.pinion_cone()
    cd, ht = blank_targets(cone, blank.pinion_face_width, -GEAR_TIP_REACH * blank.gear_addendum,
                           blank.working_depth - blank.gear_addendum,
                           lambda x: blank.depth_scale(x, cone.mean_cone_distance), n_l, n_h)
    try:
        params = solve_blank_points(gen.points, cone, cd, ht, *parameter_spans(blank))
    except (ValueError, RuntimeError) as err:
        raise _uncovered(blank, side, hand, f"the envelope does not cover the active pinion "
                         f"flank ({err})") from err
    pts, nrm = gen.surface(params)
    return FlankGrid(points=pts, normals=nrm, cone_distance=cd, height=ht, params=params,
                     member="pinion", side=side)


def _uncovered(blank: HypoidBlank, side: str, hand: float, why: str) -> ValueError:
    """The error of a pinion flank the conjugate envelope cannot give, naming the remedy: the
    tooth numbers when they do not fit the pitch geometry, else the pressure angle."""
    if blank.pinion_spiral_cosine > 1.0:
        return ValueError(
            f"tooth numbers {blank.pinion_teeth} x {blank.gear_teeth} do not fit the pitch "
            f"geometry: equal normal modules need cos(pinion spiral angle) = "
            f"{blank.pinion_spiral_cosine:.3f} > 1 at the mean point ({why}). Expected the "
            "tooth numbers of the pair (gear_sets.<set>.pinion.teeth, gear.teeth) with its "
            "pitch radii and spiral angles")
    alpha = blank.pressure_angle_concave if side == "concave" else blank.pressure_angle_convex
    return ValueError(
        f"pressure angle of the pinion {side} flank = {np.degrees(alpha):.2f} deg, limit normal at "
        f"{np.degrees(limit_pressure_angle(blank, side, hand)):.2f} deg: {why}; the conjugate "
        "pinion has an edge of regression or leaves the flank uncovered. Expected a pressure "
        "angle far from the limit normal, or tooth_contact.pitch_apexes = 'crossing' (now "
        f"{blank.pitch_apexes!r}), whose limit normal lies near the pitch plane")


def limit_pressure_angle(blank: HypoidBlank, side: str, hand: float = RIGHT_HAND) -> float:
    """Pressure angle of the pinion flank ``side`` whose normal at R is the limit normal [rad].

    The derivative of the equation of meshing as the gear turns, ``d(n . v12)/dphi2 = n . K``
    with ``K = w1 x v2 - w2 x v1`` (per unit gear turn; w the angular velocities, v the
    velocities of R on each body), vanishes there: the two roots of the equation of meshing
    merge and the contact lines on the gear flank have their envelope (Litvin & Fuentes, Gear
    Geometry and Applied Theory, 2nd ed., ch. 6). The flank normals at R are
    ``sigma cos(alpha) w - sin(alpha) c`` (``gear_flank.profile_direction``, sigma of the mating
    gear flank); ``n . K = 0`` gives ``tan(alpha) = sigma (K . w) / (K . c)``. Zero for a
    spiral-bevel pair (K along c); the flank is regular when its pressure angle is well away.
    Parameters as ``pinion_generator`` (blank, pinion flank side, gear spiral sign).
    """
    sigma = gear_side_sign(pinion_side_to_gear(side))
    w, c = mean_normal_basis(blank, hand)
    r, g0, u = blank.mean_point, blank.gear_axis_point, -blank.gear_axis
    v1 = np.cross(E_Y, r) / blank.ratio
    v2 = np.cross(u, r - g0)
    k = np.cross(E_Y / blank.ratio, v2) - np.cross(u, v1)
    return float(np.arctan(sigma * (k @ w) / (k @ c)))


def meshing_residual(blank: HypoidBlank, points: np.ndarray, normals: np.ndarray,
                     phi1: np.ndarray) -> np.ndarray:
    """``n . v12`` [m/rad] of pinion points (rest) turned to roll angle phi1, per unit speed.

    Parameters
    ----------
    blank : HypoidBlank
        Blank data.
    points, normals : ndarray, shape (..., 3)
        Pinion points [m] and unit normals at rest.
    phi1 : ndarray, shape (...)
        Pinion roll angle [rad].
    """
    r, n = rotate_coordinate(np.stack(np.broadcast_arrays(points, normals)), 1, phi1)
    return np.sum(n * blank.sliding_velocity(r), axis=-1)
