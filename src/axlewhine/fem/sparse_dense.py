"""Sparse matrix times dense block on every thread: scipy's ``A @ X`` for a CSR ``A`` runs on
one thread, and in the housing reanalysis these products (K, M and their perturbations times
the 135- and 270-column bases) took half of each entry's time. The rows are split over numba's
threads; each row is accumulated in scipy's order, so the product is bitwise scipy's. The
kernel releases the GIL, so a Python thread beside it (the reanalysis' next assembly) runs."""

from __future__ import annotations

import numba
import numpy as np
import scipy.sparse as sp


@numba.njit(parallel=True, cache=True, nogil=True)
def _csr_rows_times(indptr, indices, data, X, Y):  # pragma: no cover - compiled
    """Y[i] = sum over row i's entries, in their order, of data * X[column] (Y zeroed)."""
    m = Y.shape[1]
    for i in numba.prange(Y.shape[0]):
        row = np.zeros(m)
        for jj in range(indptr[i], indptr[i + 1]):
            a = data[jj]
            x = X[indices[jj]]
            for k in range(m):
                row[k] += a * x[k]
        Y[i] = row


def times(A, X: np.ndarray) -> np.ndarray:
    """``A @ X`` for ``A`` sparse (n, m) or dense and ``X`` dense (m,) or (m, k); a sparse ``A``
    is multiplied in CSR form on all of numba's threads, [A's unit times X's]."""
    if not sp.issparse(A) or np.ndim(X) != 2 or np.iscomplexobj(X) or np.iscomplexobj(A.data):
        return A @ X
    A = A.tocsr() if A.format != "csr" else A
    if not A.has_canonical_format:
        A = A.copy()
        A.sum_duplicates()
    X = np.asarray(X, dtype=float)
    Y = np.zeros((A.shape[0], X.shape[1]))
    _csr_rows_times(A.indptr, A.indices, np.asarray(A.data, dtype=float), X, Y)
    return Y
