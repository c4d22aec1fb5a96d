"""The housing parameters of the sensitivity study: the morphs of a coarse carrier mesh move what
they should (and nothing of the seats or the interface); on a mass-spring chain, the Ritz
reanalysis of the unperturbed structure is the baseline's modes-plus-residual response exactly
(and the band ATVs carried by its basis map give the same pressure), its eigenvalue derivatives
are the analytic phi^T (dK - lambda dM) phi, and its eigenvalue error is of second order.
The housing-scale comparison with full eigen-solves and remeshing: bench_housing_reanalysis."""

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from axlewhine.case.evaluate import ChainInputs
from axlewhine.case.housing import housing_geometry
from axlewhine.case.housing_reanalysis import reanalysed_inputs
from axlewhine.case.loading import load_yaml
from axlewhine.case.reanalysed_housings import basis_rotation
from axlewhine.fem.reanalysis import eigenvalue_derivatives, reanalysed_basis, ritz_modes
from axlewhine.housing.forced_response import basis_coordinates, basis_transfer
from axlewhine.housing.geometry import mesh_housing
from axlewhine.housing.morph import MORPH_KEYS, morph_field, morphed, volume_ratios

CONFIG = load_yaml(Path(__file__).resolve().parents[2] / "config" / "config.yaml")
G = housing_geometry(CONFIG)


@pytest.fixture(scope="module")
def mesh():
    return mesh_housing(G, 0.035, elements_per_circle=6)


def chain(n: int = 40, p: float = 0.0):
    """A fixed-free chain of n masses [kg] and springs [N/m]; the parameter p stiffens springs
    10-19 by (1 + p) and adds p x 0.5 kg to masses 20-24 (K, M linear in p)."""
    k = np.full(n, 2.0e7)
    k[10:20] *= 1.0 + p
    m = np.full(n, 1.0)
    m[20:25] += 0.5 * p
    K = np.diag(k + np.r_[k[1:], 0.0]) - np.diag(k[1:], 1) - np.diag(k[1:], -1)
    return K, np.diag(m)


LOADED = np.array([5, 17, 39])


def chain_basis(cutoff_hz: float):
    """The baseline basis of :func:`chain`: modes to the cut-off, mass-normalised, and the
    residual shapes of unit loads at LOADED, K^-1 B - Phi Lambda^-1 Phi^T B."""
    K, M = chain()
    lam, phi = scipy.linalg.eigh(K, M)
    keep = lam <= (2 * np.pi * cutoff_hz) ** 2
    lam, phi = lam[keep], phi[:, keep]
    B = np.eye(len(K))[:, LOADED]
    residual = np.linalg.solve(K, B) - phi @ ((phi[LOADED].T) / lam[:, None])
    return lam, phi, np.hstack([phi, residual])


@pytest.mark.slow
def test_the_morphs_move_the_walls_and_rib_tips_only(mesh):
    p = mesh.points
    wall = morph_field(mesh, G, "housing.wall_thickness")
    r = np.hypot(p[:, 1], p[:, 2] - G.offset)
    r_i, t0 = G.bowl_inner_radius, G.wall_thickness
    # bowl shell away from the blends (cover plane, nose, end walls)
    free = (
        (p[:, 1] > -G.cover_plane_y + t0)
        & (np.abs(p[:, 0] - G.bowl_centre_x) < 0.5 * G.bowl_length - 1e-3)
        & ((p[:, 1] < 0) | (np.hypot(p[:, 0], p[:, 2]) > G.nose_outer_radius + t0))
    )
    inner = free & (np.abs(r - r_i) < 1e-9)
    outer = free & (np.abs(r - r_i - t0) < 1e-9)
    assert inner.sum() > 20 and outer.sum() > 20
    # the inner surface moves inwards by t0 per unit relative change: thickness t0 (1 + h)
    radial = np.einsum("ij,ij->i", wall[inner][:, 1:], np.stack([p[inner, 1], p[inner, 2] - G.offset], 1)) / r[inner]
    np.testing.assert_allclose(radial, -t0, rtol=1e-6)
    assert np.abs(wall[outer]).max() <= 1e-9 * t0  # the outer skin stays (round-off of r)
    rib = morph_field(mesh, G, "housing.carrier.rib_height")
    # the vertical nose rib's top edge over the plain nose moves up by the rib height
    bosses = [abs(p[:, 1] - y) < 0.5 * w + t0 + 1e-3 for y, w in zip(G.pinion_bearing_y, G.pinion_seat_width)]
    tip = (
        (np.abs(np.abs(p[:, 2]) - G.nose_outer_radius - G.rib_height) < 1e-9)
        & (np.abs(p[:, 0]) < 0.5 * G.rib_thickness + 1e-9)
        & ~bosses[0]
        & ~bosses[1]
        & (r > r_i + t0 + 1e-3)
        & (p[:, 1] < G.nose_end_y - G.flange_thickness - 1e-3)
    )
    assert tip.sum() >= 2
    np.testing.assert_allclose(rib[tip, 2], np.sign(p[tip, 2]) * G.rib_height, rtol=1e-9)
    assert np.abs(rib[tip][:, :2]).max() == 0.0
    for key in MORPH_KEYS:  # no inverted element at +-10 %, even on this coarse mesh
        u = morph_field(mesh, G, key)
        assert min(volume_ratios(mesh, morphed(mesh, u, h)).min() for h in (-0.1, 0.1)) > 0.0


def test_the_unperturbed_reanalysis_is_the_baseline_response():
    """Modes to the cut-off plus the residual of the loads: the Ritz reanalysis of the
    unperturbed matrices gives the baseline's coordinates exactly, and the bands carried by its
    basis map the same pressure."""
    cutoff = 600.0
    lam, phi, T = chain_basis(cutoff)
    K, M = chain()
    r = reanalysed_basis(T, LOADED, K, M, cutoff)
    np.testing.assert_allclose(r.frequencies_hz, np.sqrt(lam) / (2 * np.pi), rtol=1e-10)
    assert r.basis_map.shape == (T.shape[1], lam.size + LOADED.size)
    rng = np.random.default_rng(3)
    loads = rng.normal(size=(3, 3)) + 1j * rng.normal(size=(3, 3))
    f = np.array([100.0, 450.0, 900.0])
    base = basis_coordinates(basis_transfer(phi[LOADED].T, np.sqrt(lam) / (2 * np.pi), 0.02), f, loads)
    mine = basis_coordinates(basis_transfer(r.master_shapes, r.frequencies_hz, 0.02), f, loads) @ r.basis_map.T
    assert np.abs(mine - base).max() <= 1e-9 * np.abs(base).max()
    n_b = T.shape[1]
    band = {
        k: rng.normal(size=s) + 1j * rng.normal(size=s)
        for k, s in (("microphone_atv", (3, 20, n_b)), ("grid_atv", (1, 5, n_b)), ("surface_atv", (1, 7, n_b)))
    }
    band |= {"power_matrix": rng.normal(size=(1, n_b, n_b)), "normal_shapes": rng.normal(size=(7, n_b))}
    arrays = {
        "keys": np.array(["housing.wall_thickness"]),
        "factors": np.array([1.0]),
        "frequencies_hz_0": r.frequencies_hz,
        "master_shapes_0": r.master_shapes,
        "basis_map_0": r.basis_map,
    }
    cached = ChainInputs(modal_inputs={"damping_ratio": np.array(0.02)}, bands=[band])
    moved = reanalysed_inputs(cached, arrays, "housing.wall_thickness", 1.0)
    q = basis_coordinates(
        basis_transfer(moved.modal_inputs["master_shapes"], moved.modal_inputs["mode_frequencies_hz"], 0.02), f, loads
    )
    p_new = np.einsum("fmb,fb->fm", moved.bands[0]["microphone_atv"], q)
    p_old = np.einsum("fmb,fb->fm", band["microphone_atv"], base)
    assert np.abs(p_new - p_old).max() <= 1e-9 * np.abs(p_old).max()
    with pytest.raises(KeyError, match="no reanalysed housing"):
        reanalysed_inputs(cached, arrays, "housing.wall_thickness", 1.02)


def test_ritz_eigenvalues_are_exact_to_first_order():
    """Fox-Kapoor: the central difference of the Ritz eigenvalues at p = +-1e-4 is the analytic
    phi^T (dK - lambda dM) phi (1e-6); their error against the exact eigenvalues of the
    perturbed chain is of second order (halving p divides it by 4, within 3-5)."""
    lam, phi, T = chain_basis(600.0)
    n = lam.size
    (K1, M1), (K0, M0) = chain(p=1.0), chain()
    exact = eigenvalue_derivatives(phi, lam, K1 - K0, M1 - M0)
    e = 1e-4
    plus, minus = (ritz_modes(T, *chain(p=s))[0][:n] for s in (e, -e))
    assert np.abs(exact).max() > 1e-2 * lam.max()  # the parameter does move the modes
    np.testing.assert_allclose((plus - minus) / (2 * e), exact, rtol=1e-6, atol=1e-9 * np.abs(exact).max())
    errors = []
    for p in (0.2, 0.1):
        ritz = ritz_modes(T, *chain(p=p))[0][:n]
        full = scipy.linalg.eigh(*chain(p=p), eigvals_only=True)[:n]
        errors.append(np.abs(ritz / full - 1).max())
    assert errors[1] > 0.0 and 3.0 < errors[0] / errors[1] < 5.0


def test_the_recomputed_basis_is_turned_onto_the_stored_one():
    """Signs and a rotation within a repeated frequency are recovered; other modes are refused."""
    rng = np.random.default_rng(5)
    own = np.linalg.qr(rng.normal(size=(60, 5)))[0]
    c, s = np.cos(0.7), np.sin(0.7)
    R = np.diag([1.0, -1.0, 1.0, 1.0, -1.0])
    R[2:4, 2:4] = [[c, -s], [s, c]]  # modes 3 and 4 share a frequency
    np.testing.assert_allclose(basis_rotation(own, own @ R), R, atol=1e-12)
    with pytest.raises(ValueError, match="cannot reuse the band ATVs"):
        basis_rotation(own, own @ R + 1e-3 * rng.normal(size=own.shape))
