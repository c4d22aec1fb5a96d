"""Coupled housing FE: rigid couplings, load transmission, Craig-Bampton, forced response."""

import numpy as np
import pytest
import scipy.linalg

from axlewhine.fem.eigen import spd_solver
from axlewhine.fem.elasticity import assemble_elasticity
from axlewhine.housing.forced_response import (
    direct_response,
    modal_response,
    modal_transfer,
    rayleigh_damping_ratios,
)
from axlewhine.housing.geometry import SEAT_NAMES, mesh_housing
from axlewhine.housing.modes import housing_craig_bampton, housing_model, housing_modes
from axlewhine.housing.rigid_coupling import rigid_couplings

from test_housing_geometry import GEOMETRY

E, NU, RHO = 1.1e11, 0.28, 7200.0


@pytest.fixture(scope="module")
def mesh():
    return mesh_housing(GEOMETRY, 0.06, elements_per_circle=5)


@pytest.fixture(scope="module")
def model(mesh):
    return housing_model(mesh, E, NU, RHO, GEOMETRY.sleeve_centres)


@pytest.fixture(scope="module")
def modes(model):
    return housing_modes(model, 3000.0)


def test_rigid_motion_of_free_coupled_housing_has_zero_strain_energy(mesh):
    fe = assemble_elasticity(mesh.points, mesh.tetra10, E, NU, RHO)
    rc = rigid_couplings(mesh.points, fe.point_dofs, [mesh.groups[s] for s in SEAT_NAMES],
                         GEOMETRY.sleeve_centres)
    K = rc.reduce(fe.K)
    origin = np.array([0.01, 0.2, -0.03])
    rng = np.random.default_rng(1)
    for _ in range(3):
        t, w = rng.standard_normal(3), rng.standard_normal(3)
        field = t + np.cross(w, mesh.points - origin)
        q = np.zeros(rc.n_reduced)
        full = np.zeros(fe.n_dofs)
        full[fe.point_dofs.ravel()] = field.ravel()
        q[: rc.independent_dofs.size] = full[rc.independent_dofs]
        for k, c in enumerate(rc.centres):
            q[rc.master_dofs[k]] = np.concatenate([t + np.cross(w, c - origin), w])
        u = rc.T @ q
        np.testing.assert_allclose(u, full, atol=1e-12 * np.abs(full).max())
        energy = 0.5 * q @ (K @ q)
        scale = 0.5 * (q[rc.master_dofs[0, :3]] @ q[rc.master_dofs[0, :3]]) * abs(K).max()
        assert abs(energy) < 1e-9 * scale
    # a master moving alone strains the seat's neighbourhood
    q = np.zeros(rc.n_reduced)
    q[rc.master_dofs[0, 0]] = 1.0
    assert q @ (K @ q) > 1e6


def test_master_load_reaches_fixed_interface(model, mesh):
    """A force and moment at a sleeve centre are balanced by the tube-end reactions."""
    q_f = np.zeros(model.couplings.n_reduced)
    F = np.array([1000.0, -500.0, 2000.0])
    Mo = np.array([30.0, 10.0, -20.0])
    q_f[model.master_dofs[0]] = np.concatenate([F, Mo])
    q = spd_solver(model.K)(q_f)
    fe = assemble_elasticity(mesh.points, mesh.tetra10, E, NU, RHO)
    residual = fe.K @ (model.couplings.T @ q)
    fixed_pts = mesh.groups["fixed"]
    reaction = residual[fe.point_dofs[fixed_pts]]
    np.testing.assert_allclose(reaction.sum(axis=0), -F, rtol=1e-7, atol=1e-6)
    c = GEOMETRY.sleeve_centres[0]
    moment = np.cross(mesh.points[fixed_pts] - c, reaction).sum(axis=0)
    np.testing.assert_allclose(moment, -Mo, rtol=1e-6, atol=1e-5)


def test_craig_bampton_reproduces_full_frequencies(model, modes):
    """Fixed-interface modes to 5 kHz reproduce the coupled housing's modes below 1 kHz
    (measured: 0.06 % worst; with 2 kHz modes only, 1 %: keep ~5x the band)."""
    cutoff = 5000.0
    cb = housing_craig_bampton(model, cutoff)
    assert cb.n_boundary == 24
    lam = scipy.linalg.eigh(cb.K, cb.M, eigvals_only=True)
    f_cb = np.sqrt(np.abs(lam)) / (2 * np.pi)
    check = modes.frequencies_hz < 1000.0
    assert check.sum() >= 8
    assert np.all(f_cb[: check.sum()] >= modes.frequencies_hz[check] * (1 - 1e-9))  # Rayleigh-Ritz
    np.testing.assert_allclose(f_cb[: check.sum()], modes.frequencies_hz[check], rtol=5e-3)


def test_modal_superposition_equals_direct_solve(model, modes):
    """Rayleigh damping C = a M + b K has modal ratios zeta_k = a/2w + b w/2, so the modal sum
    with residual flexibility must match the direct solve; without the residual it is worse."""
    band = np.array([300.0, 600.0, 900.0])  # modes kept to 3000 Hz, > 3 x band
    a, b = 20.0, 1e-6
    inputs = model.master_dofs[[0, 2]].ravel()
    forces = np.zeros((3, inputs.size), complex)
    forces[:, [0, 2, 8]] = [1000.0, 500.0j, -800.0]
    transfer = modal_transfer(modes, inputs, rayleigh_damping_ratios(modes.frequencies_hz, a, b),
                              K=model.K)
    nose = model.point_operator(model.mesh.groups["pinion_nose"])
    out = np.concatenate([nose.toarray(), np.eye(model.K.shape[0])[inputs]])
    u_modal = modal_response(transfer, band, forces, out @ modes.shapes, out @ transfer.residual)
    u_bare = modal_response(transfer, band, forces, out @ modes.shapes)
    full_f = np.zeros((3, model.K.shape[0]), complex)
    full_f[:, inputs] = forces
    u_direct = direct_response(model.K, model.M, band, full_f, C=a * model.M + b * model.K)
    u_direct = u_direct @ out.T
    err = np.abs(u_modal - u_direct).max(axis=1) / np.abs(u_direct).max(axis=1)
    err_bare = np.abs(u_bare - u_direct).max(axis=1) / np.abs(u_direct).max(axis=1)
    assert np.all(err < 2e-3), err
    assert np.all(err_bare > 3 * err)


def test_skin_normal_operator_on_rigid_translation(mesh):
    """Under a rigid translation t of the (free, coupled) housing the BEM-skin normal
    displacement is t . n at every vertex."""
    from axlewhine.housing.modes import HousingModel, skin_normal_operator
    from axlewhine.housing.skin import mesh_skin

    fe = assemble_elasticity(mesh.points, mesh.tetra10, E, NU, RHO)
    rc = rigid_couplings(mesh.points, fe.point_dofs, [mesh.groups[s] for s in SEAT_NAMES],
                         GEOMETRY.sleeve_centres)
    model = HousingModel(mesh, fe.point_dofs, rc, rc.reduce(fe.K), rc.reduce(fe.M))
    bem = mesh_skin(GEOMETRY, 0.06)
    N = skin_normal_operator(model, bem.points, bem.vertex_normals)
    t = np.array([0.3, -1.0, 0.5])
    full = np.zeros(fe.n_dofs)
    full[fe.point_dofs.ravel()] = np.tile(t, len(mesh.points))
    q = np.zeros(rc.n_reduced)
    q[: rc.independent_dofs.size] = full[rc.independent_dofs]
    q[rc.master_dofs[:, :3]] = t
    np.testing.assert_allclose(N @ q, bem.vertex_normals @ t, atol=1e-12)
