"""Outer radiating skin of the housing as a closed, outward-oriented triangle surface.

Two uses: the coarse BEM surface mesh (its element size set per frequency band from a
points-per-wavelength rule), and the interpolation of FE displacements onto any set of skin
points (the BEM vertices) to give the surface normal velocity.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING

import gmsh
import numpy as np

from axlewhine.housing.geometry import HousingGeometry, gmsh_session

if TYPE_CHECKING:
    import scipy.sparse as sp


@dataclass(frozen=True, eq=False)
class SkinMesh:
    """Closed triangulated surface with outward normals.

    Attributes
    ----------
    points : ndarray, shape (n_points, 3)
        Vertex coordinates [m].
    triangles : ndarray of int, shape (n_triangles, 3)
        Vertex indices, counter-clockwise seen from outside (normals point outward).
    """

    points: np.ndarray
    triangles: np.ndarray

    @property
    def normals(self) -> np.ndarray:
        """Unit outward normal of each triangle, shape (n_triangles, 3)."""
        n = self._cross()
        return n / np.linalg.norm(n, axis=1, keepdims=True)

    @property
    def areas(self) -> np.ndarray:
        """Triangle areas [m^2]."""
        return 0.5 * np.linalg.norm(self._cross(), axis=1)

    @property
    def vertex_normals(self) -> np.ndarray:
        """Area-weighted unit outward normal at each vertex, shape (n_points, 3)."""
        acc = np.zeros_like(self.points)
        cross = self._cross()
        for k in range(3):
            np.add.at(acc, self.triangles[:, k], cross)
        return acc / np.linalg.norm(acc, axis=1, keepdims=True)

    @property
    def enclosed_volume(self) -> float:
        """Volume enclosed by the surface [m^3], positive for outward orientation."""
        p = self.points[self.triangles]
        return float(np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6.0)

    def _cross(self) -> np.ndarray:
        p = self.points[self.triangles]
        return np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])


def edge_use_counts(triangles: np.ndarray) -> np.ndarray:
    """How many triangles share each undirected edge (2 everywhere on a closed manifold)."""
    edges = np.sort(triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return counts


def orient_outward(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Orient a closed triangulated surface consistently, with normals pointing outward.

    Breadth-first propagation over shared edges makes neighbours traverse their common edge
    in opposite directions; the sign of the enclosed volume then fixes the global sense.

    Parameters
    ----------
    points : ndarray, shape (n_points, 3)
        Vertex coordinates [m].
    triangles : ndarray of int, shape (n_triangles, 3)
        Triangles of one closed, connected, manifold surface.

    Returns
    -------
    ndarray of int, shape (n_triangles, 3)
    """
    tris = np.array(triangles, dtype=np.int64)
    if np.any(edge_use_counts(tris) != 2):
        raise ValueError("triangles: expected a closed manifold surface (every edge in exactly "
                         "two triangles)")
    directed = tris[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2)
    key = np.sort(directed, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    pair = order.reshape(-1, 2)  # the two half-edges of every edge
    neighbour = np.empty(len(directed), dtype=np.int64)
    neighbour[pair[:, 0]], neighbour[pair[:, 1]] = pair[:, 1], pair[:, 0]
    flip = np.zeros(len(tris), dtype=bool)
    seen = np.zeros(len(tris), dtype=bool)
    for seed in range(len(tris)):
        if seen[seed]:
            continue
        if seed > 0:
            raise ValueError("triangles: expected one connected surface, got several")
        seen[seed] = True
        queue = deque([seed])
        while queue:
            t = queue.popleft()
            for e in range(3 * t, 3 * t + 3):
                h = neighbour[e]
                u = h // 3
                same = np.array_equal(directed[e], directed[h])  # same direction: inconsistent
                if not seen[u]:
                    flip[u] = flip[t] ^ same
                    seen[u] = True
                    queue.append(u)
    tris[flip] = tris[flip][:, ::-1]
    if SkinMesh(np.asarray(points, float), tris).enclosed_volume < 0:
        tris = tris[:, ::-1]
    return tris


def mesh_skin(g: HousingGeometry, element_size: float) -> SkinMesh:
    """Triangulate only the outer skin of the housing at a given element size.

    Parameters
    ----------
    g : HousingGeometry
        Dimensions [m].
    element_size : float
        Target triangle size [m], > 0; see :func:`axlewhine.acoustics.meshes.element_size_for_frequency`.

    Returns
    -------
    SkinMesh
        Closed, outward-oriented surface.
    """
    if not element_size > 0:
        raise ValueError(f"element_size: expected > 0 m, got {element_size}")
    with gmsh_session("housing_skin"):
        groups = g.build_cad()
        points, triangles = mesh_current_faces(groups["skin"], element_size)
    return SkinMesh(points=points, triangles=orient_outward(points, triangles))


def mesh_current_faces(faces: list[int], element_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate the surfaces of the current gmsh model at ``element_size`` [m]; the points
    [m] and (unoriented) triangles of the given faces, compactly numbered."""
    # curvature-based refinement keeps the small radii (nose, tubes) resolved
    gmsh.option.setNumber("Mesh.MeshSizeMax", element_size)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 8)
    gmsh.model.mesh.generate(2)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    node_tags = np.concatenate([gmsh.model.mesh.getElementsByType(2, tag)[1] for tag in faces]).astype(np.int64)
    used, inverse = np.unique(node_tags, return_inverse=True)
    lookup = dict(zip(tags.astype(np.int64), coords.reshape(-1, 3)))
    return np.array([lookup[t] for t in used]), inverse.reshape(-1, 3)


def boundary_triangles(tetra10: np.ndarray, on_surface: np.ndarray) -> np.ndarray:
    """Corner triangles of the tetrahedral boundary faces whose vertices all lie in a point set.

    Parameters
    ----------
    tetra10 : ndarray of int, shape (n_elements, 10)
        Tetrahedra (VTK order; the first four are the vertices).
    on_surface : ndarray of int
        Point indices of the surface (e.g. the ``skin`` group).

    Returns
    -------
    ndarray of int, shape (n_faces, 3)
        Unoriented triangles.
    """
    faces = tetra10[:, [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]].reshape(-1, 3)
    _, index, counts = np.unique(np.sort(faces, axis=1), axis=0, return_index=True,
                                 return_counts=True)
    outer = faces[index[counts == 1]]
    member = np.zeros(int(tetra10.max()) + 1, dtype=bool)
    member[on_surface] = True
    return outer[member[outer].all(axis=1)]


def surface_interpolation(
    source_points: np.ndarray,
    source_triangles: np.ndarray,
    target_points: np.ndarray,
    *,
    candidates: int = 12,
) -> sp.csr_matrix:
    """Linear interpolation from a triangulated surface's vertices to nearby target points.

    Each target point is projected onto the closest of the triangles around its nearest
    source vertices; the barycentric weights of that projection form one sparse row.

    Parameters
    ----------
    source_points : ndarray, shape (n_source, 3)
        Vertices carrying the field [m], e.g. FE skin nodes.
    source_triangles : ndarray of int, shape (n_tri, 3)
        Triangles over ``source_points``.
    target_points : ndarray, shape (n_target, 3)
        Points to interpolate to [m], on or near the surface.
    candidates : int, optional
        Nearest source triangles (by centroid) examined per target point.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n_target, n_source)
        Rows sum to one.
    """
    # scipy here, not at module level: the workflow's parse imports this module (case.housing)
    import scipy.sparse as sp
    from scipy.spatial import cKDTree

    src = np.asarray(source_points, float)
    tri = np.asarray(source_triangles, np.int64)
    tgt = np.asarray(target_points, float)
    tree = cKDTree(src[tri].mean(axis=1))
    _, cand = tree.query(tgt, k=min(candidates, len(tri)))
    a, b, c = (src[tri[cand, k]] for k in range(3))
    w = _closest_barycentric(tgt[:, None, :], a, b, c)
    proj = w[..., 0:1] * a + w[..., 1:2] * b + w[..., 2:3] * c
    best = np.argmin(np.linalg.norm(proj - tgt[:, None, :], axis=2), axis=1)
    rows = np.arange(len(tgt))
    weights = w[rows, best]
    cols = tri[cand[rows, best]]
    return sp.csr_matrix((weights.ravel(), (np.repeat(rows, 3), cols.ravel())),
                         shape=(len(tgt), len(src)))


def _closest_barycentric(p, a, b, c) -> np.ndarray:
    """Barycentric coordinates of the closest point of triangles (a, b, c) to p (clamped)."""
    ab, ac, ap = b - a, c - a, p - a
    d00 = np.einsum("...i,...i", ab, ab)
    d01 = np.einsum("...i,...i", ab, ac)
    d11 = np.einsum("...i,...i", ac, ac)
    d20 = np.einsum("...i,...i", ap, ab)
    d21 = np.einsum("...i,...i", ap, ac)
    den = d00 * d11 - d01**2
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    bary = np.clip(np.stack([1 - v - w, v, w], axis=-1), 0.0, None)
    return bary / bary.sum(axis=-1, keepdims=True)


def fe_skin(points: np.ndarray, tetra10: np.ndarray, on_surface: np.ndarray
            ) -> tuple[np.ndarray, SkinMesh]:
    """The FE outer skin on its own corner nodes: closed, outward, compactly numbered.

    The radiating surface the housing's own displacement lives on (no interpolation): the BEM
    reads mode shapes at these vertices.

    Parameters
    ----------
    points : ndarray, shape (n_points, 3)
        FE mesh node coordinates [m].
    tetra10 : ndarray of int, shape (n_elements, 10)
        Quadratic tetrahedra (VTK order).
    on_surface : ndarray of int
        Point indices of the outer skin group.

    Returns
    -------
    nodes : ndarray of int, shape (n_vertices,)
        FE mesh point of each skin vertex.
    skin : SkinMesh
        Corner triangles over those vertices, normals outward.
    """
    tris = orient_outward(points, boundary_triangles(tetra10, on_surface))
    nodes, local = np.unique(tris, return_inverse=True)
    return nodes, SkinMesh(points=np.asarray(points, float)[nodes],
                           triangles=local.reshape(tris.shape))
