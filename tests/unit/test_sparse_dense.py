"""The threaded sparse-times-dense product against scipy's own (bitwise: same order of sums)."""

import numpy as np
import scipy.sparse as sp

from axlewhine.fem.sparse_dense import times


def band_matrix(n: int, seed: int) -> sp.csr_matrix:
    """A random sparse matrix with ~40 entries a row near the diagonal, duplicates summed."""
    rng = np.random.default_rng(seed)
    rows = rng.integers(0, n, 40 * n)
    cols = np.clip(rows + rng.integers(-200, 200, rows.size), 0, n - 1)
    return sp.csr_matrix((rng.standard_normal(rows.size), (rows, cols)), shape=(n, n))


def test_product_is_scipys_bitwise():
    """C-ordered blocks, column slices of them (the basis' modes), F-ordered blocks and a
    rectangular operator give scipy's products bit for bit."""
    A = band_matrix(5000, 0)
    X = np.random.default_rng(1).standard_normal((5000, 27))
    for block in (X, X[:, :11], np.asfortranarray(X)):
        assert np.array_equal(times(A, block), A @ block)
    rectangular = A[::3]
    assert np.array_equal(times(rectangular, X), rectangular @ X)
    assert np.array_equal(times(A.tocsc(), X), A @ X)


def test_other_operands_fall_back_to_matmul():
    """A vector, a dense operator and complex values are multiplied by ``@`` itself."""
    A = band_matrix(300, 2)
    x = np.random.default_rng(3).standard_normal(300)
    assert np.array_equal(times(A, x), A @ x)
    dense = A.toarray()
    X = np.random.default_rng(4).standard_normal((300, 4))
    assert np.array_equal(times(dense, X), dense @ X)
    Z = X + 1j * X[::-1]
    assert np.array_equal(times(A, Z), A @ Z)
