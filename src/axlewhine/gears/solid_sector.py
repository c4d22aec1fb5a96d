"""Solid sector of a hypoid member built from its generated flank: teeth, fillets, rim and blank.

Each tooth of the sector is bounded by the generated loaded flank (the flank grid, body at rest)
and the generated opposite flank of the member (its other side, on a grid at the same blank
coordinates), turned about the member axis so that the tooth's angular thickness on the pitch
cone at the mean cone distance is ``SectorLayout.thickness`` of the pitch (both generated flanks
pass through the mean point, so the generation gives their shapes, and with them the thickness's
change along the face and up the profile, but not the thickness itself, which the cutter's
point width sets); without an opposite flank (the spur limit, whose flanks are symmetric) the
loaded flank's mirror image about the tooth centre line of every station. Further the top land
at the tip row, toe and heel faces at the first and last stations (surfaces of constant cone
distance), and below the active flanks fillets that flare the tooth into the root land (each
flank's tangent extrapolation plus a quadratic flare to a fraction of the half tooth space).
Below the root cone the rim/blank runs over the whole sector angle down to the mounting surface,
``rim_depth`` under the root, which is clamped (the pinion's shaft seats, the gear's bolt flange
face, taken as rigid); the sector's cuts through the middle of its outer tooth spaces, and the
toe and heel faces, are free.

The mesh is structured: per lengthwise station a section of quadrilaterals in (height, angle)
coordinates about the member axis (tooth blocks on a rim block sharing the root row), swept
between stations into hexahedra, each split into six tetrahedra of the Kuhn pattern (conforming
across the block interfaces), with straight mid-edge nodes (10-node tetrahedra, VTK order).
Mesh quality is checked: every tetrahedron must have the orientation of its reference
(no inverted element) and a normalised volume 6 sqrt(2) V / l_rms^3 above ``MIN_QUALITY``
(no sliver); a flank grid whose teeth cross (a pointed tooth, or flanks that overlap the
neighbouring tooth) is refused with a message naming the station.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from itertools import permutations

import numpy as np

from axlewhine.gears.blank import Cone
from axlewhine.gears.flank_grid import FlankGrid

#: Smallest normalised tetrahedron volume accepted (1 for the regular tetrahedron) [-].
MIN_QUALITY = 0.01
#: VTK order of the six edges of a 10-node tetrahedron.
TET_EDGES = np.array([[0, 1], [1, 2], [0, 2], [0, 3], [1, 3], [2, 3]])


@dataclass(frozen=True)
class SectorLayout:
    """Cell counts and shape choices of a solid sector.

    Attributes
    ----------
    teeth : int
        Teeth in the sector (odd, >= 5), centred on tooth 0.
    across, gap : int
        Cells across a tooth and across a tooth space (even).
    fillet, rim : int
        Cell layers of the fillet (root to the active flank) and of the rim.
    rim_depth : float
        Depth of the rim/blank below the root cone down to the mounting surface [m].
    root_depth : float
        Root below the lowest active flank point at the mean section [m] (scaled with the
        tooth depth along the face).
    flare : float
        Fillet flare at the root as a fraction of the half tooth space [-].
    thickness : float
        Tooth thickness on the pitch cone as a share of the circular pitch [-] (the mate has
        the rest: no backlash).
    """

    teeth: int = 5
    across: int = 4
    gap: int = 4
    fillet: int = 2
    rim: int = 3
    rim_depth: float = 0.01
    root_depth: float = 0.001
    flare: float = 0.5
    thickness: float = 0.5

    def __post_init__(self) -> None:
        if self.teeth < 5 or self.teeth % 2 == 0:
            raise ValueError(f"teeth = {self.teeth}: expected an odd number >= 5")
        for name in ("across", "gap"):
            if getattr(self, name) < 2 or getattr(self, name) % 2:
                raise ValueError(f"{name} = {getattr(self, name)}: expected an even number >= 2")
        for name in ("fillet", "rim"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} = {getattr(self, name)}: expected >= 1")
        for name in ("rim_depth", "root_depth"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} = {getattr(self, name)} m: expected > 0")
        if not 0.0 <= self.flare < 1.0:
            raise ValueError(f"flare = {self.flare}: expected in [0, 1)")
        if not 0.0 < self.thickness < 1.0:
            raise ValueError(f"thickness = {self.thickness}: expected in (0, 1)")


@dataclass(frozen=True, eq=False)
class SectorMesh:
    """Quadratic tetrahedral mesh of a solid sector with its flank and mounting node sets.

    Attributes
    ----------
    points : numpy.ndarray
        (P, 3) nodes [m], fixed frame, body at rest.
    tetra10 : numpy.ndarray
        (E, 10) tetrahedra, VTK node order ((E, 4) vertices for :func:`linear_sector_mesh`).
    flank : dict of int to numpy.ndarray
        Vertex indices of the loaded active flank of each tooth (key: tooth offset k).
    mount : numpy.ndarray
        Vertex indices of the clamped mounting surface.
    min_quality : float
        Smallest normalised tetrahedron volume [-].
    region : numpy.ndarray
        (E,) region of each tetrahedron: 0 rim and blank (below the root cone), 1 teeth.
    """

    points: np.ndarray
    tetra10: np.ndarray
    flank: dict
    mount: np.ndarray
    min_quality: float
    region: np.ndarray


def _basis(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors completing ``axis`` to a right-handed frame."""
    seed = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = seed - (seed @ axis) * axis
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(axis, e1)


def cone_points(cone: Cone, cone_distance, height, angle) -> np.ndarray:
    """Points at blank coordinates (L, h) [m] and angle about the cone axis [rad]."""
    c, s = np.cos(cone.angle), np.sin(cone.angle)
    axial = cone_distance * c - height * s
    radial = cone.apex_radius + cone_distance * s + height * c
    e1, e2 = _basis(cone.axis)
    ring = np.cos(angle)[..., None] * e1 + np.sin(angle)[..., None] * e2
    return cone.apex + axial[..., None] * cone.axis + radial[..., None] * ring


def cone_angle(cone: Cone, points: np.ndarray) -> np.ndarray:
    """Angle of points about the cone axis [rad] (unwrapped along the last grid axis)."""
    e1, e2 = _basis(cone.axis)
    d = np.asarray(points) - cone.apex
    return np.unwrap(np.arctan2(d @ e2, d @ e1), axis=-1)


def tooth_boundaries(grid: FlankGrid, cone: Cone, teeth: int, layout: SectorLayout,
                     opposite: FlankGrid | None = None):
    """Heights and angles of the tooth rows (root to tip) of tooth 0 at every station.

    Parameters
    ----------
    grid : FlankGrid
        Loaded flank of tooth 0, body at rest.
    cone : Cone
        Pitch cone of the member.
    teeth : int
        Tooth number N.
    layout : SectorLayout
    opposite : FlankGrid, optional
        The member's other generated flank, at the blank coordinates of ``grid`` (turned to the
        thickness here); None: the mirror image of the loaded flank.

    Returns
    -------
    tuple
        (height (n_l, J), loaded-flank angle (n_l, J), opposite-flank angle (n_l, J) [rad],
        material side sigma (+1: the tooth lies at larger angle than its loaded flank)).
    """
    pitch = 2.0 * np.pi / teeth
    h_grid = grid.height
    theta = cone_angle(cone, grid.points)
    d = grid.points - cone.apex
    e_r = d - (d @ cone.axis)[..., None] * cone.axis
    e_theta = np.cross(cone.axis, e_r / np.linalg.norm(e_r, axis=-1, keepdims=True))
    sigma = -float(np.sign(np.mean(np.sum(grid.normals * e_theta, axis=-1))))
    depth = h_grid[:, -1] - h_grid[:, 0]
    scale = depth / depth[len(depth) // 2]
    h_root = h_grid[:, 0] - layout.root_depth * scale
    theta_pitch = np.array([np.interp(0.0, h, t) for h, t in zip(h_grid, theta)])
    if opposite is None:
        centre = theta_pitch + sigma * layout.thickness * pitch / 2.0
        theta_opp = 2.0 * centre[:, None] - theta
    else:
        theta_opp = _turned_opposite(grid, opposite, cone, theta_pitch,
                                     sigma * layout.thickness * pitch)
    frac = np.arange(layout.fillet) / layout.fillet
    h_fil = h_root[:, None] + frac[None, :] * (h_grid[:, :1] - h_root[:, None])

    def tangent(th):
        """Fillet rows' tangent extrapolation of a flank and its angle at the root."""
        slope = (th[:, 1] - th[:, 0]) / (h_grid[:, 1] - h_grid[:, 0])
        return (th[:, :1] + slope[:, None] * (h_fil - h_grid[:, :1]),
                th[:, 0] + slope * (h_root - h_grid[:, 0]))

    # fillet rows: tangent extrapolation of each flank, flared into the root land
    lin, root_loaded = tangent(theta)
    lin_opp, root_opp = tangent(theta_opp)
    width_root = sigma * (root_opp - root_loaded)
    half_space = 0.5 * (pitch - width_root)
    if np.any(half_space <= 0.0):
        i = int(np.argmin(half_space))
        raise ValueError(f"flank grid station {i} (cone distance {grid.cone_distance[i, 0]:.4f} "
                         "m): the extended flanks of neighbouring teeth overlap at the root; "
                         "expected a tooth space, a smaller root_depth")
    flare = layout.flare * half_space[:, None] * (1.0 - frac[None, :]) ** 2
    height = np.concatenate([h_fil, h_grid], axis=1)
    loaded = np.concatenate([lin - sigma * flare, theta], axis=1)
    opposite = np.concatenate([lin_opp + sigma * flare, theta_opp], axis=1)
    thick = sigma * (opposite - loaded)
    if np.any(thick[:, -1] <= 0.0):
        i = int(np.argmin(thick[:, -1]))
        raise ValueError(f"flank grid station {i} (cone distance {grid.cone_distance[i, 0]:.4f} "
                         "m): the tooth is pointed (its flanks cross below the tip); expected a "
                         "positive top land")
    return height, loaded, opposite, sigma


def _turned_opposite(grid: FlankGrid, opposite: FlankGrid, cone: Cone, theta_pitch: np.ndarray,
                     thickness: float) -> np.ndarray:
    """Angles of the opposite flank at the grid's nodes, turned to the signed angular thickness
    ``thickness`` from the loaded flank on the pitch cone at the mean cone distance [rad]."""
    if opposite.points.shape != grid.points.shape or not (
            np.allclose(opposite.cone_distance, grid.cone_distance, rtol=0.0, atol=1e-9)
            and np.allclose(opposite.height, grid.height, rtol=0.0, atol=1e-9)):
        raise ValueError("opposite flank grid: expected the blank coordinates (cone distance, "
                         "height) of the loaded flank grid")
    theta = cone_angle(cone, opposite.points)
    pitch_opp = np.array([np.interp(0.0, h, t) for h, t in zip(grid.height, theta)])
    length = grid.cone_distance[:, 0]
    mean = cone.mean_cone_distance
    # (any whole turn between the two grids' unwrapped angles goes into the shift)
    return theta + (np.interp(mean, length, theta_pitch) + thickness
                    - np.interp(mean, length, pitch_opp))


def sector_mesh(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                layout: SectorLayout, opposite: FlankGrid | None = None) -> SectorMesh:
    """Structured quadratic tetrahedral mesh of a sector of ``layout.teeth`` teeth.

    Parameters and result as :func:`linear_sector_mesh`, with 10-node tetrahedra (straight
    mid-edge nodes; the vertices keep their indices).
    """
    linear = linear_sector_mesh(grid, cone, teeth, spin, layout, opposite)
    points, tetra10 = _quadratic(linear.points, linear.tetra10)
    return dataclasses.replace(linear, points=points, tetra10=tetra10)


def linear_sector_mesh(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                       layout: SectorLayout, opposite: FlankGrid | None = None) -> SectorMesh:
    """Structured linear tetrahedral mesh of a sector of ``layout.teeth`` teeth (``tetra10``
    holds the 4 vertices of each tetrahedron), checked.

    Parameters
    ----------
    grid : FlankGrid
        Loaded flank of tooth 0 (n_l stations x n_h rows), body at rest.
    cone : Cone
        Pitch cone of the member (blank coordinates).
    teeth : int
        Tooth number N of the member.
    spin : numpy.ndarray
        (3,) unit axis about which tooth k sits at +2 pi k / N from tooth 0.
    layout : SectorLayout
    opposite : FlankGrid, optional
        The member's other generated flank (see :func:`tooth_boundaries`).

    Returns
    -------
    SectorMesh
    """
    height, loaded, opposite, sigma = tooth_boundaries(grid, cone, teeth, layout, opposite)
    n_l, n_rows = height.shape
    L = grid.cone_distance[:, 0]
    pitch = 2.0 * np.pi / teeth
    turn = float(np.sign(np.dot(spin, cone.axis)))
    offsets = np.arange(layout.teeth) - layout.teeth // 2
    order = offsets[np.argsort(turn * offsets)]          # teeth by ascending angle
    na, ng, nr = layout.across, layout.gap, layout.rim
    frac = np.arange(na + 1) / na
    # tooth 0 node angles (n_l, rows, na + 1), ascending in angle across the tooth
    left, right = (loaded, opposite) if sigma > 0 else (opposite, loaded)
    tooth_th = left[..., None] + frac * (right - left)[..., None]
    loaded_col = 0 if sigma > 0 else na
    # root-level columns across the sector: half space, then tooth / space / tooth ...
    root_l, root_r = tooth_th[:, 0, 0], tooth_th[:, 0, -1]
    space = pitch - (root_r - root_l)
    cols, tooth_cols = [], {}
    g = np.arange(1, ng) / ng
    for m, k in enumerate(order):
        shift = turn * k * pitch
        if m == 0:
            for t in np.arange(ng // 2) / ng:
                cols.append(root_l + shift - space / 2.0 + t * space)
        tooth_cols[int(k)] = len(cols)
        cols.extend((tooth_th[:, 0, :] + shift).T)
        gap = g if m < len(order) - 1 else np.arange(1, ng // 2 + 1) / ng
        cols.extend(root_r + shift + t * space for t in gap)
    cols = np.array(cols).T                                  # (n_l, n_cols)
    n_cols = cols.shape[1]
    # section nodes: rim rows 0..nr (row nr = root level), then each tooth's rows above root
    h_root = height[:, 0]
    rim_h = h_root[:, None] - layout.rim_depth * (1.0 - np.arange(nr + 1) / nr)
    sec_h = [np.repeat(rim_h, n_cols, axis=1)]
    sec_t = [np.tile(cols, (1, nr + 1))]
    n_sec = (nr + 1) * n_cols
    tooth_nodes = {}
    for k in offsets:
        ids = np.empty((n_rows, na + 1), int)
        ids[0] = nr * n_cols + tooth_cols[int(k)] + np.arange(na + 1)
        ids[1:] = n_sec + np.arange((n_rows - 1) * (na + 1)).reshape(n_rows - 1, na + 1)
        n_sec += (n_rows - 1) * (na + 1)
        tooth_nodes[int(k)] = ids
        sec_h.append(np.repeat(height[:, 1:], na + 1, axis=1))
        sec_t.append((tooth_th[:, 1:, :] + turn * k * pitch).reshape(n_l, -1))
    sec_h, sec_t = np.concatenate(sec_h, axis=1), np.concatenate(sec_t, axis=1)
    vertices = cone_points(cone, np.repeat(L[:, None], n_sec, axis=1), sec_h, sec_t).reshape(-1, 3)
    # section quads (a, a + 1) x (row, row + 1) as corner ids [00, 10, 01, 11]
    rim_ids = np.arange((nr + 1) * n_cols).reshape(nr + 1, n_cols)
    quads = [_block_quads(rim_ids)] + [_block_quads(ids) for ids in tooth_nodes.values()]
    in_tooth = np.concatenate([np.full(len(q), i > 0) for i, q in enumerate(quads)])
    quads = np.concatenate(quads)
    tets = _kuhn_tets(quads, n_l, n_sec)
    # _kuhn_tets orders its tetrahedra (permutation, station, quad)
    region = np.tile(in_tooth, 6 * (n_l - 1)).astype(int)
    tets, quality = _checked(vertices, tets)
    station = np.arange(n_l)[:, None] * n_sec
    flank = {k: (station + ids[layout.fillet:, loaded_col][None, :]).ravel()
             for k, ids in tooth_nodes.items()}
    mount = (station + rim_ids[0][None, :]).ravel()
    return SectorMesh(vertices, tets, flank, mount, quality, region)


def _block_quads(ids: np.ndarray) -> np.ndarray:
    """Quads of a structured (rows, columns) node block: corners [00, 10, 01, 11]."""
    return np.stack([ids[:-1, :-1], ids[:-1, 1:], ids[1:, :-1], ids[1:, 1:]], -1).reshape(-1, 4)


def _kuhn_tets(quads: np.ndarray, n_l: int, n_sec: int) -> np.ndarray:
    """Six Kuhn tetrahedra per hexahedron between consecutive stations (conforming)."""
    station = np.arange(n_l - 1)[:, None, None] * n_sec
    # hexahedron corner (du, dv, dw) -> node id
    hexa = np.concatenate([station + quads[None], station + n_sec + quads[None]], axis=-1)
    hexa = hexa.reshape(-1, 8)
    tets = []
    for perm in permutations(range(3)):
        corner = np.zeros(3, int)
        path = [0]
        for axis in perm:
            corner[axis] = 1
            path.append(corner[0] + 2 * corner[1] + 4 * corner[2])
        t = hexa[:, path]
        if _parity(perm) < 0:
            t = t[:, [0, 2, 1, 3]]
        tets.append(t)
    return np.concatenate(tets)


def _parity(perm) -> int:
    p, sign = list(perm), 1
    for i in range(len(p)):
        while p[i] != i:
            j = p[i]
            p[i], p[j] = p[j], p[i]
            sign = -sign
    return sign


def _checked(vertices: np.ndarray, tets: np.ndarray) -> tuple[np.ndarray, float]:
    """Tetrahedra with one orientation (else inverted elements) and no slivers."""
    x = vertices[tets]
    vol = np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]),
                    x[:, 3] - x[:, 0]) / 6.0
    sign = np.sign(np.median(vol))
    if np.any(sign * vol <= 0.0):
        bad = int(np.sum(sign * vol <= 0.0))
        raise ValueError(f"solid sector: {bad} inverted tetrahedra (the flank grid folds the "
                         "section); expected a flank grid with monotone heights and angles")
    if sign < 0:
        tets = tets[:, [0, 2, 1, 3]]
    edges = np.linalg.norm(x[:, TET_EDGES[:, 1]] - x[:, TET_EDGES[:, 0]], axis=-1)
    quality = 6.0 * np.sqrt(2.0) * np.abs(vol) / np.sqrt(np.mean(edges**2, axis=1)) ** 3
    q = float(quality.min())
    if q < MIN_QUALITY:
        raise ValueError(f"solid sector: sliver tetrahedra (normalised volume {q:.3g} < "
                         f"{MIN_QUALITY}); expected a layout with cells of similar sides")
    return tets, q


def _quadratic(vertices: np.ndarray, tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """10-node tetrahedra with straight mid-edge nodes; vertices keep their indices."""
    pairs = np.sort(tets[:, TET_EDGES].reshape(-1, 2), axis=1)
    uniq, inverse = np.unique(pairs, axis=0, return_inverse=True)
    mids = 0.5 * (vertices[uniq[:, 0]] + vertices[uniq[:, 1]])
    points = np.concatenate([vertices, mids])
    tetra10 = np.concatenate([tets, len(vertices) + inverse.reshape(-1, 6)], axis=1)
    return points, tetra10
