"""Parametric automotive differential carrier in gmsh's OpenCASCADE kernel.

The bowl-and-nose body of :mod:`axlewhine.housing.geometry` (same frame, seats and groups), made
a carrier as the source's figures show one:

- the ring-gear bowl is open at the rear, where the plane ``y = -cover_plane_y`` cuts it, and
  closed there by a rectangular cover flange and a dished (box) cover; flange and cover are one
  solid with the bowl (the bolted, sealed joint taken as tied),
- ribs: two ribs crossing along the pinion nose (in its vertical and horizontal planes, from
  the bowl to the nose flange) and four radial ribs on each bowl end wall, fanning out from the
  differential bearing boss as on cast carriers,
- pinion bearing bosses: external thickenings of the nose around both pinion bearing seats,
- differential bearing bosses on the gear axis (their caps taken as one with the boss),
- the mounting interface (``mounting``): ``faces``, the bolting faces of the two axle-tube
  flanges on the gear axis, fixed; or ``tubes``, axle-tube stubs fixed at their ends (the base
  body's tubes of ``tube_length``).

The interior is one connected cavity, so the outer skin is one closed radiating surface. Groups
are those of :func:`axlewhine.housing.geometry.build_housing_cad`.
"""

from __future__ import annotations

from dataclasses import dataclass

import gmsh
import numpy as np

from axlewhine.housing.geometry import HousingGeometry, body_parts, tag_solid

MOUNTINGS = ("faces", "tubes")


@dataclass(frozen=True)
class CarrierGeometry(HousingGeometry):
    """Dimensions of the differential carrier (all [m]); the base fields as in
    :class:`~axlewhine.housing.geometry.HousingGeometry`, where ``tube_outer_radius`` and
    ``tube_length`` are the axle-tube flange's radius and thickness for ``mounting = 'faces'``.

    Attributes
    ----------
    mounting : str
        ``faces`` (tube flange faces fixed) or ``tubes`` (tube stub ends fixed).
    cover_plane_y : float
        Distance of the cover flange's joint plane behind the gear axis (plane ``y = -value``) [m].
    cover_flange_width, cover_flange_thickness : float
        Width of the flange beyond the bowl's outer outline, and its thickness along y [m].
    cover_depth, cover_thickness : float
        Depth of the dished cover behind the flange and its wall thickness [m].
    rib_thickness, rib_height : float
        Thickness of every rib and its height above the surface it stiffens [m].
    nose_boss_thickness : float
        Radial thickening of the nose over each pinion bearing seat [m].
    """

    mounting: str = "faces"
    cover_plane_y: float = 0.11
    cover_flange_width: float = 0.015
    cover_flange_thickness: float = 0.012
    cover_depth: float = 0.05
    cover_thickness: float = 0.006
    rib_thickness: float = 0.010
    rib_height: float = 0.012
    nose_boss_thickness: float = 0.006

    def build_cad(self) -> dict[str, list[int]]:
        """Create this carrier in the current gmsh model (:func:`build_carrier_cad`)."""
        return build_carrier_cad(self)

    @property
    def cover_outline(self) -> tuple[float, float, float, float]:
        """x_lo, x_hi, z half-height about the gear axis of the bowl's rear opening (outer
        outline of the cut) and of its inner outline [m]: (x_lo, x_hi, h_outer, h_inner)."""
        r_out = self.bowl_inner_radius + self.wall_thickness
        yc = self.cover_plane_y
        return (self.bowl_centre_x - 0.5 * self.bowl_length - self.end_wall_thickness,
                self.bowl_centre_x + 0.5 * self.bowl_length + self.end_wall_thickness,
                float(np.sqrt(r_out**2 - yc**2)),
                float(np.sqrt(self.bowl_inner_radius**2 - (yc + self.cover_flange_thickness) ** 2)))

    def validate(self) -> None:
        """Raise ValueError when the dimensions cannot form the carrier."""
        super().validate()
        if self.mounting not in MOUNTINGS:
            raise ValueError(f"housing.mounting: expected one of {MOUNTINGS}, got {self.mounting!r}")
        for name in ("cover_flange_width", "cover_flange_thickness", "cover_depth", "cover_thickness",
                     "rib_thickness", "rib_height", "nose_boss_thickness"):
            if not getattr(self, name) > 0:
                raise ValueError(f"housing.carrier.{name}: expected > 0 m, got {getattr(self, name)}")
        r_boss = self.gear_seat_radius + self.boss_thickness
        if not r_boss < self.cover_plane_y < self.bowl_inner_radius - self.cover_flange_thickness:
            raise ValueError(f"housing.carrier.cover_plane_y: expected between the differential "
                             f"bearing bosses ({r_boss:.4f} m) and the bowl wall "
                             f"({self.bowl_inner_radius - self.cover_flange_thickness:.4f} m), "
                             f"got {self.cover_plane_y}")
        if not self.cover_thickness < self.cover_depth:
            raise ValueError(f"housing.carrier.cover_thickness: expected below cover_depth "
                             f"{self.cover_depth} m, got {self.cover_thickness}")


def _box(x0, x1, y0, y1, z0, z1) -> tuple[int, int]:
    return (3, gmsh.model.occ.addBox(x0, y0, z0, x1 - x0, y1 - y0, z1 - z0))


def _ribs(g: CarrierGeometry) -> list[tuple[int, int]]:
    """Nose ribs (vertical and horizontal plane of the pinion axis) and radial end-wall ribs."""
    occ = gmsh.model.occ
    tr, hr, zg = g.rib_thickness, g.rib_height, g.offset
    reach = g.nose_outer_radius + hr
    y_end = g.nose_end_y - g.flange_thickness
    ribs = [_box(-0.5 * tr, 0.5 * tr, 0.0, y_end, -reach, reach),
            _box(-reach, reach, 0.0, y_end, -0.5 * tr, 0.5 * tr)]
    x_lo, x_hi, _, _ = g.cover_outline
    r_boss = g.gear_seat_radius + g.boss_thickness
    r_out = g.bowl_inner_radius + g.wall_thickness
    for x0, x1 in ((x_lo - hr, x_lo + 1e-3), (x_hi - 1e-3, x_hi + hr)):
        for angle in (0.25, 0.75, 1.25, 1.75):
            rib = _box(x0, x1, -0.5 * tr, 0.5 * tr, zg + 0.5 * r_boss, zg + r_out - 1e-3)
            occ.rotate([rib], 0.0, 0.0, zg, 1.0, 0.0, 0.0, angle * np.pi)
            ribs.append(rib)
    return ribs


def build_carrier_cad(g: CarrierGeometry) -> dict[str, list[int]]:
    """Create the carrier solid in the current gmsh model and tag its physical groups.

    Parameters
    ----------
    g : CarrierGeometry
        Dimensions [m].

    Returns
    -------
    dict of str to list of int
        As :func:`axlewhine.housing.geometry.build_housing_cad`.
    """
    g.validate()
    occ = gmsh.model.occ
    outer, cavity = body_parts(g)
    zg, yc, tf = g.offset, g.cover_plane_y, g.cover_flange_thickness
    x_lo, x_hi, h_out, h_in = g.cover_outline
    big = 10.0 * (g.bowl_inner_radius + g.nose_length + g.tube_length)
    ribs = _ribs(g)
    (y1, y2), (w1, w2) = g.pinion_bearing_y, g.pinion_seat_width
    rn, t = g.nose_outer_radius + g.nose_boss_thickness, g.wall_thickness
    bosses = [(3, occ.addCylinder(0.0, y - 0.5 * w - t, 0.0, 0.0, w + 2 * t, 0.0, rn))
              for y, w in ((y1, w1), (y2, w2))]
    outer, _ = occ.fuse(outer, ribs + bosses)
    # the rear of the bowl ends at the cover flange's joint plane
    outer, _ = occ.intersect(outer, [_box(-big, big, -yc, big, -big, big)])
    wf, tc, d = g.cover_flange_width, g.cover_thickness, g.cover_depth
    flange = _box(x_lo - wf, x_hi + wf, -yc - tf, -yc, zg - h_out - wf, zg + h_out + wf)
    xi_lo, xi_hi = x_lo + g.end_wall_thickness, x_hi - g.end_wall_thickness
    cover = _box(xi_lo - tc, xi_hi + tc, -yc - tf - d, -yc - tf, zg - h_in - tc, zg + h_in + tc)
    outer, _ = occ.fuse(outer, [flange, cover])
    cavity, _ = occ.intersect(cavity, [_box(-big, big, -yc - tf - 1e-3 * tc, big, -big, big)])
    cover_inside = _box(xi_lo, xi_hi, -yc - tf - d + tc, -yc - tf, zg - h_in, zg + h_in)
    cavity, _ = occ.fuse(cavity, [cover_inside])
    return tag_solid(g, outer, cavity)
