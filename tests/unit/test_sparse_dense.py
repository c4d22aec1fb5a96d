"""fem/sparse_dense.py: the row-parallel sparse x dense-block product is scipy's bit for bit
(CSR with unsorted and duplicate entries, CSC, COO, a vector, a non-contiguous block) and
refuses a block that does not fit."""

import numpy as np
import pytest
import scipy.sparse as sp

from axlewhine.fem.sparse_dense import sparse_times_dense


def test_the_product_is_scipy_s_bit_for_bit():
    rng = np.random.default_rng(3)
    n, m, nnz = 300, 200, 4000
    rows, cols = rng.integers(0, n, nnz), rng.integers(0, m, nnz)
    A = sp.csr_matrix((rng.normal(size=nnz) * 1e9, (rows, cols)), shape=(n, m))
    shuffled = sp.csr_matrix((A.data[::-1].copy(), A.indices[::-1].copy(), A.indptr), shape=A.shape)
    X = rng.normal(size=(m, 40)) * 1e-3
    for mat in (A, shuffled, A.tocsc(), A.tocoo()):
        ref = mat.tocsr() @ X
        assert np.array_equal(sparse_times_dense(mat, X), ref)
    assert np.array_equal(sparse_times_dense(A, X[:, ::3]), A @ X[:, ::3])
    assert np.array_equal(sparse_times_dense(A, X[:, 0]), A @ X[:, 0])
    dense = A.toarray()
    assert np.array_equal(sparse_times_dense(dense, X), dense @ X)
    assert not np.array_equal(sparse_times_dense(A, X), (A * 1.000001) @ X)


def test_a_block_that_does_not_fit_raises():
    with pytest.raises(ValueError, match="do not fit"):
        sparse_times_dense(sp.eye(4, format="csr"), np.ones((5, 2)))
