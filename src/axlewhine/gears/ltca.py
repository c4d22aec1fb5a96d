"""Loaded tooth contact analysis: compliance of the contact cells, roll-angle loop, torque sweep.

Per roll angle the potential contact cells of all tooth pairs in reach (from the unloaded TCA, or
from :mod:`axlewhine.gears.spur_limit`) get the compliance

    C = W_p C_far,p W_p^T + W_g C_far,g W_g^T + B(E*),

block-diagonal over tooth pairs (each pair loads its own pinion and gear tooth; the single-tooth
FE models carry no tooth-to-tooth coupling through the rim), with B the half-space compliance of
the cells in the tangent plane of their contact. The contact solve
(:func:`axlewhine.gears.contact_solver.solve_contact`) then gives the cell forces and the loaded
TE, and :func:`axlewhine.gears.condensation.condense` the single- and multi-point mesh.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from axlewhine.gears.condensation import MeshState, condense
from axlewhine.gears.contact_solver import ContactSolution, solve_contact
from axlewhine.gears.hertz import halfspace_compliance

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

    @property
    def arms(self) -> np.ndarray:
        """Rigid normal approach per radian of pinion rotation, n_i . (Y x r_i) [m/rad]."""
        return np.einsum("ij,ij->i", self.normals, np.cross([0.0, 1.0, 0.0], self.positions))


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


def cell_compliance(cells: ContactCells, pinion, gear, contact_modulus: float) -> np.ndarray:
    """Compliance matrix of the contact cells (pinion + gear far field + half-space near field).

    Parameters
    ----------
    cells : ContactCells
    pinion, gear : axlewhine.gears.tooth_compliance.ToothCompliance
        Far-field tooth compliance models.
    contact_modulus : float
        E* of the two flanks [Pa].

    Returns
    -------
    numpy.ndarray
        (N, N) symmetric compliance [m/N].
    """
    n = cells.separation.size
    c = np.zeros((n, n))
    for p in np.unique(cells.pair):
        idx = np.flatnonzero(cells.pair == p)
        block = halfspace_compliance(
            np.column_stack([cells.across[idx], cells.face[idx]]),
            np.column_stack([cells.across[idx], cells.face[idx]]),
            cells.half_size, contact_modulus,
        )
        for model, radius in ((pinion, cells.pinion_radius), (gear, cells.gear_radius)):
            w = model.weights(radius[idx], cells.face[idx])
            block = block + w @ model.far_field @ w.T
        c[np.ix_(idx, idx)] = 0.5 * (block + block.T)
    return c


def solve_roll_angle(
    roll_angle: float,
    cells: ContactCells,
    pinion,
    gear,
    contact_modulus: float,
    torque: float,
    gap_tol: float = 1.0e-12,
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

    Returns
    -------
    RollAngleResult
    """
    arms = cells.arms
    sol = solve_contact(cells.separation, arms, cell_compliance(cells, pinion, gear, contact_modulus),
                        torque, gap_tol=gap_tol)
    single, pairs = condense(cells.positions, cells.normals, sol.forces, cells.separation, arms,
                             cells.pair, sol.rotation)
    return RollAngleResult(float(roll_angle), cells, sol, single, pairs)


def loaded_tca(
    cells_at: Callable[[float], ContactCells],
    roll_angles: np.ndarray,
    pinion,
    gear,
    contact_modulus: float,
    torque: float,
    progress: bool = True,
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

    Returns
    -------
    list of RollAngleResult
    """
    start = time.perf_counter()
    out = [
        solve_roll_angle(phi, cells_at(phi), pinion, gear, contact_modulus, torque)
        for phi in tqdm(np.asarray(roll_angles, float), desc=f"LTCA {torque:g} N m",
                        disable=not progress, leave=False)
    ]
    LOG.info("LTCA at %g N m: %d roll angles in %.2f s", torque, len(out), time.perf_counter() - start)
    return out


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
        As in :func:`loaded_tca`.
    torques : numpy.ndarray
        Pinion torques [N m].

    Returns
    -------
    dict of float to list of RollAngleResult
    """
    return {
        float(t): loaded_tca(cells_at, roll_angles, pinion, gear, contact_modulus, t, progress)
        for t in torques
    }
