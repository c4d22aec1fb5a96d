"""Unloaded tooth contact analysis (TCA) of a hypoid pair over a mesh cycle (eq 2.5).

For each pinion roll angle phi1 and each tooth pair k in reach, the pinion flank cells (the
pinion flank grid) are placed at ``phi1 + 2 pi k / N1`` and the gear at the kinematic angle
``(N1/N2)(phi1 + 2 pi k / N1) + Delta`` (assembly errors included). The separation of a cell is
the distance along its normal to the gear flank (a ray cast onto the generated gear surface)
plus the pinion ease-off. Per unit gear rotation it closes by the cell's gear arm
``lambda = n . (u x (r - G0))``, so the gear rotation at which the first cell touches is
``Delta = max_k max_i (-s_i / lambda_i)`` on a flank the pinion drives (lambda > 0; the gear lags
by the ease-off) and the minimum on one it is driven by (lambda < 0, the coast flank). The
contact point is then refined continuously on the active pinion flank (box-constrained Newton on
the angular separation: surface tangency inside, or an edge contact where the gap still falls
off the flank, e.g. on the gear-tip reach) and Delta updated until the touching point's
separation is below 1e-13 m, else a RuntimeError. Angular unloaded TE (eq 2.5):
``Delta phi2(phi1) = Delta(phi1) - Delta(0)`` (phi1* = 0 is the mean-point roll angle).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.flank_grid import FlankGrid, newton_blank_points
from axlewhine.gears.gear_flank import RIGHT_HAND, gear_flank_grid
from axlewhine.gears.pinion_flank import (
    E_Y,
    GEAR_TIP_REACH,
    EaseOff,
    Misalignment,
    PinionGenerator,
    pinion_flank_grid,
    pinion_generator,
    pinion_side_to_gear,
)
from axlewhine.gears.vectors import cross, dot, max_abs, rotate, rotate_coordinate, turn_axis, turn_coordinate

LOG = logging.getLogger(__name__)
E_Z = np.array([0.0, 0.0, 1.0])
#: Marking-compound film thickness for the bearing pattern [m] (0.00025 in).
MARKING_COMPOUND = 6.35e-6
#: Separation at the refined contact point accepted as touching [m], for blanks of cone distance
#: up to 0.1 m (scaled with the cone distance beyond: round-off grows with the coordinates).
CONTACT_TOL = 1e-13
#: Pairs refined: grid estimate within this gear rotation of the best pair's [rad].
CANDIDATE_WINDOW = 5e-4
#: Finite-difference steps of the contact refinement in (cone distance, height) [m].
REFINE_STEPS = np.array([2e-4, 1e-4])
#: Floor of the gap curvatures in the refinement step, as a fraction of the largest [-]: the
#: difference Hessian does not resolve curvatures below it (conjugate flanks, whose gap is flat
#: along the contact line, show +-0.7 rad/m^2 against ~550 rad/m^2 in profile).
CURVATURE_FLOOR = 1e-3
#: Trust region of one refinement step in (cone distance, normalized height) [m].
TRUST_RADIUS = 5e-4
#: A refined point this close to a side of the active flank is on it [m].
EDGE_TOL = 1e-12
#: The refinement's Newton steps at one gear rotation stop once no point moves by more than
#: this in (cone distance, normalized height) [m]: the gap there then differs from its
#: minimum by about curvature x step^2 ~ 1e-17 rad, far below ``CONTACT_TOL``.
STEP_TOL = 1e-10
#: Edge contact: the gap would close by more than this beyond the flank edge [m] (above the
#: ~1e-11 m numerical waviness along the line contact of conjugate flanks, far below ease-off).
EDGE_GAP = 1e-10


@dataclass(frozen=True)
class TcaResult:
    """Unloaded TCA over a set of pinion roll angles.

    Attributes
    ----------
    roll_angle : ndarray, shape (n,)
        Pinion roll angles phi1 [rad].
    transmission_error : ndarray, shape (n,)
        Angular unloaded TE of the gear, eq 2.5 [rad].
    pair : ndarray, shape (n,)
        Index k of the tooth pair in contact.
    contact_point, contact_normal : ndarray, shape (n, 3)
        Contact point [m] and unit normal (from the pinion into the gear), fixed frame.
    contact_blank : ndarray, shape (n, 2)
        Contact point on the pinion flank: cone distance and height [m] (the contact path).
    gear_arm : ndarray, shape (n,)
        Gear arm ``L . (u x (R - G0))`` of the contact normal [m].
    ellipse_axes : ndarray, shape (n, 2)
        Semi-axes (major, minor) of the instantaneous bearing ellipse for the marking compound,
        in pinion blank coordinates [m] (capped at the flank size for line contact).
    ellipse_angle : ndarray, shape (n,)
        Angle of the major axis from the lengthwise (cone-distance) direction [rad].
    edge_contact : ndarray of bool, shape (n, 2)
        Contact held on a side of the active pinion flank, lengthwise (toe or heel) and in
        profile (gear tip reach or pinion tip): the gap still falls outward there (by more
        than ``EDGE_GAP`` off the flank), so the flanks touch at the edge; the ellipse is then
        the one of the extended surfaces, partly off the flank.
    separation : ndarray, shape (n, n_pairs, n_l, n_h)
        Separation field of the pinion cells of every pair [m] (NaN off the gear flank).
    pattern : ndarray, shape (n_l, n_h)
        Cells within the marking-compound thickness at some roll angle (bearing pattern).
    pairs : ndarray, shape (n_pairs,)
        Tooth-pair indices.
    pinion : FlankGrid
        Pinion flank grid (the potential contact cells).
    ray_hits : ndarray, shape (n + 1, n_pairs, n_l * n_h, 2)
        Gear-flank params (blade height [m], cutter angle [rad]) of every cell's ray hit at zero
        gear rotation, the last row at the mean-point roll angle; NaN where the ray missed the
        gear surface. The ``start`` of the TCA of a nearby geometry.
    """

    roll_angle: np.ndarray
    transmission_error: np.ndarray
    pair: np.ndarray
    contact_point: np.ndarray
    contact_normal: np.ndarray
    contact_blank: np.ndarray
    gear_arm: np.ndarray
    ellipse_axes: np.ndarray
    ellipse_angle: np.ndarray
    edge_contact: np.ndarray
    separation: np.ndarray
    pattern: np.ndarray
    pairs: np.ndarray
    pinion: FlankGrid
    ray_hits: np.ndarray


class _Mesh:
    """Positions, gear-flank ray casts and separations of pinion points (internal)."""

    def __init__(
        self, blank: HypoidBlank, pinion: PinionGenerator, ease: EaseOff, mis: Misalignment, gear_side: str, hand: float
    ):
        self.blank, self.pinion, self.ease, self.mis = blank, pinion, ease, mis
        self.gear = pinion.gear
        self.g0 = blank.gear_axis_point
        self.u = -blank.gear_axis
        self.pcone, self.gcone = blank.pinion_cone(), blank.gear_cone()
        grid = gear_flank_grid(blank, gear_side, 31, 15, hand)
        self.tree = cKDTree(grid.points.reshape(-1, 3))
        self.tree_params = grid.params.reshape(-1, 2)
        a_m = self.gcone.mean_cone_distance
        self.gear_l = (a_m - blank.gear_face_width / 2, a_m + blank.gear_face_width / 2)
        self.gear_h = (-(blank.working_depth - blank.gear_addendum), blank.gear_addendum)
        rot = -mis.shaft_angle
        self.scale = max(1.0, self.gcone.mean_cone_distance / 0.1)
        # +1 if the gap closes as the gear turns back (the pinion drives this flank), else -1
        p0, n0 = pinion.surface(np.zeros((1, 2)))
        self.sense = float(np.sign(n0[0] @ np.cross(self.u, p0[0] - self.g0)))
        self.gear_shift = mis.offset * E_Z + mis.gear_axial * rotate(blank.gear_axis, E_Z, rot)

    def pinion_fixed(self, p: np.ndarray, phi1: np.ndarray, vector: bool) -> np.ndarray:
        """Pinion rest points (or vectors) in the fixed frame at roll angle phi1."""
        x = rotate_coordinate(p, 1, phi1)
        return x if vector else x + self.mis.pinion_axial * E_Y

    def gear_rest_rays(self, p: np.ndarray, n: np.ndarray, phi1: np.ndarray,
                       phi2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pinion rest points and normals at roll angle phi1 in the gear's rest coordinates at
        gear rotation phi2 [rad]: turned to the fixed frame (``pinion_fixed``), less the gear's
        displacement, turned back by the shaft-angle error and by phi2 about the gear axis; on
        component arrays, the cosines and sines shared by points and normals."""
        c, s = np.cos(phi1), np.sin(phi1)
        c_sa, s_sa = np.cos(self.mis.shaft_angle), np.sin(self.mis.shaft_angle)
        c_2, s_2 = np.cos(-phi2), np.sin(-phi2)
        shift = self.mis.pinion_axial * E_Y
        out = []
        for v, point in ((p, True), (n, False)):
            x = tuple(np.moveaxis(np.asarray(v), -1, 0))
            x = turn_coordinate(x, 1, c, s)  # about e_y
            if point:
                x = tuple((x[k] + shift[k]) - self.g0[k] - self.gear_shift[k] for k in range(3))
            x = turn_axis(turn_coordinate(x, 2, c_sa, s_sa), self.u, c_2, s_2)
            if point:
                x = tuple(x[k] + self.g0[k] for k in range(3))
            out.append(np.stack(np.broadcast_arrays(*x), axis=-1))
        return out[0], out[1]

    def ease_off(self, p: np.ndarray) -> np.ndarray:
        """Pinion ease-off at rest points [m]."""
        cd, h = self.pcone.blank_coordinates(p)
        return self.ease(cd - self.pcone.mean_cone_distance, h)

    def gap(
        self,
        p: np.ndarray,
        n: np.ndarray,
        phi1: np.ndarray,
        delta: np.ndarray,
        inside_only: bool = True,
        start: np.ndarray | None = None,
    ):
        """Separation s (ease-off included) [m], gear arm times ``sense`` [m], validity, params.

        p, n: pinion rest points and normals (..., 3); phi1, delta broadcast over the leading axes.
        ``inside_only``: valid only where the ray meets the gear's active flank (else anywhere on
        the generated surface, which the contact refinement's difference stencil may reach).
        ``start``: the params (..., 2) of the same rays' hits at a nearby gear rotation (NaN
        where those missed); each ray starts from its hit, and rays that missed are not cast
        (invalid: they do not reach the gear surface within the Newton steps). None: every ray
        from the nearest gear-grid point. The params returned are NaN where the ray missed.
        """
        phi2 = self.blank.ratio * phi1 + delta
        q, m = self.gear_rest_rays(p, n, phi1, phi2)
        if start is None:
            near = self.tree.query(q.reshape(-1, 3))[1]
            x, t, ok, hit = self._ray_cast(q, m, self.tree_params[near].reshape(q.shape[:-1] + (2,)))
        else:
            cast = np.isfinite(start).all(axis=-1)
            x, t = np.full(q.shape[:-1] + (2,), np.nan), np.full(q.shape[:-1], np.nan)
            ok, hit = np.zeros(q.shape[:-1], bool), np.full(q.shape, np.nan)
            x[cast], t[cast], ok[cast], hit[cast] = self._ray_cast(q[cast], m[cast], start[cast])
        x = np.where(ok[..., None], x, np.nan)
        hit = np.where(ok[..., None], hit, np.nan)
        lam = self.sense * dot(m, cross(self.u, hit - self.g0))
        cd, h = self.gcone.blank_coordinates(hit)
        scale = self.blank.depth_scale(cd, self.gcone.mean_cone_distance)
        inside = (
            (cd >= self.gear_l[0] - 1e-9)
            & (cd <= self.gear_l[1] + 1e-9)
            & (h >= self.gear_h[0] * scale - 1e-9)
            & (h <= self.gear_h[1] * scale + 1e-9)
        )
        valid = ok & (lam > 0.0) & (inside if inside_only else True)
        return t + self.ease_off(p), lam, valid, x

    def _ray_cast(self, q, m, guess, max_iter: int = 12):
        """Solve gear(x) = q + t m for (x, t) by Newton with finite-difference tangents, each
        ray iterated until its own residual is below 1e-14 m (scaled), at most ``max_iter``;
        (x, t, converged, the gear point at x [m])."""
        if max_iter < 1:
            raise ValueError(f"ray cast max_iter = {max_iter}: expected at least 1 Newton step")
        shape = q.shape[:-1]
        q, m = q.reshape(-1, 3), m.reshape(-1, 3)
        x = np.array(guess, float).reshape(-1, 2)
        steps = np.array([[1e-7, 0.0], [0.0, 1e-6]])
        act = np.arange(len(x))  # rays not yet converged
        r_all, n_all = np.empty(q.shape), np.empty(q.shape)  # the surface at every ray's x
        for it in range(max_iter):
            r, n = self.gear.surface(x[act])
            r_all[act], n_all[act] = r, n
            if it == 0:
                t = dot(r - q, m)  # the guess's distance along the ray
            res = r - q[act] - t[act, None] * m[act]
            keep = ~(max_abs(res) < 1e-14 * self.scale)
            if not keep.any():
                break
            act, r, res, xa = act[keep], r[keep], res[keep], x[act[keep]]
            # the two forward-difference neighbours of the rays still moving, in one call
            near = self.gear.points(xa[None] + steps[:, None])
            d_z = (near[0] - r) / steps[0, 0]
            d_t = (near[1] - r) / steps[1, 1]
            step = np.linalg.solve(np.stack([d_z, d_t, -m[act]], axis=-1), -res[..., None])[..., 0]
            step = np.where(np.isfinite(step), step, 0.0)
            step[..., 0] = np.clip(step[..., 0], -2e-3, 2e-3)
            step[..., 1] = np.clip(step[..., 1], -0.05, 0.05)
            x[act], t[act] = xa + step[..., :2], t[act] + step[..., 2]
        else:  # the last steps moved the rays still active
            r_all[act], n_all[act] = self.gear.surface(x[act])
        r, n_g = r_all, n_all
        res = r - q - t[..., None] * m
        # distance along the ray to the tangent plane at the hit: removes the in-plane residual
        t = t + dot(res, n_g) / dot(m, n_g)
        ok = max_abs(res) < 1e-10 * self.scale
        return x.reshape(shape + (2,)), t.reshape(shape), ok.reshape(shape), r.reshape(shape + (3,))


def unloaded_tca(
    blank: HypoidBlank,
    side: str = "concave",
    roll_angles: np.ndarray | None = None,
    ease_off: EaseOff = EaseOff(),
    misalignment: Misalignment = Misalignment(),
    pairs: tuple[int, ...] = (-2, -1, 0, 1, 2),
    n_l: int = 21,
    n_h: int = 11,
    compound: float = MARKING_COMPOUND,
    hand: float = RIGHT_HAND,
    start: np.ndarray | None = None,
) -> TcaResult:
    """Unloaded TCA of the loaded pinion flank ``side`` over the given pinion roll angles.

    Parameters
    ----------
    blank : HypoidBlank
        Blank data.
    side : {"concave", "convex"}
        Loaded pinion flank (concave in forward drive of the left-hand pinion).
    roll_angles : ndarray, optional
        Pinion roll angles [rad]; one mesh cycle ``[-pi/N1, pi/N1]`` in 21 steps if None.
    ease_off : EaseOff
        Pinion ease-off.
    misalignment : Misalignment
        Assembly errors.
    pairs : tuple of int
        Tooth-pair indices in reach.
    n_l, n_h : int
        Pinion contact-cell grid, lengthwise and in profile.
    compound : float
        Marking-compound thickness for the bearing pattern [m], > 0.
    hand : float
        Gear spiral sign at zero offset (see ``gear_generator``).
    start : ndarray, optional
        ``ray_hits`` of the TCA of a nearby geometry (the same blank, flank, cells, roll angles
        and pairs; e.g. a robustness sample's baseline): each cell's ray starts from that hit
        and the rays that missed there are not cast. None: from the nearest gear-grid point.
    """
    if compound <= 0.0:
        raise ValueError(f"marking compound thickness = {compound} m: expected > 0")
    if roll_angles is None:
        roll_angles = np.linspace(-np.pi, np.pi, 21) / blank.pinion_teeth
    t0 = time.perf_counter()
    pgen = pinion_generator(blank, side, hand)
    grid = pinion_flank_grid(blank, side, n_l, n_h, hand)
    mesh = _Mesh(blank, pgen, ease_off, misalignment, pinion_side_to_gear(side), hand)
    phis = np.append(np.asarray(roll_angles, float), 0.0)
    pairs_a = np.asarray(pairs)
    shift = 2.0 * np.pi * pairs_a / blank.pinion_teeth
    phi_eff = (phis[:, None] + shift[None, :])[..., None]  # (n, P, 1)
    cells_p = grid.points.reshape(1, 1, -1, 3)
    cells_n = grid.normals.reshape(1, 1, -1, 3)
    shape = (len(phis), len(pairs_a), n_l * n_h, 2)
    if start is not None and np.shape(start) != shape:
        raise ValueError(
            f"unloaded TCA start of shape {np.shape(start)}: expected {shape} (roll angles + 1, "
            "pairs, cells, 2) of a TCA on the same cells, roll angles and pairs"
        )
    s, lam, ok, hit = mesh.gap(cells_p, cells_n, phi_eff, np.zeros_like(phi_eff), start=start)
    sense = mesh.sense
    ang = np.where(ok, -s / np.where(ok, lam, 1.0), -np.inf)  # sense x gear turn to touch
    cell = ang.argmax(axis=2)  # best cell of every pair
    delta = np.take_along_axis(ang, cell[..., None], axis=2)[..., 0]
    live = np.isfinite(delta)
    if not live.any(axis=1).all():
        raise RuntimeError(
            "unloaded TCA: no pinion cell meets the gear flank at some roll angles;"
            " expected the tooth pairs in reach to overlap the gear flank"
        )
    # pairs whose grid estimate is within reach of the best one (refining can raise a pair's
    # estimate by the grid's sampling error only, O(curvature x spacing^2))
    live &= delta >= delta.max(axis=1, keepdims=True) - CANDIDATE_WINDOW
    roll_i, pair_i = np.nonzero(live)
    cell, delta = cell[live], delta[live]
    lh = np.stack([grid.cone_distance.ravel()[cell], grid.height.ravel()[cell]], axis=-1)
    params = grid.params.reshape(-1, 2)[cell]
    refine = _Refiner(mesh, pgen, blank, phis[roll_i] + shift[pair_i])
    lost = np.zeros(len(delta), bool)  # stencil off the generated gear surface
    for _ in range(8):
        lh, params, a, hess, tangents, forgone = refine.step(lh, params, delta)
        lost |= ~np.isfinite(a)
        a = np.where(lost, 0.0, a)
        delta = delta - a  # in units of sense x gear rotation
        if np.max(np.abs(a)) * blank.gear_pitch_radius < CONTACT_TOL * mesh.scale:
            break
    # the pair that touches first holds the gear back (largest gear rotation)
    full = np.full((len(phis), len(pairs_a)), -np.inf)
    full[roll_i, pair_i] = delta
    k_best = full.argmax(axis=1)
    pick = np.array([np.nonzero((roll_i == i) & (pair_i == k))[0][0] for i, k in enumerate(k_best)])
    if lost[pick].any():
        raise RuntimeError(
            f"unloaded TCA contact refinement left the generated gear surface at "
            f"roll angles {phis[lost[pick]]} rad; expected the contact and its "
            "difference stencil on the gear flank"
        )
    if np.max(np.abs(a[pick])) * blank.gear_pitch_radius > CONTACT_TOL * mesh.scale:
        raise RuntimeError(
            f"unloaded TCA contact refinement did not converge: angular separation "
            f"{np.max(np.abs(a[pick])):.3e} rad, expected < {CONTACT_TOL * mesh.scale} m / R_G"
        )
    delta, lh, params, hess, tangents = (sense * delta[pick], lh[pick], params[pick], hess[pick], tangents[pick])
    held = forgone[pick] * blank.gear_pitch_radius > EDGE_GAP
    phi_c = phis + shift[k_best]
    p_rest, n_rest = pgen.surface(params)
    n_eased = _eased_normal(mesh, p_rest, n_rest, tangents, lh)
    point = mesh.pinion_fixed(p_rest - mesh.ease_off(p_rest)[..., None] * n_rest, phi_c, False)
    normal = mesh.pinion_fixed(n_eased, phi_c, True)
    arm = np.sum(normal * np.cross(-blank.gear_axis, point - blank.gear_axis_point), axis=-1)
    # the cells at the contact's gear rotation, each ray from its hit at zero rotation
    s_fin, _, ok_fin, _ = mesh.gap(
        cells_p, cells_n, phi_eff, np.broadcast_to(delta[:, None, None], phi_eff.shape), start=hit
    )
    sep = np.where(ok_fin, s_fin, np.nan).reshape(len(phis), len(pairs_a), n_l, n_h)
    axes, angle = _ellipse(hess * arm[:, None, None], compound, grid)
    te = delta - delta[-1]
    n = len(phis) - 1
    LOG.info(
        "unloaded TCA: %d roll angles x %d pairs in %.2f s, %d edge contacts",
        n,
        len(pairs_a),
        time.perf_counter() - t0,
        held[:n].any(axis=-1).sum(),
    )
    return TcaResult(
        roll_angle=phis[:n],
        transmission_error=te[:n],
        pair=pairs_a[k_best][:n],
        contact_point=point[:n],
        contact_normal=normal[:n],
        contact_blank=lh[:n],
        gear_arm=arm[:n],
        ellipse_axes=axes[:n],
        ellipse_angle=angle[:n],
        separation=sep[:n],
        edge_contact=held[:n],
        pattern=np.any(sep[:n] <= compound, axis=(0, 1)),
        pairs=pairs_a,
        pinion=grid,
        ray_hits=hit,
    )


class _Refiner:
    """Box-constrained Newton on the angular separation over the pinion flank, vectorized.

    Coordinates are the cone distance L and the normalized height ``eta = h / depth_scale(L)``,
    in which the active pinion flank is a box (toe-heel x gear-tip reach to pinion tip). Where
    the gap still falls outward at a side of the box, that coordinate is held on it (active
    set) and Newton runs along the edge: the contact is then an edge contact.
    """

    def __init__(self, mesh: _Mesh, pgen: PinionGenerator, blank: HypoidBlank, phi: np.ndarray):
        self.mesh, self.pgen, self.blank, self.phi = mesh, pgen, blank, phi
        self.a_m = mesh.pcone.mean_cone_distance
        self.lo = np.array([self.a_m - blank.pinion_face_width / 2, -GEAR_TIP_REACH * blank.gear_addendum])
        self.hi = np.array([self.a_m + blank.pinion_face_width / 2, blank.working_depth - blank.gear_addendum])
        self.slope = blank.depth_scale_slope(self.a_m)
        offs = np.array([[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [-1, -1], [1, -1], [-1, 1]], float)
        self.offsets = offs * REFINE_STEPS
        self.stencil: np.ndarray | None = None  # pinion params of the last stencil, (n, 9, 2)

    def to_box(self, lh: np.ndarray) -> np.ndarray:
        """(L, h) -> (L, eta) [m]."""
        scale = self.blank.depth_scale(lh[..., 0], self.a_m)
        return np.stack([lh[..., 0], lh[..., 1] / scale], axis=-1)

    def from_box(self, le: np.ndarray) -> np.ndarray:
        """(L, eta) -> (L, h) [m]."""
        scale = self.blank.depth_scale(le[..., 0], self.a_m)
        return np.stack([le[..., 0], le[..., 1] * scale], axis=-1)

    def move(self, lh: np.ndarray, g: np.ndarray, hess: np.ndarray):
        """Projected modified-Newton step in (L, eta) [m] and, per coordinate held on an edge,
        the decrease of the angular gap a step off the edge would give [rad] (0 where free).

        g, hess: gradient [rad/m] and Hessian [rad/m^2] of the angular gap in (L, h). Curvatures
        are floored at ``CURVATURE_FLOOR`` of the largest: along an unresolved (or concave)
        direction the step is a bounded descent, so a line contact (no gradient along its
        valley) stays put while a weak crowning still pulls the point to the gap minimum. A point
        whose stencil left the flank (non-finite g or hess) takes no step.
        """
        bad = ~np.isfinite(hess).all(axis=(-1, -2)) | ~np.isfinite(g).all(axis=-1)
        g, hess = np.where(bad[:, None], 0.0, g), np.where(bad[:, None, None], np.eye(2), hess)
        le = self.to_box(lh)
        scale = self.blank.depth_scale(le[:, 0], self.a_m)
        jac = np.zeros(lh.shape + (2,))  # d(L, h) / d(L, eta)
        jac[:, 0, 0], jac[:, 1, 0], jac[:, 1, 1] = 1.0, le[:, 1] * self.slope, scale
        jt = np.swapaxes(jac, -1, -2)
        gb = (jt @ g[..., None])[..., 0]
        hb = jt @ hess @ jac + (g[:, 1] * self.slope)[:, None, None] * np.array([[0, 1], [1, 0]])
        held = ((le <= self.lo + EDGE_TOL) & (gb > 0.0)) | ((le >= self.hi - EDGE_TOL) & (gb < 0.0))
        free = ~held
        big = np.abs(hb).max(axis=(-1, -2))
        floor = np.maximum(CURVATURE_FLOOR * big, 1e-300)[:, None]
        # gap decrease a step off the edge would give (the edge's hold on the contact) [rad]
        curv = np.maximum(np.diagonal(hb, axis1=-2, axis2=-1), floor)
        forgone = np.where(held, 0.5 * gb**2 / curv, 0.0)
        gb = np.where(free, gb, 0.0)
        hb = hb * free[:, :, None] * free[:, None, :] + held[:, :, None] * np.eye(2) * big[:, None, None]
        w, v = np.linalg.eigh(hb)
        gv = (np.swapaxes(v, -1, -2) @ gb[..., None])[..., 0]
        step = (v @ (-gv / np.maximum(w, floor))[..., None])[..., 0]
        size = np.linalg.norm(step, axis=-1, keepdims=True)
        step = step * np.minimum(1.0, TRUST_RADIUS / np.maximum(size, 1e-300))
        return self.from_box(np.clip(le + step, self.lo, self.hi)), forgone

    def step(self, lh, params, delta, iterations: int = 6):
        """Newton steps on the angular gap at fixed delta (``sense`` x gear rotation [rad]), at
        most ``iterations``, fewer once no point moves by ``STEP_TOL``; return point, params,
        angular gap, Hessian, tangents and the edges' hold (see ``move``). The stencil's pinion
        params start from the last stencil's (the points move little between steps)."""
        hl, hh = REFINE_STEPS
        for it in range(iterations + 1):
            pts = lh[:, None, :] + self.offsets[None]  # (n, 9, 2)
            guess = np.broadcast_to(params[:, None, :], pts.shape) if self.stencil is None else self.stencil
            prm = newton_blank_points(
                self.pgen.points, self.mesh.pcone, pts.reshape(-1, 2), guess.reshape(-1, 2), tol=1e-12
            ).reshape(pts.shape)
            self.stencil = prm
            p, n = self.pgen.surface(prm)
            s, lam, ok, _ = self.mesh.gap(p, n, self.phi[:, None], self.mesh.sense * delta[:, None], inside_only=False)
            a = np.where(ok, s / np.where(ok, lam, 1.0), np.nan)
            params = prm[:, 0]
            g, hess = stencil_derivatives(a)
            moved, forgone = self.move(lh, g, hess)
            if it == iterations or np.max(np.abs(self.to_box(moved) - self.to_box(lh))) <= STEP_TOL:
                break
            lh = moved
        tangents = np.stack([(p[:, 1] - p[:, 2]) / (2 * hl), (p[:, 3] - p[:, 4]) / (2 * hh)], -1)
        return lh, params, a[:, 0], hess, tangents, forgone


def stencil_derivatives(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gradient and Hessian of the angular gap [rad] from its values ``a`` (n, 9) at the refiner's
    stencil (centre, +-L, +-h, the four diagonals; steps ``REFINE_STEPS`` [m]), by central
    differences (non-finite where a stencil point left the flank)."""
    hl, hh = REFINE_STEPS
    g = np.stack([(a[:, 1] - a[:, 2]) / (2 * hl), (a[:, 3] - a[:, 4]) / (2 * hh)], -1)
    h11 = (a[:, 1] - 2 * a[:, 0] + a[:, 2]) / hl**2
    h22 = (a[:, 3] - 2 * a[:, 0] + a[:, 4]) / hh**2
    h12 = (a[:, 5] + a[:, 6] - a[:, 7] - a[:, 8]) / (4 * hl * hh)
    hess = np.stack([np.stack([h11, h12], -1), np.stack([h12, h22], -1)], -2)
    return g, hess


def _eased_normal(mesh: _Mesh, p: np.ndarray, n: np.ndarray, tangents: np.ndarray, lh: np.ndarray) -> np.ndarray:
    """Normal of the eased pinion flank: n minus the surface gradient of the ease-off."""
    cd, h = lh[..., 0] - mesh.pcone.mean_cone_distance, lh[..., 1]
    grad = np.stack(mesh.ease.gradient(cd, h), axis=-1)  # d delta / d(L, h)
    metric = np.swapaxes(tangents, -1, -2) @ tangents
    coef = np.linalg.solve(metric, grad[..., None])
    out = n - (tangents @ coef)[..., 0]
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def _ellipse(hess: np.ndarray, compound: float, grid: FlankGrid) -> tuple[np.ndarray, np.ndarray]:
    """Semi-axes and major-axis angle of ``0.5 x^T H x <= compound`` in blank coordinates."""
    w, v = np.linalg.eigh(hess)
    cap = np.hypot(np.ptp(grid.cone_distance), np.ptp(grid.height))
    with np.errstate(divide="ignore", invalid="ignore"):
        axes = np.where(w > 0, np.sqrt(2.0 * compound / np.where(w > 0, w, 1.0)), np.inf)
    axes = np.minimum(axes, cap)
    major = v[..., :, 0]  # smallest curvature: longest axis
    return axes, np.arctan2(major[..., 1], major[..., 0])
