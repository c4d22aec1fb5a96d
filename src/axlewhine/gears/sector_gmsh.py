"""gmsh geometry and quadratic tetrahedral mesh of a solid sector from its structured nodes.

The source is the sector's structured vertex layout (:class:`axlewhine.gears.solid_sector.
SectorGrid`: per flank grid station a section of quadrilateral cells in (angle, height) about
the member axis, rim block and tooth blocks). Its geometry in gmsh's built-in kernel, one
entity per cell so that the mesh vertices are the source nodes themselves (the flank's nodes
are the generated flank grid points):

- curves across a section (constant cone distance and height) are circle arcs about the member
  axis (exact); curves up a tooth (its flanks and the columns between them, the fillet rows
  and the flank rows each) and along the face (every node from toe to heel) are the cubic
  Bezier pieces of the C2 cubic spline (chord-length parameter) through the whole grid line;
  the rim's radial lines are straight (exact);
- every cell face is the Coons surface of its four curves, meshed transfinite (one cell per
  curve, two triangles on the diagonal from its first corner);
- every cell (hexahedron) is split into the six tetrahedra of the Kuhn pattern around its
  diagonal from corner s0 to s6, all cells in one (angle, height, station) frame so that the
  split conforms across every interior face and matches the surface triangles; of the frame's
  four distinct orientations (as is, or one axis reversed) the one whose split has the largest
  smallest gamma. (gmsh's own transfinite split of a hexahedron into six tetrahedra cuts the
  narrow top lands and fillets of these cells into slivers: gamma 0.002 on gear set A's
  pinion, against 0.067 for the Kuhn split of the same cells.)

Then ``setOrder(2)``: gmsh puts the mid-side nodes of edges on curves on their curve; those of
the cells' face and body diagonals go to the cell's transfinite interpolation
(:func:`_transfinite_mid_nodes`), so every mid-side node on a boundary of the body lies on the
curved geometry (the cubic splines, the arcs, the Coons faces between them).

Physical groups: "flank k" (the loaded active flank faces of tooth k), "mount" (the clamped
mounting surface). Checked after meshing (criteria fixed before the first mesh): every
element valid, gmsh's minimal signed inverse condition number of the curved element
minSICN > ``MIN_SICN`` = 0 (no inverted or folded quadratic tetrahedron), and no sliver, the
inscribed-to-circumscribed radius ratio gamma (1 for the regular tetrahedron) >= ``MIN_GAMMA``
= 0.05; a failure names the station interval and the tooth (or the rim). The boundary
triangles' nodes must all be the tetrahedra's (conforming surface and volume meshes).
"""

from __future__ import annotations

from itertools import pairwise
from typing import TYPE_CHECKING

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial import cKDTree

from axlewhine.fem.tet_mesh import TetMesh, compact, tet10_mesh_from_gmsh

if TYPE_CHECKING:
    from axlewhine.gears.blank import Cone
    from axlewhine.gears.solid_sector import SectorGrid

#: Smallest accepted minimal signed inverse condition number of a quadratic tetrahedron [-].
MIN_SICN = 0.0
#: Smallest accepted inscribed-to-circumscribed radius ratio (gmsh's gamma) [-].
MIN_GAMMA = 0.05
#: gmsh element types: linear and quadratic tetrahedra, quadratic triangles.
TET4, TET10, TRI6 = 4, 11, 9
#: Corners of a transfinite hexahedron's faces (gmsh's canonical order, first two along the
#: face's first axis).
FACES = ((0, 1, 5, 4), (1, 2, 6, 5), (3, 2, 6, 7), (0, 3, 7, 4), (0, 1, 2, 3), (4, 5, 6, 7))
#: (i, j, k) offsets of the hexahedron's corners s0 .. s7 (gmsh's canonical order).
CORNERS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                    [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]])
#: The six Kuhn tetrahedra of a hexahedron about its diagonal s0 - s6 (corner numbers; the
#: paths s0 -> s6 along the axes, those of odd axis permutations with two corners swapped:
#: one orientation).
KUHN = np.array([[0, 1, 2, 6], [0, 5, 1, 6], [0, 2, 3, 6], [0, 3, 7, 6], [0, 4, 5, 6],
                 [0, 7, 4, 6]])
#: The hexahedron's twelve edges (corner numbers).
EDGES = ((0, 1), (1, 2), (2, 3), (0, 3), (4, 5), (5, 6), (6, 7), (4, 7), (0, 4), (1, 5),
         (2, 6), (3, 7))


def bezier_controls(points: np.ndarray) -> np.ndarray:
    """Inner control points of the cubic Bezier pieces of the C2 cubic spline through points.

    Parameters
    ----------
    points : numpy.ndarray
        (m, 3) points of a grid line, m >= 2 [m].

    Returns
    -------
    numpy.ndarray
        (m - 1, 2, 3) the two inner control points of each piece [m] (chord-length parameter,
        not-a-knot ends; two points: the straight line).
    """
    t = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    if len(points) == 2:
        slope = np.repeat((points[1:] - points[:1]) / t[1], 2, axis=0)
    else:
        slope = CubicSpline(t, points, axis=0)(t, 1)
    step = np.diff(t)[:, None] / 3.0
    return np.stack([points[:-1] + step * slope[:-1], points[1:] - step * slope[1:]], axis=1)


def sector_gmsh(source: SectorGrid, cone: Cone) -> tuple[TetMesh, dict]:
    """Quadratic tetrahedral gmsh mesh of the sector's cells, checked (see the module).

    Parameters
    ----------
    source : SectorGrid
        Structured nodes of the sector.
    cone : Cone
        Pitch cone of the member (its axis: the arcs' centres).

    Returns
    -------
    tuple
        (TetMesh with the groups "flank k" and "mount", only the tetrahedra's nodes;
        {"minSICN": smallest minSICN, "gamma": smallest gamma} [-]).
    """
    import gmsh

    xyz = source.points.reshape(-1, 3)
    cells, owner = cell_corners(source)
    cells = _in_frame(cells, best_frame(xyz, cells))                   # (C, 8) s0 .. s7
    tets = _oriented(xyz, cells[:, KUHN], source, owner)             # (C, 6, 4) source ids
    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("Geometry.AutoCoherence", 0)
        gmsh.model.add("sector")
        volumes = _geometry(gmsh, source, cone, cells)
        gmsh.model.mesh.generate(2)
        node = _vertex_nodes(gmsh, xyz)                                # source id -> node tag
        # all in one call (gmsh's cost is per call), tagged so that a tag gives its cell; in the
        # first cell's volume (the volumes are the faces' containers, the elements' entity
        # carries no geometry: mid-side nodes inside a cell are placed below)
        first = gmsh.model.mesh.getMaxElementTag() + 1
        gmsh.model.mesh.addElementsByType(volumes[0], TET4, (first + np.arange(tets.size // 4)).tolist(),
                                          node[tets].ravel().tolist())
        gmsh.model.mesh.setOrder(2)                                     # (renumbers nodes)
        _transfinite_mid_nodes(gmsh, _vertex_nodes(gmsh, xyz)[cells])
        quality = _checked(gmsh, source, owner, first)
        mesh = tet10_mesh_from_gmsh()
        _, tri = gmsh.model.mesh.getElementsByType(TRI6)
        tags, _, _ = gmsh.model.mesh.getNodes()
        in_tets = np.isin(tri, tags[np.unique(mesh.tetra10)])
        if not np.all(in_tets):
            raise RuntimeError(f"solid sector: {np.sum(~in_tets)} boundary triangle nodes "
                               "belong to no tetrahedron (surface and volume meshes differ)")
        return compact(mesh), quality
    finally:
        gmsh.finalize()


def cell_corners(source: SectorGrid) -> tuple[np.ndarray, list]:
    """Source node ids (C, 2, 2, 2) [angle, height, station offset] of every cell, and each
    cell's (station interval, block)."""
    n_l, n_sec, _ = source.points.shape
    cells, owner = [], []
    for s in range(n_l - 1):
        for block, ids in enumerate(source.blocks):
            quad = np.stack([ids[:-1, :-1], ids[1:, :-1], ids[:-1, 1:], ids[1:, 1:]], -1)
            quad = quad.reshape(-1, 2, 2)                    # [cell, angle, height]
            cells.append(np.stack([s * n_sec + quad, (s + 1) * n_sec + quad], axis=-1))
            owner += [(s, block)] * len(quad)
    return np.concatenate(cells), owner


def _in_frame(cells: np.ndarray, flip: np.ndarray) -> np.ndarray:
    """(C, 8) corners s0 .. s7 of the cells in the frame with the axes ``flip`` reversed."""
    i, j, k = (CORNERS ^ flip).T
    return cells[:, i, j, k]


def gamma(x: np.ndarray) -> np.ndarray:
    """Inscribed-to-circumscribed radius ratio 3 r / R of tetrahedra (..., 4, 3) [-]."""
    e = x[..., 1:, :] - x[..., :1, :]
    vol = np.abs(np.linalg.det(e)) / 6.0
    faces = ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))
    area = sum(0.5 * np.linalg.norm(np.cross(x[..., b, :] - x[..., a, :],
                                             x[..., c, :] - x[..., a, :]), axis=-1)
               for a, b, c in faces)
    centre = np.linalg.solve(2.0 * e, np.sum(e**2, axis=-1)[..., None])[..., 0]
    return 9.0 * vol / area / np.linalg.norm(centre, axis=-1)


def best_frame(xyz: np.ndarray, cells: np.ndarray) -> np.ndarray:
    """Axis reversals (i, j, k) of the common cell frame (none, or one axis: the Kuhn split's
    four distinct orientations) whose split has the largest smallest gamma."""
    frames = np.vstack([np.zeros(3, int), np.eye(3, dtype=int)])
    worst = [gamma(xyz[_in_frame(cells, f)[:, KUHN]]).min() for f in frames]
    return frames[int(np.argmax(worst))]


def split_gamma(source: SectorGrid) -> tuple[np.ndarray, list]:
    """Smallest gamma of the six linear tetrahedra of every cell in the split that
    :func:`sector_gmsh` meshes (the frame of :func:`best_frame`), and each cell's (station
    interval, block): the vertex quality of the mesh from the layout alone (gmsh's gamma of a
    quadratic tetrahedron is that of its vertices) [-]."""
    xyz = source.points.reshape(-1, 3)
    cells, owner = cell_corners(source)
    cells = _in_frame(cells, best_frame(xyz, cells))
    return gamma(xyz[cells[:, KUHN]]).min(axis=1), owner


def _where(source: SectorGrid, station: int, block: int) -> str:
    """A cell's station interval and tooth (or the rim), for messages."""
    k = source.tooth_block[block]
    L = source.cone_distance
    return (f"between stations {station} and {station + 1} (cone distance {L[station]:.4f} .. "
            f"{L[station + 1]:.4f} m), " + ("rim/blank" if k is None else f"tooth {k}"))


def _oriented(xyz: np.ndarray, tets: np.ndarray, source: SectorGrid, owner: list) -> np.ndarray:
    """Tetrahedra (C, 6, 4) turned to positive volume (they share one orientation, else the
    cells fold: refused, naming the first folded cell)."""
    x = xyz[tets]
    vol = np.linalg.det(x[..., 1:, :] - x[..., :1, :])
    sign = np.sign(np.median(vol))
    bad = np.flatnonzero(np.any(sign * vol <= 0.0, axis=1))
    if bad.size:
        raise ValueError(f"solid sector: {bad.size} cells with inverted tetrahedra, the first "
                         f"{_where(source, *owner[bad[0]])} (the flank grid folds the section); "
                         "expected a flank grid with monotone heights and angles")
    return tets if sign > 0 else tets[..., [0, 2, 1, 3]]


def _geometry(gmsh, source: SectorGrid, cone: Cone, cells: np.ndarray) -> list[int]:
    """Points, curves, transfinite faces and the volume of every cell (tags in the order of
    ``cells``, (C, 8) corners s0 .. s7), with the physical groups."""
    geo = gmsh.model.geo
    n_l, n_sec, _ = source.points.shape
    xyz = source.points.reshape(-1, 3)
    for g, x in enumerate(xyz):
        geo.addPoint(*x, tag=g + 1)
    extra = [len(xyz)]

    def point(x) -> int:
        extra[0] += 1
        return geo.addPoint(*x, tag=extra[0])

    curves = {}

    def bezier(a, b, controls):
        curves[a, b] = geo.addBezier([a + 1, point(controls[0]), point(controls[1]), b + 1])

    centres = {}
    for s in range(n_l):
        base = s * n_sec
        for ids in source.blocks:
            for row in base + ids:                       # across: arcs about the axis
                axial = (xyz[row[0]] - cone.apex) @ cone.axis
                key = (s, round(float(axial), 12))
                if key not in centres:
                    centres[key] = point(cone.apex + axial * cone.axis)
                for a, b in pairwise(row):
                    if (a, b) not in curves:
                        curves[a, b] = geo.addCircleArc(a + 1, centres[key], b + 1)
            for line in (base + ids).T:                  # up: lines (rim), splines (teeth)
                if ids is source.blocks[0]:
                    for a, b in pairwise(line):
                        curves[a, b] = geo.addLine(a + 1, b + 1)
                    continue
                # the fillet's and the flank's rows on splines of their own (the flank's
                # data alone: a spline through both rings on the fillet's flare)
                for part in (line[:source.fillet + 1], line[source.fillet:]):
                    for (a, b), ctrl in zip(pairwise(part), bezier_controls(xyz[part])):
                        bezier(a, b, ctrl)
    for n in range(n_sec):                               # along the face: splines
        line = n + n_sec * np.arange(n_l)
        for (a, b), ctrl in zip(pairwise(line), bezier_controls(xyz[line])):
            bezier(a, b, ctrl)

    def curve(a, b) -> int:
        return curves[a, b] if (a, b) in curves else -curves[b, a]

    faces, volumes = {}, []
    for corners in cells:
        tags = []
        for face in FACES:
            c = corners[list(face)]
            key = frozenset(c.tolist())
            if key not in faces:
                loop = geo.addCurveLoop([curve(c[m], c[(m + 1) % 4]) for m in range(4)])
                faces[key] = (geo.addSurfaceFilling([loop]), c)
            tags.append(faces[key][0])
        volumes.append(geo.addVolume([geo.addSurfaceLoop(tags)]))
    geo.synchronize()
    for tag in curves.values():
        gmsh.model.mesh.setTransfiniteCurve(tag, 2)
    for tag, c in faces.values():
        # the diagonal c0 - c2 of every face: the Kuhn split's
        gmsh.model.mesh.setTransfiniteSurface(tag, "Right", (c + 1).tolist())

    def lengthwise_faces(edges) -> list[int]:
        return [faces[frozenset({s * n_sec + a, s * n_sec + b, (s + 1) * n_sec + a,
                                 (s + 1) * n_sec + b})][0]
                for s in range(n_l - 1) for a, b in edges]

    for k, line in source.flank.items():
        gmsh.model.addPhysicalGroup(2, lengthwise_faces(list(pairwise(line))), name=f"flank {k}")
    gmsh.model.addPhysicalGroup(2, lengthwise_faces(list(pairwise(source.mount))), name="mount")
    return volumes


def _vertex_nodes(gmsh, xyz: np.ndarray) -> np.ndarray:
    """gmsh node tag of every source node (the surface mesh's vertex at its point)."""
    tags, coords, _ = gmsh.model.mesh.getNodes(0)
    dist, near = cKDTree(coords.reshape(-1, 3)).query(xyz)
    if dist.max() > 1e-9 * np.ptp(xyz, axis=0).max():
        raise RuntimeError("solid sector: a source node is no mesh vertex")
    return tags[near].astype(np.int64)


def _transfinite_mid_nodes(gmsh, node: np.ndarray) -> None:
    """Place the mid-side nodes of the cells' face and body diagonals on the cells' transfinite
    interpolation: a face diagonal's at the face's Coons centre (half its edges' mid-side nodes
    less a quarter of its corners), the body diagonal's at the cell's (half the six face
    centres, less a quarter of the twelve edges' mid-side nodes, plus an eighth of the eight
    corners), so that each curved cell is split into curved tetrahedra consistently (gmsh puts
    a face's mid-side nodes at the surface point closest to the straight midpoint, which on a
    thin strip curved in its own plane leaves them straight, and the body diagonal's straight).

    ``node``: (C, 8) gmsh node tags of the corners s0 .. s7 of every cell."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = np.empty(int(tags.max()) + 1, int)
    index[tags.astype(int)] = np.arange(tags.size)
    coords = coords.reshape(-1, 3)
    _, nodes = gmsh.model.mesh.getElementsByType(TET10)
    nodes = nodes.reshape(-1, 10).astype(np.int64)
    # (vertex pair) -> mid-side node, in gmsh's order of a tetrahedron's edges
    ends = np.array([[0, 1], [1, 2], [2, 0], [3, 0], [3, 2], [3, 1]])
    pairs = np.sort(nodes[:, ends].reshape(-1, 2), axis=1)
    size = int(tags.max()) + 1
    key, first = np.unique(pairs[:, 0] * size + pairs[:, 1], return_index=True)
    mids = nodes[:, 4:].reshape(-1)[first]

    def mid(a, b):
        lo, hi = np.minimum(node[:, a], node[:, b]), np.maximum(node[:, a], node[:, b])
        return mids[np.searchsorted(key, lo * size + hi)]

    x = coords[index[node]]                                        # (C, 8, 3)
    edge = {e: coords[index[mid(*e)]] for e in EDGES}
    cell = x.sum(axis=1) / 8.0 - 0.25 * sum(edge.values())
    for face in FACES:
        ring = [tuple(sorted((face[m], face[(m + 1) % 4]))) for m in range(4)]
        centre = 0.5 * sum(edge[e] for e in ring) - 0.25 * x[:, list(face)].sum(axis=1)
        cell += 0.5 * centre
        for t, c in zip(mid(face[0], face[2]), centre):
            gmsh.model.mesh.setNode(int(t), c.tolist(), [])
    for t, c in zip(mid(0, 6), cell):
        gmsh.model.mesh.setNode(int(t), c.tolist(), [])


def _checked(gmsh, source: SectorGrid, owner: list, first: int) -> dict:
    """Smallest minSICN and gamma of the quadratic tetrahedra, checked against the floors;
    ``owner``: (station interval, block) of each cell, whose six tetrahedra have the element
    tags from ``first`` on."""
    tags, _ = gmsh.model.mesh.getElementsByType(TET10)
    out = {}
    for name, floor, what in (("minSICN", MIN_SICN, "inverted curved"),
                              ("gamma", MIN_GAMMA, "sliver")):
        q = np.asarray(gmsh.model.mesh.getElementQualities(tags, name))
        bad = q <= floor if name == "minSICN" else q < floor
        if np.any(bad):
            worst = owner[(int(tags[np.argmin(q)]) - first) // 6]
            raise ValueError(f"solid sector: {int(bad.sum())} {what} tetrahedra ({name} "
                             f"{q.min():.3g}, expected {'>' if name == 'minSICN' else '>='} "
                             f"{floor}), the worst {_where(source, *worst)}; expected a "
                             "layout with cells of similar sides")
        out[name] = float(q.min())
    return out
