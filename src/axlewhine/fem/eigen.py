"""Sparse generalized eigen-solution K phi = omega^2 M phi to a frequency cut-off.

Shift-invert Lanczos (ARPACK through scipy) with one sparse factorization of K - sigma M,
reused while the number of requested modes is doubled until the cut-off is passed. The shift sits
below zero so free (rigid-body) structures factorize too.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Modes:
    """Undamped normal modes.

    Attributes
    ----------
    frequencies_hz : ndarray, shape (k,)
        Natural frequencies (Hz), ascending; rigid-body modes give ~0.
    shapes : ndarray, shape (n_dofs, k)
        Mode shapes, mass-normalized (shapes.T M shapes = I).
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray

    @property
    def omega_squared(self) -> np.ndarray:
        """Eigenvalues omega^2 (rad^2/s^2), the modal stiffness of mass-normalized modes."""
        return (2.0 * np.pi * self.frequencies_hz) ** 2


def _pardiso():
    """The optional ``pypardiso`` module, or None."""
    try:
        import pypardiso
    except ImportError:
        return None
    return pypardiso


def count_modes_below(K: sp.spmatrix, M: sp.spmatrix, cutoff_hz: float) -> int | None:
    """Number of eigenvalues omega^2 < (2 pi cutoff_hz)^2 by Sylvester's law of inertia.

    The negative pivots of an LDL^T factorization of K - omega_c^2 M (PARDISO, symmetric
    indefinite) count the modes below the cut-off exactly, so one Lanczos run suffices.

    Parameters
    ----------
    K, M : sparse matrices, (n, n)
        Stiffness (N/m) and mass (kg).
    cutoff_hz : float
        Cut-off frequency (Hz).

    Returns
    -------
    int or None
        The count, or None when ``pypardiso`` is not installed.
    """
    pypardiso = _pardiso()
    if pypardiso is None:
        return None
    shifted = sp.triu(sp.csr_matrix(K) - (2.0 * np.pi * cutoff_hz) ** 2 * sp.csr_matrix(M),
                      format="csr")
    shifted.sort_indices()
    pardiso = pypardiso.PyPardisoSolver(mtype=-2)
    pardiso.factorize(shifted)
    count = int(pardiso.get_iparm(23))
    pardiso.free_memory(everything=True)
    return count


#: Below this size SuperLU's single solves are faster than PARDISO's; above it PARDISO's
#: nested-dissection fill and factorization time win by far (3-D meshes of 1e5+ DOF).
PARDISO_MIN_DOFS = 50000


def spd_solver(A: sp.spmatrix):
    """Factorize a sparse symmetric positive definite matrix once; return ``solve(b)``.

    Uses Intel MKL PARDISO through ``pypardiso`` (symmetric positive definite mode, METIS
    ordering; threads from MKL_NUM_THREADS) for matrices of PARDISO_MIN_DOFS or more when it is
    installed, else SuperLU with a symmetric ordering.

    Parameters
    ----------
    A : sparse matrix, (n, n)
        Symmetric positive definite, e.g. K - sigma M with sigma < 0 (N/m).

    Returns
    -------
    callable
        ``solve(b)`` for b of shape (n,) or (n, k).
    """
    t0 = time.perf_counter()
    pypardiso = _pardiso() if A.shape[0] >= PARDISO_MIN_DOFS else None
    if pypardiso is not None:
        upper = sp.triu(sp.csr_matrix(A), format="csr")
        upper.sort_indices()
        pardiso = pypardiso.PyPardisoSolver(mtype=2)
        pardiso.factorize(upper)

        def solve(b):
            x = pardiso.solve(upper, np.asarray(b, dtype=float))
            return x.reshape(np.shape(b))
        backend = "PARDISO"
    else:
        lu = spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A",
                       options={"SymmetricMode": True})
        solve = lu.solve
        backend = "SuperLU"
    log.info("%s factorization of %d DOFs in %.1f s", backend, A.shape[0],
             time.perf_counter() - t0)
    return solve


def shift_invert_operator(A: sp.spmatrix) -> spla.LinearOperator:
    """LinearOperator applying A^-1 for A symmetric positive definite (see :func:`spd_solver`).

    Parameters
    ----------
    A : sparse matrix, (n, n)
        Typically K - sigma M with sigma below the spectrum (N/m).

    Returns
    -------
    scipy.sparse.linalg.LinearOperator
    """
    return spla.LinearOperator(A.shape, matvec=spd_solver(A), dtype=float)


def modes_to_cutoff(
    K: sp.spmatrix,
    M: sp.spmatrix,
    *,
    cutoff_hz: float | None = None,
    n_modes: int | None = None,
    shift_hz: float | None = None,
    initial_modes: int = 20,
) -> Modes:
    """Lowest normal modes of (K, M): all modes up to ``cutoff_hz``, or the first ``n_modes``.

    Parameters
    ----------
    K, M : sparse matrices, (n, n)
        Symmetric stiffness (N/m) and positive definite mass (kg), constraints already applied.
    cutoff_hz : float, optional
        Return every mode with frequency <= cutoff_hz (Hz), > 0.
    n_modes : int, optional
        Return exactly this many lowest modes (with ``cutoff_hz``: at most this many).
    shift_hz : float, optional
        Magnitude of the negative spectral shift sigma = -(2 pi shift_hz)^2 (Hz); default a tenth
        of the cut-off, or 1 Hz with ``n_modes`` only.
    initial_modes : int, optional
        First number of modes requested when searching a cut-off without an inertia count
        (no ``pypardiso``); doubled until passed.

    Returns
    -------
    Modes
    """
    n = K.shape[0]
    if K.shape != (n, n) or M.shape != (n, n):
        raise ValueError(f"K, M: expected square matrices of one size, got {K.shape}, {M.shape}")
    if cutoff_hz is None and n_modes is None:
        raise ValueError("cutoff_hz, n_modes: expected at least one of them, got neither")
    if cutoff_hz is not None and not cutoff_hz > 0:
        raise ValueError(f"cutoff_hz: expected > 0 Hz, got {cutoff_hz}")
    if n_modes is not None and not 1 <= n_modes < n:
        raise ValueError(f"n_modes: expected in [1, {n - 1}], got {n_modes}")
    if shift_hz is None:
        shift_hz = 0.1 * cutoff_hz if cutoff_hz is not None else 1.0
    sigma = -(2.0 * np.pi * shift_hz) ** 2
    K = sp.csr_matrix(K)
    M = sp.csr_matrix(M)
    op = shift_invert_operator(K - sigma * M)
    k = n_modes if cutoff_hz is None else min(n_modes or initial_modes, initial_modes, n - 1)
    if cutoff_hz is not None:
        below = count_modes_below(K, M, cutoff_hz)
        if below is not None:
            k = min(below + 2, n_modes or n - 1, n - 1)
            log.info("%d modes below %.1f Hz (inertia count)", below, cutoff_hz)
    k_max = n_modes or n - 1
    while True:
        t0 = time.perf_counter()
        lam, phi = spla.eigsh(K, k=k, M=M, sigma=sigma, which="LM", OPinv=op)
        order = np.argsort(lam)
        lam, phi = lam[order], phi[:, order]
        freqs = np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi)
        log.info("%d modes to %.1f Hz in %.1f s", k, freqs[-1], time.perf_counter() - t0)
        if cutoff_hz is None or freqs[-1] > cutoff_hz or k >= k_max:
            break
        k = min(2 * k, k_max)
    if cutoff_hz is not None:
        keep = freqs <= cutoff_hz
        freqs, phi = freqs[keep], phi[:, keep]
    modal_mass = np.einsum("ik,ik->k", phi, M @ phi)
    if np.any(modal_mass <= 0):
        raise RuntimeError("modes_to_cutoff: non-positive modal mass; M must be positive definite")
    return Modes(frequencies_hz=freqs, shapes=phi / np.sqrt(modal_mass))
