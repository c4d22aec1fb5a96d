"""Tapered roller bearing geometry from the catalogue data of Tables 4.2-4.3.

Bearing frame: the origin is the bearing's effective load centre on the axis (the point where
the layout places the bearing), the axis is local y (as in every body frame of the project), and
x, z span the radial plane. Rollers sit at angles psi measured from +x towards +z.

Reading of the table columns (the source does not define them; chosen and documented here):

- ``outer_raceway_diameter``: outside diameter of the cup, i.e. the housing seat;
- ``inner_raceway_diameter``: bore of the cone, i.e. the shaft seat;
- ``cup_inner_diameter``: diameter of the cup raceway at the roller mid-length;
- ``thrust_centre_distance``: distance of the effective load centre from the cup back face, so
  the roller mid-plane lies ``thrust_centre_distance - width/2`` from the load centre.

The roller is a truncated cone whose apex lies on the bearing axis (the on-apex design of real
tapered roller bearings): with the cup line at the cup angle alpha, the apex is
``r_o / sin(alpha)`` from the mid contact point along the cup line, and the roller half-angle
gamma follows from the large-end diameter. The cone raceway angle is ``alpha - 2 gamma``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TaperedRollerBearing:
    """Geometry and material of one single-row tapered roller bearing.

    Attributes
    ----------
    rollers : int
        Number of rollers Z [-].
    roller_length : float
        Effective roller (contact) length l [m].
    roller_large_diameter : float
        Roller large-end diameter [m].
    cup_angle : float
        Cup (outer raceway) contact angle alpha [rad]; 0 gives the cylindrical-roller limit.
    width : float
        Bearing width T [m].
    outer_raceway_diameter : float
        Cup outside diameter (housing seat) [m].
    inner_raceway_diameter : float
        Cone bore (shaft seat) [m].
    cup_inner_diameter : float
        Cup raceway diameter at the roller mid-length [m].
    thrust_centre_distance : float
        Load-centre distance from the cup back face [m].
    youngs_modulus : float
        Young's modulus of rollers and rings [Pa].
    poisson_ratio : float
        Poisson ratio of rollers and rings [-].
    crown_drop : float
        Roller crown drop at each roller end (circular crown) [m].
    slices : int
        Number of slices along the roller [-].
    """

    rollers: int
    roller_length: float
    roller_large_diameter: float
    cup_angle: float
    width: float
    outer_raceway_diameter: float
    inner_raceway_diameter: float
    cup_inner_diameter: float
    thrust_centre_distance: float
    youngs_modulus: float
    poisson_ratio: float
    crown_drop: float
    slices: int

    def __post_init__(self) -> None:
        if int(self.rollers) != self.rollers or self.rollers < 3:
            raise ValueError(f"rollers = {self.rollers!r}: expected an integer >= 3")
        if int(self.slices) != self.slices or self.slices < 1:
            raise ValueError(f"slices = {self.slices!r}: expected an integer >= 1")
        for name in ("roller_length", "roller_large_diameter", "width", "outer_raceway_diameter",
                     "inner_raceway_diameter", "cup_inner_diameter", "thrust_centre_distance",
                     "youngs_modulus"):
            if not 0.0 < getattr(self, name) < np.inf:
                raise ValueError(f"{name} = {getattr(self, name)!r}: expected finite and > 0")
        if not 0.0 <= self.cup_angle < np.pi / 4:
            raise ValueError(f"cup_angle = {self.cup_angle!r} rad: expected in [0, pi/4)")
        if not 0.0 <= self.crown_drop < self.roller_large_diameter / 10:
            raise ValueError(f"crown_drop = {self.crown_drop!r} m: expected in [0, roller diameter/10)")
        if not -1.0 < self.poisson_ratio < 0.5:
            raise ValueError(f"poisson_ratio = {self.poisson_ratio!r}: expected in (-1, 0.5)")
        if not (self.inner_raceway_diameter < self.cone_raceway_radius * 2
                < self.cup_inner_diameter < self.outer_raceway_diameter):
            raise ValueError(
                f"diameters bore {self.inner_raceway_diameter}, cone raceway "
                f"{2 * self.cone_raceway_radius:.5f}, cup raceway {self.cup_inner_diameter}, "
                f"cup outside {self.outer_raceway_diameter} m: expected increasing")

    @property
    def cup_raceway_radius(self) -> float:
        """Cup raceway radius r_o at the roller mid-length [m]."""
        return 0.5 * self.cup_inner_diameter

    @property
    def roller_half_angle(self) -> float:
        """Roller cone half-angle gamma [rad] from the on-apex condition (0 for alpha = 0)."""
        if self.cup_angle == 0.0:
            return 0.0
        apex_distance = self.cup_raceway_radius / np.sin(self.cup_angle)
        return float(np.arctan(0.5 * self.roller_large_diameter
                               / (apex_distance + 0.5 * self.roller_length)))

    @property
    def roller_mean_radius(self) -> float:
        """Roller radius at mid-length [m]."""
        gamma = self.roller_half_angle
        return 0.5 * self.roller_large_diameter - 0.5 * self.roller_length * np.tan(gamma)

    @property
    def cone_angle(self) -> float:
        """Cone (inner raceway) contact angle alpha - 2 gamma [rad]."""
        return self.cup_angle - 2.0 * self.roller_half_angle

    @property
    def cone_raceway_radius(self) -> float:
        """Cone raceway radius at the roller mid-length [m] (across the roller diameter)."""
        axis_tilt = self.cup_angle - self.roller_half_angle
        return self.cup_raceway_radius - 2.0 * self.roller_mean_radius * np.cos(axis_tilt)

    @property
    def cup_thickness(self) -> float:
        """Radial thickness of the cup under the raceway [m]."""
        return 0.5 * (self.outer_raceway_diameter - self.cup_inner_diameter)

    @property
    def cone_thickness(self) -> float:
        """Radial thickness of the cone under the raceway [m]."""
        return self.cone_raceway_radius - 0.5 * self.inner_raceway_diameter

    @property
    def load_centre_offset(self) -> float:
        """Axial distance e of the roller mid-plane from the load centre [m]."""
        return self.thrust_centre_distance - 0.5 * self.width

    def slice_positions(self) -> np.ndarray:
        """Slice centres u along the contact line, measured from the roller middle [m]."""
        edges = np.linspace(-0.5, 0.5, self.slices + 1) * self.roller_length
        return 0.5 * (edges[1:] + edges[:-1])

    def crown(self) -> np.ndarray:
        """Crown drop of each slice, a circular crown reaching ``crown_drop`` at the ends [m]."""
        return self.crown_drop * (2.0 * self.slice_positions() / self.roller_length) ** 2

