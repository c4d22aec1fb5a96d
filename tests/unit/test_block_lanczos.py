"""Block shift-invert Lanczos against dense eigen-solutions (LAPACK), and its breakdown and
reproducibility."""

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

from axlewhine.fem.eigen import block_lanczos, spd_solver


def spring_chain(n, seed):
    """A fixed-free chain of n unequal masses and springs: K tridiagonal (N/m), M diagonal (kg)."""
    rng = np.random.default_rng(seed)
    k = rng.uniform(1e6, 3e6, n)
    main = k + np.append(k[1:], 0.0)
    K = sp.diags([main, -k[1:], -k[1:]], [0, 1, -1], format="csr")
    M = sp.diags(rng.uniform(0.5, 2.0, n), format="csr")
    return K, M


@pytest.mark.parametrize("block_size", [1, 3, 8])
def test_lowest_eigenpairs_match_lapack(block_size):
    K, M = spring_chain(400, seed=1)
    sigma = -1e3
    lam, phi = block_lanczos(spd_solver(K - sigma * M), M, sigma, 30, block_size=block_size)
    exact = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True, subset_by_index=[0, 29])
    np.testing.assert_allclose(lam, exact, rtol=1e-9)
    np.testing.assert_allclose(phi.T @ (M @ phi), np.eye(30), atol=1e-10)
    residual = np.linalg.norm(K @ phi - (M @ phi) * lam, axis=0) / np.linalg.norm(K @ phi, axis=0)
    assert residual.max() < 1e-5


def test_whole_space_and_breakdown():
    """A space smaller than a few blocks: the Krylov space fills R^n and stays exact."""
    K, M = spring_chain(12, seed=2)
    lam, _ = block_lanczos(spd_solver(K + 10.0 * M), M, -10.0, 11, block_size=5)
    np.testing.assert_allclose(lam, sla.eigh(K.toarray(), M.toarray(), eigvals_only=True)[:11], rtol=1e-10)
    # an identity-like M-invariant start: K = M = I has one eigenvalue; the space breaks down
    eye = sp.identity(20, format="csr")
    lam, phi = block_lanczos(spd_solver(2.0 * eye), eye, -1.0, 6, block_size=2)
    np.testing.assert_allclose(lam, 1.0, rtol=1e-12)
    np.testing.assert_allclose(phi.T @ phi, np.eye(6), atol=1e-12)


def test_reproducible_and_checked():
    K, M = spring_chain(200, seed=3)
    solve = spd_solver(K + 1e3 * M)
    a = block_lanczos(solve, M, -1e3, 10)
    b = block_lanczos(solve, M, -1e3, 10)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    with pytest.raises(ValueError, match="n_wanted"):
        block_lanczos(solve, M, -1e3, 200)
