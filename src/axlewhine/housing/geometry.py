"""Parametric axle housing (differential carrier) in gmsh's OpenCASCADE kernel.

Fixed frame f (metres): the pinion axis is the Y axis, the gear (axle) axis is parallel to X
through (0, 0, offset). The housing is the union of

- a ring-gear bowl: a cylindrical shell about the gear axis with flat end walls,
- two differential bearing bosses on the gear axis, one in each end wall, whose bores are the
  gear bearing seats (bearings 3 and 4, at x = gear_bearing_x),
- two axle-tube stubs continuing the gear axis outwards, capped; the outer cap faces are the
  fixed interface to the rest of the vehicle,
- a pinion nose along +Y with a stepped bore holding the two pinion bearing seats (bearings 1, 2
  at y = pinion_bearing_y), ending in a closed flange,

minus one connected interior cavity, so the outer skin is one closed radiating surface.
Physical groups: ``housing`` (volume), ``skin`` (outer surface), ``fixed`` (tube end faces),
``seat_1`` ... ``seat_4`` (bearing seat bores); the meshed model adds ``pinion_nose``, the skin
node nearest to the top of the nose above the head bearing.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

import gmsh
import numpy as np

from axlewhine.fem.tet_mesh import TetMesh, tet10_mesh_from_gmsh

SEAT_NAMES = ("seat_1", "seat_2", "seat_3", "seat_4")


@dataclass(frozen=True)
class HousingGeometry:
    """Dimensions of the parametric housing (all [m]).

    Attributes
    ----------
    offset : float
        Hypoid offset E: height of the gear axis above the pinion axis [m].
    bowl_inner_radius, bowl_length, bowl_centre_x : float
        Bowl inner radius, inner axial length between the end walls, and the x of its centre [m].
    wall_thickness : float
        Wall thickness of bowl, nose, tubes and caps [m].
    nose_outer_radius, nose_length : float
        Pinion nose outer radius and its length beyond the bowl's outer surface [m].
    tube_outer_radius, tube_length : float
        Axle-tube stub outer radius and length beyond the bearing boss [m].
    pinion_bearing_y : tuple of 2 float
        y of the pinion head (1) and tail (2) bearing centres [m].
    pinion_seat_radius, pinion_seat_width : tuple of 2 float
        Seat bore radius (bearing outer-raceway radius) and seat width (bearing width) [m].
    gear_bearing_x : tuple of 2 float
        x of the gear bearing centres 3 and 4 on the gear axis [m].
    gear_seat_radius, gear_seat_width : float
        Gear bearing seat bore radius and width [m].
    end_wall_thickness : float
        Thickness of the flat bowl end walls that carry the gear bearing bosses [m]; thicker than
        the shell as the ribbed end walls of real carriers are.
    fillet_radius : float
        Fillet of the outer nose-to-bowl junction [m]; 0 for a sharp edge.
    seat_relief : float
        Radial relief of the bore beyond a seat on its open side, so each seat is its own face [m].
    shoulder_depth : float
        Radial depth of the cup-backing shoulder between the two pinion seats [m].
    boss_thickness : float
        Radial thickness of the gear bearing bosses [m].
    flange_radius, flange_thickness : float
        Radius and thickness of the closed flange at the end of the nose [m].
    """

    offset: float
    bowl_inner_radius: float
    bowl_length: float
    bowl_centre_x: float
    wall_thickness: float
    nose_outer_radius: float
    nose_length: float
    tube_outer_radius: float
    tube_length: float
    pinion_bearing_y: tuple[float, float]
    pinion_seat_radius: tuple[float, float]
    pinion_seat_width: tuple[float, float]
    gear_bearing_x: tuple[float, float]
    gear_seat_radius: float
    gear_seat_width: float
    end_wall_thickness: float = 0.02
    fillet_radius: float = 0.01
    seat_relief: float = 0.002
    shoulder_depth: float = 0.006
    boss_thickness: float = 0.012
    flange_radius: float = 0.085
    flange_thickness: float = 0.012

    @property
    def bowl_outer_y(self) -> float:
        """y where the pinion axis leaves the bowl's outer cylinder [m]."""
        r_out = self.bowl_inner_radius + self.wall_thickness
        return float(np.sqrt(r_out**2 - self.offset**2))

    @property
    def nose_end_y(self) -> float:
        """y of the outer face of the nose flange [m]."""
        return self.bowl_outer_y + self.nose_length

    @property
    def tube_end_x(self) -> tuple[float, float]:
        """x of the two fixed tube end faces [m]."""
        lo, hi = sorted(self.gear_bearing_x)
        half = 0.5 * self.gear_seat_width + self.wall_thickness
        return (lo - half - self.tube_length, hi + half + self.tube_length)

    @property
    def sleeve_centres(self) -> np.ndarray:
        """Bearing-sleeve centre points of bearings 1-4 [m], shape (4, 3)."""
        y1, y2 = self.pinion_bearing_y
        x3, x4 = self.gear_bearing_x
        return np.array([[0.0, y1, 0.0], [0.0, y2, 0.0],
                         [x3, 0.0, self.offset], [x4, 0.0, self.offset]])

    @property
    def nose_point(self) -> np.ndarray:
        """Pinion-nose response point: top of the nose above the head bearing [m]."""
        return np.array([0.0, self.pinion_bearing_y[0], self.nose_outer_radius])

    def build_cad(self) -> dict[str, list[int]]:
        """Create this housing in the current gmsh model (:func:`build_housing_cad`)."""
        return build_housing_cad(self)

    def validate(self) -> None:
        """Raise ValueError when the dimensions cannot form the housing."""
        for name in ("bowl_inner_radius", "bowl_length", "wall_thickness", "nose_outer_radius",
                     "nose_length", "tube_outer_radius", "tube_length", "gear_seat_radius",
                     "gear_seat_width", "end_wall_thickness", "seat_relief", "shoulder_depth", "boss_thickness",
                     "flange_thickness"):
            if not getattr(self, name) > 0:
                raise ValueError(f"housing.{name}: expected > 0 m, got {getattr(self, name)}")
        if self.fillet_radius < 0:
            raise ValueError(f"housing.fillet_radius: expected >= 0 m, got {self.fillet_radius}")
        if not 0 <= self.offset < self.bowl_inner_radius - self.nose_outer_radius:
            raise ValueError(f"offset: expected in [0, bowl_inner_radius - nose_outer_radius), "
                             f"got {self.offset}")
        y1, y2 = self.pinion_bearing_y
        w1, w2 = self.pinion_seat_width
        r1, r2 = self.pinion_seat_radius
        if not self.bowl_outer_y < y1 - 0.5 * w1 and y1 + 0.5 * w1 < y2 - 0.5 * w2 \
                and y2 + 0.5 * w2 < self.nose_end_y - self.flange_thickness:
            raise ValueError(f"layout.pinion_bearing_y: expected seats in order inside the nose "
                             f"({self.bowl_outer_y:.4f} m to "
                             f"{self.nose_end_y - self.flange_thickness:.4f} m), got {y1}, {y2}")
        if not r1 + self.seat_relief < self.nose_outer_radius - 0.5 * self.wall_thickness:
            raise ValueError(f"bearings.pinion_head.outer_raceway_diameter: seat radius {r1} m "
                             f"leaves no wall in a nose of radius {self.nose_outer_radius} m")
        if not r2 - self.shoulder_depth > 0 or not r2 + self.seat_relief < r1:
            raise ValueError(f"bearings.pinion_tail.outer_raceway_diameter: seat radius {r2} m "
                             f"expected below the head seat radius {r1} m")
        x3, x4 = self.gear_bearing_x
        lo = self.bowl_centre_x - 0.5 * self.bowl_length
        hi = self.bowl_centre_x + 0.5 * self.bowl_length
        if not (abs(x3 - lo) < 0.5 * self.gear_seat_width
                and abs(x4 - hi) < 0.5 * self.gear_seat_width):
            raise ValueError(f"layout.gear_bearing_x: expected the gear bearings in the bowl end "
                             f"walls at x = {lo:.4f} and {hi:.4f} m (within half a seat width), "
                             f"got {x3}, {x4}")
        if not self.tube_outer_radius - self.wall_thickness < self.gear_seat_radius \
                < self.bowl_inner_radius - self.boss_thickness:
            raise ValueError(f"gear_seat_radius: expected between the tube bore and the bowl, "
                             f"got {self.gear_seat_radius} m")


@contextlib.contextmanager
def gmsh_session(name: str):
    """Initialize gmsh (quiet) for one model and finalize it afterwards."""
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(name)
        yield
    finally:
        gmsh.finalize()


def _cyl_x(x0: float, x1: float, radius: float, z: float) -> tuple[int, int]:
    return (3, gmsh.model.occ.addCylinder(x0, 0.0, z, x1 - x0, 0.0, 0.0, radius))


def _cyl_y(y0: float, y1: float, radius: float) -> tuple[int, int]:
    return (3, gmsh.model.occ.addCylinder(0.0, y0, 0.0, 0.0, y1 - y0, 0.0, radius))


def body_parts(g: HousingGeometry) -> tuple[list, list]:
    """The bowl-and-nose solid of the current gmsh model as OCC dim-tags before the final cut:
    the outer body and the connected cavity (bowl interior, seat bores, tube bores) [m]."""
    occ = gmsh.model.occ
    t, zg = g.wall_thickness, g.offset
    r_in, r_out = g.bowl_inner_radius, g.bowl_inner_radius + g.wall_thickness
    x_lo = g.bowl_centre_x - 0.5 * g.bowl_length
    x_hi = g.bowl_centre_x + 0.5 * g.bowl_length
    (x3, x4), hw = sorted(g.gear_bearing_x), 0.5 * g.gear_seat_width
    r_boss = g.gear_seat_radius + g.boss_thickness
    tx_lo, tx_hi = g.tube_end_x
    y_end = g.nose_end_y
    (y1, y2), (w1, w2), (r1, r2) = g.pinion_bearing_y, g.pinion_seat_width, g.pinion_seat_radius

    te = g.end_wall_thickness
    bowl = _cyl_x(x_lo - te, x_hi + te, r_out, zg)
    nose = _cyl_y(0.0, y_end - g.flange_thickness, g.nose_outer_radius)
    outer, _ = occ.fuse([bowl], [nose])
    if g.fillet_radius > 0:
        occ.synchronize()
        junction = _junction_curves(g)
        outer = occ.fillet([outer[0][1]], junction, [g.fillet_radius])
    flange = _cyl_y(y_end - g.flange_thickness, y_end, g.flange_radius)
    bosses = [_cyl_x(x3 - hw - t, x3 + hw, r_boss, zg), _cyl_x(x4 - hw, x4 + hw + t, r_boss, zg)]
    tubes = [_cyl_x(tx_lo, x3 - hw - t, g.tube_outer_radius, zg),
             _cyl_x(x4 + hw + t, tx_hi, g.tube_outer_radius, zg)]
    outer, _ = occ.fuse(outer, [flange] + bosses + tubes)

    bowl_cavity, _ = occ.cut([_cyl_x(x_lo, x_hi, r_in, zg)],
                             [_cyl_x(x3 - hw - t, x3 + hw, r_boss, zg),
                              _cyl_x(x4 - hw, x4 + hw + t, r_boss, zg)])
    r_tube_in = g.tube_outer_radius - t
    bores = [
        _cyl_x(x3 - hw, x3 + hw, g.gear_seat_radius, zg),
        _cyl_x(x4 - hw, x4 + hw, g.gear_seat_radius, zg),
        _cyl_x(tx_lo + t, x3 - hw + 1e-3 * t, r_tube_in, zg),
        _cyl_x(x4 + hw - 1e-3 * t, tx_hi - t, r_tube_in, zg),
        _cyl_y(0.0, y1 - 0.5 * w1, r1 + g.seat_relief),
        _cyl_y(y1 - 0.5 * w1, y1 + 0.5 * w1, r1),
        _cyl_y(y1 + 0.5 * w1, y2 - 0.5 * w2, r2 - g.shoulder_depth),
        _cyl_y(y2 - 0.5 * w2, y2 + 0.5 * w2, r2),
        _cyl_y(y2 + 0.5 * w2, y_end - g.flange_thickness, r2 + g.seat_relief),
    ]
    cavity, _ = occ.fuse(bowl_cavity, bores)
    return outer, cavity


def build_housing_cad(g: HousingGeometry) -> dict[str, list[int]]:
    """Create the housing solid in the current gmsh model and tag its physical groups.

    Parameters
    ----------
    g : HousingGeometry
        Dimensions [m].

    Returns
    -------
    dict of str to list of int
        Entity tags per group: ``housing`` (volume), ``skin``, ``fixed``, ``seat_1..4``
        (surfaces).
    """
    g.validate()
    return tag_solid(g, *body_parts(g))


def tag_solid(g: HousingGeometry, outer: list, cavity: list) -> dict[str, list[int]]:
    """Cut the cavity from the outer body, find the skin, fixed faces and seats of ``g`` and
    tag them as physical groups (as :func:`build_housing_cad` returns them)."""
    occ = gmsh.model.occ
    zg = g.offset
    (x3, x4), hw = sorted(g.gear_bearing_x), 0.5 * g.gear_seat_width
    tx_lo, tx_hi = g.tube_end_x
    (y1, y2), (w1, w2), (r1, r2) = g.pinion_bearing_y, g.pinion_seat_width, g.pinion_seat_radius
    solid, _ = occ.cut(outer, cavity)
    if len(solid) != 1:
        raise RuntimeError(f"housing CAD: expected one solid after the Booleans, got {len(solid)}")
    vol = solid[0][1]
    occ.synchronize()

    loops, loop_faces = occ.getSurfaceLoops(vol)
    if len(loops) != 2:
        raise RuntimeError(f"housing CAD: expected an outer skin and one cavity, got "
                           f"{len(loops)} surface loops")
    extent = [np.ptp(np.reshape(gmsh.model.getBoundingBox(2, int(f[0]))
                                if len(f) == 1 else _bbox_faces(f), (2, 3)), axis=0).max()
              for f in loop_faces]
    skin = [int(f) for f in loop_faces[int(np.argmax(extent))]]

    def faces_where(pred) -> list[int]:
        return [s for _, s in gmsh.model.getBoundary(solid, oriented=False)
                if pred(np.reshape(gmsh.model.getBoundingBox(2, s), (2, 3)))]

    tol = 1e-5
    fixed = [s for s in skin if any(
        np.allclose(np.reshape(gmsh.model.getBoundingBox(2, s), (2, 3))[:, 0], xe, atol=tol)
        for xe in (tx_lo, tx_hi))]
    seats = {
        "seat_1": faces_where(lambda b: _is_cyl_y(b, r1, y1 - 0.5 * w1, y1 + 0.5 * w1, tol)),
        "seat_2": faces_where(lambda b: _is_cyl_y(b, r2, y2 - 0.5 * w2, y2 + 0.5 * w2, tol)),
        "seat_3": faces_where(lambda b: _is_cyl_x(b, g.gear_seat_radius, zg, x3 - hw, x3 + hw, tol)),
        "seat_4": faces_where(lambda b: _is_cyl_x(b, g.gear_seat_radius, zg, x4 - hw, x4 + hw, tol)),
    }
    for name, faces in seats.items():
        if not faces:
            raise RuntimeError(f"housing CAD: no face found for {name}")
    if len(fixed) != 2:
        raise RuntimeError(f"housing CAD: expected 2 fixed tube end faces, got {len(fixed)}")

    groups = {"housing": [vol], "skin": skin, "fixed": fixed, **seats}
    for name, tags in groups.items():
        gmsh.model.addPhysicalGroup(3 if name == "housing" else 2, tags, name=name)
    return groups


def write_step(g: HousingGeometry, path: str) -> None:
    """Write the parametric housing solid as a STEP file (coordinates in metres, as the model's).

    Parameters
    ----------
    g : HousingGeometry
        Dimensions [m].
    path : str
        Output ``.step`` file.
    """
    with gmsh_session("housing_step"):
        g.build_cad()
        gmsh.write(str(path))


def _bbox_faces(faces) -> np.ndarray:
    boxes = np.array([gmsh.model.getBoundingBox(2, int(f)) for f in faces])
    return np.concatenate([boxes[:, :3].min(axis=0), boxes[:, 3:].max(axis=0)])


def _is_cyl_y(box: np.ndarray, r: float, y0: float, y1: float, tol: float) -> bool:
    return (np.allclose(box[:, 1], [y0, y1], atol=tol)
            and np.allclose(box[:, 0], [-r, r], atol=tol) and np.allclose(box[:, 2], [-r, r], atol=tol))


def _is_cyl_x(box: np.ndarray, r: float, z: float, x0: float, x1: float, tol: float) -> bool:
    return (np.allclose(box[:, 0], [x0, x1], atol=tol)
            and np.allclose(box[:, 1], [-r, r], atol=tol)
            and np.allclose(box[:, 2], [z - r, z + r], atol=tol))


def _junction_curves(g: HousingGeometry) -> list[int]:
    """Curves where the nose meets the bowl's outer cylinder (fillet candidates)."""
    r_out = g.bowl_inner_radius + g.wall_thickness
    rn = g.nose_outer_radius
    tol = 0.02 * rn  # OCC boxes of B-spline curves are loose
    y_min = np.sqrt(r_out**2 - (g.offset + rn) ** 2)
    curves = []
    for _, c in gmsh.model.getEntities(1):
        box = np.reshape(gmsh.model.getBoundingBox(1, c), (2, 3))
        if (np.allclose(box[:, 0], [-rn, rn], atol=tol) and box[0, 1] > y_min - tol
                and box[1, 1] < r_out + tol):
            curves.append(c)
    if not curves:
        raise RuntimeError("housing CAD: nose-to-bowl junction curve not found for the fillet")
    return curves


def mesh_housing(g: HousingGeometry, mesh_size: float, *, order: int = 2,
                 elements_per_circle: int = 12) -> TetMesh:
    """Mesh the housing with 10-node tetrahedra.

    Parameters
    ----------
    g : HousingGeometry
        Dimensions [m].
    mesh_size : float
        Target element size [m], > 0.
    order : int, optional
        Element order; 2 (10-node tetrahedra) is what the FE solver takes.
    elements_per_circle : int, optional
        Curvature-based refinement: elements per full circle on curved faces (fewer for quick
        tests).

    Returns
    -------
    TetMesh
        Points [m], tetrahedra (VTK order) and point sets of the physical groups plus
        ``pinion_nose`` (one skin node).
    """
    if not mesh_size > 0:
        raise ValueError(f"housing.mesh_size: expected > 0 m, got {mesh_size}")
    with gmsh_session("housing"):
        g.build_cad()
        tet = mesh_current_solid(mesh_size, elements_per_circle, order)
    # the response point is the skin node nearest to g.nose_point: embedding a CAD point in the
    # curved nose face makes gmsh leave slivers around it
    skin = tet.groups["skin"]
    nearest = skin[np.argmin(np.linalg.norm(tet.points[skin] - g.nose_point, axis=1))]
    return TetMesh(tet.points, tet.tetra10, {**tet.groups, "pinion_nose": np.array([nearest])})


def mesh_current_solid(mesh_size: float, elements_per_circle: int, order: int = 2) -> TetMesh:
    """Mesh the solid of the current gmsh model with tetrahedra of ``order`` at ``mesh_size`` [m]
    (curvature refinement ``elements_per_circle``) and read it with its physical groups."""
    gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.25 * mesh_size)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", elements_per_circle)
    # straight-sided quadratic tets: always valid on thin curved walls, affine (fast) in
    # scikit-fem; the chordal error at h = 8 mm on R = 0.2 m is h^2 / 8R = 40 um
    gmsh.option.setNumber("Mesh.SecondOrderLinear", 1)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(order)
    return tet10_mesh_from_gmsh()


def tet_mesh_arrays(mesh: TetMesh) -> dict[str, np.ndarray]:
    """Flat dict of arrays of a TetMesh (``points``, ``tetra10``, ``group_<name>``) for NPZ."""
    return {"points": mesh.points, "tetra10": mesh.tetra10,
            **{f"group_{k}": v for k, v in mesh.groups.items()}}


def tet_mesh_from_arrays(data: dict[str, np.ndarray]) -> TetMesh:
    """Inverse of :func:`tet_mesh_arrays`."""
    groups = {k[len("group_"):]: np.asarray(v) for k, v in data.items() if k.startswith("group_")}
    return TetMesh(points=np.asarray(data["points"]), tetra10=np.asarray(data["tetra10"]),
                   groups=groups)
