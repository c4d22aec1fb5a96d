"""Loaded tooth contact analysis: compliance of the contact cells, roll-angle loop, torque sweep.

Per roll angle the potential contact cells of all tooth pairs in reach (from the unloaded TCA, or
from :mod:`axlewhine.gears.spur_limit`) get the compliance

    C = W_p C_far,p W_p^T + W_g C_far,g W_g^T + B(E*),

with B the half-space compliance of the cells in the tangent plane of their contact (per pair).
Cells reach the flank edges (:func:`hypoid_cells`), and B stays the half-space one there (chosen):
a free edge (toe, heel, top land) is softer than the half-space under a load at it (a quarter-space
under an edge load deflects more), but at the scale of the far field's load patches the FE models
hold that softness (their toe and heel faces and top land are free, and only the half-space part
of a patch, B_patch, is taken out of them); only the part within one patch of the edge, at the
cell scale, is left out. The cells are centred on the refined grid nodes, the outermost on the
edge, and keep the full cell area, half of an edge cell lying beyond the flank. Both make an edge
cell somewhat stiff, so the load share of the edge cells is an upper estimate and their pressure
(force over the full cell area) the mean over the cell, not over its half on the flank.
The far field is either block-diagonal over tooth pairs (virtual spur teeth: each pair loads its
own single-tooth FE model, no coupling through the rim) or full (solid sectors,
:mod:`axlewhine.gears.solid_compliance`: every tooth of the sector loads every other). The contact solve
(:func:`axlewhine.gears.contact_solver.solve_contact`) then gives the cell forces and the loaded
TE, and :func:`axlewhine.gears.condensation.condense` the single- and multi-point mesh.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.interpolate import RectBivariateSpline
from scipy.ndimage import binary_erosion, distance_transform_edt
from scipy.spatial import cKDTree
from threadpoolctl import threadpool_limits
from tqdm import tqdm

from axlewhine.gears.condensation import MeshState, condense
from axlewhine.gears.contact_solver import ContactSolution, solve_contact
from axlewhine.gears.flank_grid import FlankGrid
from axlewhine.gears.hertz import halfspace_compliance
from axlewhine.gears.pinion_flank import E_Y
from axlewhine.gears.solid_compliance import SolidCompliance
from axlewhine.gears.tca import TcaResult
from axlewhine.gears.vectors import cross, rotate_coordinate

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class ContactCells:
    """Potential contact cells of one roll angle (all tooth pairs in reach).

    Attributes
    ----------
    positions : numpy.ndarray
        (N, 3) cell centres [m], frame with origin on the pinion axis and y along it.
    normals : numpy.ndarray
        (N, 3) unit normals from the pinion flank into the gear [-].
    separation : numpy.ndarray
        (N,) unloaded separations along the normals [m].
    pair : numpy.ndarray
        (N,) tooth-pair labels (>= 0).
    pinion_radius, gear_radius : numpy.ndarray
        (N,) radius of the cell on the pinion and on the gear flank [m] (profile coordinate of
        the tooth compliance grids).
    face : numpy.ndarray
        (N,) face coordinate on both flanks, from the face centre [m].
    across : numpy.ndarray
        (N,) tangent-plane coordinate across the contact line [m]; (across, face) place the cell
        in the tangent plane for the half-space term.
    half_size : numpy.ndarray
        (2,) half side lengths of the cells along (across, face) [m].
    unloaded_te : float
        Translational unloaded TE of the position the separations refer to [m] (zero for the
        kinematic position; see :func:`axlewhine.gears.condensation.mesh_state`).
    reach : float
        Cells separated by more than this were left out [m] (infinite: none left out).
    tooth : numpy.ndarray or None
        (N,) tooth offset k of the pair of each cell (pinion tooth at +2 pi k / N1, gear tooth
        at +2 pi k / N2), which a solid sector needs; None where unknown.
    sense : float
        +1 where a pinion rotation about +y closes the gaps (the pinion drives: drive flank),
        -1 where the reverse rotation does (the gear drives the pinion at the same rotation
        direction: coast flank, whose normals face the other way round the axis) [-].
    edge : numpy.ndarray or None
        (N,) True for the cells within one TCA grid cell of an edge of the pinion flank or of
        the gear flank (toe, heel, tip; :func:`hypoid_cells`); None where unknown.
    """

    positions: np.ndarray
    normals: np.ndarray
    separation: np.ndarray
    pair: np.ndarray
    pinion_radius: np.ndarray
    gear_radius: np.ndarray
    face: np.ndarray
    across: np.ndarray
    half_size: np.ndarray
    unloaded_te: float = 0.0
    reach: float = np.inf
    tooth: np.ndarray | None = None
    sense: float = 1.0
    edge: np.ndarray | None = None

    @property
    def arms(self) -> np.ndarray:
        """Rigid normal approach per radian of pinion rotation in the closing sense,
        sense n_i . (Y x r_i) [m/rad] (positive on the loaded flank: the pinion turns by
        sense dtheta for a rigid approach dtheta)."""
        return self.sense * np.einsum("ij,ij->i", self.normals, cross(E_Y, self.positions))


@dataclass(frozen=True)
class RollAngleResult:
    """Loaded contact at one roll angle.

    Attributes
    ----------
    roll_angle : float
        Pinion roll angle [rad].
    cells : ContactCells
    solution : ContactSolution
    single : MeshState
        Single-point mesh.
    pairs : dict of int to MeshState
        Multi-point mesh, per tooth pair.
    """

    roll_angle: float
    cells: ContactCells
    solution: ContactSolution
    single: MeshState
    pairs: dict[int, MeshState]

    @property
    def contact_area(self) -> float:
        """Area of the loaded cells [m^2]."""
        return float(self.solution.loaded.sum() * 4.0 * np.prod(self.cells.half_size))

    @property
    def loaded_pairs(self) -> int:
        """Number of tooth pairs carrying load."""
        return int(sum(st.force > 0.0 for st in self.pairs.values()))


def _refine(values: np.ndarray, factor: tuple[int, int]) -> np.ndarray:
    """Bicubic spline refinement of a (n_l, n_h, ...) grid field by integer factors."""
    n_l, n_h = values.shape[:2]
    fine = [np.linspace(0, n - 1, (n - 1) * f + 1) for n, f in zip((n_l, n_h), factor)]
    flat = values.reshape(n_l, n_h, -1)
    out = np.stack([
        RectBivariateSpline(np.arange(n_l), np.arange(n_h), flat[..., c], kx=3, ky=3)(*fine)
        for c in range(flat.shape[-1])
    ], axis=-1)
    return out.reshape(out.shape[:2] + values.shape[2:])


class RefinedGrid(NamedTuple):
    """The pinion flank grid of a TCA refined for the contact cells (:func:`refined_grid`)."""

    #: Refined points [m] and unit normals, (n_l, n_h, 3), pinion at rest.
    points: np.ndarray
    normals: np.ndarray
    #: Heights above the pinion pitch cone [m], (n_l, n_h).
    height: np.ndarray
    #: Arc lengths along the lengthwise grid lines from mid-face, and along the profile lines
    #: from the first row [m], (n_l, n_h).
    face: np.ndarray
    across: np.ndarray
    #: Half cell size (profile, lengthwise) [m], (2,).
    half_size: np.ndarray


def refined_grid(grid: FlankGrid, refine: tuple[int, int]) -> RefinedGrid:
    """The pinion flank grid refined by bicubic splines by the factors ``refine`` (lengthwise,
    profile), with its arc-length coordinates and half cell size (see :func:`hypoid_cells`)."""
    points, normals = _refine(grid.points, refine), _refine(grid.normals, refine)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    height = _refine(grid.height, refine)
    n_l, n_h = height.shape
    d_l = np.linalg.norm(np.diff(points, axis=0), axis=-1)
    d_h = np.linalg.norm(np.diff(points, axis=1), axis=-1)
    s_l = np.concatenate([np.zeros((1, n_h)), np.cumsum(d_l, axis=0)], axis=0)
    s_l = s_l - s_l[n_l // 2]
    s_h = np.concatenate([np.zeros((n_l, 1)), np.cumsum(d_h, axis=1)], axis=1)
    return RefinedGrid(points, normals, height, s_l, s_h, np.array([d_h.mean(), d_l.mean()]) / 2.0)


def hypoid_cells(
    tca: TcaResult,
    index: int,
    pinion_teeth: int,
    pinion_reference_radius: float,
    gear_reference_radius: float,
    reach: float = 50e-6,
    refine: tuple[int, int] = (2, 3),
    fine: RefinedGrid | None = None,
) -> ContactCells:
    """Potential contact cells of a hypoid pair at one roll angle of an unloaded TCA.

    The unloaded TCA's pinion flank grid and its separation field (at the TCA contact position,
    the gear turned by the unloaded TE) are refined by bicubic splines (the separation is smooth,
    quadratic across the contact line, which a spline reproduces) so that the narrow loaded band
    is resolved; the TCA grid must resolve the separation's curvature (spline undershoot, which
    the refinement clips at zero since the flanks do not interpenetrate at the TCA contact, grows
    with the grid spacing squared). Cells reach the edges of the flanks (edge contact): the
    pinion grid's own edges (toe, heel, tip and the gear-tip reach row), where the interpolating
    spline is one-sided, and the last TCA cell with four corners on the gear flank where the
    gear flank ends inside the pinion grid. Off the gear flank the separation is extended by
    one-sided extrapolation (:func:`_extend`: quadratic for the first two grid lines, then
    linear), so that the spline of the cells within one TCA cell of an edge (``edge``) does not
    see the kink of a constant fill; the interior cells keep the spline of the nearest-value
    fill, so that results with no load on an edge cell are those of the interior-only cells.
    Cells off the gear flank or separated by more than ``reach`` are left out.
    Every pair's cells are turned to its roll angle phi + 2 pi k / N1. The separations are
    shifted by lambda_i min_j(s_j / lambda_j) so that the first cell touches exactly at the TCA
    contact position (removing the grid's sampling error from eps0), and ``unloaded_te`` is the
    TCA's eps0 = -lambda_g dphi2.

    Tooth compliance uses the virtual spur teeth of the members' mean normal sections
    (:func:`axlewhine.gears.spur_limit.virtual_spur_gear`): a cell at height h above the pinion
    pitch cone sits at radius r_vp + h on the virtual pinion and r_vg - h on the virtual gear
    (the pitch cones touch at the mean point); its face coordinate is its arc length along the
    lengthwise grid line from mid-face. The tangent-plane coordinates of the near field are the
    arc lengths along the profile and lengthwise grid lines.

    Parameters
    ----------
    tca : axlewhine.gears.tca.TcaResult
        Unloaded TCA.
    index : int
        Roll-angle index into ``tca.roll_angle``.
    pinion_teeth : int
        N1.
    pinion_reference_radius, gear_reference_radius : float
        Reference radii of the virtual spur pinion and gear [m].
    reach : float, optional
        Largest unloaded separation kept [m]; 50 um, about twice the loaded approach of an
        automotive hypoid set at rated torque (:func:`solve_roll_angle` checks that no left-out
        cell could close).
    refine : tuple of int, optional
        Refinement factors of the TCA grid (lengthwise, profile).
    fine : RefinedGrid, optional
        ``refined_grid(tca.pinion, refine)``, the same at every roll angle (made here if None).

    Returns
    -------
    ContactCells
        Pair labels are indices into ``tca.pairs``.
    """
    grid = tca.pinion
    sep = tca.separation[index]                       # (pairs, n_l, n_h)
    valid = np.isfinite(sep)
    fill = np.empty_like(sep)
    for j in range(len(sep)):  # nearest valid value off the gear flank (spline support only)
        if valid[j].any():
            near = distance_transform_edt(~valid[j], return_distances=False, return_indices=True)
            fill[j] = sep[j][tuple(near)]
    points, normals, height, s_l, s_h, half = fine or refined_grid(grid, refine)
    blocks = []
    for j, k in enumerate(tca.pairs):
        if not valid[j].any():
            continue
        # Interior: refined cells at least one coarse cell inside the gear flank and the grid;
        # edge: the rest of the cells on the gear flank, up to the edges.
        interior = _bilinear_mask(binary_erosion(valid[j]), refine)
        on_flank = _bilinear_mask(valid[j], refine)
        s = np.where(interior, _refine(fill[j], refine),
                     _refine(_extend(sep[j], valid[j]), refine))
        # No interpenetration at the TCA contact position: clip spline undershoot at zero.
        s = np.maximum(s, 0.0)
        keep = on_flank & (s <= reach)
        if not keep.any():
            continue
        phi = np.full(keep.sum(), tca.roll_angle[index] + 2.0 * np.pi * k / pinion_teeth)
        positions, turned = rotate_coordinate(np.stack([points[keep], normals[keep]]), 1, phi)
        blocks.append(dict(
            positions=positions, normals=turned,
            separation=s[keep], pair=np.full(keep.sum(), j), tooth=np.full(keep.sum(), k),
            pinion_radius=pinion_reference_radius + height[keep],
            gear_radius=gear_reference_radius - height[keep], face=s_l[keep], across=s_h[keep],
            edge=~interior[keep],
        ))
    if not blocks:
        raise RuntimeError(f"roll angle index {index}: no pinion cell within reach = {reach} m")
    cat = {key: np.concatenate([b[key] for b in blocks]) for key in blocks[0]}
    # The TCA's gear arm is signed: positive where the pinion drives (drive flank), negative
    # where the gear drives (coast flank); the pinion arms of conjugate action share its sign.
    sense = float(np.sign(tca.gear_arm[index]))
    arms = sense * np.einsum("ij,ij->i", cat["normals"], cross(E_Y, cat["positions"]))
    cat["separation"] = cat["separation"] - arms * np.min(cat["separation"] / arms)
    # closing approach of the gear's TCA position, in both senses (gear arm and TE signed)
    eps0 = -float(tca.gear_arm[index] * tca.transmission_error[index])
    return ContactCells(**cat, half_size=half, unloaded_te=eps0, reach=reach, sense=sense)


def roll_angle_cells(tca: TcaResult, pinion_teeth: int, pinion_reference_radius: float,
                     gear_reference_radius: float, reach: float = 50e-6,
                     refine: tuple[int, int] = (2, 3)) -> Callable[[float], ContactCells]:
    """The contact cells at each roll angle of ``tca`` [rad], as :func:`loaded_tca` asks for
    them: :func:`hypoid_cells` of that angle (arguments as there), built once per angle, since
    they do not depend on the torque."""
    index = {float(p): i for i, p in enumerate(tca.roll_angle)}
    built: dict[float, ContactCells] = {}
    fine: list[RefinedGrid] = []  # the refined grid, made with the first cells

    def cells(phi: float) -> ContactCells:
        if float(phi) not in built:
            if not fine:
                fine.append(refined_grid(tca.pinion, refine))
            built[float(phi)] = hypoid_cells(tca, index[float(phi)], pinion_teeth,
                                             pinion_reference_radius, gear_reference_radius,
                                             reach, refine, fine[0])
        return built[float(phi)]

    return cells


def _extend(values: np.ndarray, valid: np.ndarray, quadratic_layers: int = 2) -> np.ndarray:
    """A grid field extended off its valid nodes by one-sided extrapolation, layer by layer.

    Each invalid node next to the known ones (4-neighbours) gets the mean over the grid
    directions with a known neighbour of the extrapolation from the known line of nodes behind
    it: quadratic, 3 s_1 - 3 s_2 + s_3, where three are known and within the first
    ``quadratic_layers`` layers (a quadratic field is continued exactly), else linear,
    2 s_1 - s_2, else constant; the further layers at most linear, so that the round-off of the
    known values is not amplified (quadratic extrapolation multiplies it by up to 7 per layer).
    Only the spline support off the gear flank uses these values. The layers run in a compiled
    loop (numba, loaded on first use); the sums run over the directions in a fixed order
    (axis 0 forwards, backwards, axis 1 forwards, backwards), without fused arithmetic.

    Parameters
    ----------
    values : numpy.ndarray
        (n_l, n_h) field, any values where not ``valid``.
    valid : numpy.ndarray
        (n_l, n_h) bool, at least one True.

    Returns
    -------
    numpy.ndarray
        (n_l, n_h) field equal to ``values`` on the valid nodes.
    """
    out = np.where(valid, values, 0.0).astype(float)
    from .extension_layers import extend_layers  # numba: loaded by the jobs that extend only

    if not extend_layers(out, np.array(valid, dtype=bool), int(quadratic_layers)):
        raise ValueError("no valid node to extend the field from")
    return out


def _bilinear_mask(valid: np.ndarray, refine: tuple[int, int]) -> np.ndarray:
    """Refined points whose surrounding coarse cell has four valid corners."""
    n_l, n_h = valid.shape
    il = np.minimum(np.arange((n_l - 1) * refine[0] + 1) // refine[0], n_l - 2)
    ih = np.minimum(np.arange((n_h - 1) * refine[1] + 1) // refine[1], n_h - 2)
    cell = valid[:-1, :-1] & valid[1:, :-1] & valid[:-1, 1:] & valid[1:, 1:]
    return cell[np.ix_(il, ih)]


def cell_compliance(cells: ContactCells, pinion, gear, contact_modulus: float) -> np.ndarray:
    """Compliance matrix of the contact cells (pinion + gear far field + half-space near field).

    Parameters
    ----------
    cells : ContactCells
    pinion, gear : ToothCompliance or SolidCompliance
        Far-field models: virtual spur teeth (one per pair, no coupling between pairs) or solid
        sectors (every tooth on every other, through the rim and blank; needs ``cells.tooth``).
    contact_modulus : float
        E* of the two flanks [Pa].

    Returns
    -------
    numpy.ndarray
        (N, N) symmetric compliance [m/N] (every column of :class:`ComplianceColumns`).
    """
    return ComplianceColumns(cells, pinion, gear, contact_modulus)(np.arange(cells.separation.size))


class ComplianceColumns:
    """Columns of the compliance of one roll angle's contact cells, each evaluated on first use
    and kept: the contact solve reads only the columns of the cells it loads (about a tenth of
    the potential cells at rated torque), so the rest is never assembled.

    Column j is C[:, j] of

        C = sum_b W_b F_b W_b^T + blockdiag_pairs(B + sum_v W_v F_v W_v^T),

    with F the far field of a body made symmetric, (F + F^T) / 2 (solid sectors b over all
    cells, virtual spur teeth v within a pair), and B the half-space term of the cells of one
    pair, (B_ij + B_ji) / 2: the matrix is symmetric by construction (to round-off: the far
    field's products are grouped by column).

    Parameters
    ----------
    cells : ContactCells
    pinion, gear : ToothCompliance or SolidCompliance
    contact_modulus : float
        As in :func:`cell_compliance`.
    """

    def __init__(self, cells: ContactCells, pinion, gear, contact_modulus: float):
        self.cells, self.contact_modulus = cells, contact_modulus
        n = cells.separation.size
        self.solid, self.spur = [], []
        for model, radius in ((pinion, cells.pinion_radius), (gear, cells.gear_radius)):
            far = 0.5 * (model.far_field + model.far_field.T)
            if isinstance(model, SolidCompliance):
                if cells.tooth is None:
                    raise ValueError("contact cells without tooth offsets (cells.tooth is None): a "
                                     "solid-sector compliance needs the tooth of every cell")
                self.solid.append((model.weights(cells.tooth, cells.positions), far))
            else:
                self.spur.append((model.weights(radius, cells.face), far))
        self.plane = np.column_stack([cells.across, cells.face])
        self.members = {int(p): np.flatnonzero(cells.pair == p) for p in np.unique(cells.pair)}
        # the columns evaluated so far, stored contiguously in the order of evaluation (only
        # those: a fresh process pays for every page of memory it first touches)
        self.kept = np.empty((n, 0), order="F")
        self.slot = np.full(n, -1)  # column j's place in kept (-1: not evaluated)
        self.count = 0

    def __call__(self, columns: np.ndarray) -> np.ndarray:
        """(N, len(columns)) compliance C[:, columns] [m/N]."""
        columns = np.asarray(columns, dtype=int)
        new = np.unique(columns[self.slot[columns] < 0])
        if new.size:
            k, end = self.count, self.count + new.size
            if end > self.kept.shape[1]:  # room for twice as many (amortized growth)
                grown = np.empty((self.kept.shape[0], max(2 * self.kept.shape[1], end)), order="F")
                grown[:, :k] = self.kept[:, :k]
                self.kept = grown
            self.kept[:, k:end] = self._evaluate(new)
            self.slot[new] = np.arange(k, end)
            self.count = end
        return self.kept[:, self.slot[columns]]

    def _evaluate(self, new: np.ndarray) -> np.ndarray:
        out = np.zeros((self.cells.separation.size, new.size))
        for w, far in self.solid:
            out += w @ (far @ w[new].T)
        pair = self.cells.pair[new]
        for p, rows in self.members.items():
            mine = np.flatnonzero(pair == p)
            if not mine.size:
                continue
            cols = new[mine]
            a, b = self.plane[rows], self.plane[cols]
            half = self.cells.half_size
            block = 0.5 * (halfspace_compliance(a, b, half, self.contact_modulus)
                           + halfspace_compliance(b, a, half, self.contact_modulus).T)
            for w, far in self.spur:
                block = block + w[rows] @ (far @ w[cols].T)
            out[np.ix_(rows, mine)] += block
        return out


class RollAngleCompliance:
    """:class:`ComplianceColumns` of the cells of each roll angle, made on first use and kept
    with the columns evaluated so far: they do not depend on the torque, so a torque sweep
    assembles each column once per roll angle.

    Parameters
    ----------
    cells_at : callable
        Roll angle [rad] -> :class:`ContactCells` (the same cells on every call).
    pinion, gear, contact_modulus
        As in :func:`cell_compliance`.
    """

    def __init__(self, cells_at: Callable[[float], ContactCells], pinion, gear,
                 contact_modulus: float):
        self.cells_at, self.pinion, self.gear = cells_at, pinion, gear
        self.contact_modulus = contact_modulus
        self.kept: dict[float, ComplianceColumns] = {}

    def __call__(self, roll_angle: float) -> ComplianceColumns:
        """The compliance columns of the cells at ``roll_angle`` [rad] [m/N]."""
        key = float(roll_angle)
        if key not in self.kept:
            self.kept[key] = ComplianceColumns(self.cells_at(key), self.pinion, self.gear,
                                               self.contact_modulus)
        return self.kept[key]


#: Shares of :func:`compliance_split`, in the order the figures stack them.
SPLIT_SHARES = ("contact", "pinion_teeth", "pinion_rim", "pinion_web", "gear_teeth", "gear_rim",
                "gear_web")


def compliance_split(cells, forces: np.ndarray, pinion, gear, contact_modulus: float,
                     compliance: ComplianceColumns | None = None) -> dict[str, float]:
    """Shares of the elastic work f^T C f of a contact solution by where it is stored.

    f^T C f is the mesh's compliance along the line of action times the square of its load
    (F delta = F^2 / k), so the shares are those of the mesh compliance. The teeth, rim and web
    shares of a solid sector are the strain energies of its FE solution under the patch forces
    W^T f (teeth: bending, shear and the tooth's own foundation above the root cone; rim: below
    the root to the sector's ``rim_depth``; web/blank: below the rim to the clamped mounting,
    NaN for a sector without a web, whose rim's bottom is the clamp); a virtual spur tooth is one
    FE body, so its whole share (its rim segment included) is the teeth share and its rim and
    web shares are NaN. The contact share is the rest: the half-space near field of the cells
    less the patch-scale local part the FE already holds (B_patch, removed from the far field).
    The clamped mounting stores nothing: it belongs to K_SB, not to the mesh.

    Parameters
    ----------
    cells : ContactCells
    forces : numpy.ndarray
        (N,) cell forces [N].
    pinion, gear : SolidCompliance or ToothCompliance
    contact_modulus : float
        E* [Pa].
    compliance : ComplianceColumns, optional
        The cells' compliance columns as the solve kept them (only the loaded cells' are read).

    Returns
    -------
    dict of str to float
        The :data:`SPLIT_SHARES` [-] (the finite ones summing to 1) and the total work
        ``work_N_m`` = f^T C f [N m].
    """
    loaded = np.flatnonzero(forces > 0.0)
    f = forces[loaded]
    columns = (ComplianceColumns(cells, pinion, gear, contact_modulus) if compliance is None
               else compliance)
    total = float(f @ columns(loaded)[loaded] @ f)
    out = {}
    for name, body, radius in (("pinion", pinion, cells.pinion_radius),
                               ("gear", gear, cells.gear_radius)):
        if isinstance(body, SolidCompliance):
            p = body.weights(cells.tooth[loaded], cells.positions[loaded]).T @ f
            out[f"{name}_teeth"] = float(p @ body.region_energy[1] @ p) / total
            out[f"{name}_rim"] = float(p @ body.region_energy[0] @ p) / total
            out[f"{name}_web"] = (float(p @ body.region_energy[2] @ p) / total
                                  if np.any(body.region_energy[2]) else float("nan"))
            continue
        w = body.weights(radius[loaded], cells.face[loaded])
        fe = 0.5 * (body.fe + body.fe.T)
        work = 0.0
        for pair in np.unique(cells.pair[loaded]):
            mine = cells.pair[loaded] == pair
            p = w[mine].T @ f[mine]
            work += float(p @ fe @ p)
        out[f"{name}_teeth"] = work / total
        out[f"{name}_rim"] = out[f"{name}_web"] = float("nan")
    # the rest: f^T B f - sum P^T B_patch P (total = f^T B f + sum P^T (C_FE - B_patch) P)
    out["contact"] = 1.0 - sum(v for v in out.values() if np.isfinite(v))
    out = {k: out[k] for k in SPLIT_SHARES}
    out["work_N_m"] = total
    return out


def cycle_split(results: list[RollAngleResult], pinion, gear, contact_modulus: float,
                compliance_at: RollAngleCompliance | None = None) -> dict[str, float]:
    """:func:`compliance_split` over a mesh cycle: each share of the summed work of every roll
    angle (the cycle's mean compliance split) [-], and the mean work ``work_N_m`` [N m]."""
    splits = [compliance_split(r.cells, r.solution.forces, pinion, gear, contact_modulus,
                               None if compliance_at is None else compliance_at(r.roll_angle))
              for r in results]
    work = np.array([s["work_N_m"] for s in splits])
    out = {k: float(np.array([s[k] for s in splits]) @ work / work.sum()) for k in SPLIT_SHARES}
    out["work_N_m"] = float(work.mean())
    return out


def solve_roll_angle(
    roll_angle: float,
    cells: ContactCells,
    pinion,
    gear,
    contact_modulus: float,
    torque: float,
    gap_tol: float = 1.0e-12,
    compliance: np.ndarray | None = None,
    start: np.ndarray | None = None,
) -> RollAngleResult:
    """Loaded contact and condensation at one roll angle.

    Parameters
    ----------
    roll_angle : float
        Pinion roll angle [rad].
    cells : ContactCells
    pinion, gear : ToothCompliance
    contact_modulus : float
        E* [Pa].
    torque : float
        Pinion torque [N m].
    gap_tol : float, optional
        Contact tolerance [m] (see :func:`solve_contact`).
    compliance : numpy.ndarray or ComplianceColumns, optional
        :func:`cell_compliance` of the cells [m/N], or their :class:`ComplianceColumns`, when
        already at hand (it does not depend on the torque); when None, the columns the solve
        reads are evaluated.
    start : numpy.ndarray, optional
        (M, 3) centres of the cells a nearby problem loaded [m] (:func:`loaded_points`), the
        contact solve's starting active set (the cells here within a quarter cell of them;
        the solution does not depend on it).

    Returns
    -------
    RollAngleResult
    """
    arms = cells.arms
    if compliance is None:
        compliance = ComplianceColumns(cells, pinion, gear, contact_modulus)
    sol = solve_contact(cells.separation, arms, compliance, torque, gap_tol=gap_tol,
                        start=None if start is None else cells_near(cells, start))
    if np.max(arms) * sol.rotation >= cells.reach:
        raise RuntimeError(
            f"loaded approach {np.max(arms) * sol.rotation:.3e} m reaches the separation cut-off "
            f"reach = {cells.reach:.3e} m: cells left out could touch, expected a larger reach"
        )
    single, pairs = condense(cells.positions, cells.normals, sol.forces, cells.separation, arms,
                             cells.pair, sol.rotation, cells.unloaded_te)
    return RollAngleResult(float(roll_angle), cells, sol, single, pairs)


def loaded_tca(
    cells_at: Callable[[float], ContactCells],
    roll_angles: np.ndarray,
    pinion,
    gear,
    contact_modulus: float,
    torque: float,
    progress: bool = True,
    compliance_at: Callable[[float], np.ndarray] | None = None,
    start: list[np.ndarray] | None = None,
) -> list[RollAngleResult]:
    """Loaded TCA over a set of roll angles at one torque.

    Parameters
    ----------
    cells_at : callable
        Roll angle [rad] -> :class:`ContactCells`.
    roll_angles : numpy.ndarray
        Pinion roll angles [rad].
    pinion, gear : ToothCompliance
    contact_modulus : float
        E* [Pa].
    torque : float
        Pinion torque [N m].
    progress : bool, optional
        Show a tqdm progress bar.
    compliance_at : callable, optional
        Roll angle [rad] -> :func:`cell_compliance` of ``cells_at`` there [m/N] or its
        :class:`ComplianceColumns`, e.g. kept from an earlier torque; evaluated per roll angle
        when None.
    start : list of numpy.ndarray, optional
        Per roll angle, the loaded cell centres of a nearby problem [m] (:func:`loaded_points`
        of its results), where each contact solve starts (see :func:`solve_roll_angle`).

    Returns
    -------
    list of RollAngleResult
    """
    t0 = time.perf_counter()
    # One BLAS thread: the dense blocks here (a few hundred to a thousand cells) gain little from
    # threads, and on a loaded machine oversubscribed BLAS threads made them up to 70x slower.
    rolls = np.asarray(roll_angles, float)
    if start is not None and len(start) != len(rolls):
        raise ValueError(f"{len(start)} start cell sets for {len(rolls)} roll angles: expected one per roll angle")
    with threadpool_limits(limits=1, user_api="blas"):
        out = [
            solve_roll_angle(phi, cells_at(phi), pinion, gear, contact_modulus, torque,
                             compliance=None if compliance_at is None else compliance_at(phi),
                             start=None if start is None else start[i])
            for i, phi in enumerate(tqdm(rolls, desc=f"LTCA {torque:g} N m", disable=not progress,
                                         leave=False))
        ]
    LOG.info("LTCA at %g N m: %d roll angles in %.2f s", torque, len(out), time.perf_counter() - t0)
    return out


def loaded_points(results: list[RollAngleResult]) -> list[np.ndarray]:
    """Centres of the loaded cells of each roll angle's result, (M_i, 3) [m]: the ``start`` of
    the loaded TCA of a nearby geometry (:func:`loaded_tca`)."""
    return [r.cells.positions[r.solution.loaded] for r in results]


def cells_near(cells: ContactCells, points: np.ndarray) -> np.ndarray:
    """Indices of the cells whose centre lies within a quarter cell (half the smaller half
    size) of one of ``points`` (M, 3) [m]: the same cells of the same flank grid in a nearby
    geometry."""
    if len(points) == 0:
        return np.zeros(0, int)
    d, _ = cKDTree(points).query(cells.positions, distance_upper_bound=0.5 * float(np.min(cells.half_size)))
    return np.flatnonzero(np.isfinite(d))


def torque_sweep(
    cells_at: Callable[[float], ContactCells],
    roll_angles: np.ndarray,
    pinion,
    gear,
    contact_modulus: float,
    torques: np.ndarray,
    progress: bool = True,
) -> dict[float, list[RollAngleResult]]:
    """Loaded TCA over a set of roll angles for each of several torques.

    Parameters
    ----------
    cells_at, roll_angles, pinion, gear, contact_modulus, progress
        As in :func:`loaded_tca`; ``cells_at`` must give the same cells on every call (the
        compliance of each roll angle is assembled once for all torques).
    torques : numpy.ndarray
        Pinion torques [N m].

    Returns
    -------
    dict of float to list of RollAngleResult
    """
    kept = RollAngleCompliance(cells_at, pinion, gear, contact_modulus)
    return {
        float(t): loaded_tca(cells_at, roll_angles, pinion, gear, contact_modulus, t, progress,
                             kept)
        for t in torques
    }
