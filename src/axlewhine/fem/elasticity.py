"""Isotropic linear elasticity on quadratic (10-node) tetrahedra, assembled by scikit-fem.

The mesh comes from gmsh (or any meshio source) as points and 10-node tetrahedra in the
meshio/VTK node order. Assembly returns the sparse stiffness K and consistent mass M together
with the map from every mesh point to its three global displacement DOFs, so callers can pick
DOFs of physical groups, apply Dirichlet conditions by elimination, and solve.

Example
-------
>>> tet = tet_mesh.tet10_mesh_from_gmsh()              # after gmsh.model.mesh.generate(3)
>>> model = assemble_elasticity(tet.points, tet.tetra10, 2.1e11, 0.3, 7850.0)
>>> fixed = model.point_dofs[tet.groups["clamp"]].ravel()
>>> u = solve_static(model.K, f, fixed)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.spatial import cKDTree
from skfem import Basis, BilinearForm, ElementTetP2, MeshTet1, MeshTet2, asm
from skfem.models.elasticity import lame_parameters


@dataclass(frozen=True, eq=False)
class ElasticModel:
    """Assembled linear-elastic FE model.

    DOFs are interleaved by scalar P2 node: DOF ``3 * node + c`` is displacement component
    c (0 = x, 1 = y, 2 = z) of the scalar basis node ``node``.

    Attributes
    ----------
    K : scipy.sparse.csr_matrix, shape (n_dofs, n_dofs)
        Stiffness matrix [N/m].
    M : scipy.sparse.csr_matrix, shape (n_dofs, n_dofs)
        Consistent mass matrix [kg].
    point_dofs : ndarray of int, shape (n_points, 3)
        Global DOF indices of the (x, y, z) displacement of each input mesh point; -1 for points
        that belong to no tetrahedron.
    basis : skfem.Basis
        Scalar P2 basis; interpolate component c of a displacement vector u with
        ``basis.interpolate(u[c::3])``.
    """

    K: sp.csr_matrix
    M: sp.csr_matrix
    point_dofs: np.ndarray
    basis: Basis

    @property
    def n_dofs(self) -> int:
        """Number of displacement DOFs."""
        return self.K.shape[0]


def skfem_mesh(points: np.ndarray, tetra10: np.ndarray) -> MeshTet1 | MeshTet2:
    """Build the scikit-fem tetrahedral mesh for P2 elements from meshio arrays.

    Straight-edged input (every edge node at its edge midpoint, e.g. gmsh with
    ``Mesh.SecondOrderLinear = 1``) gives an affine :class:`skfem.MeshTet1`, which assembles
    several times faster; curved edges give an isoparametric :class:`skfem.MeshTet2`.

    Parameters
    ----------
    points : ndarray, shape (n_points, 3)
        Node coordinates [m].
    tetra10 : ndarray, shape (n_elements, 10)
        10-node tetrahedra in meshio/VTK order.

    Returns
    -------
    skfem.MeshTet1 or skfem.MeshTet2
    """
    points = np.asarray(points, dtype=float)
    tetra10 = np.asarray(tetra10)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points: expected shape (n, 3), got {points.shape}")
    if tetra10.ndim != 2 or tetra10.shape[1] != 10:
        raise ValueError(f"tetra10: expected shape (n_elements, 10), got {tetra10.shape}")
    if tetra10.size == 0 or tetra10.min() < 0 or tetra10.max() >= len(points):
        raise ValueError("tetra10: expected a non-empty connectivity indexing into points")
    ends = np.array([[0, 1], [1, 2], [0, 2], [0, 3], [1, 3], [2, 3]])
    mid = 0.5 * (points[tetra10[:, ends[:, 0]]] + points[tetra10[:, ends[:, 1]]])
    if np.abs(mid - points[tetra10[:, 4:]]).max() <= 1e-9 * np.ptp(points, axis=0).max():
        vertices, t = np.unique(tetra10[:, :4], return_inverse=True)
        return MeshTet1(points[vertices].T.copy(), t.reshape(-1, 4).T.copy())
    return MeshTet2(points.T.copy(), tetra10.T.copy())


def _point_dofs(basis: Basis, points: np.ndarray, used: np.ndarray) -> np.ndarray:
    """Map each used input point to its three interleaved DOFs by matching node locations."""
    tree = cKDTree(basis.doflocs.T)
    dist, node = tree.query(points[used])
    size = np.ptp(points, axis=0).max()
    if dist.size and dist.max() > 1e-9 * size:
        raise RuntimeError(
            f"point/DOF matching failed: largest distance {dist.max():.3e} m exceeds "
            f"{1e-9 * size:.3e} m (unexpected tetra10 node order?)"
        )
    out = np.full((len(points), 3), -1, dtype=np.int64)
    out[used] = 3 * node[:, None] + np.arange(3)
    return out


def _assemble_chunked(form: BilinearForm, mesh, intorder: int, chunk: int) -> sp.csr_matrix:
    """Assemble a scalar P2 bilinear form over element chunks to bound the COO memory."""
    total = None
    for start in range(0, mesh.nelements, chunk):
        part = Basis(mesh, ElementTetP2(), intorder=intorder,
                     elements=np.arange(start, min(start + chunk, mesh.nelements)))
        A = asm(form, part).tocsr()
        total = A if total is None else total + A
    return total


def assemble_elasticity(
    points: np.ndarray,
    tetra10: np.ndarray,
    youngs_modulus: float,
    poisson_ratio: float,
    density: float,
    *,
    chunk_elements: int = 50000,
) -> ElasticModel:
    """Assemble stiffness and consistent mass of an isotropic linear-elastic solid.

    The 3x3 blocks of K are built from the six scalar matrices G_ab = int d_a phi_i d_b phi_j:
    K_ab = lambda G_ab + mu G_ba + delta_ab mu sum_c G_cc (Navier's form of
    lambda div u div v + 2 mu eps(u):eps(v)), which is an order of magnitude faster in
    scikit-fem than the vector-element form and gives the same matrix.

    Parameters
    ----------
    points : ndarray, shape (n_points, 3)
        Node coordinates [m].
    tetra10 : ndarray, shape (n_elements, 10)
        10-node tetrahedra in meshio/VTK order.
    youngs_modulus : float
        Young's modulus E [Pa], > 0.
    poisson_ratio : float
        Poisson ratio nu (-), in (-1, 0.5).
    density : float
        Mass density rho [kg/m^3], > 0.
    chunk_elements : int, optional
        Elements assembled at once; bounds peak memory on large meshes.

    Returns
    -------
    ElasticModel
    """
    if not youngs_modulus > 0:
        raise ValueError(f"youngs_modulus: expected > 0 Pa, got {youngs_modulus}")
    if not -1.0 < poisson_ratio < 0.5:
        raise ValueError(f"poisson_ratio: expected in (-1, 0.5), got {poisson_ratio}")
    if not density > 0:
        raise ValueError(f"density: expected > 0 kg/m^3, got {density}")
    if chunk_elements < 1:
        raise ValueError(f"chunk_elements: expected >= 1, got {chunk_elements}")
    mesh = skfem_mesh(points, tetra10)
    lam, mu = lame_parameters(youngs_modulus, poisson_ratio)
    # gradients of P2 on affine tets are linear: order 2 integrates G_ab exactly
    k_order = 4 if isinstance(mesh, MeshTet2) else 2
    G = {}
    for a in range(3):
        for b in range(a, 3):
            form = BilinearForm(lambda u, v, w, a=a, b=b: v.grad[a] * u.grad[b])
            G[a, b] = _assemble_chunked(form, mesh, k_order, chunk_elements)
            G[b, a] = G[a, b].T.tocsr()
    laplace = G[0, 0] + G[1, 1] + G[2, 2]
    unit = np.eye(3)
    K = sum(sp.kron(lam * G[a, b] + mu * G[b, a] + (mu * laplace if a == b else 0),
                    sp.csr_matrix(unit[[a]].T @ unit[[b]]), format="csr")
            for a in range(3) for b in range(3))
    mass = _assemble_chunked(BilinearForm(lambda u, v, w: density * u * v), mesh, 4,
                             chunk_elements)
    M = sp.kron(mass, sp.identity(3), format="csr")
    K = (0.5 * (K + K.T)).tocsr()
    basis = Basis(mesh, ElementTetP2(), intorder=1)
    used = np.zeros(len(points), dtype=bool)
    used[np.asarray(tetra10).ravel()] = True
    return ElasticModel(K=K, M=M, point_dofs=_point_dofs(basis, np.asarray(points, float), used),
                        basis=basis)


def free_dofs(n_dofs: int, fixed_dofs: np.ndarray) -> np.ndarray:
    """Sorted DOF indices that are not fixed.

    Parameters
    ----------
    n_dofs : int
        Total number of DOFs.
    fixed_dofs : array_like of int
        Constrained DOF indices.

    Returns
    -------
    ndarray of int
    """
    fixed = np.asarray(fixed_dofs, dtype=np.int64).ravel()
    if fixed.size and (fixed.min() < 0 or fixed.max() >= n_dofs):
        raise ValueError(f"fixed_dofs: expected indices in [0, {n_dofs}), got range "
                         f"[{fixed.min()}, {fixed.max()}]")
    mask = np.ones(n_dofs, dtype=bool)
    mask[fixed] = False
    return np.flatnonzero(mask)


def eliminate_dofs(matrices: tuple[sp.spmatrix, ...], fixed_dofs: np.ndarray):
    """Remove fixed (zero-displacement) DOFs from square matrices by row/column elimination.

    Parameters
    ----------
    matrices : tuple of sparse matrices, each (n_dofs, n_dofs)
        E.g. (K, M).
    fixed_dofs : array_like of int
        DOFs held at zero.

    Returns
    -------
    reduced : tuple of scipy.sparse.csr_matrix
        The matrices restricted to the free DOFs.
    free : ndarray of int
        The free DOF indices (row i of a reduced matrix is DOF free[i]).
    """
    n = matrices[0].shape[0]
    free = free_dofs(n, fixed_dofs)
    return tuple(sp.csr_matrix(A)[free][:, free] for A in matrices), free


def expand(reduced: np.ndarray, free: np.ndarray, n_dofs: int) -> np.ndarray:
    """Scatter vectors (or columns) on the free DOFs back to all DOFs, zeros elsewhere.

    Parameters
    ----------
    reduced : ndarray, shape (len(free),) or (len(free), k)
        Values on the free DOFs.
    free : ndarray of int
        Free DOF indices from :func:`eliminate_dofs`.
    n_dofs : int
        Total number of DOFs.

    Returns
    -------
    ndarray, shape (n_dofs,) or (n_dofs, k)
    """
    reduced = np.asarray(reduced)
    out = np.zeros((n_dofs,) + reduced.shape[1:], dtype=reduced.dtype)
    out[free] = reduced
    return out


def solve_static(
    K: sp.spmatrix,
    f: np.ndarray,
    fixed_dofs: np.ndarray,
    fixed_values: np.ndarray | None = None,
) -> np.ndarray:
    """Solve K u = f with Dirichlet conditions u[fixed_dofs] = fixed_values (default 0).

    Parameters
    ----------
    K : sparse matrix, (n_dofs, n_dofs)
        Stiffness [N/m].
    f : ndarray, shape (n_dofs,) or (n_dofs, k)
        Nodal forces [N]; several load cases as columns.
    fixed_dofs : array_like of int
        Constrained DOFs; must remove all rigid-body motions.
    fixed_values : ndarray, optional
        Prescribed displacements [m] of the fixed DOFs, shape (len(fixed_dofs),) or
        (len(fixed_dofs), k).

    Returns
    -------
    ndarray
        Displacements [m] of all DOFs, same shape as ``f``.
    """
    K = sp.csr_matrix(K)
    f = np.asarray(f, dtype=float)
    n = K.shape[0]
    if f.shape[0] != n:
        raise ValueError(f"f: expected {n} rows, got {f.shape[0]}")
    fixed = np.asarray(fixed_dofs, dtype=np.int64).ravel()
    free = free_dofs(n, fixed)
    u = np.zeros_like(f)
    if fixed_values is not None:
        u[fixed] = np.asarray(fixed_values, dtype=float).reshape(u[fixed].shape)
    rhs = f[free] - K[free][:, fixed] @ u[fixed]
    lu = spla.splu(K[free][:, free].tocsc())
    u[free] = lu.solve(rhs)
    if not np.all(np.isfinite(u)):
        raise RuntimeError("solve_static: non-finite displacements; fixed_dofs must remove all "
                           "rigid-body motions")
    return u
