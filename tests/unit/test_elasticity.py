"""Linear elasticity on quadratic tetrahedra: DOF map, rigid-body modes, mass, patch test."""

import gmsh
import numpy as np
import pytest

from axlewhine.fem.eigen import modes_to_cutoff
from axlewhine.fem.elasticity import (
    assemble_elasticity,
    eliminate_dofs,
    expand,
    solve_static,
)
from axlewhine.fem.tet_mesh import tet10_mesh_from_gmsh

E, NU, RHO = 2.1e11, 0.3, 7850.0
LX, LY, LZ = 0.2, 0.04, 0.03


def box_mesh(size: float, lx: float = LX, ly: float = LY, lz: float = LZ):
    """A gmsh box [0, lx] x [0, ly] x [0, lz] with quadratic tets and its two end faces named."""
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("box")
        gmsh.model.occ.addBox(0, 0, 0, lx, ly, lz)
        gmsh.model.occ.synchronize()
        faces = gmsh.model.getEntities(2)
        for name, x in (("x0", 0.0), ("x1", lx)):
            tags = [t for d, t in faces
                    if abs(gmsh.model.occ.getCenterOfMass(d, t)[0] - x) < 1e-9]
            gmsh.model.addPhysicalGroup(2, tags, name=name)
        gmsh.model.addPhysicalGroup(3, [1], name="solid")
        gmsh.option.setNumber("Mesh.MeshSizeMin", size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(3)
        gmsh.model.mesh.setOrder(2)
        return tet10_mesh_from_gmsh()
    finally:
        gmsh.finalize()


@pytest.fixture(scope="module")
def box():
    tet = box_mesh(0.02)
    return tet, assemble_elasticity(tet.points, tet.tetra10, E, NU, RHO, chunk_elements=300)


def test_stiffness_equals_vector_element_form(box):
    """The Navier block assembly equals scikit-fem's vector-element elasticity form."""
    from skfem import Basis, ElementTetP2, ElementVector, asm
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    tet, model = box
    vb = Basis(model.basis.mesh, ElementVector(ElementTetP2()), intorder=2)
    K_ref = asm(linear_elasticity(*lame_parameters(E, NU)), vb)
    # vector-basis DOF of scalar node s, component c
    n_vert = model.basis.mesh.nvertices
    scalar = np.arange(model.n_dofs // 3)
    vec = np.where(scalar[:, None] < n_vert,
                   vb.nodal_dofs[:, np.minimum(scalar, n_vert - 1)].T,
                   vb.edge_dofs[:, np.maximum(scalar - n_vert, 0)].T).ravel()
    diff = model.K - K_ref[vec][:, vec]
    assert abs(diff).max() < 1e-10 * abs(model.K).max()


def test_curved_cylinder_mass_isoparametric():
    """Curved 10-node tets (gmsh default) use the isoparametric map: the volume of a cylinder
    converges far faster than with straight-sided tets."""
    from skfem import MeshTet2

    from axlewhine.fem.elasticity import skfem_mesh

    radius, length = 0.05, 0.1
    for linear in (0, 1):
        gmsh.initialize()
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, length, radius)
            gmsh.model.occ.synchronize()
            gmsh.option.setNumber("Mesh.MeshSizeMax", 0.03)
            gmsh.option.setNumber("Mesh.SecondOrderLinear", linear)
            gmsh.model.mesh.generate(3)
            gmsh.model.mesh.setOrder(2)
            tet = tet10_mesh_from_gmsh()
        finally:
            gmsh.finalize()
        assert isinstance(skfem_mesh(tet.points, tet.tetra10), MeshTet2) == (linear == 0)
        model = assemble_elasticity(tet.points, tet.tetra10, E, NU, RHO)
        u = np.zeros(model.n_dofs)
        u[model.point_dofs[:, 2]] = 1.0
        error = u @ (model.M @ u) / (RHO * np.pi * radius**2 * length) - 1.0
        if linear:
            assert -0.1 < error < -1e-3  # inscribed polyhedron
        else:
            assert abs(error) < 1e-3


def rigid_motions(points):
    """Six rigid-body displacement fields (3 translations, 3 small rotations), (n_points*3, 6)."""
    fields = []
    for k in range(3):
        u = np.zeros_like(points)
        u[:, k] = 1.0
        fields.append(u)
    for axis in np.eye(3):
        fields.append(np.cross(axis, points))
    return fields


def test_point_dofs_locate_points(box):
    tet, model = box
    locs = model.basis.doflocs
    np.testing.assert_allclose(locs[:, model.point_dofs[:, 0] // 3].T, tet.points, atol=1e-12)
    np.testing.assert_array_equal(model.point_dofs % 3, np.broadcast_to([0, 1, 2], tet.points.shape))
    assert model.n_dofs == 3 * len(tet.points)
    assert np.unique(model.point_dofs).size == model.n_dofs


def test_rigid_motions_carry_no_strain_energy(box):
    tet, model = box
    for u_pts in rigid_motions(tet.points):
        u = np.zeros(model.n_dofs)
        u[model.point_dofs.ravel()] = u_pts.ravel()
        energy = 0.5 * u @ (model.K @ u)
        scale = 0.5 * E * LX * LY * LZ  # energy of a unit strain field, for scale
        assert abs(energy) < 1e-10 * scale


def test_mass_matrix_total_mass_and_inertia(box):
    tet, model = box
    u = np.zeros(model.n_dofs)
    u[model.point_dofs[:, 0]] = 1.0
    mass = RHO * LX * LY * LZ
    assert u @ (model.M @ u) == pytest.approx(mass, rel=1e-12)
    # rotation about z through the origin: integral of rho (x^2 + y^2)
    w = np.zeros(model.n_dofs)
    w[model.point_dofs.ravel()] = np.cross([0, 0, 1.0], tet.points).ravel()
    j_z = RHO * LX * LY * LZ * (LX**2 + LY**2) / 3.0
    assert w @ (model.M @ w) == pytest.approx(j_z, rel=1e-12)


def test_patch_uniaxial_tension_exact(box):
    """Prescribe the uniaxial-stress field on the end faces; the P2 solution is exact inside."""
    tet, model = box
    eps = 1e-4
    x, y, z = tet.points.T
    exact = np.zeros(model.n_dofs)
    exact[model.point_dofs[:, 0]] = eps * x
    exact[model.point_dofs[:, 1]] = -NU * eps * y
    exact[model.point_dofs[:, 2]] = -NU * eps * z
    ends = np.concatenate([tet.groups["x0"], tet.groups["x1"]])
    fixed = model.point_dofs[ends, 0]
    # remove the lateral rigid motions with a minimal set of point constraints (the exact field
    # is zero there): y, z at the origin corner, z at (0, LY, 0), y at (0, 0, LZ)
    def at(p):
        return int(np.argmin(np.linalg.norm(tet.points - p, axis=1)))
    o, py, pz = at([0, 0, 0]), at([0, LY, 0]), at([0, 0, LZ])
    fixed = np.concatenate([fixed, model.point_dofs[o, 1:], [model.point_dofs[py, 2]],
                            [model.point_dofs[pz, 1]]])
    u = solve_static(model.K, np.zeros(model.n_dofs), fixed, exact[fixed])
    np.testing.assert_allclose(u, exact, atol=1e-12 * eps * LX + 1e-9 * eps * LX)
    # the reaction on the x1 face is the axial force E eps A
    reaction = (model.K @ u)[model.point_dofs[tet.groups["x1"], 0]].sum()
    assert reaction == pytest.approx(E * eps * LY * LZ, rel=1e-9)


def test_elimination_round_trip(box):
    tet, model = box
    fixed = model.point_dofs[tet.groups["x0"]].ravel()
    (K_ff, M_ff), free = eliminate_dofs((model.K, model.M), fixed)
    assert K_ff.shape == (model.n_dofs - fixed.size,) * 2
    v = np.arange(free.size, dtype=float)
    full = expand(v, free, model.n_dofs)
    assert np.all(full[fixed] == 0.0)
    np.testing.assert_array_equal(full[free], v)


def test_bad_input_names_parameter():
    pts = np.zeros((10, 3))
    tets = np.arange(10)[None, :]
    with pytest.raises(ValueError, match="youngs_modulus"):
        assemble_elasticity(pts, tets, -1.0, 0.3, 7850.0)
    with pytest.raises(ValueError, match="poisson_ratio"):
        assemble_elasticity(pts, tets, 1.0, 0.5, 7850.0)
    with pytest.raises(ValueError, match="tetra10"):
        assemble_elasticity(pts, tets[:, :4], 1.0, 0.3, 7850.0)


def test_clamped_bar_axial_modes_converge_at_rate_four():
    """nu = 0 bar, axially clamped at x = 0, lateral DOFs held: u = sin((2k-1) pi x / 2L) is an
    exact 3-D solution with f_k = (2k - 1) c / (4 L); P2 eigenvalue errors fall as h^4."""
    length, c = 0.5, np.sqrt(E / RHO)
    sizes = np.array([0.1, 0.07, 0.05, 0.035])
    errors = []
    for size in sizes:
        tet = box_mesh(size, length, 0.02, 0.02)
        model = assemble_elasticity(tet.points, tet.tetra10, E, 0.0, RHO)
        fixed = np.concatenate([model.point_dofs[:, 1], model.point_dofs[:, 2],
                                model.point_dofs[tet.groups["x0"], 0]])
        (K, M), _ = eliminate_dofs((model.K, model.M), fixed)
        f = modes_to_cutoff(K, M, n_modes=3).frequencies_hz
        errors.append(f[2] / (5 * c / (4 * length)) - 1.0)
    errors = np.array(errors)
    assert np.all(errors > 0)  # consistent mass, conforming elements: upper bounds
    assert errors[-1] < 2e-5
    slope = np.polyfit(np.log(sizes), np.log(2 * errors), 1)[0]
    assert 3.5 < slope < 6.0, f"eigenvalue convergence rate {slope:.2f}, theory 4"


def test_cantilever_bending_modes_vs_euler_bernoulli():
    """Slender cantilever (L/h = 30): first bending modes in both planes within 1 % of
    Euler-Bernoulli, f = beta^2 / (2 pi L^2) sqrt(E I / (rho A))."""
    length, b, h = 0.3, 0.02, 0.01
    tet = box_mesh(0.01, length, b, h)
    model = assemble_elasticity(tet.points, tet.tetra10, E, NU, RHO)
    (K, M), _ = eliminate_dofs((model.K, model.M), model.point_dofs[tet.groups["x0"]].ravel())
    f = modes_to_cutoff(K, M, cutoff_hz=700.0).frequencies_hz
    beta1, beta2 = 1.8751040687, 4.6940911330
    f_z1 = beta1**2 / (2 * np.pi * length**2) * np.sqrt(E * h**2 / (12 * RHO))
    expected = np.array([f_z1, f_z1 * b / h, f_z1 * (beta2 / beta1) ** 2])  # z1, y1, z2
    assert f.size == 3
    np.testing.assert_allclose(f, expected, rtol=0.01)


def test_cutoff_search_backends_and_inertia_count(monkeypatch):
    """PARDISO (with the Sylvester inertia count) and SuperLU (with mode doubling) find the
    same modes below a cut-off that needs more than the first Lanczos request."""
    import axlewhine.fem.eigen as eigen

    tet = box_mesh(0.01, 0.3, 0.02, 0.01)
    model = assemble_elasticity(tet.points, tet.tetra10, E, NU, RHO)
    (K, M), _ = eliminate_dofs((model.K, model.M), model.point_dofs[tet.groups["x0"]].ravel())
    if eigen._pardiso() is not None:
        fast = eigen.modes_to_cutoff(K, M, cutoff_hz=10000.0)
        assert eigen.count_modes_below(K, M, 10000.0) == fast.frequencies_hz.size
    else:
        fast = None
    monkeypatch.setattr(eigen, "_pardiso", lambda: None)
    slow = eigen.modes_to_cutoff(K, M, cutoff_hz=10000.0, initial_modes=4)
    assert slow.frequencies_hz.size == 14  # 4 -> 8 -> 16 requests
    assert slow.frequencies_hz[-1] < 10000.0
    np.testing.assert_allclose(slow.shapes.T @ (M @ slow.shapes), np.eye(14), atol=1e-9)
    if fast is not None:
        np.testing.assert_allclose(fast.frequencies_hz, slow.frequencies_hz, rtol=1e-9)
