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
Below the root cone the rim runs over the whole sector angle down to ``rim_depth`` under the
root; below it, with ``web`` layers, the web/blank runs down to the mounting surface (a plane
normal to the member axis: the ring gear's back face on the differential case flange; or a
cylinder about the axis: a pinion's core; :func:`mount_heights`), which is clamped (taken as
rigid: the case and the shaft beyond it are K_SB's); without a web the rim's bottom is the
clamped mounting. The sector's cuts through the middle of its outer tooth spaces are free or
tied cyclically (``cyclic``: the second cut face's displacements the first's turned by the
sector angle, :func:`cut_pairs`); the toe and heel faces are free.

The mesh is gmsh's (:mod:`axlewhine.gears.sector_gmsh`): per lengthwise station a section of
quadrilateral cells in (height, angle) coordinates about the member axis (tooth blocks on a rim
block sharing the root row, :func:`sector_grid`), its nodes the source points of a geometry of
one volume per cell between stations, bounded by circle arcs about the axis across the
sections, the cubic splines through the flank, fillet and face grid lines, and the Coons faces
between them; each cell split into six tetrahedra (Kuhn), conforming, quadratic (10 nodes, VTK
order) with the mid-side nodes on the curved geometry. Mesh quality is checked by gmsh's
measures (no inverted curved element, no sliver: :data:`~axlewhine.gears.sector_gmsh.MIN_SICN`,
:data:`~axlewhine.gears.sector_gmsh.MIN_GAMMA`), a failure naming the station and tooth; a
flank grid whose teeth cross (a pointed tooth, or flanks that overlap the neighbouring tooth)
is refused with a message naming the station.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from axlewhine.gears.blank import Cone
from axlewhine.gears.flank_grid import FlankGrid
from axlewhine.gears.sector_gmsh import MIN_GAMMA, sector_gmsh, split_gamma

#: Stations of a fine flank grid per station step of a graded sector's (the halvings a
#: station interval can take, :func:`graded_stations`).
REFINE = 2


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
        Depth of the rim below the root cone [m] (the rim region; the mounting surface when
        there is no web).
    root_depth : float
        Root below the lowest active flank point at the mean section [m] (scaled with the
        tooth depth along the face).
    flare : float
        Fillet flare at the root as a fraction of the half tooth space [-].
    thickness : float
        Tooth thickness on the pitch cone as a share of the circular pitch [-] (the mate has
        the rest: no backlash).
    web : int
        Cell layers of the web/blank from the rim's bottom (``rim_depth`` below the root) down
        to the mounting surface; 0: no web, the rim's bottom is the clamped mounting.
    mount_normal, mount_offset : float
        The mounting surface of a web (``web`` > 0): the points whose axial and radial
        coordinates about the member axis (from the pitch-cone apex, :func:`mount_heights`)
        satisfy cos(beta) axial + sin(beta) radial = c, with beta = ``mount_normal`` [rad]
        (0: a plane normal to the axis, the ring gear's back face on its case flange; pi/2: a
        cylinder about the axis, a pinion's core) and c = ``mount_offset`` [m].
    cyclic : bool
        The sector's two cut faces (through the middle of its outer tooth spaces) tied by the
        sector's rotation (u on one = R u on the other: the body continued periodically past
        the cuts); False: free cuts.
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
    web: int = 0
    mount_normal: float = 0.0
    mount_offset: float = 0.0
    cyclic: bool = False

    def __post_init__(self) -> None:
        if self.teeth < 5 or self.teeth % 2 == 0:
            raise ValueError(f"teeth = {self.teeth}: expected an odd number >= 5")
        for name in ("across", "gap"):
            if getattr(self, name) < 2 or getattr(self, name) % 2:
                raise ValueError(f"{name} = {getattr(self, name)}: expected an even number >= 2")
        for name in ("fillet", "rim"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} = {getattr(self, name)}: expected >= 1")
        if self.web < 0:
            raise ValueError(f"web = {self.web}: expected >= 0")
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
        (E, 10) tetrahedra, VTK node order.
    flank : dict of int to numpy.ndarray
        Node indices (vertices and mid-side nodes) of the loaded active flank of each tooth
        (key: tooth offset k).
    mount : numpy.ndarray
        Node indices of the clamped mounting surface.
    min_quality : float
        Smallest inscribed-to-circumscribed radius ratio (gmsh's gamma, 1 for the regular
        tetrahedron) [-].
    region : numpy.ndarray
        (E,) region of each tetrahedron (:func:`region_of_depth`): 0 rim (below the root cone
        to ``rim_depth``), 1 teeth, 2 web/blank (below the rim to the mounting).
    min_sicn : float
        Smallest minimal signed inverse condition number of the curved elements [-].
    cuts : numpy.ndarray
        (M, 2) node pairs of the two cut faces (:func:`cut_pairs`): the second node is the
        first turned by the sector angle ``layout.teeth`` 2 pi / N about the member axis.
    """

    points: np.ndarray
    tetra10: np.ndarray
    flank: dict
    mount: np.ndarray
    min_quality: float
    region: np.ndarray
    min_sicn: float
    cuts: np.ndarray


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
    scale = depth / np.interp(cone.mean_cone_distance, grid.cone_distance[:, 0], depth)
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


@dataclass(frozen=True, eq=False)
class SectorGrid:
    """The structured vertex layout of a sector: the source points of its gmsh geometry.

    Attributes
    ----------
    points : numpy.ndarray
        (n_l, n_sec, 3) section nodes of every station [m].
    blocks : list of numpy.ndarray
        (rows, columns) section node ids of each block (the rim, then tooth by tooth; rows up,
        columns in ascending angle about the member axis); blocks share their common nodes.
    tooth_block : list of int or None
        Tooth offset k of each block (None: the rim).
    flank : dict of int to numpy.ndarray
        (rows,) section node ids of the loaded active flank of each tooth, root to tip.
    mount : numpy.ndarray
        Section node ids of the mounting row (rim block row 0: the web's bottom, or the rim's
        without a web).
    root : numpy.ndarray
        (n_l,) root height of every station [m] (the root cone).
    cone_distance : numpy.ndarray
        (n_l,) cone distances of the stations [m].
    fillet : int
        Cell layers of the fillet: tooth block rows 0 .. fillet (root to the active flank).
    """

    points: np.ndarray
    blocks: list
    tooth_block: list
    flank: dict
    mount: np.ndarray
    root: np.ndarray
    cone_distance: np.ndarray
    fillet: int


def sector_grid(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                layout: SectorLayout, opposite: FlankGrid | None = None) -> SectorGrid:
    """Section nodes of the sector at every flank grid station (rim block, tooth blocks).

    Per station a section in (height, angle) about the member axis: the web's ``web`` rows
    from the mounting surface up to the rim (none without a web), the rim's ``rim`` rows from
    ``rim_depth`` below the root up to the root, over the whole sector angle, its
    columns the teeth's root nodes and ``gap`` cells across each tooth space (half spaces at
    the sector's cuts), and on it each tooth's rows (fillet, then the flank grid's rows) of
    ``across`` cells between its flanks. Parameters as :func:`sector_mesh`.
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
    if layout.web:
        # the web's rows from the mounting surface up to the rim's bottom row
        h_rim = rim_h[:, 0]
        h_mount = mount_heights(cone, L, layout)
        if np.any(h_mount >= h_rim):
            i = int(np.argmax(h_mount - h_rim))
            raise ValueError(f"flank grid station {i} (cone distance {L[i]:.4f} m): the "
                             "mounting surface lies above the rim's bottom; expected a web "
                             "below the rim (mount_offset)")
        web_h = h_mount[:, None] + (h_rim - h_mount)[:, None] * (np.arange(layout.web)
                                                                 / layout.web)
        rim_h = np.concatenate([web_h, rim_h], axis=1)
        nr += layout.web
    sec_h = [np.repeat(rim_h, n_cols, axis=1)]
    sec_t = [np.tile(cols, (1, nr + 1))]
    n_sec = (nr + 1) * n_cols
    rim_ids = np.arange(n_sec).reshape(nr + 1, n_cols)
    blocks, tooth_block, flank = [rim_ids], [None], {}
    for k in offsets:
        ids = np.empty((n_rows, na + 1), int)
        ids[0] = rim_ids[nr, tooth_cols[int(k)] + np.arange(na + 1)]
        ids[1:] = n_sec + np.arange((n_rows - 1) * (na + 1)).reshape(n_rows - 1, na + 1)
        n_sec += (n_rows - 1) * (na + 1)
        blocks.append(ids)
        tooth_block.append(int(k))
        flank[int(k)] = ids[layout.fillet:, loaded_col]
        sec_h.append(np.repeat(height[:, 1:], na + 1, axis=1))
        sec_t.append((tooth_th[:, 1:, :] + turn * k * pitch).reshape(n_l, -1))
    sec_h, sec_t = np.concatenate(sec_h, axis=1), np.concatenate(sec_t, axis=1)
    points = cone_points(cone, np.repeat(L[:, None], n_sec, axis=1), sec_h, sec_t)
    return SectorGrid(points, blocks, tooth_block, flank, rim_ids[0], h_root, L, layout.fillet)


def mount_heights(cone: Cone, cone_distance: np.ndarray, layout: SectorLayout) -> np.ndarray:
    """Heights h [m] at cone distances L [m] (on the pitch-cone normal) where the mounting
    surface cos(beta) axial + sin(beta) radial = c of ``layout`` lies (axial = L cos(delta) -
    h sin(delta), radial = R_0 + L sin(delta) + h cos(delta) about the member axis from the
    apex, :func:`cone_points`)."""
    beta, delta = layout.mount_normal, cone.angle
    across = np.sin(beta - delta)
    if abs(across) < 1e-6:
        raise ValueError(f"mount_normal = {beta:.4f} rad: the mounting surface contains the "
                         "pitch-cone normal; expected it across the body")
    L = np.asarray(cone_distance, dtype=float)
    along = np.cos(beta) * L * np.cos(delta) + np.sin(beta) * (cone.apex_radius
                                                                + L * np.sin(delta))
    return (layout.mount_offset - along) / across


def mount_offset(cone: Cone, cone_distance: np.ndarray, rim_bottom: np.ndarray,
                 mount_normal: float, web_depth: float) -> float:
    """The offset c [m] of the mounting surface of normal angle ``mount_normal`` [rad]
    (:class:`SectorLayout`) for which the web's smallest depth below the rim's bottom
    heights ``rim_bottom`` (at ``cone_distance``) is ``web_depth`` [m] (along the pitch-cone
    normal): the surface touches the depth ``web_depth`` under the rim at one station and lies
    deeper at the others."""
    if not web_depth > 0.0:
        raise ValueError(f"web_depth = {web_depth} m: expected > 0")
    probe = SectorLayout(mount_normal=mount_normal, mount_offset=0.0)
    # h_mount(c) = h_mount(0) + c / s (s = sin(beta - delta)), so depth(L) = depth0(L) - c / s
    across = np.sin(mount_normal - cone.angle)
    depth0 = np.asarray(rim_bottom) - mount_heights(cone, cone_distance, probe)
    return float(across * (np.min(depth0) - web_depth))


def station_subset(grid: FlankGrid, keep: np.ndarray) -> FlankGrid:
    """The flank grid at its stations ``keep`` (index or mask)."""
    return replace(grid, points=grid.points[keep], normals=grid.normals[keep],
                   cone_distance=grid.cone_distance[keep], height=grid.height[keep],
                   params=grid.params[keep])


def graded_stations(fine: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                    layout: SectorLayout, opposite: FlankGrid | None = None,
                    step: int = REFINE) -> tuple[FlankGrid, FlankGrid | None]:
    """The sector's flank grids: every ``step``-th station of the fine grids, and the fine
    stations halving each station interval whose cells' Kuhn split has a sliver (linear gamma
    below :data:`~axlewhine.gears.sector_gmsh.MIN_GAMMA`, :func:`~axlewhine.gears.sector_gmsh.
    split_gamma`), again until no interval has one or the fine grid has no station left
    inside it (the mesh's check then names it). Deterministic: the same fine grids give the
    same stations.

    Parameters
    ----------
    fine : FlankGrid
        Loaded flank of tooth 0 on ``step`` (n_l - 1) + 1 stations (every generated point of
        the graded grid is one of its points).
    cone, teeth, spin, layout
        As in :func:`sector_mesh`.
    opposite : FlankGrid, optional
        The other flank at the blank coordinates of ``fine``.
    step : int
        Fine stations per station step of the coarse grid.

    Returns
    -------
    tuple
        (loaded flank grid, opposite flank grid or None) on the graded stations.
    """
    n = fine.points.shape[0]
    if step < 1 or (n - 1) % step:
        raise ValueError(f"{n} fine stations: expected step ({step}) x intervals + 1")
    keep = np.zeros(n, bool)
    keep[::step] = True
    while True:
        grids = (station_subset(fine, keep),
                 None if opposite is None else station_subset(opposite, keep))
        q, owner = split_gamma(sector_grid(*grids[:1], cone, teeth, spin, layout, grids[1]))
        ids = np.flatnonzero(keep)
        bad = np.unique([owner[c][0] for c in np.flatnonzero(q < MIN_GAMMA)]).astype(int)
        wide = bad[ids[bad + 1] - ids[bad] > 1]
        if not wide.size:
            return grids
        keep[(ids[wide] + ids[wide + 1]) // 2] = True


def region_of_depth(depth: np.ndarray, rim_depth: float = np.inf) -> np.ndarray:
    """Region of a tetrahedron from its centroid's depth below the root cone [m] (negative
    above it): 1 the teeth (above the root cone), 0 the rim (below it, down to ``rim_depth``
    [m]), 2 the web/blank (below the rim, to the mounting)."""
    depth = np.asarray(depth)
    return np.where(depth < 0.0, 1, np.where(depth < rim_depth, 0, 2))


def rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """(3, 3) right-handed rotation by ``angle`` [rad] about the unit ``axis`` (Rodrigues)."""
    a = np.asarray(axis, dtype=float)
    k = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k


def cut_pairs(points: np.ndarray, cone: Cone, turn: float) -> np.ndarray:
    """(M, 2) node pairs (first cut face, second) of a sector spanning ``turn`` [rad] about the
    cone axis: the nodes that the sector's rotation by ``turn`` about the axis through the apex
    carries onto nodes (only the first cut face's: every other node lands outside the sector)."""
    from scipy.spatial import cKDTree

    d = points - cone.apex
    turned = cone.apex + d @ rotation(cone.axis, turn).T
    # (gmsh's curve and surface points of the two faces agree to about 1e-8 of the size)
    tol = 1e-6 * float(np.ptp(points, axis=0).max())
    dist, near = cKDTree(points).query(turned, distance_upper_bound=tol)
    # (a half-turn sector also carries its second face onto the first: keep the first face,
    # the side of negative angle from the sector's middle)
    mid = np.mean(d, axis=0)
    e1 = mid - (mid @ cone.axis) * cone.axis
    e1 /= np.linalg.norm(e1)
    side = d @ np.cross(cone.axis, e1)
    first = np.flatnonzero(np.isfinite(dist) & (side < 0.0))
    return np.stack([first, near[first]], axis=1)


def sector_mesh(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                layout: SectorLayout, opposite: FlankGrid | None = None) -> SectorMesh:
    """gmsh quadratic tetrahedral mesh of a sector of ``layout.teeth`` teeth, checked.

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
    source = sector_grid(grid, cone, teeth, spin, layout, opposite)
    tet, quality = sector_gmsh(source, cone)
    length, height = cone.blank_coordinates(np.mean(tet.points[tet.tetra10[:, :4]], axis=1))
    depth = np.interp(length, source.cone_distance, source.root) - height
    flank = {k: tet.groups[f"flank {k}"] for k in source.flank}
    cuts = cut_pairs(tet.points, cone, layout.teeth * 2.0 * np.pi / teeth)
    return SectorMesh(tet.points, tet.tetra10, flank, tet.groups["mount"], quality["gamma"],
                      region_of_depth(depth, layout.rim_depth), quality["minSICN"], cuts)
