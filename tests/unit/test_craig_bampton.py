"""Craig-Bampton reduction: frequencies below the cut-off, static exactness, both solver paths."""

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from axlewhine.fem.craig_bampton import DENSE_INTERIOR_LIMIT, craig_bampton


def grid_model(nx: int, ny: int, ground: float = 0.0, seed: int = 1):
    """Scalar spring-mass membrane on an nx x ny grid with random spring and mass values.

    Springs 0.5-1.5e6 N/m between neighbours, masses 0.5-1.5 kg; ``ground`` [N/m] ties the
    first node to the ground (0: free, one rigid-body mode).
    """
    rng = np.random.default_rng(seed)
    idx = np.arange(nx * ny).reshape(nx, ny)
    pairs = np.vstack([np.c_[idx[:-1, :].ravel(), idx[1:, :].ravel()],
                       np.c_[idx[:, :-1].ravel(), idx[:, 1:].ravel()]])
    k = 1e6 * rng.uniform(0.5, 1.5, len(pairs))
    i, j = pairs.T
    rows = np.r_[i, j, i, j]
    cols = np.r_[i, j, j, i]
    vals = np.r_[k, k, -k, -k]
    n = nx * ny
    K = sp.coo_array((vals, (rows, cols)), shape=(n, n)).tocsr()
    K = K + sp.csr_array(([ground], ([0], [0])), shape=(n, n))
    M = sp.diags_array(rng.uniform(0.5, 1.5, n)).tocsr()
    return M, K


def edge_boundary(nx: int, ny: int) -> np.ndarray:
    """DOFs of the first grid row plus one interior node: a multi-point interface."""
    return np.r_[np.arange(ny), (nx // 2) * ny + ny // 2]


def freqs_dense(M, K) -> np.ndarray:
    lam = sla.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(lam, 0.0, None)) / (2 * np.pi)


def test_dense_reduced_frequencies_below_cutoff():
    nx, ny = 20, 20
    M, K = grid_model(nx, ny)
    f_full = freqs_dense(M.toarray(), K.toarray())
    cutoff = 0.5 * f_full[-1]
    cb = craig_bampton(M.toarray(), K.toarray(), edge_boundary(nx, ny), cutoff_hz=cutoff)
    assert cb.modal_frequencies_hz.max() <= cutoff
    assert cb.M.shape == (cb.n_boundary + cb.n_modes,) * 2
    f_red = freqs_dense(cb.M, cb.K)
    # band of interest = cut-off / 1.5 (the usual CMS rule); a lattice's modes just below the
    # cut-off itself can be a few % off with a 21-DOF interface
    band = f_full[f_full < cutoff / 1.5]
    n = band.size
    assert n > 50
    # rigid-body mode (free membrane) reproduced as a zero frequency
    assert abs(f_red[0]) < 1e-6 * band[-1] and abs(band[0]) < 1e-6 * band[-1]
    rel = np.abs(f_red[1:n] - band[1:]) / band[1:]
    assert rel.max() < 5e-3
    # CB frequencies are Rayleigh-Ritz upper bounds
    n_all = np.count_nonzero(f_full < cutoff)
    assert np.all(f_red[1:n_all] >= f_full[1:n_all] * (1 - 1e-10))


def test_sparse_path_matches_full_lanczos():
    nx, ny = 70, 40
    M, K = grid_model(nx, ny, ground=2e5, seed=3)
    b = edge_boundary(nx, ny)
    assert M.shape[0] - b.size > DENSE_INTERIOR_LIMIT  # exercise the sparse LU + Lanczos path
    lam = spla.eigsh(K, k=40, M=M, sigma=0.0, which="LM", return_eigenvectors=False)
    f_full = np.sort(np.sqrt(lam)) / (2 * np.pi)
    cutoff = 1.5 * f_full[29]  # 30 modes of the full model in the band cut-off / 1.5
    cb = craig_bampton(M, K, b, cutoff_hz=cutoff)
    assert cb.n_modes > 24  # forced the adaptive Lanczos request to grow past its first guess
    f_red = freqs_dense(cb.M, cb.K)
    band = f_full[:30]  # by construction (cutoff / 1.5 can round one ulp below f_full[29])
    rel = np.abs(f_red[:band.size] - band) / band
    assert rel.max() < 5e-3


def test_dense_and_sparse_paths_agree():
    nx, ny = 30, 80  # interior 2369 DOF: sparse path for sparse input
    M, K = grid_model(nx, ny, ground=1e5, seed=5)
    b = edge_boundary(nx, ny)
    cb_sp = craig_bampton(M, K, b, n_modes=15)
    small_M, small_K = grid_model(12, 12, ground=1e5, seed=5)
    cb_a = craig_bampton(small_M, small_K, edge_boundary(12, 12), n_modes=15)
    cb_b = craig_bampton(small_M.toarray(), small_K.toarray(), edge_boundary(12, 12), n_modes=15)
    np.testing.assert_allclose(cb_a.modal_frequencies_hz, cb_b.modal_frequencies_hz, rtol=1e-10)
    np.testing.assert_allclose(cb_a.K, cb_b.K, rtol=1e-9, atol=1e-9 * abs(cb_b.K).max())
    # sparse path: boundary block is the exact static condensation of the full model
    Kd = K.toarray()
    i = np.setdiff1d(np.arange(K.shape[0]), b)
    K_cond = Kd[np.ix_(b, b)] - Kd[np.ix_(b, i)] @ np.linalg.solve(Kd[np.ix_(i, i)],
                                                                   Kd[np.ix_(i, b)])
    nb = cb_sp.n_boundary
    np.testing.assert_allclose(cb_sp.K[:nb, :nb], K_cond, rtol=1e-8, atol=1e-8 * abs(K_cond).max())
    # modal block diagonal with ω², mass block identity
    w2 = (2 * np.pi * cb_sp.modal_frequencies_hz) ** 2
    np.testing.assert_allclose(np.diag(cb_sp.K)[nb:], w2, rtol=1e-8)
    np.testing.assert_allclose(cb_sp.M[nb:, nb:], np.eye(15), atol=1e-8)
    assert np.abs(cb_sp.K[:nb, nb:]).max() < 1e-7 * abs(cb_sp.K).max()


def test_sparse_path_factorizes_the_interior_once(monkeypatch):
    """The constraint modes' factorization of K_II also drives the Lanczos (shift 0), and the
    fixed-interface modes it gives are the dense generalized eigenpairs of (K_II, M_II)."""
    from axlewhine.fem import craig_bampton as cb_module

    nx, ny = 30, 80  # interior 2369 DOF: sparse path
    M, K = grid_model(nx, ny, ground=1e5, seed=11)
    b = edge_boundary(nx, ny)
    factorized, original = [], cb_module.spd_solver

    def counted(A):
        factorized.append(A.shape[0])
        return original(A)

    monkeypatch.setattr(cb_module, "spd_solver", counted)
    monkeypatch.setattr("axlewhine.fem.eigen.spd_solver", counted)
    cb = craig_bampton(M, K, b, n_modes=12)
    i = np.setdiff1d(np.arange(K.shape[0]), b)
    assert factorized == [i.size]
    Kd, Md = K.toarray(), M.toarray()
    lam = sla.eigh(Kd[np.ix_(i, i)], Md[np.ix_(i, i)], eigvals_only=True, subset_by_index=[0, 11])
    np.testing.assert_allclose((2 * np.pi * cb.modal_frequencies_hz) ** 2, lam, rtol=1e-9)


@pytest.mark.parametrize("sparse_input", [False, True])
def test_static_interface_loads_exact(sparse_input):
    nx, ny = 15, 15
    M, K = grid_model(nx, ny, ground=3e5, seed=7)
    b = edge_boundary(nx, ny)
    rng = np.random.default_rng(11)
    f = np.zeros(K.shape[0])
    f[b] = rng.normal(size=b.size) * 1e3
    u_full = np.linalg.solve(K.toarray(), f)
    args = (M, K) if sparse_input else (M.toarray(), K.toarray())
    cb = craig_bampton(*args, b, n_modes=10)
    q = np.linalg.solve(cb.K, cb.T.T @ f)
    np.testing.assert_allclose(cb.T @ q, u_full, rtol=1e-9, atol=1e-12 * abs(u_full).max())
    np.testing.assert_allclose(q[cb.n_boundary:], 0.0, atol=1e-9 * abs(q).max())


def test_gyroscopic_projection_skew_and_ordering():
    nx, ny = 10, 10
    M, K = grid_model(nx, ny, ground=1e5)
    rng = np.random.default_rng(2)
    A = rng.normal(size=M.shape)
    G = A - A.T
    b = np.array([57, 3, 99])  # arbitrary order: the reduced coordinates follow it
    cb = craig_bampton(M.toarray(), K.toarray(), b, n_modes=6, G=G)
    np.testing.assert_allclose(cb.G, -cb.G.T, atol=0.0)
    np.testing.assert_allclose(cb.G, cb.T.T @ G @ cb.T, rtol=1e-12, atol=1e-12 * abs(cb.G).max())
    np.testing.assert_array_equal(cb.T[b][:, :3], np.eye(3))
    np.testing.assert_array_equal(cb.boundary_dofs, b)
    assert cb.modal_frequencies_hz.size == 6 and np.all(np.diff(cb.modal_frequencies_hz) > 0)


def test_bad_input_raises():
    M, K = grid_model(6, 6)
    Md, Kd = M.toarray(), K.toarray()
    with pytest.raises(ValueError, match="cutoff_hz"):
        craig_bampton(Md, Kd, [0, 1])
    with pytest.raises(ValueError, match="repeated"):
        craig_bampton(Md, Kd, [0, 0], n_modes=2)
    with pytest.raises(ValueError, match="boundary_dofs"):
        craig_bampton(Md, Kd, [0, 36], n_modes=2)
    with pytest.raises(ValueError, match="cutoff_hz must be > 0"):
        craig_bampton(Md, Kd, [0], cutoff_hz=-5.0)
    Kbad = Kd.copy()
    Kbad[0, 1] += 1e3
    with pytest.raises(ValueError, match="symmetric"):
        craig_bampton(Md, Kbad, [0], n_modes=2)
    # two disconnected halves, boundary in one only: K_II singular
    Ks = sla.block_diag(Kd, Kd)
    Ms = sla.block_diag(Md, Md)
    with pytest.raises(RuntimeError, match="rigid-body"):
        craig_bampton(Ms, Ks, [0], n_modes=2)
