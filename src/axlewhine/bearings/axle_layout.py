"""Pinion shaft and differential carrier on their bearings: layout, mounting and mesh loads.

Chosen dimensions (the source gives no shaft data; typical passenger-car hypoid axle of gear set
A, coordinates in the fixed frame, diameters in m; proposed as config keys ``shaft_bearing.*``):

- pinion shaft along Y_f: pinion head y = 0.130-0.200 as a solid 75 mm cylinder (the root cone
  of the 96 mm pinion), head-bearing seat 0.200-0.250 at the 50 mm cone bore, 42 mm between the
  bearings (spacer region) 0.250-0.320, tail-bearing seat 0.320-0.350 at 50 mm, and a 40 mm
  spline to the companion flange at y = 0.420, where the driveline holds the pinion torque;
- differential carrier along X_f: hubs of 95 mm (the cone bore) with a 50 mm bore for the axle
  shafts, x = -0.120 to -0.075 and 0.105 to 0.150, joined by the case, a 160/120 mm tube that
  carries the ring-gear flange; the axle shaft at the x = -0.120 end holds the torque.

Mounting: both bearing pairs are indirectly mounted (back to back, "O"), so the load centres
lie outside the bearing span. Pinion head bearing (1) takes pinion thrust along +Y_f, the
drive-side thrust that pushes the pinion away from the gear; tail (2) along -Y_f. Gear bearing
3 (at -x) takes thrust along +Y_g = +X_f, bearing 4 along -Y_g. The config's axial clearance is
the end play of a pair; each bearing gets half of it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from axlewhine.bearings.geometry import TaperedRollerBearing
from axlewhine.bearings.shaft_bearing import (
    ShaftBearingModel,
    build_shaft_bearing_model,
    pinion_mesh_force,
)
from axlewhine.bearings.tapered_roller import mount_bearing
from axlewhine.fem.beam3d import ShaftSegment
from axlewhine.frames import to_body_frames

#: Chosen pinion shaft, fixed-frame y [m]: (start, end, outer diameter, bore).
PINION_SHAFT = ((0.130, 0.200, 0.075, 0.0), (0.200, 0.250, 0.050, 0.0),
                (0.250, 0.320, 0.042, 0.0), (0.320, 0.350, 0.050, 0.0),
                (0.350, 0.420, 0.040, 0.0))
#: Chosen differential carrier, fixed-frame x [m]: (start, end, outer diameter, bore).
GEAR_CARRIER = ((-0.120, -0.075, 0.095, 0.050), (-0.075, 0.105, 0.160, 0.120),
                (0.105, 0.150, 0.095, 0.050))


@dataclass(frozen=True)
class ShaftLayout:
    """A shaft with its bearings, in its body frame.

    Attributes
    ----------
    segments : tuple of ShaftSegment
        Shaft segments in body-frame y [m].
    bearing_positions : tuple of float
        Bearing load-centre positions in body-frame y [m].
    bearings : tuple of TaperedRollerBearing
        Bearing geometry per position.
    thrust_senses : tuple of int
        Thrust direction (+1 / -1 along body y) carried by each bearing.
    torque_end : str
        ``"start"`` or ``"end"``: where the spin rotation is held.
    youngs_modulus : float
        Shaft modulus [Pa].
    poisson_ratio : float
        Shaft Poisson ratio [-].
    """

    segments: tuple[ShaftSegment, ...]
    bearing_positions: tuple[float, ...]
    bearings: tuple[TaperedRollerBearing, ...]
    thrust_senses: tuple[int, ...]
    torque_end: str
    youngs_modulus: float
    poisson_ratio: float


def _segments(rows: Sequence[Sequence[float]], origin: float) -> tuple[ShaftSegment, ...]:
    for row in rows:
        if len(row) != 4:
            raise ValueError(f"shaft segment {row!r}: expected (start, end, outer_diameter, bore)")
    return tuple(ShaftSegment(r[0] - origin, r[1] - origin, r[2], r[3]) for r in rows)


def pinion_layout(head: TaperedRollerBearing, tail: TaperedRollerBearing, centre_y: float,
                  bearing_y: Sequence[float], shaft: Sequence[Sequence[float]],
                  youngs_modulus: float, poisson_ratio: float) -> ShaftLayout:
    """Overhung pinion: head and tail bearings behind the pinion head.

    Parameters
    ----------
    head, tail : TaperedRollerBearing
        Bearings 1 and 2.
    centre_y : float
        Pinion body centre on Y_f [m] (``layout.pinion_body_centre_y``).
    bearing_y : sequence of 2 float
        Load centres of bearings 1, 2 on Y_f [m] (``layout.pinion_bearing_y``).
    shaft : sequence of (start, end, outer_diameter, bore)
        Shaft segments in fixed-frame y [m], e.g. :data:`PINION_SHAFT`.
    youngs_modulus : float
        Shaft modulus [Pa].
    poisson_ratio : float
        Shaft Poisson ratio [-].

    Returns
    -------
    ShaftLayout
    """
    if len(bearing_y) != 2:
        raise ValueError(f"layout.pinion_bearing_y = {list(bearing_y)}: expected 2 positions")
    return ShaftLayout(segments=_segments(shaft, centre_y),
                       bearing_positions=tuple(float(y) - centre_y for y in bearing_y),
                       bearings=(head, tail), thrust_senses=(1, -1), torque_end="end",
                       youngs_modulus=youngs_modulus, poisson_ratio=poisson_ratio)


def gear_layout(bearing: TaperedRollerBearing, centre_x: float, bearing_x: Sequence[float],
                carrier: Sequence[Sequence[float]], youngs_modulus: float,
                poisson_ratio: float) -> ShaftLayout:
    """Straddled gear: differential bearings 3 and 4 either side of the ring gear.

    Parameters
    ----------
    bearing : TaperedRollerBearing
        Geometry of each differential bearing.
    centre_x : float
        Gear body centre on the gear axis, fixed-frame x [m] (``layout.gear_body_centre_x``).
    bearing_x : sequence of 2 float
        Load centres of bearings 3, 4, fixed-frame x [m] (``layout.gear_bearing_x``).
    carrier : sequence of (start, end, outer_diameter, bore)
        Carrier segments in fixed-frame x [m], e.g. :data:`GEAR_CARRIER`.
    youngs_modulus : float
        Carrier modulus [Pa].
    poisson_ratio : float
        Carrier Poisson ratio [-].

    Returns
    -------
    ShaftLayout
    """
    if len(bearing_x) != 2:
        raise ValueError(f"layout.gear_bearing_x = {list(bearing_x)}: expected 2 positions")
    return ShaftLayout(segments=_segments(carrier, centre_x),
                       bearing_positions=tuple(float(x) - centre_x for x in bearing_x),
                       bearings=(bearing, bearing), thrust_senses=(1, -1), torque_end="start",
                       youngs_modulus=youngs_modulus, poisson_ratio=poisson_ratio)


def layout_model(layout: ShaftLayout, model: str, end_play: float, housing_youngs_modulus: float,
                 housing_poisson_ratio: float, load_position: float) -> ShaftBearingModel:
    """Shaft-bearing model of a layout with the chosen bearing model and pair end play.

    Parameters
    ----------
    layout : ShaftLayout
        Shaft and bearings.
    model : str
        ``"rigid_ring"`` or ``"flexible_ring"``.
    end_play : float
        Axial clearance of the bearing pair [m] (negative = preload); half per bearing.
    housing_youngs_modulus : float
        Housing modulus behind the cups [Pa].
    housing_poisson_ratio : float
        Housing Poisson ratio [-].
    load_position : float
        Body-frame y of the mesh point [m].

    Returns
    -------
    ShaftBearingModel
    """
    mounted = [mount_bearing(b, model, s, 0.5 * end_play, housing_youngs_modulus,
                             housing_poisson_ratio)
               for b, s in zip(layout.bearings, layout.thrust_senses)]
    return build_shaft_bearing_model(layout.segments, layout.youngs_modulus,
                                     layout.poisson_ratio, mounted, layout.bearing_positions,
                                     load_position, layout.torque_end)


@dataclass(frozen=True)
class BodyMeshLoads:
    """Mesh force and its point of application in both body frames.

    Attributes
    ----------
    pinion_point, pinion_force : ndarray, shape (3,)
        Mesh point [m] and force on the pinion [N], pinion frame.
    gear_point, gear_force : ndarray, shape (3,)
        Mesh point [m] and force on the gear [N], gear frame.
    """

    pinion_point: np.ndarray
    pinion_force: np.ndarray
    gear_point: np.ndarray
    gear_force: np.ndarray


def body_mesh_loads(point: np.ndarray, line_of_action: np.ndarray, torque: float,
                    pinion_centre_y: float, gear_centre_x: float, offset: float) -> BodyMeshLoads:
    """Mesh force |T| / |lambda_py| along L at R, expressed in the pinion and gear frames.

    Parameters
    ----------
    point : ndarray, shape (3,)
        Mesh point R in the fixed frame [m].
    line_of_action : ndarray, shape (3,)
        Unit line of action L in the fixed frame, from the pinion into the gear.
    torque : float
        Pinion torque [N m].
    pinion_centre_y : float
        Pinion body centre on Y_f [m].
    gear_centre_x : float
        Gear body centre on X_f [m].
    offset : float
        Hypoid offset E [m].

    Returns
    -------
    BodyMeshLoads
    """
    frames = to_body_frames(point, line_of_action, pinion_centre_y, gear_centre_x, offset)
    force_p = pinion_mesh_force(frames.r_pinion, frames.l_pinion, torque)
    scale = np.linalg.norm(force_p)
    return BodyMeshLoads(pinion_point=frames.r_pinion, pinion_force=force_p,
                         gear_point=frames.r_gear, gear_force=scale * frames.l_gear)

