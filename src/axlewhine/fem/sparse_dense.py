"""Sparse matrix times a block of dense vectors on the job's threads.

scipy's ``A @ X`` for a CSR matrix and an (n, k) block runs on one thread (``csr_matvecs``);
the housing reanalysis multiplies K and M (~10^5-10^6 DOF) by blocks of ~100-300 vectors
about twenty times per housing variant. :func:`sparse_times_dense` runs the rows of A in
parallel (numba, the pool :func:`axlewhine.jobthreads.limit` sizes to the job's threads),
each row's sum over its stored entries in their stored order as scipy's loop does, so the
product is scipy's bit for bit (no fused or reordered arithmetic).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

_KERNEL = []


def _kernel():
    """The compiled row-parallel kernel (numba loaded on first use only)."""
    if not _KERNEL:
        import numba

        @numba.njit(parallel=True, cache=True)
        def csr_block(indptr, indices, data, x, out):
            for i in numba.prange(out.shape[0]):
                for jj in range(indptr[i], indptr[i + 1]):
                    a = data[jj]
                    j = indices[jj]
                    for c in range(x.shape[1]):
                        out[i, c] += a * x[j, c]

        _KERNEL.append(csr_block)
    return _KERNEL[0]


def sparse_times_dense(A, X: np.ndarray) -> np.ndarray:
    """``A @ X`` for a real sparse (or dense) A, (m, n), and a real X, (n,) or (n, k) [the
    product of their units], equal to scipy's product bit for bit for a CSR A (a CSC or COO A
    is taken in CSR form first)."""
    if not sp.issparse(A):
        return A @ X
    X = np.asarray(X)
    if X.shape[0] != A.shape[1]:
        raise ValueError(f"sparse_times_dense: A {A.shape} and X {X.shape} do not fit")
    if not (np.isrealobj(X) and np.isrealobj(A.data)):
        return A @ X
    A = A.tocsr()
    block = np.ascontiguousarray(X.reshape(X.shape[0], -1), dtype=float)
    out = np.zeros((A.shape[0], block.shape[1]))
    _kernel()(A.indptr, A.indices, np.asarray(A.data, dtype=float), block, out)
    return out.reshape((A.shape[0],) + X.shape[1:])
