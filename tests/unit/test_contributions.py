"""Transfer-path, modal and panel contributions sum to their totals (complex, 1e-9)."""

import numpy as np

from axlewhine.acoustics.contributions import (
    complex_projections,
    modal_parts,
    panel_powers,
    quadratic_shares,
    vertex_areas,
)
from axlewhine.acoustics.modal_response import modal_pressure
from axlewhine.housing.forced_response import basis_coordinates, basis_output, basis_transfer, housing_loads
from axlewhine.housing.panels import PANELS, skin_panels
from axlewhine.housing.transfer_paths import PATHS, path_forces

RNG = np.random.default_rng(20)


def crandn(*shape):
    return RNG.standard_normal(shape) + 1j * RNG.standard_normal(shape)


def housing(n_modes=7, n_out=3):
    """A random modal housing: modes at the 24 seat loads, nose outputs and residuals."""
    transfer = basis_transfer(RNG.standard_normal((n_modes, 24)), np.linspace(300.0, 2500.0, n_modes), 0.02)
    return transfer, RNG.standard_normal((n_modes, n_out)), RNG.standard_normal((n_out, 24)) * 1e-9


def test_paths_sum_to_the_total_in_nose_acceleration_and_sound_power():
    """16 paths (12 bearing x direction forces, 4 bearings' moments): their complex nose
    accelerations and microphone pressures sum to the whole; their shares sum to one (1e-9)."""
    n_l = 9
    f = np.linspace(200.0, 2400.0, n_l)
    forces = crandn(n_l, 4, 6)
    transfer, nose, residual = housing()
    parts = path_forces(forces)
    assert parts.shape == (len(PATHS), n_l, 4, 6) and len(PATHS) == 16
    np.testing.assert_allclose(parts.sum(axis=0), forces, rtol=0, atol=1e-12)
    coords = basis_coordinates(transfer, f, housing_loads(forces))
    path_coords = np.stack([basis_coordinates(transfer, f, housing_loads(p)) for p in parts])
    acc = basis_output(coords, nose, residual)
    path_acc = np.stack([basis_output(c, nose, residual) for c in path_coords])
    np.testing.assert_allclose(path_acc.sum(axis=0), acc, rtol=1e-9, atol=1e-9 * np.abs(acc).max())
    np.testing.assert_allclose(quadratic_shares(path_acc, acc).sum(axis=0), 1.0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(complex_projections(path_acc, acc).sum(axis=0), np.linalg.norm(acc, axis=1),
                               rtol=1e-9)
    atv = crandn(n_l, 20, coords.shape[1])
    w = 2j * np.pi * f[:, None]
    p = modal_pressure(atv, w * coords)
    path_p = np.stack([modal_pressure(atv, w * c) for c in path_coords])
    np.testing.assert_allclose(path_p.sum(axis=0), p, rtol=1e-9, atol=1e-9 * np.abs(p).max())
    shares = quadratic_shares(path_p, p)
    np.testing.assert_allclose(shares.sum(axis=0), 1.0, rtol=0, atol=1e-9)
    # a single path's share is its own power when it is alone
    only = np.zeros_like(forces)
    only[:, 2, 1] = forces[:, 2, 1]
    c_only = basis_coordinates(transfer, f, housing_loads(only))
    s_only = quadratic_shares(np.stack([modal_pressure(atv, w * c) for c in
                                        [basis_coordinates(transfer, f, housing_loads(x)) for x in path_forces(only)]]))
    np.testing.assert_allclose(s_only[PATHS.index("bearing3_axial")], 1.0, rtol=1e-12)
    assert np.allclose(c_only[:, :7], path_coords[PATHS.index("bearing3_axial"), :, :7])


def test_modal_contributions_sum_to_the_total_and_one_mode_is_the_whole():
    n_l, n_modes = 6, 5
    atv = crandn(n_l, 20, n_modes + 24)
    v = crandn(n_l, n_modes + 24)
    groups = [np.array([j]) for j in range(n_modes)] + [np.arange(n_modes, n_modes + 24)]
    parts = modal_parts(atv, v, groups)
    p = modal_pressure(atv, v)
    np.testing.assert_allclose(parts.sum(axis=0), p, rtol=1e-9, atol=1e-9 * np.abs(p).max())
    np.testing.assert_allclose(quadratic_shares(parts, p).sum(axis=0), 1.0, rtol=0, atol=1e-9)
    # a single-mode housing (one basis coordinate): its modal contribution is the whole
    one = modal_parts(atv[:, :, :1], v[:, :1], [np.array([0])])
    np.testing.assert_allclose(one[0], modal_pressure(atv[:, :, :1], v[:, :1]), rtol=1e-12)
    np.testing.assert_allclose(quadratic_shares(one), 1.0, rtol=1e-12)


def test_panel_powers_sum_to_the_skin_intensity_power():
    """Panels of a box-like carrier skin: each named panel is found, and the panel powers sum
    to the whole skin's 1/2 Re(p conj v) A (1e-9)."""
    # points on: the nose (+y, near the pinion axis), bowl front/back, an end wall, a tube
    offset, cx, half, r_out, nose_r, t_end = 0.04, 0.015, 0.11, 0.209, 0.075, 0.02
    pts = np.array([
        [0.0, 0.35, 0.0],                      # nose
        [0.05, 0.15, offset + 0.14],           # bowl front
        [0.0, -0.209, offset],                 # cover (rear)
        [cx + half + t_end, 0.05, offset],     # end wall
        [cx + half + t_end + 0.1, 0.0, offset + 0.045],   # tube
    ])
    labels = skin_panels(pts, offset=offset, bowl_centre_x=cx, bowl_half_length=half,
                         bowl_outer_radius=r_out, nose_radius=nose_r, end_wall_thickness=t_end)
    assert [PANELS[k] for k in labels] == ["nose", "bowl", "cover", "ribs", "tubes"]
    # a closed octahedron: lumped areas sum to the surface area; panel powers to the total
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    tri = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    areas = vertex_areas(v, tri)
    np.testing.assert_allclose(areas.sum(), 8 * np.sqrt(3) / 2, rtol=1e-12)
    p, vn = crandn(6), crandn(6)
    lab = np.array([0, 0, 1, 2, 3, 4])
    panels = panel_powers(p, vn, areas, lab, len(PANELS))
    np.testing.assert_allclose(panels.sum(), np.sum(0.5 * np.real(p * np.conj(vn)) * areas), rtol=1e-9)
