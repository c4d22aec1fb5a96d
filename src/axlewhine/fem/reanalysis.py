"""Modal reanalysis of a perturbed structure on a baseline reduction basis (Rayleigh-Ritz).

The perturbed K(p), M(p) are projected onto the baseline basis T (its modes to a cut-off and the
residual shapes of the loaded DOFs): K_r = T^T K T, M_r = T^T M T. The Ritz eigenvalues are
exact to first order in the perturbation, since the basis holds the baseline modes exactly
(the Rayleigh quotient is stationary: d lambda_i = phi_i^T (dK - lambda_i dM) phi_i, Fox and
Kapoor), and every response stays in the span of T, so anything computed once per basis vector
(the skin's acoustic transfer vectors) applies unchanged.

The response to loads F at the loaded DOFs (generalised force P F, P = T_loaded^T) is split as
the baseline's is: Ritz modes up to the cut-off dynamically, the rest by their static residual
flexibility in the Ritz space, R_r = K_r^-1 - C_k Lambda_k^-1 C_k^T. For the unperturbed
matrices this is the baseline's modes-plus-residual response exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla


def project(T: np.ndarray, A) -> np.ndarray:
    """T^T A T, symmetrised (A sparse or dense, symmetric) [A's unit]."""
    R = T.T @ (A @ T)
    return 0.5 * (R + R.T)


def _scaling(K_r: np.ndarray) -> np.ndarray:
    """Column scales D making diag(D K_r D) = 1: a basis of mass-normalised modes [kg^-1/2]
    and residual shapes [m/N] differs in scale by ~1e12, which the dense solves would not bear."""
    return 1.0 / np.sqrt(np.diag(K_r))


def ritz_modes(T: np.ndarray, K, M) -> tuple[np.ndarray, np.ndarray]:
    """Eigenpairs of (T^T K T, T^T M T): eigenvalues lambda [rad^2/s^2], ascending, and the
    coordinates C in the basis, mass-normalised (C^T M_r C = I) [kg^-1/2]."""
    K_r, M_r = project(T, K), project(T, M)
    d = _scaling(K_r)
    lam, C = sla.eigh(d[:, None] * K_r * d, d[:, None] * M_r * d)
    return lam, d[:, None] * C


def eigenvalue_derivatives(shapes: np.ndarray, eigenvalues: np.ndarray, dK, dM) -> np.ndarray:
    """Analytic derivatives of simple eigenvalues, phi_i^T (dK - lambda_i dM) phi_i
    [rad^2/s^2 per unit parameter], for mass-normalised ``shapes`` (n, k) and the derivatives
    dK, dM of the matrices [N/m, kg per unit parameter]."""
    phi = np.asarray(shapes)
    return np.einsum("ik,ik->k", phi, dK @ phi) - eigenvalues * np.einsum("ik,ik->k", phi, dM @ phi)


@dataclass(frozen=True)
class ReanalysedBasis:
    """The perturbed structure's response basis, written in the baseline basis.

    Attributes
    ----------
    frequencies_hz : numpy.ndarray
        Ritz natural frequencies up to the cut-off [Hz], (n_k,).
    master_shapes : numpy.ndarray
        Those modes at the loaded DOFs, (n_k, n_in) [kg^-1/2].
    basis_map : numpy.ndarray
        Baseline basis coordinates of each new basis vector, (n_b, n_k + n_in): the Ritz modes,
        then the residual shapes of unit loads [per modal coordinate; m/N for the loads].
    """

    frequencies_hz: np.ndarray
    master_shapes: np.ndarray
    basis_map: np.ndarray


def reanalysed_basis(T: np.ndarray, loaded: np.ndarray, K, M, cutoff_hz: float) -> ReanalysedBasis:
    """Rayleigh-Ritz reanalysis of (K, M) on the baseline basis ``T``.

    Parameters
    ----------
    T : numpy.ndarray
        Baseline basis, (n, n_b) [its modes' kg^-1/2, m/N of its residual shapes].
    loaded : numpy.ndarray of int
        DOFs the loads act on, (n_in,).
    K, M : matrices (n, n)
        Perturbed stiffness [N/m] and mass [kg] in the baseline's coordinates.
    cutoff_hz : float
        Highest Ritz mode treated dynamically [Hz]; the rest are static residual flexibility.
    """
    lam, C = ritz_modes(T, K, M)
    omega_c2 = (2.0 * np.pi * cutoff_hz) ** 2
    keep = lam <= omega_c2
    P = T[np.asarray(loaded)].T  # (n_b, n_in): generalised force of a unit load
    Ck = C[:, keep]
    K_r = project(T, K)
    d = _scaling(K_r)
    static = d[:, None] * sla.solve(d[:, None] * K_r * d, d[:, None] * P, assume_a="pos")
    residual = static - Ck @ ((Ck.T @ P) / lam[keep, None])
    return ReanalysedBasis(
        frequencies_hz=np.sqrt(np.maximum(lam[keep], 0.0)) / (2.0 * np.pi),
        master_shapes=Ck.T @ P,
        basis_map=np.hstack([Ck, residual]),
    )
