"""Modal reanalysis of a perturbed structure on a baseline reduction basis (Rayleigh-Ritz),
enriched with the perturbation's own shapes (combined approximations).

The baseline basis T holds the baseline's modes to a cut-off and the residual shapes of the
loaded DOFs. The Ritz eigenvalues on T alone are exact to first order in the perturbation
(the Rayleigh quotient is stationary: d lambda_i = phi_i^T (dK - lambda_i dM) phi_i, Fox and
Kapoor), but a morph of a wall changes its local distortion, which the baseline's modes below
the cut-off do not hold: on a small housing 3-6 % at +-10 %. :func:`enrichment` adds the first
term of the mode's and the static response's expansion in the perturbation (Kirsch's combined
approximations, the static modal derivatives),

    v_i = K0^-1 (dK - lambda_i dM) phi_i        (each retained mode),
    w_j = K0^-1 dK K0^-1 b_j                    (each unit load's static response),

mass-orthonormalised against T (near-dependent ones dropped), from one factorisation of K0 for
every perturbation. A mode's first-order change has a share in each truncated mode j of
phi_j^T (dK - lambda_i dM) phi_i / (lambda_i - lambda_j), which v_i holds statically
(1 / lambda_j): the error left is that share times lambda_i / lambda_j, so the Ritz eigenvalue
error stays of second order in the perturbation, with a constant smaller by about
(lambda_i / lambda_j)^2 (a hundredth of the plain basis's on a chain, tests/unit/
test_sensitivity_housing.py). For dK = dM = 0 nothing is added and the reanalysis is the
baseline's modes-plus-residual response exactly.

The response to loads F at the loaded DOFs (generalised force P F, P = T_loaded^T) is split as
the baseline's is: Ritz modes up to the cut-off dynamically, the rest by their static residual
flexibility in the Ritz space, R_r = K_r^-1 - C_k Lambda_k^-1 C_k^T.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .sparse_dense import times

#: Drop limit of an enrichment vector: its mass norm left after the projection off the basis,
#: relative to its generating vector's (a mode, or a unit load's static shape) [-]. Far above
#: round-off of the projection (1e-16 of a vector of norm ~1), far below any perturbation that
#: matters (a relative step of 1e-4 leaves ~1e-5).
DROP = 1e-10
#: Smallest eigenvalue of the Gram matrix of the unit-normalised enrichment vectors kept,
#: relative to the largest: directions below it are near-dependent and dropped [-].
DEPENDENCE = 1e-10


def project(T: np.ndarray, A) -> np.ndarray:
    """T^T A T, symmetrised (A sparse or dense, symmetric) [A's unit]."""
    R = T.T @ times(A, T)
    return 0.5 * (R + R.T)


def _scaling(K_r: np.ndarray) -> np.ndarray:
    """Column scales D making diag(D K_r D) = 1: a basis of mass-normalised modes [kg^-1/2]
    and residual shapes [m/N] differs in scale by ~1e12, which the dense solves would not bear."""
    return 1.0 / np.sqrt(np.diag(K_r))


def ritz_modes(T: np.ndarray, K, M) -> tuple[np.ndarray, np.ndarray]:
    """Eigenpairs of (T^T K T, T^T M T): eigenvalues lambda [rad^2/s^2], ascending, and the
    coordinates C in the basis, mass-normalised (C^T M_r C = I) [kg^-1/2]."""
    return _reduced_modes(project(T, K), project(T, M))


def _reduced_modes(K_r: np.ndarray, M_r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`ritz_modes` of the projected matrices."""
    d = _scaling(K_r)
    lam, C = sla.eigh(d[:, None] * K_r * d, d[:, None] * M_r * d)
    return lam, d[:, None] * C


def eigenvalue_derivatives(shapes: np.ndarray, eigenvalues: np.ndarray, dK, dM) -> np.ndarray:
    """Analytic derivatives of simple eigenvalues, phi_i^T (dK - lambda_i dM) phi_i
    [rad^2/s^2 per unit parameter], for mass-normalised ``shapes`` (n, k) and the derivatives
    dK, dM of the matrices [N/m, kg per unit parameter]."""
    phi = np.asarray(shapes)
    return np.einsum("ik,ik->k", phi, times(dK, phi)) - eigenvalues * np.einsum("ik,ik->k", phi, times(dM, phi))


def off_basis(T: np.ndarray, M):
    """The map V -> V minus its M-orthogonal projection onto span(T) (twice, for round-off);
    one map of the baseline (T, M0) serves every perturbation's :func:`enrichment`."""
    G = project(T, M)
    d = 1.0 / np.sqrt(np.diag(G))
    factor = sla.cho_factor(d[:, None] * G * d)

    def off(V):
        for _ in range(2):
            V = V - T @ (d[:, None] * sla.cho_solve(factor, d[:, None] * (T.T @ times(M, V))))
        return V

    return off


def mass_orthonormal_complement(T: np.ndarray, V: np.ndarray, M, scale: np.ndarray,
                                off=None) -> np.ndarray:
    """An M-orthonormal basis of the part of span(V) off span(T), (n, n_e) [kg^-1/2].

    A column of V whose M-norm off span(T) is below :data:`DROP` x ``scale`` (its generating
    vector's M-norm) is dropped, then the directions of the rest whose Gram eigenvalue is below
    :data:`DEPENDENCE` of the largest (near-dependent); n_e = 0 when nothing is left. ``off``:
    :func:`off_basis` of (T, M), made here if not given.
    """
    off = off_basis(T, M) if off is None else off
    V = off(np.asarray(V, dtype=float))
    norms = np.sqrt(np.maximum(np.einsum("ik,ik->k", V, times(M, V)), 0.0))
    kept = norms > DROP * np.asarray(scale)
    V = V[:, kept] / norms[kept]
    if V.shape[1] == 0:
        return V
    s, W = np.linalg.eigh(project(V, M))
    keep = s > DEPENDENCE * s.max()
    E = off(V @ (W[:, keep] / np.sqrt(s[keep])))
    return E @ np.linalg.inv(np.linalg.cholesky(project(E, M))).T


def static_shapes(T: np.ndarray, n_modes: int, eigenvalues: np.ndarray, loaded: np.ndarray) -> np.ndarray:
    """K0^-1 B of the unit loads at ``loaded``, from a basis [modes, residual shapes] (the
    residual is K0^-1 B - Phi Lambda^-1 Phi^T B), (n, n_in) [m/N]."""
    phi = T[:, :n_modes]
    return T[:, n_modes:] + phi @ (phi[np.asarray(loaded)].T / np.asarray(eigenvalues)[:, None])


def enrichment(solve, T: np.ndarray, n_modes: int, eigenvalues: np.ndarray, loaded: np.ndarray, M0, dK, dM,
               off=None):
    """The combined-approximations vectors of a perturbation (dK, dM) of (K0, M0), off the
    basis and M0-orthonormal, (n, n_e) [kg^-1/2].

    Parameters
    ----------
    solve : callable
        ``solve(b)`` applying K0^-1 (one factorisation for every perturbation).
    T : numpy.ndarray
        Baseline basis, (n, n_b): ``n_modes`` mass-normalised modes [kg^-1/2], then the
        residual shapes of unit loads at ``loaded`` [m/N].
    eigenvalues : numpy.ndarray
        The modes' eigenvalues [rad^2/s^2], (n_modes,).
    loaded : numpy.ndarray of int
        DOFs the loads act on, (n_in,).
    M0, dK, dM : matrices (n, n)
        Baseline mass [kg] and the perturbation of stiffness [N/m] and mass [kg].
    off : callable, optional
        :func:`off_basis` of (T, M0), shared by the perturbations of one baseline; made here if
        not given.
    """
    phi = T[:, :n_modes]
    lam = np.asarray(eigenvalues, dtype=float)
    static = static_shapes(T, n_modes, lam, loaded)
    rhs = np.hstack([times(dK, phi) - times(dM, phi) * lam, times(dK, static)])
    if not np.any(rhs):
        return np.zeros((T.shape[0], 0))
    V = np.asarray(solve(rhs)).reshape(rhs.shape)
    del rhs  # its memory (n x n_modes + n_in) is free for the orthonormalisation
    scale = np.r_[np.ones(n_modes), np.sqrt(np.einsum("ik,ik->k", static, times(M0, static)))]
    return mass_orthonormal_complement(T, V, M0, scale, off)


def output_fit(base: np.ndarray, extra: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted least-squares coordinates A of outputs ``extra`` (n_out, n_e) in those of a
    basis ``base`` (n_out, n_b) (e.g. skin normal displacements), base A ~ extra, and the part
    left, extra - base A; ``weights`` (n_out,) > 0 (e.g. the vertices' areas [m^2]). Columns
    are scaled to unit norm first (mixed units of the basis)."""
    w = np.sqrt(np.asarray(weights, dtype=float))[:, None]
    B = w * base
    d = 1.0 / np.linalg.norm(B, axis=0)
    A = d[:, None] * np.linalg.lstsq(B * d, w * extra, rcond=None)[0]
    return A, extra - base @ A


@dataclass(frozen=True)
class ReanalysedBasis:
    """The perturbed structure's response basis, written in the baseline basis.

    Attributes
    ----------
    frequencies_hz : numpy.ndarray
        Ritz natural frequencies up to the cut-off [Hz], (n_k,).
    master_shapes : numpy.ndarray
        Those modes at the loaded DOFs, (n_k, n_in) [kg^-1/2].
    coordinates : numpy.ndarray
        Coordinates of each new basis vector in the Ritz basis, (n_T, n_k + n_in): the Ritz
        modes, then the residual shapes of unit loads [per modal coordinate; m/N for the loads].
    basis_map : numpy.ndarray
        The same in the baseline basis, ``output_map @ coordinates``, (n_b, n_k + n_in).
    """

    frequencies_hz: np.ndarray
    master_shapes: np.ndarray
    coordinates: np.ndarray
    basis_map: np.ndarray


def reanalysed_basis(
    T: np.ndarray, loaded: np.ndarray, K, M, cutoff_hz: float, output_map: np.ndarray | None = None
) -> ReanalysedBasis:
    """Rayleigh-Ritz reanalysis of (K, M) on the basis ``T``.

    Parameters
    ----------
    T : numpy.ndarray
        Ritz basis, (n, n_T): the baseline's [modes (kg^-1/2), residual shapes (m/N)], and
        any enrichment (:func:`enrichment`) after them.
    loaded : numpy.ndarray of int
        DOFs the loads act on, (n_in,).
    K, M : matrices (n, n)
        Perturbed stiffness [N/m] and mass [kg] in the baseline's coordinates.
    cutoff_hz : float
        Highest Ritz mode treated dynamically [Hz]; the rest are static residual flexibility.
    output_map : numpy.ndarray, optional
        (n_b, n_T) coordinates of each Ritz basis vector in the baseline basis, for the outputs
        computed once per baseline vector; the identity when omitted (T is the baseline's).
    """
    K_r = project(T, K)
    lam, C = _reduced_modes(K_r, project(T, M))
    omega_c2 = (2.0 * np.pi * cutoff_hz) ** 2
    keep = lam <= omega_c2
    P = T[np.asarray(loaded)].T  # (n_T, n_in): generalised force of a unit load
    Ck = C[:, keep]
    d = _scaling(K_r)
    static = d[:, None] * sla.solve(d[:, None] * K_r * d, d[:, None] * P, assume_a="pos")
    coordinates = np.hstack([Ck, static - Ck @ ((Ck.T @ P) / lam[keep, None])])
    return ReanalysedBasis(
        frequencies_hz=np.sqrt(np.maximum(lam[keep], 0.0)) / (2.0 * np.pi),
        master_shapes=Ck.T @ P,
        coordinates=coordinates,
        basis_map=coordinates if output_map is None else output_map @ coordinates,
    )
