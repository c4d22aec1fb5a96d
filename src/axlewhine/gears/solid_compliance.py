"""Influence coefficients of a solid tooth sector: every flank patch of every tooth on every other.

The sector (:mod:`axlewhine.gears.solid_sector`) is assembled once by
:mod:`axlewhine.fem.elasticity`, its mounting clamped, and factorised once
(:func:`axlewhine.fem.eigen.superlu_spd`, SuperLU in its symmetric mode: on set A's 5-tooth
pinion sector, 83 700 free DOFs, 95 M factor entries against 126 M with SuperLU's default
column ordering, factorization 10.7-14.1 s against 15.2-17.8 s on one thread at load 3-3.6,
the 160 load cases' solves alike, 6-11 s; PARDISO: 15 + 10 s; with cyclic cut faces the
reduced matrix by :func:`axlewhine.fem.eigen.spd_solver`, PARDISO where installed); a unit
normal force
spread uniformly over each patch of a (profile x face) grid on the loaded active flank of every
tooth of the sector gives one right-hand side, all solved against the one factorisation. The
work-conjugate FE compliance C_FE[k, j] = f_k^T K^-1 f_j is the pressure-weighted mean normal
deflection of patch k per newton on patch j, teeth coupled through the rim and blank.

As for the virtual spur teeth (:mod:`axlewhine.gears.tooth_compliance`), the FE resolves the
local contact deformation only at the patch scale, so the far field is C_far = C_FE - B_patch,
with B_patch the half-space compliance of the same patches on the same tooth (averaged over the
receiving patch like C_FE; between teeth the half-space term is negligible and not removed); the
contact solve adds the exact half-space term of its own cells. Patches sit at normalised
heights eta = (h - h_low(L)) / (h_high(L) - h_low(L)) over the active flank and at cone
distances L; contact points are interpolated bilinearly in (eta, L), so only the blank
coordinates of a point, which do not change as the body turns, are needed. Cached as NPZ keyed
by a hash of every input (:mod:`axlewhine.cache`).

The cut faces of the sector are free or tied cyclically (``SectorLayout.cyclic``: the
reduction u = T q of :func:`cyclic_map`, the second face's nodes the first's turned by the
sector angle, K_q = T^T K T, one factorisation as before). Choice, measured on gear set A's
gear (ch2 face milled, production layout, web 1.5 m_n to the back face; decision rule stated
before the run in commit 1e8a507): the mean diagonal compliance of the central three teeth is
1.519e-9 m/N with free cuts (outer two teeth 1.862e-9 and 1.943e-9: soft next to a free cut),
1.488e-9 with cyclic ties (every tooth alike), 2.1 % apart, above the rule's 2 %; the coupling
four pitches away in the free sector (an upper bound for a periodic image's at five) is 0.54 %
of the diagonal, below the rule's 2 %: cyclic (for the pinions too, whose sectors have no web:
the same reasoning, not measured separately).

The mesh stiffness from these bodies holds the contact, the teeth, their rim and their web/blank
down to the clamped mounting (the ring gear's back face on the case flange; the pinion's rim
bottom, or its core cylinder); the shafts, bearings, case and housing beyond the mounting are
in K_SB of the lumped model and not counted again. Strain energies per region (rim, teeth,
web/blank: :data:`REGIONS`) split the FE compliance.
"""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from axlewhine import cache
from axlewhine.fem import eigen, elasticity, tet_mesh
from axlewhine.fem.elasticity import assemble_elasticity, expand, free_dofs
from axlewhine.gears import hertz, sector_gmsh, solid_sector, tooth_compliance
from axlewhine.gears.blank import Cone, HypoidBlank
from axlewhine.gears.flank_grid import FlankGrid
from axlewhine.gears.gear_flank import gear_flank_grid
from axlewhine.gears.pinion_flank import E_Y, GEAR_TIP_REACH, pinion_flank_grid, pinion_side_to_gear
from axlewhine.gears.solid_sector import (
    REFINE,
    SectorLayout,
    SectorMesh,
    graded_stations,
    sector_mesh,
)
from axlewhine.gears.tooth_compliance import _linear_weights, _patch_halfspace, patch_loads
from axlewhine.sources import source_digest

LOG = logging.getLogger(__name__)
CACHE_VERSION = "solid-compliance-6"
#: Regions of :attr:`SolidCompliance.region_energy` (:func:`axlewhine.gears.solid_sector.
#: region_of_depth`): rim, teeth, web/blank.
REGIONS = (0, 1, 2)
#: Modules whose source the cached influence coefficients depend on.
CODE = (sys.modules[__name__], solid_sector, sector_gmsh, tet_mesh, tooth_compliance, elasticity,
        eigen, hertz)


#: Normal angle of the mounting surface (:class:`~axlewhine.gears.solid_sector.SectorLayout`)
#: of the pinion and the gear: the pinion's core cylinder about its axis, the ring gear's back
#: face (a plane normal to its axis, machined square with the bore) on the case flange.
MOUNT_NORMAL = (0.5 * np.pi, 0.0)


@dataclass(frozen=True)
class SolidCompliance:
    """Far-field compliance of the loaded flanks of a solid sector.

    Attributes
    ----------
    apex, axis : numpy.ndarray
        (3,) pitch-cone apex [m] and unit axis [-] of the member.
    angle : float
        Pitch angle [rad].
    apex_radius : float
        Radius of the pitch generator at the apex [m] (0 for a cone; the pitch radius of a spur
        gear's pitch cylinder, :class:`axlewhine.gears.blank.Cone`).
    offsets : numpy.ndarray
        (T,) tooth offsets k of the sector (tooth k at +2 pi k / N from tooth 0).
    stations, low, high : numpy.ndarray
        (n_l,) cone distances of the flank grid stations and the active flank's lowest and
        highest heights there [m].
    eta : numpy.ndarray
        (n_arc,) normalised heights of the patch centres [-].
    lengthwise : numpy.ndarray
        (n_face,) cone distances of the patch centres [m].
    far_field, fe : numpy.ndarray
        (T n_p, T n_p) C_FE - B_patch and C_FE [m/N], index t n_p + i_arc n_face + i_face.
    region_energy : numpy.ndarray
        (3, T n_p, T n_p) U^T K_r U of the patch load cases for the regions r = rim, teeth,
        web/blank (:attr:`SectorMesh.region`; zero for a sector without a web): twice the
        strain energy in each region, summing to C_FE [m/N].
    n_dofs : int
        FE displacement DOFs.
    min_quality : float
        Smallest inscribed-to-circumscribed radius ratio (gamma) of the mesh's tetrahedra [-].
    opposite_flank : str
        The teeth's opposite flanks: "generated" (the member's other generated flank) or
        "mirrored" (the loaded flank's mirror image).
    """

    apex: np.ndarray
    axis: np.ndarray
    angle: float
    apex_radius: float
    offsets: np.ndarray
    stations: np.ndarray
    low: np.ndarray
    high: np.ndarray
    eta: np.ndarray
    lengthwise: np.ndarray
    far_field: np.ndarray
    fe: np.ndarray
    region_energy: np.ndarray
    n_dofs: int
    min_quality: float
    opposite_flank: str

    def cone(self) -> Cone:
        """The member's pitch cone (blank coordinates)."""
        return Cone(self.apex, self.axis, float(self.angle), 0.5 * float(self.stations[0] + self.stations[-1]),
                    float(self.apex_radius))

    def weights(self, offset: np.ndarray, points: np.ndarray) -> np.ndarray:
        """Interpolation weights of flank points of the given teeth on the patch grid.

        Parameters
        ----------
        offset : numpy.ndarray
            (N,) tooth offset k of each point (one of ``offsets``).
        points : numpy.ndarray
            (N, 3) points on the loaded flanks, at any rotation of the body [m].

        Returns
        -------
        numpy.ndarray
            (N, T n_p) weights W, so that the far-field compliance of the points is W C W^T.
        """
        offset = np.asarray(offset)
        slot = np.searchsorted(self.offsets, offset)
        if np.any(slot >= self.offsets.size) or np.any(self.offsets[np.minimum(
                slot, self.offsets.size - 1)] != offset):
            raise ValueError(f"tooth offsets {sorted(set(offset.tolist()))}: expected teeth of "
                             f"the solid sector {self.offsets.tolist()}")
        length, height = self.cone().blank_coordinates(points)
        lo, hi = np.interp(length, self.stations, self.low), np.interp(length, self.stations,
                                                                       self.high)
        ws = _linear_weights(self.eta, (height - lo) / (hi - lo))
        ww = _linear_weights(self.lengthwise, length)
        n_p = self.eta.size * self.lengthwise.size
        out = np.zeros((offset.size, self.offsets.size * n_p))
        local = (ws[:, :, None] * ww[:, None, :]).reshape(offset.size, n_p)
        cols = slot[:, None] * n_p + np.arange(n_p)
        np.put_along_axis(out, cols, local, axis=1)
        return out


@dataclass(frozen=True, eq=False)
class SectorLoadCases:
    """The FE problem of a sector: mesh, model, clamped DOFs, the patch load cases and the
    sector's rotation (3, 3) carrying its first cut face onto its second."""

    mesh: SectorMesh
    model: elasticity.ElasticModel
    fixed: np.ndarray
    loads: np.ndarray
    turn: np.ndarray


def _patch_grid(grid: FlankGrid, n_arc: int, n_face: int):
    """Stations, active heights and the patch centres (eta, L) of a flank grid."""
    stations = grid.cone_distance[:, 0]
    low, high = grid.height[:, 0], grid.height[:, -1]
    eta = (np.arange(n_arc) + 0.5) / n_arc
    lengthwise = stations[0] + (np.arange(n_face) + 0.5) / n_face * (stations[-1] - stations[0])
    return stations, low, high, eta, lengthwise


def sector_load_cases(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                      layout: SectorLayout, n_arc: int, n_face: int, youngs_modulus: float,
                      poisson_ratio: float, opposite: FlankGrid | None = None
                      ) -> SectorLoadCases:
    """Mesh, assemble and load the sector: one unit patch load per column (see the module).

    Parameters
    ----------
    grid, cone, teeth, spin, layout, opposite
        As in :func:`axlewhine.gears.solid_sector.sector_mesh`.
    n_arc, n_face : int
        Load patches per flank along the profile and the face.
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-].
    """
    stations, low, high, _, _ = _patch_grid(grid, n_arc, n_face)
    mesh = sector_mesh(grid, cone, teeth, spin, layout, opposite)
    model = assemble_elasticity(mesh.points, mesh.tetra10, youngs_modulus, poisson_ratio, 7850.0)
    n_p = n_arc * n_face

    def patch_of(xq):
        length, height = cone.blank_coordinates(np.moveaxis(xq, 0, -1))
        lo, hi = np.interp(length, stations, low), np.interp(length, stations, high)
        i = np.floor((height - lo) / (hi - lo) * n_arc)
        j = np.floor((length - stations[0]) / (stations[-1] - stations[0]) * n_face)
        inside = (i >= 0) & (i < n_arc) & (j >= 0) & (j < n_face)
        return np.where(inside, i * n_face + j, -1).astype(int)

    loads = np.concatenate([patch_loads(model, mesh.points[mesh.flank[int(k)]], patch_of, n_p)
                            for k in sorted(mesh.flank)], axis=1)
    empty = np.flatnonzero(~np.any(loads, axis=0))
    if empty.size:
        raise RuntimeError(f"solid sector: load patches {empty.tolist()} cover no flank facet; "
                           "expected at least one flank cell per patch (more stations/rows)")
    turn = solid_sector.rotation(cone.axis, layout.teeth * 2.0 * np.pi / teeth)
    return SectorLoadCases(mesh, model, model.point_dofs[mesh.mount].ravel(), loads, turn)


def cache_key(grid: FlankGrid, cone: Cone, teeth: int, spin, layout: SectorLayout, n_arc: int,
              n_face: int, youngs: float, poisson: float,
              opposite: FlankGrid | None = None) -> str:
    """SHA-256 hash of every input of :func:`solid_compliance` (the NPZ cache key)."""
    h = hashlib.sha256(CACHE_VERSION.encode())
    for arr in (grid.points, grid.normals, grid.cone_distance, grid.height, cone.apex, cone.axis,
                spin):
        h.update(np.ascontiguousarray(arr, dtype=float).tobytes())
    h.update(b"mirrored" if opposite is None else
             np.ascontiguousarray(opposite.points, dtype=float).tobytes())
    h.update(np.array([cone.angle, cone.apex_radius, teeth, n_arc, n_face, youngs, poisson,
                       *dataclasses.astuple(layout)], dtype=float).tobytes())
    return h.hexdigest()


def solid_compliance(grid: FlankGrid, cone: Cone, teeth: int, spin: np.ndarray,
                     layout: SectorLayout, n_arc: int, n_face: int, youngs_modulus: float,
                     poisson_ratio: float, cache_dir: str | os.PathLike | None = None,
                     opposite: FlankGrid | None = None) -> SolidCompliance:
    """Influence coefficients of the loaded flanks of a solid sector, cached per geometry.

    Parameters
    ----------
    grid : FlankGrid
        Loaded flank of tooth 0 (stations x profile rows), body at rest.
    cone : Cone
        Pitch cone of the member.
    teeth : int
        Tooth number N of the member.
    spin : numpy.ndarray
        (3,) axis about which tooth k sits at +2 pi k / N [-].
    layout : SectorLayout
        Sector cells and shape choices.
    n_arc, n_face : int
        Load patches per flank along the profile and the face.
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-].
    cache_dir : path-like, optional
        Directory of the NPZ cache; no caching when None.
    opposite : FlankGrid, optional
        The member's other generated flank at the blank coordinates of ``grid``; None: the
        loaded flank mirrored (:func:`axlewhine.gears.solid_sector.tooth_boundaries`).

    Returns
    -------
    SolidCompliance
    """
    if n_arc < 1 or n_face < 1:
        raise ValueError(f"n_arc = {n_arc}, n_face = {n_face}: expected >= 1")

    def compute() -> dict:
        start = time.perf_counter()
        case = sector_load_cases(grid, cone, teeth, spin, layout, n_arc, n_face, youngs_modulus,
                                 poisson_ratio, opposite)
        u = sector_displacements(case, layout.cyclic)
        c_fe = case.loads.T @ u
        c_fe = 0.5 * (c_fe + c_fe.T)
        stations, low, high, eta, lengthwise = _patch_grid(grid, n_arc, n_face)
        b_patch = _flank_halfspace(grid, eta, lengthwise, youngs_modulus / (1.0 - poisson_ratio**2))
        n_p = b_patch.shape[0]
        far = c_fe.copy()
        for t in range(layout.teeth):
            far[t * n_p:(t + 1) * n_p, t * n_p:(t + 1) * n_p] -= b_patch
        energy = np.array([_region_energy(case, u, r, youngs_modulus, poisson_ratio)
                           for r in REGIONS])
        LOG.info("solid sector: %d DOFs, %d load cases, min gamma %.3f, min SICN %.3f, %.1f s",
                 case.model.n_dofs, case.loads.shape[1], case.mesh.min_quality,
                 case.mesh.min_sicn, time.perf_counter() - start)
        return dict(apex=cone.apex, axis=cone.axis, angle=np.array(cone.angle),
                    apex_radius=np.array(cone.apex_radius),
                    offsets=np.array(sorted(case.mesh.flank)), stations=stations, low=low,
                    high=high, eta=eta, lengthwise=lengthwise, far_field=far, fe=c_fe,
                    region_energy=energy,
                    n_dofs=np.array(case.model.n_dofs),
                    min_quality=np.array(case.mesh.min_quality),
                    opposite_flank=np.array("mirrored" if opposite is None else "generated"))

    if cache_dir is None:
        arrays = compute()
    else:
        key = cache_key(grid, cone, teeth, spin, layout, n_arc, n_face, youngs_modulus,
                        poisson_ratio, opposite)
        arrays = cache.cached(Path(cache_dir) / f"sector_{key[:20]}.npz", key,
                              source_digest(m.__file__ for m in CODE), compute)
    scalars = {"angle": float, "apex_radius": float, "n_dofs": int, "min_quality": float,
               "opposite_flank": str}
    return SolidCompliance(**{k: scalars.get(k, np.asarray)(arrays[k])
                              for k in SolidCompliance.__dataclass_fields__})


def cyclic_map(model: elasticity.ElasticModel, pairs: np.ndarray, rotation: np.ndarray,
               fixed: np.ndarray):
    """The sparse map T of the reduced DOFs q to all DOFs u = T q that ties each second node of
    ``pairs`` to its first, u_second = R u_first (R = ``rotation``), and the reduced indices
    of the ``fixed`` DOFs; pairs whose second node is fixed drop out (their first is fixed as
    well, else refused: the clamp is not periodic)."""
    import scipy.sparse as sp

    if not len(pairs):
        raise ValueError("cyclic sector: no node of one cut face turns onto the other")
    n = model.n_dofs
    fixed_set = np.zeros(n, bool)
    fixed_set[fixed] = True
    first, second = model.point_dofs[pairs[:, 0]], model.point_dofs[pairs[:, 1]]
    held = fixed_set[second].all(axis=1)
    if np.any(held != fixed_set[first].all(axis=1)):
        raise ValueError("cyclic sector: the clamped mounting differs between the cut faces")
    first, second = first[~held], second[~held]
    slave = np.zeros(n, bool)
    slave[second.ravel()] = True
    index = np.cumsum(~slave) - 1                                 # reduced index of a kept DOF
    kept = np.flatnonzero(~slave)
    rows = [kept, np.repeat(second, 3, axis=1).ravel()]
    cols = [index[kept], index[np.tile(first, (1, 3))].ravel()]
    vals = [np.ones(kept.size), np.tile(rotation.ravel(), len(second))]
    T = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n, kept.size))
    return T, index[fixed[~slave[fixed]]]


def sector_displacements(case: SectorLoadCases, cyclic: bool) -> np.ndarray:
    """Displacements (all DOFs, one column per load case) of the clamped sector, its cut
    faces free or tied cyclically (:func:`cyclic_map`), from one factorisation [m/N]."""
    n = case.model.n_dofs
    if not cyclic:
        free = free_dofs(n, case.fixed)
        return expand(eigen.superlu_spd(case.model.K[free][:, free]).solve(case.loads[free]),
                      free, n)
    T, fixed = cyclic_map(case.model, case.mesh.cuts, case.turn, case.fixed)
    free = free_dofs(T.shape[1], fixed)
    Tf = T[:, free].tocsc()
    # (PARDISO's METIS ordering where installed: the ties close the sector into a ring, on
    # which SuperLU's minimum degree ordering fills in; set A's gear with its web, 126 225
    # DOFs: 19 s against 511 s, compliances equal to 2e-14)
    q = eigen.spd_solver((Tf.T @ case.model.K @ Tf).tocsc())(Tf.T @ case.loads)
    return Tf @ q


def _region_energy(case: SectorLoadCases, u: np.ndarray, region: int, youngs_modulus: float,
                   poisson_ratio: float) -> np.ndarray:
    """U^T K_r U of the load cases' displacements ``u`` over one region of the mesh [m/N]
    (zero for a region without elements: a sector without a web)."""
    part = case.mesh.tetra10[case.mesh.region == region]
    if not len(part):
        return np.zeros((u.shape[1], u.shape[1]))
    sub = assemble_elasticity(case.mesh.points, part, youngs_modulus, poisson_ratio, 7850.0)
    used = np.flatnonzero(sub.point_dofs[:, 0] >= 0)
    u_sub = np.zeros((sub.n_dofs, u.shape[1]))
    u_sub[sub.point_dofs[used].ravel()] = u[case.model.point_dofs[used].ravel()]
    e = u_sub.T @ (sub.K @ u_sub)
    return 0.5 * (e + e.T)


def _flank_halfspace(grid: FlankGrid, eta: np.ndarray, lengthwise: np.ndarray,
                     modulus: float) -> np.ndarray:
    """Half-space compliance of the patches in their flank's arc-length coordinates."""
    length = grid.cone_distance[:, 0]
    off = np.abs(length - 0.5 * (length[0] + length[-1]))
    mid = int(np.flatnonzero(off <= off.min() + 1e-9 * (length[-1] - length[0]))[-1])
    prof = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(grid.points[mid], axis=0),
                                                           axis=1))])
    row = grid.points[:, grid.points.shape[1] // 2]
    along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(row, axis=0), axis=1))])
    arc = np.interp(eta, np.linspace(0.0, 1.0, prof.size), prof)
    face = np.interp(lengthwise, grid.cone_distance[:, 0], along)
    return _patch_halfspace(arc, face, prof[-1] / eta.size, along[-1] / lengthwise.size, modulus)


def hypoid_sectors(blank: HypoidBlank, side: str, layout: SectorLayout, stations: int,
                   profile: int, n_arc: int, n_face: int, clearance: float, youngs_modulus: float,
                   poisson_ratio: float, cache_dir: str | os.PathLike | None = None,
                   opposite_flank: str = "generated",
                   web_depth: tuple[float, float] = (0.0, 0.0)
                   ) -> tuple[SolidCompliance, SolidCompliance]:
    """Solid-sector influence coefficients of the pinion and gear of a hypoid blank.

    The loaded flanks are the pinion flank ``side`` and its mating gear flank, on grids of
    ``stations`` x ``profile`` points over the active flanks; the roots lie ``clearance`` below
    the mate's tip, and the pitch-cone tooth thicknesses compensate the long pinion addendum,
    s_1 = p / 2 + (a_1 - a_2) tan(alpha) of the normal circular pitch p (chosen: the classical
    long-short addendum balance; the source does not give the thicknesses); ``layout``'s
    root_depth and thickness are set here. With ``opposite_flank`` "generated" the teeth's other
    flanks are the members' other generated flanks (the gear's other cutter side, the pinion's
    conjugate of it) on the same grid; where the conjugate pinion flank does not exist (its
    normal beyond the limit normal: set A's 23 deg convex flank with the eq 2.2 pitch apexes),
    that member's is the mirrored loaded flank, logged as a warning and recorded in
    ``SolidCompliance.opposite_flank``.

    Parameters
    ----------
    blank : HypoidBlank
    side : {"concave", "convex"}
        Loaded pinion flank.
    layout : SectorLayout
        Sector cells and rim depth.
    stations, profile : int
        Flank grid points lengthwise and in profile.
    n_arc, n_face : int
        Load patches per flank.
    clearance : float
        Root clearance [m].
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-].
    cache_dir : path-like, optional
        NPZ cache directory.
    opposite_flank : {"generated", "mirrored"}, optional
        The teeth's other flanks.
    web_depth : tuple of float, optional
        (pinion, gear) smallest web depth below the rim to the mounting [m]
        (:func:`hypoid_members`).
    """
    return tuple(
        solid_compliance(*member[:5], n_arc, n_face, youngs_modulus, poisson_ratio, cache_dir,
                         member[5])
        for member in hypoid_members(blank, side, layout, stations, profile, clearance,
                                     opposite_flank, web_depth=web_depth))


def hypoid_members(blank: HypoidBlank, side: str, layout: SectorLayout, stations: int,
                   profile: int, clearance: float, opposite_flank: str = "generated",
                   refine: int = REFINE, web_depth: tuple[float, float] = (0.0, 0.0)) -> tuple:
    """The sector inputs of the pinion and the gear of :func:`hypoid_sectors` (parameters as
    there): per member (loaded flank grid, pitch cone, tooth number, spin axis, its layout,
    opposite flank grid or None), the arguments of
    :func:`axlewhine.gears.solid_sector.sector_mesh`. The flanks are generated on
    ``refine (stations - 1) + 1`` stations and the sector takes every ``refine``-th, and
    between them the stations halving an interval whose cells would be slivers
    (:func:`axlewhine.gears.solid_sector.graded_stations`; ``refine`` = 1: the ``stations``
    alone). ``web_depth`` (pinion, gear) [m]: the web's smallest depth below the rim down to
    the member's mounting surface (:data:`MOUNT_NORMAL`, placed by
    :func:`axlewhine.gears.solid_sector.mount_offset` on the fine stations); 0, or
    ``layout.web`` = 0: no web, the rim's bottom clamped."""
    if opposite_flank not in ("generated", "mirrored"):
        raise ValueError(f"opposite_flank = {opposite_flank!r}: expected 'generated' or "
                         "'mirrored'")
    alpha = blank.pressure_angle_concave if side == "concave" else blank.pressure_angle_convex
    add_g = blank.gear_addendum
    add_p = blank.working_depth - add_g
    share = 0.5 + (add_p - add_g) * np.tan(alpha) / (np.pi * blank.mean_normal_module)
    other = "convex" if side == "concave" else "concave"
    gear_side = pinion_side_to_gear(side)
    fine = refine * (stations - 1) + 1
    opposites = (None, None)
    if opposite_flank == "generated":
        try:
            pinion_other = pinion_flank_grid(blank, other, fine, profile)
        except ValueError as err:
            LOG.warning("solid sector: the pinion %s flank is not generated (%s); its teeth get "
                        "the mirrored %s flank", other, err, side)
            pinion_other = None
        opposites = (pinion_other, gear_flank_grid(blank, pinion_side_to_gear(other), fine,
                                                   profile))
    members = (
        (pinion_flank_grid(blank, side, fine, profile), blank.pinion_cone(),
         blank.pinion_teeth, E_Y, (1.0 - GEAR_TIP_REACH) * add_g + clearance, share),
        (gear_flank_grid(blank, gear_side, fine, profile), blank.gear_cone(),
         blank.gear_teeth, -blank.gear_axis, clearance, 1.0 - share),
    )
    out = []
    for (grid, cone, n, spin, root, thick), opp, web, normal in zip(members, opposites,
                                                                    web_depth, MOUNT_NORMAL):
        member_layout = dataclasses.replace(layout, root_depth=root, thickness=thick)
        if web > 0.0 and layout.web > 0:
            height = solid_sector.tooth_boundaries(grid, cone, n, member_layout, opp)[0]
            offset = solid_sector.mount_offset(cone, grid.cone_distance[:, 0],
                                               height[:, 0] - layout.rim_depth, normal, web)
            member_layout = dataclasses.replace(member_layout, mount_normal=normal,
                                                mount_offset=offset)
        else:
            member_layout = dataclasses.replace(member_layout, web=0)
        graded, graded_opp = graded_stations(grid, cone, n, spin, member_layout, opp, refine)
        out.append((graded, cone, n, spin, member_layout, graded_opp))
    return tuple(out)
