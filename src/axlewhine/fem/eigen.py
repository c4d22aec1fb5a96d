"""Sparse generalized eigen-solution K phi = omega^2 M phi to a frequency cut-off.

One sparse factorization of K - sigma M, with the shift below zero so free (rigid-body)
structures factorize too. With PARDISO, the inertia of K - omega_c^2 M counts the modes below the
cut-off, and a block shift-invert Lanczos finds exactly those: a factorized solve with a few
right-hand sides reads the factor once for all of them (memory-bound triangular solves): on the
272k-DOF housing a block of 8 costs 0.27 s per vector against 0.6 s for one, and the 117 modes
below 6 kHz take 101 s instead of ARPACK's 204 s, equal to 7.5e-12 (benchmarks/bench_eigen.py).
Without PARDISO,
ARPACK's shift-invert Lanczos runs with the number of requested modes doubled until the cut-off
is passed.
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
        Natural frequencies [Hz], ascending; rigid-body modes give ~0.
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
        Stiffness [N/m] and mass [kg].
    cutoff_hz : float
        Cut-off frequency [Hz].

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


#: Below this size SuperLU's factorization is faster than PARDISO's (whose first call also pays
#: ~0.3 s of MKL start-up); above it PARDISO's nested-dissection fill wins. Measured on one
#: thread (session 13): on the housing's quadratic tets PARDISO took 1.9 / 2.3 / 3.8 / 4.8 s for
#: the first ten modes at 20 / 25 / 35 / 48 thousand DOFs against SuperLU's 4.0 / 7.4 / 9.8 /
#: 20.7 s; on a sparser 3-D lattice (7-point stencil, 3 DOFs a node) the factorizations break
#: even near 12 thousand DOFs (0.42 against 0.34 s) and SuperLU wins below (0.08 against 0.34 s
#: at 5 thousand).
PARDISO_MIN_DOFS = 15000


def superlu_spd(A: sp.spmatrix) -> spla.SuperLU:
    """SuperLU factorization of a sparse symmetric positive definite matrix in its symmetric
    mode (minimum degree ordering of A^T + A, diagonal pivots)."""
    return spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A",
                     options={"SymmetricMode": True})


def spd_solver(A: sp.spmatrix):
    """Factorize a sparse symmetric positive definite matrix once; return ``solve(b)``.

    Uses Intel MKL PARDISO through ``pypardiso`` (symmetric positive definite mode, METIS
    ordering, no iterative refinement; threads from MKL_NUM_THREADS) for matrices of
    PARDISO_MIN_DOFS or more when it is installed, else SuperLU with a symmetric ordering.

    Parameters
    ----------
    A : sparse matrix, (n, n)
        Symmetric positive definite, e.g. K - sigma M with sigma < 0 [N/m].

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
        # No iterative refinement (iparm 8; the default does two steps on every solve): a
        # Cholesky factor needs no pivot perturbation, so a step cannot lower the residual below
        # round-off of the product it computes. On the 278k-DOF housing one step-free solve took
        # 0.15 s against 0.46 s (4.8 against 18.1 s for 135 right-hand sides), with relative
        # residuals 9.0e-10 against 6.4e-10 and solutions 1.0e-11 apart (session 15).
        pardiso.set_iparm(8, 0)

        def solve(b):
            x = pardiso.solve(upper, np.asarray(b, dtype=float))
            return x.reshape(np.shape(b))
        backend = "PARDISO"
    else:
        solve = superlu_spd(A).solve
        backend = "SuperLU"
    log.info("%s factorization of %d DOFs in %.1f s", backend, A.shape[0],
             time.perf_counter() - t0)
    return solve


def _grown(a: np.ndarray, rows: int, square: bool = False) -> np.ndarray:
    """``a`` with room for at least ``rows`` rows (and as many columns if ``square``), doubling."""
    if a.shape[0] >= rows:
        return a
    size = max(rows, 2 * a.shape[0])
    out = np.zeros((size, size) if square else (size, a.shape[1]))
    out[: a.shape[0], : a.shape[1]] = a
    return out


def block_lanczos(solve, M: sp.spmatrix, sigma: float, n_wanted: int, *, block_size: int = 8,
                  tol: float = 1e-8, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The ``n_wanted`` eigenpairs of (K, M) closest above ``sigma`` by block shift-invert Lanczos.

    The Krylov space of A = (K - sigma M)^-1 M, self-adjoint in the M inner product, is built
    block by block with full M-reorthogonalization (two passes) and no restart; the projected
    matrix H = V^T M A V gives Ritz values theta, lambda = sigma + 1/theta. A Ritz pair's residual
    lies in the part of the last block's image outside the space, so its norm costs a small
    matrix product. The space grows until the ``n_wanted`` largest theta all have
    ||A x - theta x||_M <= tol theta.

    Parameters
    ----------
    solve : callable
        ``solve(B)`` = (K - sigma M)^-1 B for B of shape (n, b) [N/m]^-1.
    M : sparse matrix, (n, n)
        Mass [kg], symmetric positive definite.
    sigma : float
        Spectral shift (rad^2/s^2), below the wanted eigenvalues.
    n_wanted : int
        Number of eigenpairs, 1 <= n_wanted < n.
    block_size : int
        Vectors per block.
    tol : float
        Relative residual of a converged Ritz pair.
    seed : int
        Seed of the random start block (results are reproducible run to run).

    Returns
    -------
    lam : ndarray, shape (n_wanted,)
        Eigenvalues omega^2 (rad^2/s^2), ascending.
    phi : ndarray, shape (n, n_wanted)
        M-orthonormal eigenvectors.
    """
    n = M.shape[0]
    if not 1 <= n_wanted < n:
        raise ValueError(f"n_wanted: expected in [1, {n - 1}], got {n_wanted}")
    rng = np.random.default_rng(seed)
    V = np.empty((0, n))        # rows: M-orthonormal Krylov basis
    MV = np.empty((0, n))       # rows: M V
    H = np.zeros((0, 0))
    m, last = 0, 0              # basis size, size of the last block
    X = rng.standard_normal((min(block_size, n), n))
    fresh = True                # X is a random block, not the image of the last one
    while True:
        scale = np.einsum("ij,ij->i", X, np.asarray(M @ X.T).T).max()
        for _ in range(2):
            if m:
                X -= (X @ MV[:m].T) @ V[:m]
        MX = np.ascontiguousarray(np.asarray(M @ X.T).T)
        G = X @ MX.T
        w, U = np.linalg.eigh(0.5 * (G + G.T))
        if m >= n_wanted and not fresh:
            theta, Z = np.linalg.eigh(H[:m, :m])
            theta, Z = theta[::-1][:n_wanted], Z[:, ::-1][:, :n_wanted]
            tail = U.T @ Z[m - last:m]                    # residual = X^T z_last, in M-norm
            residual = np.sqrt(np.maximum(np.einsum("ij,i,ij->j", tail, np.maximum(w, 0.0), tail), 0.0))
            if np.all(residual <= tol * theta) or m >= n:
                log.info("block Lanczos: %d eigenpairs from %d vectors (block %d)", n_wanted, m,
                         block_size)
                order = np.argsort(sigma + 1.0 / theta)
                return (sigma + 1.0 / theta)[order], V[:m].T @ Z[:, order]
        keep = w > 1e-14 * scale
        if not keep.any():          # an invariant subspace: continue from a fresh random block
            X, fresh = rng.standard_normal((min(block_size, n - m), n)), True
            continue
        S = U[:, keep] / np.sqrt(w[keep])
        Q, MQ = S.T @ X, S.T @ MX
        last = Q.shape[0]
        V, MV, H = _grown(V, m + last), _grown(MV, m + last), _grown(H, m + last, square=True)
        V[m:m + last], MV[m:m + last] = Q, MQ
        W = np.ascontiguousarray(np.asarray(solve(MQ.T)).reshape(n, last).T)
        H[:m + last, m:m + last] = MV[:m + last] @ W.T
        H[m:m + last, :m] = H[:m, m:m + last].T
        m += last
        X, fresh = W, False


def modes_to_cutoff(
    K: sp.spmatrix,
    M: sp.spmatrix,
    *,
    cutoff_hz: float | None = None,
    n_modes: int | None = None,
    shift_hz: float | None = None,
    initial_modes: int = 20,
    solve=None,
) -> Modes:
    """Lowest normal modes of (K, M): all modes up to ``cutoff_hz``, or the first ``n_modes``.

    Parameters
    ----------
    K, M : sparse matrices, (n, n)
        Symmetric stiffness [N/m] and positive definite mass [kg], constraints already applied.
    cutoff_hz : float, optional
        Return every mode with frequency <= cutoff_hz [Hz], > 0.
    n_modes : int, optional
        Return exactly this many lowest modes (with ``cutoff_hz``: at most this many).
    shift_hz : float, optional
        Magnitude of the negative spectral shift sigma = -(2 pi shift_hz)^2 [Hz]; default a tenth
        of the cut-off, or 1 Hz with ``n_modes`` only.
    initial_modes : int, optional
        First number of modes requested when searching a cut-off without an inertia count
        (no ``pypardiso``); doubled until passed.
    solve : callable, optional
        ``solve(B)`` = (K - sigma M)^-1 B [m/N] for the shift of ``shift_hz``, factorized
        already: a structure held against rigid-body motion shares one factorization of K
        (``shift_hz=0``) between its modes and its static solves. Factorized here if None.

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
    if solve is None:
        solve = spd_solver(K - sigma * M)
    k = n_modes if cutoff_hz is None else min(n_modes or initial_modes, initial_modes, n - 1)
    below = None if cutoff_hz is None else count_modes_below(K, M, cutoff_hz)
    if below is not None:
        log.info("%d modes below %.1f Hz (inertia count)", below, cutoff_hz)
        wanted = min(below, n_modes or n - 1, n - 1)
        if wanted == 0:
            return Modes(frequencies_hz=np.zeros(0), shapes=np.zeros((n, 0)))
        t0 = time.perf_counter()
        lam, phi = block_lanczos(solve, M, sigma, wanted)
        freqs = np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi)
        log.info("%d modes to %.1f Hz in %.1f s", wanted, freqs[-1], time.perf_counter() - t0)
        return _mass_normalized(freqs, phi, M)
    op = spla.LinearOperator(K.shape, matvec=solve, dtype=float)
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
    return _mass_normalized(freqs, phi, M)


def _mass_normalized(freqs: np.ndarray, phi: np.ndarray, M: sp.spmatrix) -> Modes:
    """Modes with shapes scaled to unit modal mass [kg]."""
    modal_mass = np.einsum("ik,ik->k", phi, M @ phi)
    if np.any(modal_mass <= 0):
        raise RuntimeError("modes_to_cutoff: non-positive modal mass; M must be positive definite")
    return Modes(frequencies_hz=freqs, shapes=phi / np.sqrt(modal_mass))
