"""Fixed-interface Craig-Bampton component mode synthesis (eq 6.6-6.10, 7.1-7.5).

The full model's DOFs split into retained boundary DOFs B and interior DOFs I. The interior
motion is the static constraint modes plus fixed-interface normal modes kept up to a cut-off:

    u_I = Φ_C x_B + Φ_N η,   Φ_C = -K_II⁻¹ K_IB,   (K_II - ω² M_II) Φ_N = 0,

so u = T [x_B; η] and the reduced matrices are Tᵀ M T, Tᵀ K T, Tᵀ G T. The same function
serves the propeller shaft (a few hundred DOF, dense LAPACK) and the housing (1e5-3e5 DOF,
sparse: one factorization of K_II, PARDISO when installed, for both the constraint modes and
the shift-invert Lanczos of :func:`axlewhine.fem.eigen.modes_to_cutoff` for the normal modes).
"""

from __future__ import annotations

import logging

import numpy as np
import scipy.sparse as sp

from axlewhine.fem.eigen import modes_to_cutoff, spd_solver
from axlewhine.fem.reduced_model import CraigBamptonModel

__all__ = ["CraigBamptonModel", "craig_bampton"]

_log = logging.getLogger(__name__)

#: Interior sizes up to this use dense LAPACK (Cholesky, eigh); larger ones the sparse
#: factorization and shift-invert Lanczos of :mod:`axlewhine.fem.eigen`.
DENSE_INTERIOR_LIMIT = 2000


def _check_square(name: str, A, n: int | None) -> int:
    if A.ndim != 2 or A.shape[0] != A.shape[1]:
        raise ValueError(f"{name} must be a square matrix, got shape {A.shape}")
    if n is not None and A.shape[0] != n:
        raise ValueError(f"{name} has shape {A.shape}, expected ({n}, {n}) like K")
    return A.shape[0]


def _check_symmetry(name: str, A, sign: int) -> None:
    """Raise if A is not symmetric (sign=+1) or skew-symmetric (sign=-1) to round-off."""
    D = A - sign * A.T
    scale = abs(A).max()
    err = abs(D).max()
    if scale > 0 and err > 1e-9 * scale:
        kind = "symmetric" if sign > 0 else "skew-symmetric"
        raise ValueError(f"{name} must be {kind}: max |{name} {'-' if sign > 0 else '+'} "
                         f"{name}ᵀ| = {err:.3e} vs max |{name}| = {scale:.3e}")


def _dense_interior(K_II, M_II, K_IB, omega_c2: float, n_max: int | None):
    """Static constraint modes and fixed-interface modes by dense LAPACK."""
    import scipy.linalg as sla  # here: the lumped chain's jobs import this module for its types

    try:
        cho = sla.cho_factor(K_II)
    except np.linalg.LinAlgError as exc:
        raise RuntimeError("K_II (interior stiffness with the boundary DOFs fixed) is not "
                           "positive definite: the boundary DOFs must restrain all rigid-body "
                           "motion") from exc
    phi_c = -sla.cho_solve(cho, K_IB)
    n_i = K_II.shape[0]
    if n_max == 0:
        return phi_c, np.zeros(0), np.zeros((n_i, 0))
    kwargs = {}
    if n_max is not None:
        kwargs["subset_by_index"] = [0, min(n_max, n_i) - 1]
    else:
        kwargs["subset_by_value"] = [-np.inf, omega_c2]
    lam, phi = sla.eigh(K_II, M_II, **kwargs)
    keep = lam <= omega_c2
    return phi_c, lam[keep], phi[:, keep]


def _sparse_interior(K_II, M_II, K_IB, cutoff_hz: float | None, n_max: int | None):
    """Static constraint modes and fixed-interface modes by sparse factorization + Lanczos."""
    n_i = K_II.shape[0]
    _log.info("Craig-Bampton: constraint modes of %d interior DOF", n_i)
    K_IB = np.asarray(K_IB.toarray(), dtype=float)
    try:
        solve = spd_solver(K_II)
        phi_c = -solve(K_IB)
    except RuntimeError as exc:
        raise RuntimeError(f"factorization of K_II failed ({exc}): the boundary DOFs must "
                           "restrain all rigid-body motion") from exc
    residual = np.abs(K_II @ phi_c + K_IB).max()
    if not residual <= 1e-6 * np.abs(K_IB).max():
        raise RuntimeError(f"K_II solve residual {residual:.3e} vs max |K_IB| "
                           f"{np.abs(K_IB).max():.3e}: K_II is singular, the boundary DOFs must "
                           "restrain all rigid-body motion")
    if n_max == 0:
        return phi_c, np.zeros(0), np.zeros((n_i, 0))
    # the constraint modes' factorization of K_II serves the Lanczos too (shift 0: K_II is
    # positive definite once the boundary is fixed)
    modes = modes_to_cutoff(K_II, M_II, cutoff_hz=cutoff_hz, n_modes=n_max, shift_hz=0.0, solve=solve)
    return phi_c, modes.omega_squared, modes.shapes


def craig_bampton(M, K, boundary_dofs, *, cutoff_hz: float | None = None,
                  n_modes: int | None = None, G=None) -> CraigBamptonModel:
    """Reduce a structural model by fixed-interface Craig-Bampton synthesis.

    Parameters
    ----------
    M, K : numpy.ndarray or scipy.sparse matrix
        Full symmetric mass [kg, kg m²] and stiffness [N/m, N m/rad] matrices, n x n.
    boundary_dofs : array_like of int
        Indices of the retained (interface) DOFs; they must restrain all rigid-body motion.
    cutoff_hz : float, optional
        Keep the fixed-interface modes with natural frequency up to this [Hz].
    n_modes : int, optional
        Keep at most this many fixed-interface modes (the lowest). At least one of
        ``cutoff_hz`` and ``n_modes`` is required; ``n_modes=0`` is static (Guyan) condensation.
    G : numpy.ndarray or scipy.sparse matrix, optional
        Skew-symmetric gyroscopic matrix [kg m²/rad per rad/s of spin], n x n, projected like M.

    Returns
    -------
    CraigBamptonModel
        Reduced matrices in the coordinates [boundary DOFs in the given order, modal DOFs].

    Raises
    ------
    ValueError
        Bad shapes, asymmetric matrices, repeated or out-of-range boundary DOFs, or no
        mode-selection rule.
    RuntimeError
        K_II not positive definite (the boundary does not fix the rigid-body motion).
    """
    n = _check_square("K", K, None)
    _check_square("M", M, n)
    if G is not None:
        _check_square("G", G, n)
    if cutoff_hz is None and n_modes is None:
        raise ValueError("craig_bampton needs cutoff_hz [Hz] or n_modes (got neither)")
    if cutoff_hz is not None and not cutoff_hz > 0:
        raise ValueError(f"cutoff_hz must be > 0 Hz, got {cutoff_hz}")
    if n_modes is not None and (int(n_modes) != n_modes or n_modes < 0):
        raise ValueError(f"n_modes must be a non-negative integer, got {n_modes}")
    b = np.asarray(boundary_dofs, dtype=np.int64).ravel()
    if b.size == 0 or b.size >= n:
        raise ValueError(f"boundary_dofs must hold between 1 and {n - 1} DOFs, got {b.size}")
    if b.min() < 0 or b.max() >= n:
        raise ValueError(f"boundary_dofs must lie in [0, {n - 1}], got range "
                         f"[{b.min()}, {b.max()}]")
    values, counts = np.unique(b, return_counts=True)
    if np.any(counts > 1):
        raise ValueError(f"boundary_dofs contains repeated indices {values[counts > 1].tolist()}")
    _check_symmetry("M", M, +1)
    _check_symmetry("K", K, +1)
    if G is not None:
        _check_symmetry("G", G, -1)

    interior = np.setdiff1d(np.arange(n), b)
    n_i = interior.size
    omega_c2 = np.inf if cutoff_hz is None else (2.0 * np.pi * cutoff_hz) ** 2
    n_max = None if n_modes is None else int(n_modes)

    sparse_in = sp.issparse(K) or sp.issparse(M)
    if sparse_in:
        Ks, Ms = sp.csr_array(K), sp.csr_array(M)
        K_II, M_II, K_IB = Ks[interior][:, interior], Ms[interior][:, interior], Ks[interior][:, b]
    else:
        Kd, Md = np.asarray(K, dtype=float), np.asarray(M, dtype=float)
        K_II, M_II, K_IB = Kd[np.ix_(interior, interior)], Md[np.ix_(interior, interior)], \
            Kd[np.ix_(interior, b)]
    if n_i <= DENSE_INTERIOR_LIMIT:
        dense = (lambda A: A.toarray()) if sparse_in else (lambda A: A)
        phi_c, lam, phi_n = _dense_interior(dense(K_II), dense(M_II), dense(K_IB), omega_c2, n_max)
    else:
        to_sp = (lambda A: A) if sparse_in else sp.csr_array
        phi_c, lam, phi_n = _sparse_interior(to_sp(K_II), to_sp(M_II), to_sp(K_IB), cutoff_hz,
                                             n_max)

    n_b, n_m = b.size, lam.size
    T = np.zeros((n, n_b + n_m))
    T[b, np.arange(n_b)] = 1.0
    T[np.ix_(interior, np.arange(n_b))] = phi_c
    T[np.ix_(interior, np.arange(n_b, n_b + n_m))] = phi_n

    def project(A, sign: int) -> np.ndarray:
        R = T.T @ (A @ T)
        return 0.5 * (R + sign * R.T)

    return CraigBamptonModel(
        M=project(M, +1),
        K=project(K, +1),
        G=None if G is None else project(G, -1),
        T=T,
        boundary_dofs=b,
        n_boundary=int(n_b),
        modal_frequencies_hz=np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi),
    )
