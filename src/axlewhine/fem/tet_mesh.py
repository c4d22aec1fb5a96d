"""Quadratic tetrahedral meshes with named point sets, read from gmsh.

Kept apart from the FE assembly so that stages which only mesh or read meshes (housing geometry,
BEM skins) do not need scikit-fem.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# gmsh 10-node tetrahedron node order -> meshio/VTK order (gmsh swaps the last two edge nodes).
GMSH_TO_VTK_TET10 = np.array([0, 1, 2, 3, 4, 5, 6, 7, 9, 8])
# gmsh element type numbers used here.
GMSH_TET10 = 11


@dataclass(frozen=True, eq=False)
class TetMesh:
    """A quadratic tetrahedral mesh with named point sets.

    Attributes
    ----------
    points : ndarray, shape (n_points, 3)
        Node coordinates [m].
    tetra10 : ndarray, shape (n_elements, 10)
        10-node tetrahedra in meshio/VTK node order (4 vertices, then edges 01, 12, 02, 03, 13, 23).
    groups : dict of str to ndarray
        Sorted point indices of each named physical group (any dimension).
    """

    points: np.ndarray
    tetra10: np.ndarray
    groups: dict[str, np.ndarray] = field(default_factory=dict)


def tet10_mesh_from_gmsh() -> TetMesh:
    """Read the quadratic tetrahedral mesh and all physical groups of the current gmsh model.

    Call after ``gmsh.model.mesh.generate(3)`` and ``gmsh.model.mesh.setOrder(2)``.

    Returns
    -------
    TetMesh
        Points, tetrahedra (VTK order) and the point indices of every named physical group.
    """
    import gmsh

    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = np.full(int(tags.max()) + 1, -1, dtype=np.int64)
    index[tags.astype(np.int64)] = np.arange(len(tags))
    points = coords.reshape(-1, 3)
    _, node_tags = gmsh.model.mesh.getElementsByType(GMSH_TET10)
    if len(node_tags) == 0:
        raise RuntimeError("gmsh model: expected 10-node tetrahedra (mesh order 2), found none")
    tetra10 = index[node_tags.astype(np.int64).reshape(-1, 10)][:, GMSH_TO_VTK_TET10]
    groups = {}
    for dim, tag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, tag) or f"{dim}:{tag}"
        nodes, _ = gmsh.model.mesh.getNodesForPhysicalGroup(dim, tag)
        groups[name] = np.unique(index[nodes.astype(np.int64)])
    return TetMesh(points=points, tetra10=tetra10, groups=groups)


def compact(mesh: TetMesh) -> TetMesh:
    """The mesh without the points no tetrahedron uses (e.g. a geometry's control points),
    renumbered; the groups keep only used points."""
    used = np.unique(mesh.tetra10)
    index = np.full(len(mesh.points), -1, dtype=np.int64)
    index[used] = np.arange(used.size)
    groups = {name: index[ids[index[ids] >= 0]] for name, ids in mesh.groups.items()}
    return TetMesh(points=mesh.points[used], tetra10=index[mesh.tetra10], groups=groups)
