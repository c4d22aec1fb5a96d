"""Mesh morphs of the parametric carrier: a housing dimension changed by moving the baseline
mesh's nodes, same topology, so a housing sensitivity is a smooth function of the parameter
(a remesh at each step would add meshing noise larger than a 2 % difference).

A morph is a nodal displacement field U [m per unit relative change]: the mesh of the parameter
x (1 + h) has nodes x0 + h U, linear in h. U is evaluated at the tetrahedra's corner nodes and
each edge node is put back at its edge's midpoint, so the straight-sided P2 mesh stays straight
(and affine in the assembly).

- ``housing.wall_thickness``: the bowl shell (the cylinder about the gear axis between
  ``bowl_inner_radius`` r_i and r_o = r_i + t) thickens inwards: a node at radius r from the gear
  axis moves by -h t0 g(r) radially, g = (r_o - r) / t0 on [r_i, r_o] and (r - r_i + t0) / t0 on
  [r_i - t0, r_i] (the end walls' rims, so the field is continuous), 0 elsewhere, blended to 0
  over one wall thickness in front of the cover joint plane and around the pinion nose. The outer skin does not move, so
  the radiating surface is the baseline's. Unlike the CAD (which moves the outer radius and
  also lengthens the bosses and tubes by t), only the bowl shell changes.
- ``housing.carrier.rib_height``: every rib's tip moves outwards by h times its height, its
  foot stays: the nose ribs along their plane away from the pinion axis (above the nose, or
  above the pinion bearing bosses over them), the end-wall ribs along the gear axis away from
  the end wall. Rib nodes on the bowl, the bosses, the flanges and the cover joint plane slide
  along those surfaces.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

# g is a housing.carrier.CarrierGeometry and mesh a fem.tet_mesh.TetMesh throughout, neither
# imported: their modules reach gmsh, and the morph keys are read by core-container jobs

#: Configuration keys a morph changes, each with its field (:func:`morph_field`).
MORPH_KEYS = ("housing.wall_thickness", "housing.carrier.rib_height")
#: Edge node -> its two corner nodes, VTK tet10 order (edges 01, 12, 02, 03, 13, 23).
_EDGES = np.array([[0, 1], [1, 2], [0, 2], [0, 3], [1, 3], [2, 3]])


def _tol(g) -> float:
    """Geometric tolerance of the node selections [m]: far below any dimension, far above
    gmsh's round-off."""
    return 1e-6 * g.bowl_inner_radius


def wall_thickness_field(points: np.ndarray, g) -> np.ndarray:
    """Displacement per unit relative change of ``wall_thickness`` [m], (n_points, 3)."""
    p = np.asarray(points, dtype=float)
    t0, r_i = g.wall_thickness, g.bowl_inner_radius
    r_o = r_i + t0
    yz = np.stack([p[:, 1], p[:, 2] - g.offset], axis=1)
    r = np.linalg.norm(yz, axis=1)
    gr = np.where(r >= r_i, (r_o - r) / t0, (r - r_i + t0) / t0)
    gr = np.clip(gr, 0.0, 1.0) * (r <= r_o)
    # blend to zero over one wall thickness in front of the cover joint plane y = -cover_plane_y
    # and outside the pinion nose (whose bore and seats pierce the shell)
    gr *= np.clip((p[:, 1] + g.cover_plane_y) / t0, 0.0, 1.0)
    nose = np.hypot(p[:, 0], p[:, 2]) - g.nose_outer_radius
    gr *= np.where(p[:, 1] > 0.0, np.clip(nose / t0, 0.0, 1.0), 1.0)
    out = np.zeros_like(p)
    radial = yz / np.maximum(r, _tol(g))[:, None]
    out[:, 1:] = -t0 * gr[:, None] * radial
    return out


def _nose_rib(p: np.ndarray, g, along: int, across: int) -> np.ndarray:
    """Field of the nose rib in the plane ``across`` = 0 (coordinate index), growing along
    ``along``: rib nodes outside the bowl move by their height above the nose (or boss)."""
    tol = _tol(g)
    hr, tr = g.rib_height, g.rib_thickness
    rn = g.nose_outer_radius
    base = np.full(len(p), rn)
    (y1, y2), (w1, w2), t = g.pinion_bearing_y, g.pinion_seat_width, g.wall_thickness
    for y, w in ((y1, w1), (y2, w2)):
        on_boss = np.abs(p[:, 1] - y) <= 0.5 * w + t + tol
        base[on_boss] = rn + g.nose_boss_thickness
    r_bowl = np.hypot(p[:, 1], p[:, 2] - g.offset)
    rho = np.abs(p[:, along])
    rib = (
        (np.abs(p[:, across]) <= 0.5 * tr + tol)
        & (rho > base)
        & (rho <= rn + hr + tol)
        & (r_bowl >= g.bowl_inner_radius + g.wall_thickness - tol)
        & (p[:, 1] >= -tol)
        & (p[:, 1] <= g.nose_end_y - g.flange_thickness + tol)
    )
    out = np.zeros_like(p)
    out[rib, along] = np.sign(p[rib, along]) * hr * (rho[rib] - base[rib]) / (rn + hr - base[rib])
    return out


def _end_wall_ribs(p: np.ndarray, g) -> np.ndarray:
    """Field of the radial end-wall ribs: nodes beyond an end wall's outer face, in a rib's
    slab and outside the bearing boss, move along the gear axis by their height."""
    tol = _tol(g)
    x_lo, x_hi, _, _ = g.cover_outline
    y, z = p[:, 1], p[:, 2] - g.offset
    r = np.hypot(y, z)
    in_slab = np.zeros(len(p), dtype=bool)
    for angle in (0.25, 0.75, 1.25, 1.75):
        a = angle * np.pi
        across = y * np.cos(a) + z * np.sin(a)
        radial = -y * np.sin(a) + z * np.cos(a)
        in_slab |= (np.abs(across) <= 0.5 * g.rib_thickness + tol) & (radial > 0.0)
    rib = in_slab & (r >= g.gear_seat_radius + g.boss_thickness - tol) & (y >= -g.cover_plane_y - tol)
    out = np.zeros_like(p)
    lo, hi = rib & (p[:, 0] < x_lo), rib & (p[:, 0] > x_hi)
    out[lo, 0] = p[lo, 0] - x_lo
    out[hi, 0] = p[hi, 0] - x_hi
    return out


def rib_height_field(points: np.ndarray, g) -> np.ndarray:
    """Displacement per unit relative change of ``carrier.rib_height`` [m], (n_points, 3)."""
    p = np.asarray(points, dtype=float)
    return _nose_rib(p, g, along=2, across=0) + _nose_rib(p, g, along=0, across=2) + _end_wall_ribs(p, g)


def morph_field(mesh, g, key: str) -> np.ndarray:
    """The displacement field of ``key`` (:data:`MORPH_KEYS`) on ``mesh`` [m per unit relative
    change], corner nodes evaluated, edge nodes at their edge midpoints; the fixed interface
    and the bearing seats never move."""
    fields = {"housing.wall_thickness": wall_thickness_field, "housing.carrier.rib_height": rib_height_field}
    if key not in fields:
        raise KeyError(f"morph key {key!r}: expected one of {MORPH_KEYS}")
    if not hasattr(g, "rib_height"):
        raise TypeError(f"morph of {key!r}: expected the parametric carrier, got {type(g).__name__}")
    u = fields[key](mesh.points, g)
    tet = mesh.tetra10
    u[tet[:, 4:]] = 0.5 * (u[tet[:, _EDGES[:, 0]]] + u[tet[:, _EDGES[:, 1]]])
    for name in ("fixed", "seat_1", "seat_2", "seat_3", "seat_4"):
        if np.abs(u[mesh.groups[name]]).max(initial=0.0) > 0.0:
            raise ValueError(
                f"morph of {key!r} moves the {name!r} nodes: the morph must keep the interface and the seats"
            )
    return u


def morphed(mesh, field: np.ndarray, h: float):
    """The mesh with nodes ``points + h field`` (same tetrahedra and groups).

    Parameters
    ----------
    mesh : TetMesh
        Baseline mesh [m].
    field : ndarray, (n_points, 3)
        Morph field [m per unit relative change] (:func:`morph_field`).
    h : float
        Relative change of the parameter [-].
    """
    return replace(mesh, points=mesh.points + h * np.asarray(field))


def volume_ratios(base, other) -> np.ndarray:
    """Signed corner-tetrahedron volume of ``other`` over that of ``base`` per element [-]; a
    value <= 0 is an inverted element (the mesh-quality check of a morph)."""

    def volume(points):
        v = points[base.tetra10[:, :4]]
        return np.einsum("ij,ij->i", v[:, 1] - v[:, 0], np.cross(v[:, 2] - v[:, 0], v[:, 3] - v[:, 0]))

    return volume(other.points) / volume(base.points)
