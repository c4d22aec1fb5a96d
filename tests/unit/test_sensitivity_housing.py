"""The housing parameters of the sensitivity study: the morphs of a coarse carrier mesh move what
they should (and nothing of the seats or the interface); on a mass-spring chain, the Ritz
reanalysis of the unperturbed structure is the baseline's modes-plus-residual response exactly
(and the band ATVs carried by its basis map give the same pressure), its eigenvalue derivatives
are the analytic phi^T (dK - lambda dM) phi, and its eigenvalue error is of second order, of
still second on the basis enriched with the perturbation's shapes but a hundredth of the plain
basis's (none for no perturbation). On the
tiny test housing the enriched reanalysis is within 0.5 % of full eigen-solves of the morphed
mesh at +-10 %, on the stored basis (written, read and checked against the skin basis).
The comparison with remeshing: bench_housing_reanalysis."""

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from axlewhine.case.evaluate import ChainInputs
from axlewhine.case.housing import housing_geometry
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.case.housing_reanalysis import reanalysed_inputs
from axlewhine.case.loading import load_yaml
from axlewhine.case.reanalysed_housings import check_stored_basis, reanalyse, skin_operators
from axlewhine.fem.eigen import modes_to_cutoff
from axlewhine.fem.reanalysis import eigenvalue_derivatives, enrichment, reanalysed_basis, ritz_modes
from axlewhine.housing.forced_response import basis_coordinates, basis_transfer
from axlewhine.housing.geometry import mesh_housing
from axlewhine.housing.modes import read_reduced_basis, response_basis, skin_basis_arrays, write_reduced_basis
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


def test_the_enrichment_is_of_the_perturbation():
    """No perturbation, no enrichment vector (the reanalysis stays the baseline's exactly);
    with one, mass-orthonormal vectors off the basis, and the Ritz eigenvalue error below a
    hundredth of the plain basis's, still of second order (halving p divides it by 3-5: the
    vectors hold the truncated modes' first-order share only statically)."""
    cutoff = 600.0
    lam, phi, T = chain_basis(cutoff)
    n = lam.size
    K0, M0 = chain()
    solve = scipy.linalg.cho_factor(K0)

    def apply(b):
        return scipy.linalg.cho_solve(solve, b)

    assert enrichment(apply, T, n, lam, LOADED, M0, 0.0 * K0, 0.0 * M0).shape == (len(K0), 0)
    errors = {}
    for p in (0.2, 0.1):
        K, M = chain(p=p)
        E = enrichment(apply, T, n, lam, LOADED, M0, K - K0, M - M0)
        assert E.shape[1] > 0
        np.testing.assert_allclose(E.T @ M0 @ E, np.eye(E.shape[1]), atol=1e-10)
        assert np.abs(T.T @ M0 @ E).max() <= 1e-10 * np.abs(T).max()
        full = scipy.linalg.eigh(K, M, eigvals_only=True)[:n]
        plain = ritz_modes(T, K, M)[0][:n]
        enriched = ritz_modes(np.hstack([T, E]), K, M)[0][:n]
        errors[p] = np.abs(enriched / full - 1).max()
        assert errors[p] < 1e-2 * np.abs(plain / full - 1).max()
    assert 3.0 < errors[0.2] / errors[0.1] < 5.0


@pytest.fixture(scope="module")
def tiny_basis(mesh):
    """The tiny housing's FE model and its response basis to 3 kHz."""
    model = housing_fe_model(mesh, CONFIG)
    return model, response_basis(model, 3000.0, 0.02)


@pytest.mark.slow
def test_the_stored_basis_reanalysis_is_within_half_a_percent(tiny_basis, tmp_path):
    """Criterion (session 8, kept): the first ten reanalysed frequencies within 0.5 % of a full
    eigen-solve of the same morphed mesh at +-10 %, both keys; the stored reduced basis is
    read back and checked against the skin basis (a mismatched one is refused)."""
    model, basis = tiny_basis
    write_reduced_basis(tmp_path / "basis.npy", basis)
    T = read_reduced_basis(tmp_path / "basis.npy")
    stored = skin_basis_arrays(model, basis)
    P = skin_operators(model)[0]
    check_stored_basis(P, T, stored)
    with pytest.raises(ValueError, match="cannot reuse the band ATVs"):
        check_stored_basis(P, T, stored | {"shapes": stored["shapes"] * (1.0 + 1e-9)})
    params = {**CONFIG, "housing": {**CONFIG["housing"], "response_cutoff_hz": 3000.0}}
    arrays, summary = reanalyse(params, model, T, basis.modes.omega_squared, MORPH_KEYS, [0.1])
    for e, row in enumerate(summary):
        moved = housing_fe_model(morphed(model.mesh, morph_field(model.mesh, G, row["key"]), row["factor"] - 1), CONFIG)
        full = modes_to_cutoff(moved.K, moved.M, n_modes=10).frequencies_hz
        error = np.abs(arrays[f"frequencies_hz_{e}"][:10] / full - 1).max()
        assert error <= 5e-3, (row["key"], row["factor"], error)


@pytest.mark.slow
def test_a_morph_that_inverts_an_element_stops_the_reanalysis(tiny_basis, tmp_path):
    """A step whose morph turns an element inside out stops the job with the key, the factor and
    the volume ratio, also when its model is assembled on the second thread beside the entry
    before (the third entry here)."""
    model, basis = tiny_basis
    write_reduced_basis(tmp_path / "basis.npy", basis)
    T = read_reduced_basis(tmp_path / "basis.npy")
    params = {**CONFIG, "housing": {**CONFIG["housing"], "response_cutoff_hz": 3000.0}}
    with pytest.raises(ValueError, match=r"housing.wall_thickness x -0.5: the morph inverts an element"):
        reanalyse(params, model, T, basis.modes.omega_squared, ("housing.wall_thickness",), [0.1, 1.5])
