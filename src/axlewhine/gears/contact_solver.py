"""Influence-coefficient contact solve with torque balance (open-models.md section 1).

For potential contact cells i with unloaded separation s_i, arm lambda_i (rigid approach of cell i
per radian of pinion rotation) and compliance C (pinion + gear far field + near field), find the
cell forces f and the rigid pinion rotation dtheta with

    g_i = s_i - lambda_i dtheta + sum_j C_ij f_j >= 0,   f_i >= 0,   g_i f_i = 0,
    sum_i lambda_i f_i = T.

These are the optimality conditions of the convex quadratic programme
min 1/2 f^T C f + s^T f subject to f >= 0 and lambda^T f = T, with dtheta the multiplier of the
torque constraint and g the multipliers of f >= 0. It is solved by a primal active-set method
(Lawson-Hanson type, with the torque equality kept in every sub-problem), which terminates in a
finite number of steps for a symmetric positive definite C. The cells join in batches (all those
interpenetrating by at least half the worst), and the sub-problems reuse one Cholesky factor of
the active block, grown as cells join: a heavy-load roll angle with hundreds of loaded cells
needs a handful of sub-problems instead of one dense bordered solve per loaded cell. The method
reads only the columns of C of the cells it loads, so C may be given as a function of those
columns (evaluated on demand, :class:`axlewhine.gears.ltca.ComplianceColumns`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg


@dataclass(frozen=True)
class ContactSolution:
    """Solution of one contact problem.

    Attributes
    ----------
    forces : numpy.ndarray
        (N,) cell normal forces f_i >= 0 [N].
    gaps : numpy.ndarray
        (N,) loaded gaps g_i >= 0 [m] (zero on loaded cells).
    rotation : float
        Rigid pinion approach dtheta [rad] (the loaded angular TE as a pinion rotation).
    unloaded_rotation : float
        Rigid pinion rotation at first contact, min_i s_i / lambda_i [rad].
    iterations : int
        Active-set enlargements used (each adds a batch of cells).
    torque_residual : float
        |sum_i lambda_i f_i - T| / T [-].
    """

    forces: np.ndarray
    gaps: np.ndarray
    rotation: float
    unloaded_rotation: float
    iterations: int
    torque_residual: float

    @property
    def loaded(self) -> np.ndarray:
        """Boolean mask of the cells carrying force."""
        return self.forces > 0.0


def solve_contact(
    separation: np.ndarray,
    arm: np.ndarray,
    compliance: np.ndarray | Callable[[np.ndarray], np.ndarray],
    torque: float,
    gap_tol: float = 1.0e-12,
    max_iter: int | None = None,
    start: np.ndarray | None = None,
) -> ContactSolution:
    """Solve the loaded contact problem of one roll angle.

    Parameters
    ----------
    separation : numpy.ndarray
        (N,) unloaded separations s_i along the cell normals [m].
    arm : numpy.ndarray
        (N,) arms lambda_i > 0 [m/rad]: rigid normal approach of cell i per radian of pinion rotation.
    compliance : numpy.ndarray or callable
        (N, N) symmetric positive definite compliance C [m/N], or a function of column
        indices (k,) -> the (N, k) columns C[:, k] of such a matrix (its symmetry is then the
        function's to keep; each block read is checked finite).
    torque : float
        Pinion torque T > 0 [N m].
    gap_tol : float, optional
        Accepted gap violation on unloaded cells and complementarity residual on loaded
        cells [m]; 1e-12 m (1 pm), six orders below the micrometre deflections of tooth contact.
    max_iter : int, optional
        Maximum number of active-set enlargements (default 10 N + 50).
    start : numpy.ndarray, optional
        Indices of cells expected to carry load (e.g. a nearby problem's loaded cells): the
        active set starts there, from the feasible forces T / sum_A lambda on each (the
        solution is the programme's unique minimum whatever the start; a good start saves the
        sub-problems and the columns of C of the cells that would join and leave again). None:
        from the cell that touches first.

    Returns
    -------
    ContactSolution

    Raises
    ------
    ValueError
        On bad shapes, non-positive arms or torque, or a non-symmetric compliance.
    RuntimeError
        If the active set does not converge within ``max_iter`` changes or the converged
        solution violates the conditions above by more than ``gap_tol``.
    """
    s = np.asarray(separation, dtype=float).ravel()
    lam = np.asarray(arm, dtype=float).ravel()
    n = s.size
    if lam.shape != (n,):
        raise ValueError(f"arm shape {lam.shape}: expected ({n},) to match separation")
    if n == 0:
        raise ValueError("separation is empty: expected at least one potential contact cell")
    if not np.all(np.isfinite(s)):
        raise ValueError("separation holds non-finite values: expected finite numbers")
    if np.any(lam <= 0.0):
        raise ValueError(f"arm min = {lam.min()!r} m/rad: expected positive arms")
    if not np.isfinite(torque) or torque <= 0.0:
        raise ValueError(f"torque = {torque!r} N m: expected a finite positive pinion torque")
    c = _columns(compliance, n)
    max_iter = 10 * n + 50 if max_iter is None else int(max_iter)

    first = int(np.argmin(s / lam))
    theta0 = float(s[first] / lam[first])
    active = np.array([first]) if start is None or len(start) == 0 else np.unique(np.asarray(start, int))
    if active[0] < 0 or active[-1] >= n:
        raise ValueError(f"start cells {active.min()}..{active.max()}: expected indices of the {n} cells")
    f = np.zeros(n)
    f[active] = torque / lam[active].sum()
    factor = _ActiveCholesky(c, active)

    previous = np.array([], dtype=int)  # the active set before the last join
    for iteration in range(max_iter):
        while True:
            z, theta = factor.subproblem(s, lam, torque)
            if np.all(z > 0.0):
                break
            fa = f[active]
            neg = z <= 0.0
            alpha = np.min(fa[neg] / (fa[neg] - z[neg]))
            fa = fa + alpha * (z - fa)
            # only cells driven to zero leave (a joined cell at f = 0 with z > 0 stays free)
            drop = neg & (fa <= 1e-14 * np.max(fa))
            f[active] = np.where(drop, 0.0, fa)
            active = active[~drop]
            factor = _ActiveCholesky(c, active)
        f[:] = 0.0
        f[active] = z
        g = s - lam * theta + c(active) @ z
        g_free = np.where(f > 0.0, np.inf, g)
        worst = int(np.argmin(g_free))
        if g_free[worst] >= -gap_tol:
            break
        # Every cell interpenetrating by more than half the worst one joins at once: far fewer
        # sub-problems than one cell per change. The energy never rises along the way; if the
        # batch left nothing new (the joined cells all dropped out again) only the worst cell
        # joins, the classical step whose sub-problem is known to load it (finite termination).
        stalled = np.array_equal(np.sort(active), np.sort(previous))
        join = np.array([worst]) if stalled else np.flatnonzero(g_free <= 0.5 * g_free[worst])
        previous = active
        active = np.concatenate([active, join])
        factor.extend(c, join)
    else:
        raise RuntimeError(
            f"contact active set did not converge in max_iter = {max_iter} changes "
            f"({len(active)} loaded of {n} cells, worst gap {g_free[worst]:.3e} m)"
        )

    residual = abs(float(lam @ f) - torque) / torque
    loaded_gap = np.abs(g[f > 0.0]).max()
    if loaded_gap > gap_tol or np.min(g) < -gap_tol or residual > 1e-9:
        raise RuntimeError(
            f"contact solution violates its conditions: max |g| on loaded cells "
            f"{loaded_gap:.3e} m, min gap {g.min():.3e} m (gap_tol = {gap_tol:.1e} m), "
            f"torque residual {residual:.3e} (expected <= 1e-9)"
        )
    g = np.where(f > 0.0, 0.0, g)
    return ContactSolution(
        forces=f,
        gaps=g,
        rotation=theta,
        unloaded_rotation=theta0,
        iterations=iteration + 1,
        torque_residual=residual,
    )


def _columns(compliance, n: int) -> Callable[[np.ndarray], np.ndarray]:
    """Column reader of ``compliance`` (matrix or column function, see :func:`solve_contact`),
    each block it returns checked (N, k) and finite; a matrix is checked square and symmetric
    once."""
    if callable(compliance):
        def read(idx: np.ndarray) -> np.ndarray:
            block = compliance(idx)
            if block.shape != (n, len(idx)) or not np.all(np.isfinite(block)):
                raise ValueError(
                    f"compliance columns of shape {block.shape} (finite: "
                    f"{bool(np.all(np.isfinite(block)))}): expected finite ({n}, {len(idx)})"
                )
            return block

        return read
    c = np.asarray(compliance, dtype=float)
    if c.shape != (n, n):
        raise ValueError(f"compliance shape {c.shape}: expected ({n}, {n}) to match separation")
    if not np.all(np.isfinite(c)):
        raise ValueError("compliance holds non-finite values: expected finite numbers")
    mag = np.abs(c)
    if np.any(np.abs(c - c.T) > 1e-12 * mag.max() + 1e-8 * mag.T):  # np.allclose, cheaper
        raise ValueError("compliance is not symmetric: expected C_ij = C_ji (Maxwell-Betti)")
    return lambda idx: c[:, idx]


class _ActiveCholesky:
    """Lower Cholesky factor of C_AA over the active cells, grown by blocks as cells join.

    The sub-problem C_AA z - lambda_A dtheta = -s_A, lambda_A^T z = T is solved by
    elimination: z = -C_AA^-1 s_A + dtheta C_AA^-1 lambda_A with dtheta from the torque, two
    triangular solve pairs instead of a fresh factorisation of the bordered matrix per change.
    """

    def __init__(self, c: Callable[[np.ndarray], np.ndarray], active: np.ndarray):
        self.index = np.asarray(active, dtype=int)
        self.lower = scipy.linalg.cholesky(c(self.index)[self.index], lower=True)

    def extend(self, c: Callable[[np.ndarray], np.ndarray], join: np.ndarray) -> None:
        """Add the cells ``join`` (block update: L21 = C_JA L^-T, L22 = chol(C_JJ - L21 L21^T))."""
        cols = c(join)
        l21 = scipy.linalg.solve_triangular(self.lower, cols[self.index], lower=True).T
        l22 = scipy.linalg.cholesky(cols[join] - l21 @ l21.T, lower=True)
        k, m = self.index.size, join.size
        lower = np.zeros((k + m, k + m))
        lower[:k, :k] = self.lower
        lower[k:, :k] = l21
        lower[k:, k:] = l22
        self.lower = lower
        self.index = np.concatenate([self.index, join])

    def subproblem(self, s: np.ndarray, lam: np.ndarray, torque: float) -> tuple[np.ndarray, float]:
        """Forces z of the active cells [N] and the rotation dtheta [rad] with all of them in
        contact and the torque balanced."""
        ab = scipy.linalg.cho_solve((self.lower, True),
                                    np.column_stack([s[self.index], lam[self.index]]))
        lam_a = lam[self.index]
        theta = (torque + lam_a @ ab[:, 0]) / (lam_a @ ab[:, 1])
        return theta * ab[:, 1] - ab[:, 0], float(theta)
