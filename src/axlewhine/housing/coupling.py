"""Coupling of the 14-DOF gear model with the flexible housing (eq 7.14).

Each bearing j is a spring K_j between the inner ring, moving with a gear body,
a_j = A_j x1, and the outer ring, moving with the housing interface node, b_j = B_j q_h:

    V_j = 1/2 (A_j x1 - B_j q_h)^T K_j (A_j x1 - B_j q_h).

With the bearings grounded (rigid housing) the gear model's support stiffness is
sum_j A_j^T K_j A_j; with a flexible housing (Craig-Bampton coordinates q_h) the coupled
matrices in [x1; q_h] are

    K = [[K1 + sum A^T K A, -sum A^T K B], [-sum B^T K A, K_h + sum B^T K B]],
    M = blockdiag(M1, M_h),  C = blockdiag(C1, C_h),  G = blockdiag(G1, 0).

All arrays are plain numpy; A_j, B_j map to the bearing's own DOF set (e.g. 5 or 6 DOF in the
body frame) through :func:`rigid_point_map` and :func:`frame_rotation_map`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla


@dataclass(frozen=True)
class BearingLink:
    """One bearing between a gear body and a housing interface node.

    Attributes
    ----------
    stiffness : ndarray, shape (d, d)
        Symmetric bearing stiffness in its DOF set (N/m, N/rad, N m/rad).
    body_map : ndarray, shape (d, n_gear)
        Inner-ring motion from the gear-model coordinates x1.
    housing_map : ndarray, shape (d, n_housing)
        Outer-ring motion from the housing coordinates q_h.
    damping : ndarray, shape (d, d), optional
        Viscous damping acting like ``stiffness`` (N s/m, ...); none if omitted.
    """

    stiffness: np.ndarray
    body_map: np.ndarray
    housing_map: np.ndarray
    damping: np.ndarray | None = None


def two_port_link(stiffness: np.ndarray, body_map: np.ndarray, housing_map: np.ndarray,
                  damping: np.ndarray | None = None) -> BearingLink:
    """A multi-port spring on v = [body_map x1; housing_map q_h] (energy 1/2 v^T K v) as a link.

    Unlike a bearing spring on the difference of its two ends, a condensed shaft-bearing model
    couples the body's DOFs and several outer rings through one full matrix.

    Parameters
    ----------
    stiffness : ndarray, shape (d_b + d_h, d_b + d_h)
        Port stiffness, body ports first (N/m, N, N m/rad).
    body_map : ndarray, shape (d_b, n_gear)
        Body ports from x1.
    housing_map : ndarray, shape (d_h, n_housing)
        Housing ports (outer rings) from q_h.
    damping : ndarray, shape like ``stiffness``, optional
        Port damping (N s/m, ...).

    Returns
    -------
    BearingLink
    """
    d_b, d_h = body_map.shape[0], housing_map.shape[0]
    A = np.vstack([body_map, np.zeros((d_h, body_map.shape[1]))])
    B = np.vstack([np.zeros((d_b, housing_map.shape[1])), -housing_map])
    return BearingLink(stiffness, A, B, damping)


@dataclass(frozen=True)
class CoupledSystem:
    """Matrices of the coupled gear-housing model in coordinates [x1 (n_gear); q_h].

    Attributes
    ----------
    M, K, C, G : ndarray
        Mass, stiffness, damping and gyroscopic matrices (SI units of the blocks).
    n_gear : int
        Number of gear-model coordinates (14).
    """

    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    n_gear: int


def rigid_point_map(offset: np.ndarray) -> np.ndarray:
    """6x6 map from (u, theta) at a reference point to (u, theta) at reference + offset.

    Small rotations: u_p = u + theta x r = u - [r]x theta.

    Parameters
    ----------
    offset : ndarray, shape (3,)
        Vector r from the reference point to the point (m).

    Returns
    -------
    ndarray, shape (6, 6)
    """
    rx, ry, rz = np.asarray(offset, dtype=float)
    skew = np.array([[0.0, -rz, ry], [rz, 0.0, -rx], [-ry, rx, 0.0]])
    out = np.eye(6)
    out[:3, 3:] = -skew
    return out


def frame_rotation_map(rotation: np.ndarray) -> np.ndarray:
    """6x6 map of (u, theta) from the fixed frame into a body frame.

    Parameters
    ----------
    rotation : ndarray, shape (3, 3)
        Columns are the body axes expressed in the fixed frame (e.g. the gear frame
        X_g = -Y_f, Y_g = X_f, Z_g = Z_f).

    Returns
    -------
    ndarray, shape (6, 6)
        blockdiag(R^T, R^T).
    """
    R = np.asarray(rotation, dtype=float)
    if R.shape != (3, 3) or not np.allclose(R.T @ R, np.eye(3), atol=1e-10):
        raise ValueError(f"rotation: expected an orthonormal 3x3 matrix, got {R}")
    return sla.block_diag(R.T, R.T)


def grounded_support_stiffness(links: list[BearingLink], n_gear: int) -> np.ndarray:
    """Support stiffness of the bearings to a rigid housing, sum_j A_j^T K_j A_j (n_gear^2)."""
    K = np.zeros((n_gear, n_gear))
    for link in links:
        K += link.body_map.T @ link.stiffness @ link.body_map
    return K


def couple_gear_housing(
    M1: np.ndarray,
    K1: np.ndarray,
    links: list[BearingLink],
    M_h: np.ndarray,
    K_h: np.ndarray,
    *,
    C1: np.ndarray | None = None,
    G1: np.ndarray | None = None,
    C_h: np.ndarray | None = None,
) -> CoupledSystem:
    """Assemble the gear model, its bearings and the housing into one model (eq 7.14).

    Parameters
    ----------
    M1, K1 : ndarray, shape (n_gear, n_gear)
        Gear-model mass and stiffness WITHOUT the bearing support to ground (mesh, shaft
        torsion, ...), SI units.
    links : list of BearingLink
        The bearings; their body maps act on x1 and housing maps on q_h.
    M_h, K_h : ndarray, shape (n_h, n_h)
        Housing matrices, e.g. a Craig-Bampton model's M and K.
    C1 : ndarray, optional
        Gear-model damping (N s/m), zero if omitted.
    G1 : ndarray, optional
        Gear-model gyroscopic matrix (per unit spin speed), zero if omitted.
    C_h : ndarray, optional
        Housing damping, e.g. :func:`modal_damping_matrix` of (M_h, K_h).

    Returns
    -------
    CoupledSystem
    """
    n1, nh = M1.shape[0], M_h.shape[0]
    for name, A, n in (("K1", K1, n1), ("M_h", M_h, nh), ("K_h", K_h, nh)):
        if A.shape != (n, n):
            raise ValueError(f"{name}: expected shape ({n}, {n}), got {A.shape}")
    for j, link in enumerate(links):
        d = link.stiffness.shape[0]
        if link.body_map.shape != (d, n1) or link.housing_map.shape != (d, nh):
            raise ValueError(f"links[{j}]: expected maps of shape ({d}, {n1}) and ({d}, {nh}), "
                             f"got {link.body_map.shape} and {link.housing_map.shape}")
        lam = np.linalg.eigvalsh(0.5 * (link.stiffness + link.stiffness.T))
        if lam.min() < -1e-9 * max(lam.max(), 0.0):   # round-off of free (rigid) port motions
            raise ValueError(f"links[{j}].stiffness: expected positive semi-definite, got "
                             f"eigenvalues {lam}")
    K = sla.block_diag(K1, K_h)
    zeros1 = np.zeros((n1, n1))
    C = sla.block_diag(zeros1 if C1 is None else C1, np.zeros((nh, nh)) if C_h is None else C_h)
    for link in links:
        P = np.hstack([link.body_map, -link.housing_map])
        K += P.T @ link.stiffness @ P
        if link.damping is not None:
            C += P.T @ link.damping @ P
    G = sla.block_diag(zeros1 if G1 is None else G1, np.zeros((nh, nh)))
    return CoupledSystem(M=sla.block_diag(M1, M_h), K=0.5 * (K + K.T), C=C, G=G, n_gear=n1)


def modal_damping_matrix(M: np.ndarray, K: np.ndarray, damping_ratio: float) -> np.ndarray:
    """Viscous damping with the same ratio in every mode of (K, M): C = M Psi diag(2 zeta w)
    Psi^T M, Psi mass-normalized.

    Parameters
    ----------
    M, K : ndarray, shape (n, n)
        Mass and stiffness of a constrained (positive definite) model, e.g. a Craig-Bampton model.
    damping_ratio : float
        Modal damping ratio (-), >= 0.

    Returns
    -------
    ndarray, shape (n, n)
    """
    if not damping_ratio >= 0:
        raise ValueError(f"housing.modal_damping_ratio: expected >= 0, got {damping_ratio}")
    lam, psi = sla.eigh(K, M)
    if lam.min() <= 0:
        raise ValueError("K: expected positive definite (a constrained housing model)")
    mpsi = M @ psi
    return (mpsi * (2.0 * damping_ratio * np.sqrt(lam))) @ mpsi.T
