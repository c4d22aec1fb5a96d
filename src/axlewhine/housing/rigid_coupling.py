"""RBE2-like rigid couplings as a constraint transformation (not a penalty).

Each coupling ties the nodes of a bearing seat (slaves) to a new master node at the bearing-sleeve
centre c with 6 DOF (u, theta) in the fixed frame. The slaves follow the master rigidly,

    u_s = u_m + theta_m x (x_s - c) = [I, -[x_s - c]x] [u_m; theta_m],

and the fixed DOFs are dropped, so u_full = T q with q = [independent DOFs, master DOFs]; the
reduced matrices are T^T K T and T^T M T, and nodal loads reduce as T^T f.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


@dataclass(frozen=True, eq=False)
class RigidCouplings:
    """Constraint transformation u_full = T q of a model with rigid couplings and fixed DOFs.

    Attributes
    ----------
    T : scipy.sparse.csr_matrix, shape (n_full, n_reduced)
        Transformation; its last 6 n_couplings columns are the master DOFs.
    independent_dofs : ndarray of int
        Full-model DOF of each of the first columns of T (identity part).
    master_dofs : ndarray of int, shape (n_couplings, 6)
        Reduced-coordinate index of (u_x, u_y, u_z, theta_x, theta_y, theta_z) of each master.
    centres : ndarray, shape (n_couplings, 3)
        Master node positions [m].
    """

    T: sp.csr_matrix
    independent_dofs: np.ndarray
    master_dofs: np.ndarray
    centres: np.ndarray

    @property
    def n_reduced(self) -> int:
        """Number of reduced coordinates."""
        return self.T.shape[1]

    def reduce(self, A: sp.spmatrix) -> sp.csr_matrix:
        """Project a full symmetric matrix (K [N/m], M [kg]): T^T A T."""
        return (self.T.T @ A @ self.T).tocsr()


def rigid_couplings(
    points: np.ndarray,
    point_dofs: np.ndarray,
    slave_points: list[np.ndarray],
    centres: np.ndarray,
    fixed_dofs: np.ndarray | None = None,
) -> RigidCouplings:
    """Build the transformation for rigid couplings of point sets to master nodes.

    Parameters
    ----------
    points : ndarray, shape (n_points, 3)
        Mesh point coordinates [m].
    point_dofs : ndarray of int, shape (n_points, 3)
        Full-model DOFs of the (x, y, z) displacement of each point.
    slave_points : list of ndarray of int
        Point indices tied to each master (e.g. the nodes of a bearing seat); disjoint.
    centres : ndarray, shape (n_couplings, 3)
        Master node positions [m], e.g. bearing-sleeve centres.
    fixed_dofs : ndarray of int, optional
        Full-model DOFs held at zero (e.g. the fixed interface); must not hold slave DOFs.

    Returns
    -------
    RigidCouplings
    """
    centres = np.atleast_2d(np.asarray(centres, dtype=float))
    if centres.shape != (len(slave_points), 3):
        raise ValueError(f"centres: expected shape ({len(slave_points)}, 3), got {centres.shape}")
    n_full = int(point_dofs.max()) + 1
    slaves = [np.asarray(s, dtype=np.int64) for s in slave_points]
    for k, s in enumerate(slaves):
        if s.size == 0:
            raise ValueError(f"slave_points[{k}]: expected at least one point, got none")
    all_slaves = np.concatenate(slaves)
    if np.unique(all_slaves).size != all_slaves.size:
        raise ValueError("slave_points: expected disjoint point sets, got shared points")
    slave_dofs = point_dofs[all_slaves].ravel()
    fixed = np.zeros(0, np.int64) if fixed_dofs is None else np.asarray(fixed_dofs, np.int64)
    if np.intersect1d(fixed, slave_dofs).size:
        raise ValueError("fixed_dofs: expected no DOF of a coupled (slave) point, got some")
    dependent = np.zeros(n_full, dtype=bool)
    dependent[slave_dofs] = True
    dependent[fixed] = True
    independent = np.flatnonzero(~dependent)
    n_ind = independent.size
    rows = [independent]
    cols = [np.arange(n_ind)]
    vals = [np.ones(n_ind)]
    master = n_ind + 6 * np.arange(len(slaves))[:, None] + np.arange(6)
    for k, s in enumerate(slaves):
        r = points[s] - centres[k]
        # u_s = u_m - [r]x theta: row block per slave point
        block = np.zeros((len(s), 3, 6))
        block[:, :, :3] = np.eye(3)
        block[:, 0, 4], block[:, 0, 5] = r[:, 2], -r[:, 1]
        block[:, 1, 3], block[:, 1, 5] = -r[:, 2], r[:, 0]
        block[:, 2, 3], block[:, 2, 4] = r[:, 1], -r[:, 0]
        dof = point_dofs[s]
        rows.append(np.repeat(dof.ravel(), 6))
        cols.append(np.tile(master[k], 3 * len(s)))
        vals.append(block.ravel())
    T = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n_full, n_ind + 6 * len(slaves)))
    T.eliminate_zeros()
    return RigidCouplings(T=T, independent_dofs=independent, master_dofs=master, centres=centres)
