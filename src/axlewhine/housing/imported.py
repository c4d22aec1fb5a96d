"""The user's own housing: a STEP solid (meshed by gmsh's OpenCASCADE kernel) or a volume mesh
(read by meshio: gmsh .msh, Abaqus .inp, Nastran .bdf, VTU), with its groups named from
coordinates.

The file carries no bearing seats or interface, so the configuration names them: each seat by
its centre, axis, bore radius and width (the boundary faces whose corner nodes lie on that
cylinder), the fixed interface by a named node or element group of the file or by boxes (the
boundary faces inside any of them). The radiating skin is the outer boundary surface, which must be
closed; the housing's size is checked so that a file in millimetres read as metres is refused.
The groups are those of the parametric housing (:mod:`axlewhine.housing.geometry`), so every
later stage treats both alike.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import gmsh
import numpy as np

from axlewhine.fem.tet_mesh import TetMesh
from axlewhine.housing.geometry import SEAT_NAMES, HousingGeometry, _bbox_faces, gmsh_session, mesh_current_solid
from axlewhine.housing.skin import SkinMesh, mesh_current_faces, orient_outward

#: Plausible extent of an axle housing [m]: a file 1000x too large (millimetres read as
#: metres) or too small is refused.
EXTENT_RANGE_M = (0.05, 5.0)
#: Volume-mesh formats read through meshio.
MESH_SUFFIXES = (".msh", ".inp", ".bdf", ".nas", ".vtu")
#: STEP suffixes read through gmsh's OpenCASCADE kernel.
STEP_SUFFIXES = (".step", ".stp")
#: Corner nodes of the four faces of a tetrahedron, and the VTK tet10 edge node of each corner
#: pair (edges 01, 12, 02, 03, 13, 23 at positions 4-9).
_FACES = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
_EDGE_NODE = {(0, 1): 4, (1, 2): 5, (0, 2): 6, (0, 3): 7, (1, 3): 8, (2, 3): 9}


@dataclass(frozen=True)
class Seat:
    """A bearing seat bore of an imported housing.

    Attributes
    ----------
    centre : tuple of 3 float
        Bearing-sleeve centre on the bore axis [m].
    axis : tuple of 3 float
        Bore axis direction (any length > 0).
    radius : float
        Bore radius (the bearing's outer-raceway radius) [m].
    width : float
        Seat width along the axis [m].
    """

    centre: tuple[float, float, float]
    axis: tuple[float, float, float]
    radius: float
    width: float


@dataclass(frozen=True)
class ImportedHousing:
    """A housing from a STEP or volume-mesh file, with its seats and interface named.

    Attributes
    ----------
    path : str
        The file (.step/.stp, or .msh/.inp/.bdf/.nas/.vtu).
    length_unit : float
        Metres per length unit of the file (1 for metres, 1e-3 for millimetres).
    seats : tuple of 4 Seat
        Seats of bearings 1-4 (pinion head, pinion tail, gear bearings 3 and 4), in metres.
    fixed_group : str
        Name of the file's node or element group of the fixed interface ("" when boxes name it).
    fixed_boxes : tuple of (lower corner, upper corner) pairs of 3 float
        Boxes holding the fixed interface faces [m] (used when ``fixed_group`` is "").
    nose_point : tuple of 3 float
        Point of the pinion-nose response (the nearest skin node is used) [m].
    """

    path: str
    length_unit: float
    seats: tuple[Seat, Seat, Seat, Seat]
    fixed_group: str
    fixed_boxes: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...]
    nose_point: tuple[float, float, float]

    @property
    def sleeve_centres(self) -> np.ndarray:
        """Bearing-sleeve centres of bearings 1-4 [m], shape (4, 3)."""
        return np.array([s.centre for s in self.seats], dtype=float)

    @property
    def kind(self) -> str:
        """``step`` or ``mesh`` from the file's suffix."""
        suffix = Path(self.path).suffix.lower()
        if suffix in STEP_SUFFIXES:
            return "step"
        if suffix in MESH_SUFFIXES:
            return "mesh"
        raise ValueError(f"housing.import.file = {self.path!r}: expected a suffix in "
                         f"{STEP_SUFFIXES + MESH_SUFFIXES}")


def check_extent(points: np.ndarray, where: str) -> None:
    """Refuse a housing whose size is outside :data:`EXTENT_RANGE_M` (a unit mistake)."""
    extent = float(np.max(np.ptp(points, axis=0)))
    lo, hi = EXTENT_RANGE_M
    if not lo <= extent <= hi:
        raise ValueError(f"{where}: the housing is {extent:g} m across, expected {lo:g}-{hi:g} m; "
                         "is housing.import.length_unit right (1e-3 for a file in millimetres)?")


def mesh_step(h: ImportedHousing, mesh_size: float, *, elements_per_circle: int = 12) -> TetMesh:
    """Mesh a STEP housing with 10-node tetrahedra and name its groups.

    Parameters
    ----------
    h : ImportedHousing
        The housing (a .step/.stp file).
    mesh_size : float
        Target element size [m], > 0.
    elements_per_circle : int, optional
        Curvature-based refinement: elements per full circle on curved faces.

    Returns
    -------
    TetMesh
        As :func:`axlewhine.housing.geometry.mesh_housing`.
    """
    if not mesh_size > 0:
        raise ValueError(f"housing.mesh_size: expected > 0 m, got {mesh_size}")
    with gmsh_session("imported_housing"):
        _import_step(h)
        tet = mesh_current_solid(mesh_size, elements_per_circle)
    return name_groups(tet.points, tet.tetra10, h, {})


def mesh_step_skin(h: ImportedHousing, element_size: float) -> SkinMesh:
    """Triangulate the outer skin of a STEP housing at an element size [m] (the BEM surface)."""
    if not element_size > 0:
        raise ValueError(f"element_size: expected > 0 m, got {element_size}")
    with gmsh_session("imported_skin"):
        volumes = _import_step(h)
        _, loop_faces = gmsh.model.occ.getSurfaceLoops(volumes[0])
        extent = [np.ptp(np.reshape(_bbox_faces(faces), (2, 3)), axis=0).max() for faces in loop_faces]
        skin = [int(f) for f in loop_faces[int(np.argmax(extent))]]
        points, triangles = mesh_current_faces(skin, element_size)
    _check_closed(points, triangles, h.path)
    return SkinMesh(points=points, triangles=orient_outward(points, triangles))


def _import_step(h: ImportedHousing) -> list[int]:
    """Import the STEP solid into the current gmsh model in metres; its volume tags."""
    if not Path(h.path).is_file():
        raise FileNotFoundError(f"housing.import.file = {h.path!r}: no such file")
    gmsh.option.setString("Geometry.OCCTargetUnit", "")
    shapes = gmsh.model.occ.importShapes(h.path)
    volumes = [tag for dim, tag in shapes if dim == 3]
    if len(volumes) != 1:
        raise ValueError(f"housing.import.file = {h.path!r}: expected one solid, got {len(volumes)} "
                         "(a housing of open surfaces has gaps: close them in the CAD)")
    gmsh.model.occ.synchronize()
    box = np.reshape(gmsh.model.getBoundingBox(3, volumes[0]), (2, 3))
    check_extent(h.length_unit * box, f"housing.import.file = {h.path!r}")
    if h.length_unit != 1.0:
        gmsh.model.occ.dilate(shapes, 0.0, 0.0, 0.0, h.length_unit, h.length_unit, h.length_unit)
        gmsh.model.occ.synchronize()
    gmsh.model.addPhysicalGroup(3, volumes, name="housing")
    return volumes


def read_volume_mesh(h: ImportedHousing) -> TetMesh:
    """Read a volume mesh (meshio) as 10-node tetrahedra and name its groups.

    Linear tetrahedra are given straight-edged midside nodes (the FE is quadratic).

    Parameters
    ----------
    h : ImportedHousing
        The housing (a .msh/.inp/.bdf/.nas/.vtu file of tetrahedra).

    Returns
    -------
    TetMesh
        As :func:`axlewhine.housing.geometry.mesh_housing`.
    """
    import meshio

    if not Path(h.path).is_file():
        raise FileNotFoundError(f"housing.import.file = {h.path!r}: no such file")
    m = meshio.read(h.path)
    points = np.asarray(m.points, dtype=float)[:, :3] * h.length_unit
    kinds = {c.type for c in m.cells}
    if "tetra10" in kinds:
        tetra10 = np.concatenate([c.data for c in m.cells if c.type == "tetra10"]).astype(np.int64)
    elif "tetra" in kinds:
        points, tetra10 = quadratic_tetrahedra(points, np.concatenate(
            [c.data for c in m.cells if c.type == "tetra"]).astype(np.int64))
    else:
        raise ValueError(f"housing.import.file = {h.path!r}: expected tetrahedra (tetra or tetra10), "
                         f"got cells {sorted(kinds)}")
    used = np.unique(tetra10)
    if used.size != len(points):
        index = np.full(len(points), -1, dtype=np.int64)
        index[used] = np.arange(used.size)
        groups_points = {k: index[v][index[v] >= 0] for k, v in _file_groups(m).items()}
        points, tetra10 = points[used], index[tetra10]
    else:
        groups_points = _file_groups(m)
    check_extent(points, f"housing.import.file = {h.path!r}")
    return name_groups(points, tetra10, h, groups_points)


def _file_groups(m) -> dict[str, np.ndarray]:
    """Point indices of the file's named node sets and element sets."""
    groups = {k: np.unique(np.asarray(v, dtype=np.int64)) for k, v in m.point_sets.items()}
    for name, per_block in m.cell_sets.items():
        nodes = [np.asarray(m.cells[b].data)[np.asarray(ids, dtype=np.int64)].ravel()
                 for b, ids in enumerate(per_block) if ids is not None and len(ids)]
        if nodes:
            groups.setdefault(name, np.unique(np.concatenate(nodes)))
    return groups


def quadratic_tetrahedra(points: np.ndarray, tetra: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Straight-edged 10-node tetrahedra (VTK order) of linear ones: a midside node per edge.

    Parameters
    ----------
    points : numpy.ndarray
        Corner nodes [m], (n, 3).
    tetra : numpy.ndarray
        4-node tetrahedra, (n_e, 4).

    Returns
    -------
    points, tetra10 : numpy.ndarray
        Nodes with the edge midpoints appended, and the 10-node tetrahedra.
    """
    pairs = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]
    edges = np.sort(np.stack([tetra[:, list(p)] for p in pairs], axis=1).reshape(-1, 2), axis=1)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    mid = 0.5 * (points[unique[:, 0]] + points[unique[:, 1]])
    tetra10 = np.hstack([tetra, len(points) + inverse.reshape(-1, 6)])
    return np.vstack([points, mid]), tetra10


def boundary_faces(tetra10: np.ndarray) -> np.ndarray:
    """The 6-node boundary faces of a tet10 mesh: corners then midsides (01, 12, 02), (n_f, 6)."""
    corner = tetra10[:, _FACES].reshape(-1, 3)
    mids = np.stack([tetra10[:, [_EDGE_NODE[(f[0], f[1])], _EDGE_NODE[(f[1], f[2])], _EDGE_NODE[(f[0], f[2])]]]
                     for f in _FACES], axis=1).reshape(-1, 3)
    _, index, counts = np.unique(np.sort(corner, axis=1), axis=0, return_index=True, return_counts=True)
    once = index[counts == 1]
    return np.hstack([corner[once], mids[once]])


def _check_closed(points: np.ndarray, triangles: np.ndarray, where: str) -> None:
    """Raise naming the first gap when a skin is not a closed manifold."""
    edges = np.sort(triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    bad = unique[counts != 2]
    if bad.size:
        a, b = points[bad[0, 0]], points[bad[0, 1]]
        raise ValueError(f"housing.import.file = {where!r}: the radiating skin is not closed: {len(bad)} "
                         f"edges not shared by two faces, the first from {np.round(a, 5)} to "
                         f"{np.round(b, 5)} m")


def outer_skin(points: np.ndarray, faces: np.ndarray, where: str) -> np.ndarray:
    """The boundary faces of the outer surface (the component with the largest box), checked closed."""
    # scipy here, not at module level: the workflow's parse imports this module (case.housing)
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    tri = faces[:, :3]
    n_f = len(tri)
    adjacency = sp.csr_matrix((np.ones(3 * n_f), (np.repeat(np.arange(n_f), 3), tri.ravel())),
                              shape=(n_f, len(points)))
    n_comp, label = connected_components(adjacency @ adjacency.T, directed=False)
    extent = [np.ptp(points[tri[label == k].ravel()], axis=0).max() for k in range(n_comp)]
    outer = faces[label == int(np.argmax(extent))]
    _check_closed(points, outer[:, :3], where)
    return outer


def _seat_faces(points: np.ndarray, faces: np.ndarray, seat: Seat, tol: float) -> np.ndarray:
    """Boundary faces whose corners all lie on the seat's cylinder within its width."""
    axis = np.asarray(seat.axis, float) / np.linalg.norm(seat.axis)
    rel = points[faces[:, :3]] - np.asarray(seat.centre, float)
    along = rel @ axis
    radial = np.linalg.norm(rel - along[..., None] * axis, axis=-1)
    on = (np.abs(radial - seat.radius) < tol) & (np.abs(along) < 0.5 * seat.width + tol)
    return faces[on.all(axis=1)]


def name_groups(points: np.ndarray, tetra10: np.ndarray, h: ImportedHousing,
                file_groups: dict[str, np.ndarray]) -> TetMesh:
    """The groups of the parametric housing on an imported mesh: ``skin``, ``fixed``,
    ``seat_1..4``, ``pinion_nose`` (and ``housing``, every node).

    Parameters
    ----------
    points : numpy.ndarray
        Nodes [m], (n, 3).
    tetra10 : numpy.ndarray
        10-node tetrahedra (VTK order), (n_e, 10).
    h : ImportedHousing
        Seats, fixed interface and nose point.
    file_groups : dict of str to numpy.ndarray
        Named point sets of the file (for ``h.fixed_group``).

    Returns
    -------
    TetMesh
    """
    faces = boundary_faces(tetra10)
    scale = float(np.max(np.ptp(points, axis=0)))
    tol = 1e-6 * scale
    skin = outer_skin(points, faces, h.path)
    groups = {"housing": np.arange(len(points)), "skin": np.unique(skin)}
    for name, seat in zip(SEAT_NAMES, h.seats):
        on = _seat_faces(points, faces, seat, tol)
        if len(on) == 0:
            raise ValueError(f"housing.import.seats: no boundary face of {h.path!r} lies on {name} "
                             f"(centre {seat.centre} m, radius {seat.radius} m, width {seat.width} m)")
        groups[name] = np.unique(on)
    if h.fixed_group:
        if h.fixed_group not in file_groups:
            raise ValueError(f"housing.import.fixed_group = {h.fixed_group!r}: not a group of "
                             f"{h.path!r}, which has {sorted(file_groups)}")
        groups["fixed"] = np.asarray(file_groups[h.fixed_group], dtype=np.int64)
    else:
        corners = points[faces[:, :3]]
        inside = np.zeros(len(faces), dtype=bool)
        for lo, hi in h.fixed_boxes:
            inside |= ((corners >= np.asarray(lo) - tol) & (corners <= np.asarray(hi) + tol)).all(axis=(1, 2))
        if not inside.any():
            raise ValueError(f"housing.import.fixed_boxes = {h.fixed_boxes}: no boundary face of "
                             f"{h.path!r} lies inside them")
        groups["fixed"] = np.unique(faces[inside])
    skin_nodes = groups["skin"]
    nearest = skin_nodes[np.argmin(np.linalg.norm(points[skin_nodes] - np.asarray(h.nose_point), axis=1))]
    groups["pinion_nose"] = np.array([nearest])
    return TetMesh(points=points, tetra10=tetra10, groups=groups)


def parametric_seats(g: HousingGeometry) -> tuple[Seat, Seat, Seat, Seat]:
    """The seats of the parametric housing named as for an imported one (bearings 1-4) [m]."""
    c = g.sleeve_centres
    pinion = [Seat(tuple(c[j]), (0.0, 1.0, 0.0), g.pinion_seat_radius[j], g.pinion_seat_width[j]) for j in (0, 1)]
    gear = [Seat(tuple(c[j]), (1.0, 0.0, 0.0), g.gear_seat_radius, g.gear_seat_width) for j in (2, 3)]
    return (*pinion, *gear)


def parametric_fixed_boxes(g: HousingGeometry) -> tuple[tuple[tuple[float, float, float], ...], ...]:
    """Boxes holding the parametric housing's fixed tube end faces (0.1 mm thick) [m]."""
    half = g.tube_outer_radius + 1e-3
    z = g.offset
    return tuple(((x - 1e-4, -half, z - half), (x + 1e-4, half, z + half)) for x in g.tube_end_x)
