"""Closed triangle surface meshes for the BEM: checks, gmsh spheres and frequency-adaptive sizes.

The BEM stage needs a closed, consistently oriented triangle surface whose normals point out of
the body into the air. Element size follows a points-per-wavelength rule, h <= c / (f n_epw),
with a cap for geometry at low frequency, so that low frequencies use coarse meshes.
"""

from __future__ import annotations

import numpy as np


def check_closed_surface(vertices: np.ndarray, triangles: np.ndarray) -> float:
    """Check that a triangle mesh is closed, oriented and has outward normals.

    Parameters
    ----------
    vertices : numpy.ndarray
        Vertex coordinates, shape (n_vertices, 3), in m.
    triangles : numpy.ndarray
        Vertex indices of each triangle, shape (n_triangles, 3); the normal of (a, b, c) is
        (b - a) x (c - a).

    Returns
    -------
    float
        Enclosed volume in m^3 (positive for outward normals).

    Raises
    ------
    ValueError
        If the arrays have the wrong shape, a vertex is unused, an edge is not shared by exactly
        two triangles with opposite orientation, or the normals point inward.
    """
    vertices = np.asarray(vertices, dtype=float)
    triangles = np.asarray(triangles)
    if vertices.ndim != 2 or vertices.shape[1] != 3:
        raise ValueError(f"vertices: expected shape (n, 3), got {vertices.shape}")
    if triangles.ndim != 2 or triangles.shape[1] != 3 or not np.issubdtype(triangles.dtype, np.integer):
        raise ValueError(f"triangles: expected integer shape (m, 3), got {triangles.dtype} {triangles.shape}")
    if triangles.min() < 0 or triangles.max() >= len(vertices):
        raise ValueError(f"triangles: indices must lie in [0, {len(vertices) - 1}]")
    unused = np.setdiff1d(np.arange(len(vertices)), triangles.ravel())
    if unused.size:
        raise ValueError(f"vertices: {unused.size} vertices are not used by any triangle (first {unused[0]})")
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    forward = {tuple(e) for e in directed}
    if len(forward) != len(directed):
        raise ValueError("triangles: an edge is used twice in the same direction (inconsistent orientation)")
    if any((b, a) not in forward for a, b in forward):
        raise ValueError("triangles: the surface is not closed (an edge belongs to only one triangle)")
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    volume = float(np.einsum("ij,ij->", a, np.cross(b, c)) / 6.0)
    if volume <= 0.0:
        raise ValueError(
            f"triangles: normals point inward (enclosed volume {volume:.3e} m^3 <= 0); reverse the triangles"
        )
    return volume


def element_size_for_frequency(
    frequency: float, sound_speed: float, elements_per_wavelength: float, max_size: float
) -> float:
    """Element size that resolves the wavelength, capped for geometry at low frequency.

    Parameters
    ----------
    frequency : float
        Frequency in Hz (> 0).
    sound_speed : float
        Speed of sound [m/s].
    elements_per_wavelength : float
        Minimum number of elements per wavelength (>= 6 in this project).
    max_size : float
        Largest element size in m that still describes the geometry.

    Returns
    -------
    float
        Element size [m], min(c / (f n), max_size).
    """
    for name, value in (("frequency", frequency), ("sound_speed", sound_speed), ("max_size", max_size)):
        if not value > 0.0:
            raise ValueError(f"{name}: expected > 0, got {value}")
    if elements_per_wavelength < 6.0:
        raise ValueError(f"elements_per_wavelength: expected >= 6, got {elements_per_wavelength}")
    return min(sound_speed / (frequency * elements_per_wavelength), max_size)


def frequency_bands(
    frequencies: np.ndarray, sound_speed: float, elements_per_wavelength: float, max_size: float, ratio: float
) -> list[tuple[float, np.ndarray]]:
    """Group frequencies into bands that share one mesh, sized for each band's top frequency.

    Frequencies up to f_cap = c / (n max_size) share the coarsest mesh (max_size); above it band
    edges rise geometrically, f_cap ratio^j, and each band's element size resolves the highest
    frequency it holds. The BEM cost per frequency grows as h^-4 (dense assembly of N ~ h^-2
    DOF), so a small ratio wastes little on over-resolved low ends of bands, at the price of
    more meshes (jobs).

    Parameters
    ----------
    frequencies : numpy.ndarray
        Analysis frequencies in Hz (> 0).
    sound_speed : float
        Speed of sound [m/s].
    elements_per_wavelength : float
        Minimum number of elements per wavelength (>= 6).
    max_size : float
        Largest element size in m (geometric fidelity at low frequency).
    ratio : float
        Top-to-bottom frequency ratio of a band (> 1).

    Returns
    -------
    list of (float, numpy.ndarray)
        (element size [m], indices into `frequencies`), coarsest first; only non-empty bands.
    """
    frequencies = np.asarray(frequencies, dtype=float)
    if not ratio > 1.0:
        raise ValueError(f"ratio: expected > 1, got {ratio}")
    needed = np.array(
        [element_size_for_frequency(f, sound_speed, elements_per_wavelength, max_size) for f in frequencies]
    )
    f_cap = sound_speed / (elements_per_wavelength * max_size)
    level = np.where(
        needed >= max_size, 0, 1 + np.floor(np.log(np.maximum(frequencies, f_cap) / f_cap) / np.log(ratio) - 1e-12)
    ).astype(int)
    bands = []
    for lev in np.unique(level):
        index = np.flatnonzero(level == lev)
        bands.append((float(needed[index].min()), index))
    return bands


def sphere_mesh(
    radius: float, element_size: float, centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh of a sphere surface with outward normals, made by gmsh.

    Parameters
    ----------
    radius : float
        Sphere radius [m].
    element_size : float
        Target element edge length [m].
    centre : tuple of float
        Centre [m].

    Returns
    -------
    vertices : numpy.ndarray
        Shape (n, 3), in m, on the sphere.
    triangles : numpy.ndarray
        Shape (m, 3), outward oriented.
    """
    import gmsh

    if not radius > 0.0 or not element_size > 0.0:
        raise ValueError(f"radius, element_size: expected > 0, got {radius}, {element_size}")
    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("sphere")
        gmsh.model.occ.addSphere(*centre, radius)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", element_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", element_size)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.model.mesh.generate(2)
        return _surface_arrays(gmsh)
    finally:
        gmsh.finalize()


def remesh_surface(
    vertices: np.ndarray, triangles: np.ndarray, element_size: float, feature_angle_deg: float = 40.0
) -> tuple[np.ndarray, np.ndarray]:
    """Remesh a closed triangle surface at a new element size with gmsh.

    The input (e.g. the fine housing skin of the FE stage) is split into patches at sharp edges
    (dihedral angle above `feature_angle_deg`), reparametrised, and meshed again, so a BEM mesh
    for each frequency band can be made from one fine skin.

    Parameters
    ----------
    vertices : numpy.ndarray
        Shape (n, 3), in m.
    triangles : numpy.ndarray
        Shape (m, 3), closed, outward oriented.
    element_size : float
        Target element size [m].
    feature_angle_deg : float
        Edges sharper than this angle in degrees are kept as patch boundaries.

    Returns
    -------
    vertices, triangles : numpy.ndarray
        The new mesh, closed and outward oriented.
    """
    import gmsh

    check_closed_surface(vertices, triangles)
    if not element_size > 0.0:
        raise ValueError(f"element_size: expected > 0, got {element_size}")
    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("skin")
        surf = gmsh.model.addDiscreteEntity(2)
        tags = np.arange(1, len(vertices) + 1)
        gmsh.model.mesh.addNodes(2, surf, tags, np.asarray(vertices, dtype=float).ravel())
        gmsh.model.mesh.addElementsByType(surf, 2, [], (np.asarray(triangles) + 1).ravel())
        gmsh.model.mesh.classifySurfaces(np.radians(feature_angle_deg), True, True, np.pi)
        gmsh.model.mesh.createGeometry()
        gmsh.model.geo.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", element_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", element_size)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.model.mesh.clear()
        gmsh.model.mesh.generate(2)
        new_vertices, new_triangles = _surface_arrays(gmsh)
    finally:
        gmsh.finalize()
    return new_vertices, new_triangles


def _surface_arrays(gmsh) -> tuple[np.ndarray, np.ndarray]:
    """Collect the triangles of the current gmsh model, renumbered and oriented outward."""
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    types, _, elem_nodes = gmsh.model.mesh.getElements(2)
    if 2 not in list(types):
        raise RuntimeError("gmsh: meshing produced no triangles")
    tri_tags = np.asarray(elem_nodes[list(types).index(2)], dtype=np.int64).reshape(-1, 3)
    used, inverse = np.unique(tri_tags, return_inverse=True)
    lookup = {int(t): i for i, t in enumerate(node_tags)}
    xyz = np.asarray(coords).reshape(-1, 3)[[lookup[int(t)] for t in used]]
    triangles = inverse.reshape(-1, 3).astype(np.int64)
    a, b, c = (xyz[triangles[:, i]] for i in range(3))
    if np.einsum("ij,ij->", a, np.cross(b, c)) < 0.0:
        triangles = triangles[:, ::-1].copy()
    return xyz, triangles
