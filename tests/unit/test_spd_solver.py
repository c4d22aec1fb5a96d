"""The sparse SPD solver (PARDISO's Cholesky without iterative refinement above
PARDISO_MIN_DOFS, SuperLU below) against backward stability and against the other backend."""

import numpy as np
import pytest
import scipy.sparse as sp

from axlewhine.fem import eigen


def stiff_lattice(n: int) -> sp.csr_matrix:
    """A 3-D 7-point lattice Laplacian, n^3 DOFs, with every 97th DOF held by a spring 1e8 times
    the lattice's (the housing's stiff couplings): SPD, condition number ~1e10."""
    d = sp.diags([-np.ones(n - 1), 2.0 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1])
    eye = sp.identity(n)
    A = sp.kron(sp.kron(d, eye), eye) + sp.kron(sp.kron(eye, d), eye) + sp.kron(sp.kron(eye, eye), d)
    springs = np.zeros(n**3)
    springs[::97] = 1e8
    return (A + sp.diags(springs)).tocsr()


def relative_residual(A, x, b) -> float:
    """Largest ||b - A x|| / ||b|| over the columns."""
    return float((np.linalg.norm(b - A @ x, axis=0) / np.linalg.norm(b, axis=0)).max())


@pytest.mark.skipif(eigen._pardiso() is None, reason="pypardiso not installed")
def test_pardiso_solve_is_backward_stable_without_refinement(monkeypatch):
    """Above PARDISO_MIN_DOFS the step-free Cholesky solve leaves a residual at round-off for
    several right-hand sides (1.1e-15 of b measured, as SuperLU's), and its solution is
    SuperLU's to 7e-15 of its largest entry, though the condition number is ~1e9."""
    A = stiff_lattice(28)
    assert A.shape[0] >= eigen.PARDISO_MIN_DOFS
    b = np.random.default_rng(3).standard_normal((A.shape[0], 5))
    x = eigen.spd_solver(A)(b)
    assert relative_residual(A, x, b) < 1e-14
    monkeypatch.setattr(eigen, "_pardiso", lambda: None)
    y = eigen.spd_solver(A)(b)
    assert relative_residual(A, y, b) < 1e-14
    np.testing.assert_allclose(x, y, rtol=0, atol=1e-12 * np.abs(y).max())
