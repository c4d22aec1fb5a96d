"""Timoshenko shaft element: exact statics, rigid-body invariants, closed-form frequencies.

References without FE: pinned-pinned from the characteristic quartic of mode k = n pi / L
(spinning or not), free-free from the exact transfer matrix of the Timoshenko equations
(state w, psi, M, Q), its exponential over the length and roots of the free-end determinant.
"""

from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla
import yaml
from scipy.optimize import brentq

from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.fem.beam3d import circular_section
from axlewhine.shafts.propeller import TubeSection, assemble_propeller_shaft
from axlewhine.shafts.timoshenko import timoshenko_element
from axlewhine.shafts.whirl import campbell, whirl_modes

CONFIG = Path(__file__).resolve().parents[2] / "config" / "config.yaml"


def beam_constants(outer_radius, wall_thickness, density, youngs_modulus, poisson_ratio):
    sec = circular_section(2 * outer_radius, 2 * (outer_radius - wall_thickness), poisson_ratio)
    kga = sec.shear_coefficient * youngs_modulus / (2 * (1 + poisson_ratio)) * sec.area
    return dict(EI=youngs_modulus * sec.second_moment, kGA=kga, rhoA=density * sec.area,
                rhoI=density * sec.second_moment, rhoIp=density * sec.polar_moment)


def pinned_pinned_hz(length, n, c, spin=0.0, euler=False):
    """Mode n (1, 2, ...) of the pinned-pinned beam; returns (forward, backward) [Hz].

    Complex coordinate w = z + i x: the positive root whirls forward (z towards x, with the
    spin about +y), the negative root backward.
    """
    k = n * np.pi / length
    if euler:
        f = np.sqrt(c["EI"] * k**4 / c["rhoA"]) / (2 * np.pi)
        return f, f
    a, b, cc, d, e = c["kGA"] * k**2, c["rhoA"], c["EI"] * k**2 + c["kGA"], c["rhoI"], \
        c["rhoIp"] * spin
    roots = np.roots([b * d, -b * e, -(a * d + b * cc), a * e, c["EI"] * c["kGA"] * k**4])
    roots = roots[np.abs(roots.imag) < 1e-6 * np.abs(roots).max()].real
    return roots[roots > 0].min() / (2 * np.pi), -roots[roots < 0].max() / (2 * np.pi)


def free_free_hz(length, c, n_modes):
    """Lowest n_modes elastic free-free frequencies [Hz] from the exact transfer matrix."""
    L = length
    phi = 12 * c["EI"] / (c["kGA"] * L**2)

    def det(omega):
        r = c["rhoI"] * omega**2 * L**2 / c["EI"]
        a = c["rhoA"] * omega**2 * L**4 / c["EI"]
        A = np.array([[0, 1, 0, phi / 12], [0, 0, 1, 0], [0, -r, 0, -1], [-a, 0, 0, 0]])
        lam, V = np.linalg.eig(A)  # distinct roots +-a, +-ib: expm(A) by diagonalisation
        T = ((V * np.exp(lam)) @ np.linalg.inv(V)).real
        return np.linalg.det(T[2:4, 0:2])

    # Euler-Bernoulli free-free roots beta L = 4.730, 7.853, ... bound the Timoshenko ones
    w_eb = (np.array([4.730, 7.853, 10.996, 14.137, 17.279, 20.420])[:n_modes] ** 2
            * np.sqrt(c["EI"] / (c["rhoA"] * L**4)))
    grid = np.linspace(0.05 * w_eb[0], 1.05 * w_eb[-1], 400)
    vals = np.array([det(w) for w in grid])
    idx = np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]
    roots = [brentq(det, grid[i], grid[i + 1], xtol=1e-12 * grid[i + 1]) for i in idx]
    if len(roots) < n_modes:
        raise RuntimeError(f"found {len(roots)} free-free roots, wanted {n_modes}")
    return np.array(roots[:n_modes]) / (2 * np.pi)


# A stubby thin tube (L / r_o = 10.5): shear and rotary inertia change the modes by 10-110 %.
TUBE = dict(outer_radius=0.038, wall_thickness=0.002, density=7850.0, youngs_modulus=2.1e11,
            poisson_ratio=0.3)
LENGTH = 0.4


def plane_matrices(n_el):
    """One bending plane (z, th_x) of the free uniform beam: the planes decouple at rest."""
    sh = assemble_propeller_shaft([TubeSection(length=LENGTH, **TUBE)], max_element_length=LENGTH / n_el)
    idx = np.r_[np.arange(sh.n_nodes) * 4 + 1, np.arange(sh.n_nodes) * 4 + 2]
    return sh.M[np.ix_(idx, idx)], sh.K[np.ix_(idx, idx)], sh.n_nodes


def fe_free_free(n_el, n_modes):
    M, K, _ = plane_matrices(n_el)
    lam = sla.eigh(K, M, eigvals_only=True)
    assert np.all(np.abs(lam[:2]) < 1e-6 * lam[2])  # two rigid-body modes per plane
    return np.sqrt(lam[2:2 + n_modes]) / (2 * np.pi)


def fe_pinned_pinned(n_el, n_modes):
    M, K, n = plane_matrices(n_el)
    keep = np.r_[1:n - 1, n:2 * n]  # z = 0 at both end nodes, rotations free
    lam = sla.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)], eigvals_only=True)
    return np.sqrt(lam[:n_modes]) / (2 * np.pi)


def test_stiffness_matches_closed_form_timoshenko_matrix():
    """Przemieniecki's Timoshenko beam stiffness with phi = 12 EI / (kappa G A L²)."""
    L = 0.1
    e = timoshenko_element(L, **TUBE)
    c = beam_constants(**TUBE)
    phi = 12 * c["EI"] / (c["kGA"] * L**2)
    k = c["EI"] / ((1 + phi) * L**3) * np.array(
        [[12, 6 * L, -12, 6 * L], [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
         [-12, -6 * L, 12, -6 * L], [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2]])
    plane1 = [1, 2, 5, 6]  # (z, th_x) with dz/dy = th_x
    np.testing.assert_allclose(e.K[np.ix_(plane1, plane1)], k, rtol=1e-12, atol=1e-9 * k.max())
    plane2 = [0, 3, 4, 7]  # (x, th_z) with dx/dy = -th_z
    flip = np.diag([1, -1, 1, -1])
    np.testing.assert_allclose(e.K[np.ix_(plane2, plane2)], flip @ k @ flip, rtol=1e-12,
                               atol=1e-9 * k.max())


def test_rigid_body_invariants():
    L = 0.1
    e = timoshenko_element(L, **TUBE)
    c = beam_constants(**TUBE)
    translate_x = np.array([1, 0, 0, 0, 1, 0, 0, 0.0])
    tilt_x = np.array([0, -L / 2, 1, 0, 0, L / 2, 1, 0])  # rotation about x through mid-span
    tilt_z = np.array([L / 2, 0, 0, 1, -L / 2, 0, 0, 1])  # rotation about z: dx/dy = -th_z
    for q in (translate_x, tilt_x, tilt_z):
        assert np.abs(e.K @ q).max() < 1e-9 * np.abs(e.K).max()
    assert translate_x @ e.M @ translate_x == pytest.approx(c["rhoA"] * L, rel=1e-12)
    # rigid tilt: translational part rhoA L³/12 plus rotary part rhoI L
    assert tilt_x @ e.M @ tilt_x == pytest.approx(c["rhoA"] * L**3 / 12 + c["rhoI"] * L,
                                                  rel=1e-12)
    # gyroscopic coupling of the rigid tilts is the polar inertia, skew
    assert tilt_x @ e.G @ tilt_z == pytest.approx(-c["rhoIp"] * L, rel=1e-12)
    np.testing.assert_allclose(e.G, -e.G.T, atol=0.0)
    assert np.all(np.linalg.eigvalsh(e.M) > 0)


def test_bad_element_input_raises():
    with pytest.raises(ValueError, match="wall_thickness"):
        timoshenko_element(0.1, 0.02, 0.03, 7850.0, 2.1e11, 0.3)
    with pytest.raises(ValueError, match="density"):
        timoshenko_element(0.1, 0.02, 0.002, -7850.0, 2.1e11, 0.3)
    solid = timoshenko_element(0.1, 0.02, 0.02, 7850.0, 2.1e11, 0.3)  # t = r_o: solid shaft
    assert np.trace(solid.M[:2, :2]) > 0


def test_pinned_pinned_frequencies_and_convergence():
    c = beam_constants(**TUBE)
    exact = np.array([pinned_pinned_hz(LENGTH, n, c)[0] for n in range(1, 5)])
    euler = np.array([pinned_pinned_hz(LENGTH, n, c, euler=True)[0] for n in range(1, 5)])
    assert np.all(euler / exact - 1 > 0.1)  # the test discriminates Timoshenko from Euler
    errors = {n: np.abs(fe_pinned_pinned(n, 4) / exact - 1) for n in (8, 16, 32)}
    assert errors[32].max() < 5e-3
    # Nelson's interpolation turns linear as the element shear parameter phi_e ~ 1/h² grows,
    # so the consistent-mass frequencies converge as h²
    h = 1.0 / np.array([8, 16, 32])
    slope = np.polyfit(np.log(h), np.log([errors[n][2] for n in (8, 16, 32)]), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.15)
    assert all(np.all(fe_pinned_pinned(n, 4) >= exact) for n in (8, 16))  # upper bounds


def test_free_free_frequencies_and_convergence():
    c = beam_constants(**TUBE)
    exact = free_free_hz(LENGTH, c, 4)
    errors = {n: np.abs(fe_free_free(n, 4) / exact - 1) for n in (8, 16, 32)}
    assert errors[32].max() < 5e-3
    h = 1.0 / np.array([8, 16, 32])
    slope = np.polyfit(np.log(h), np.log([errors[n][1] for n in (8, 16, 32)]), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.2)


def test_whirl_split_matches_spinning_pinned_pinned_closed_form():
    """Forward and backward whirl of a spinning pinned-pinned tube vs the exact quartic."""
    c = beam_constants(**TUBE)
    n_el = 20
    sh = assemble_propeller_shaft([TubeSection(length=LENGTH, **TUBE)], max_element_length=LENGTH / n_el)
    ends = np.r_[sh.node_dofs(0)[:2], sh.node_dofs(-1)[:2]]  # x = z = 0 at both ends
    keep = np.setdiff1d(np.arange(sh.M.shape[0]), ends)
    sub = [A[np.ix_(keep, keep)] for A in (sh.M, sh.K, sh.G)]
    position = {d: i for i, d in enumerate(keep)}
    x_dofs = [position[4 * i] for i in range(1, sh.n_nodes - 1)]
    z_dofs = [position[4 * i + 1] for i in range(1, sh.n_nodes - 1)]
    speeds_rpm = np.array([0.0, 40000.0, 80000.0])
    freqs, whirl = campbell(*sub, speeds_rpm, x_dofs, z_dofs, n_modes=4)
    for i, rpm in enumerate(speeds_rpm[1:], start=1):
        for mode in (1, 2):
            fwd, bwd = pinned_pinned_hz(LENGTH, mode, c, spin=rpm * np.pi / 30)
            pair = freqs[i, 2 * mode - 2:2 * mode]
            assert bwd < fwd and (fwd - bwd) / fwd > 0.01  # a real split at this speed
            assert pair[0] == pytest.approx(bwd, rel=5e-3)
            assert pair[1] == pytest.approx(fwd, rel=5e-3)
            assert pair[1] - pair[0] == pytest.approx(fwd - bwd, rel=0.03)
            np.testing.assert_array_equal(whirl[i, 2 * mode - 2:2 * mode], [-1, 1])
    # at rest the pairs coincide; with speed forward rises and backward falls
    np.testing.assert_allclose(freqs[0, 0::2], freqs[0, 1::2], rtol=1e-9)
    assert np.all(np.diff(freqs[:, 1::2], axis=0) > 0)
    assert np.all(np.diff(freqs[:, 0::2], axis=0) < 0)


def test_propeller_shaft_mesh_convergence_at_default_element_length():
    """Table 6.2 shaft on U-joint springs, 3000 rpm: whirl frequencies below 2 kHz."""
    cfg = yaml.safe_load(CONFIG.read_text())["propeller_shaft"]
    k = cfg["coupling_stiffness"]

    def below_2khz(element_length=None):
        kwargs = {} if element_length is None else {"max_element_length": element_length}
        sh = assemble_propeller_shaft(tube_sections(cfg["sections"]), joint_stiffness=k,
                            far_end_stiffness=k, **kwargs)
        n = np.arange(sh.n_nodes)
        f = whirl_modes(sh.M, sh.K, sh.G, 100 * np.pi, 4 * n, 4 * n + 1).frequencies_hz
        return f[:8]

    fine = below_2khz(0.0125)
    assert fine[-1] < 2000.0
    errors = [np.abs(below_2khz(h) / fine - 1).max() for h in (0.1, 0.05)]
    assert np.abs(below_2khz() / fine - 1).max() < 1e-3  # default 0.025 m
    assert np.log2(errors[0] / errors[1]) > 1.8  # h² or better in this range
