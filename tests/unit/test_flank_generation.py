"""Gear and conjugate pinion flanks: unit normals, equation of meshing, limits."""

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.gear_flank import gear_flank_grid, gear_generator
from axlewhine.gears.pinion_flank import limit_pressure_angle, meshing_residual, pinion_flank_grid, pinion_generator
from axlewhine.gears.pitch_cone import pitch_cone_mesh

with open("config/config.yaml") as fh:
    GEAR_SETS = yaml.safe_load(fh)["gear_sets"]


def blank(name="A", method="face_milled", pitch_apexes="beyond"):
    return hypoid_blank(GEAR_SETS[name], method=method, pitch_apexes=pitch_apexes)


def fd_normals(grid):
    """Normals of the grid from central differences of its points (independent of the model)."""
    p = grid.points
    n = np.cross(p[2:, 1:-1] - p[:-2, 1:-1], p[1:-1, 2:] - p[1:-1, :-2])
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


@pytest.mark.parametrize("name,method", [("A", "face_milled"), ("A", "face_hobbed"),
                                         ("B", "face_milled"), ("B", "face_hobbed")])
def test_normals_are_unit_and_normal_to_the_flank(name, method):
    b = blank(name, method)
    for grid in (gear_flank_grid(b, "convex"), pinion_flank_grid(b, "concave")):
        assert np.abs(np.linalg.norm(grid.normals, axis=-1) - 1.0).max() < 1e-14
        dots = np.abs(np.sum(fd_normals(grid) * grid.normals[1:-1, 1:-1], axis=-1))
        assert np.abs(dots - 1.0).max() < 1e-5        # O(h^2) of the grid spacing


@pytest.mark.parametrize("name,side", [("A", "concave"), ("B", "concave"), ("B", "convex")])
def test_equation_of_meshing_holds_at_every_pinion_point(name, side):
    b = blank(name)
    grid = pinion_flank_grid(b, side)
    phi2, _, _ = pinion_generator(b, side).contact_angle(grid.params)
    phi1 = phi2 / b.ratio
    v = np.linalg.norm(b.sliding_velocity(grid.points), axis=-1).max()
    assert np.abs(meshing_residual(b, grid.points, grid.normals, phi1)).max() < 1e-14 * max(v, 1)
    # with normals from the pinion points alone (the envelope is tangent to the gear flank)
    gen = pinion_generator(b, side)
    d = [np.array([1e-6, 0.0]), np.array([0.0, 1e-6])]
    tang = [gen.points(grid.params + h) - gen.points(grid.params - h) for h in d]
    n = np.cross(*tang)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    assert np.abs(meshing_residual(b, grid.points, n, phi1)).max() < 1e-9


@pytest.mark.parametrize("direction,side", [("drive", "convex"), ("coast", "concave")])
def test_gear_flank_at_mean_point_matches_pitch_cone_line_of_action(direction, side):
    g = GEAR_SETS["A"]
    pc = pitch_cone_mesh(g["offset"], g["gear"]["pitch_radius"], g["pinion"]["pitch_angle"],
                         g["gear"]["pitch_angle"], g["pinion"]["spiral_angle"],
                         np.radians(g["pressure_angle_concave_deg"]),
                         np.radians(g["pressure_angle_convex_deg"]), "left", direction)
    r, n = gear_generator(blank(), side).surface(np.zeros((1, 2)))
    np.testing.assert_allclose(r[0], pc.point, atol=1e-12)
    # line of action from the pinion into the gear = -(gear outward normal); the rounded table
    # spiral angles differ from the exact-ratio sliding direction by ~4.5 deg
    assert np.degrees(np.arccos(-n[0] @ pc.line_of_action)) < 5.0


def test_spiral_bevel_limit_rolls_at_the_mean_point():
    """E = 0 (gear set B): no sliding at R, both apexes at the axes' crossing, R on the pinion."""
    b = blank("B")
    assert np.linalg.norm(b.sliding_velocity(b.mean_point)) < 1e-5   # table angles: sum 3e-7 off
    np.testing.assert_allclose(b.pinion_cone().apex, 0.0, atol=1e-7)
    np.testing.assert_allclose(b.gear_cone().apex, 0.0, atol=1e-6)
    r, n = pinion_generator(b, "concave").surface(np.zeros((1, 2)))
    np.testing.assert_allclose(r[0], b.mean_point, atol=2e-6)


def spur_blank(method="face_milled"):
    """Zero spiral, near-cylindrical blanks (cone distance 40 m), straight cutter: a spur pair.

    Short gear addendum (long-addendum pinion) so that the 10-tooth pinion is not undercut."""
    n1, n2, r_g, cone = 10, 43, 0.168, 40.0
    g_g, g_p = np.arcsin(r_g / cone), np.arcsin(r_g * n1 / n2 / cone)
    return HypoidBlank(pinion_teeth=n1, gear_teeth=n2, offset=0.0, gear_pitch_radius=r_g,
                       pinion_pitch_angle=g_p, gear_pitch_angle=g_g, gear_spiral_angle=0.0,
                       pinion_face_width=0.03, gear_face_width=0.03,
                       pressure_angle_concave=np.radians(20.0),
                       pressure_angle_convex=np.radians(20.0), method=method,
                       cutter_radius=1.0e4, working_depth=0.009, gear_addendum=0.002,
                       shaft_angle=g_g + g_p)


def test_spur_limit_pinion_profile_is_an_involute_of_the_base_circle():
    b = spur_blank()
    grid = pinion_flank_grid(b, "concave", n_l=5, n_h=9)
    r_p = b.gear_pitch_radius * b.ratio
    # every flank normal is tangent to the base circle r_b = r_p cos(alpha) about the pinion axis
    p, n = grid.points, grid.normals
    n_t = n - n[..., 1:2] * np.array([0.0, 1.0, 0.0])
    arm = np.abs(np.cross(p, n_t)[..., 1]) / np.linalg.norm(n_t, axis=-1)
    np.testing.assert_allclose(arm, r_p * np.cos(np.radians(20.0)), rtol=2e-3)
    # straight teeth: normals do not turn along the face width
    assert np.abs(n[0] - n[-1]).max() < 2e-3


def test_flank_vtu_round_trip(tmp_path):
    import meshio

    from axlewhine.gears.flank_vtu import write_flank_vtu
    grid = gear_flank_grid(blank(), "convex", n_l=5, n_h=4)
    write_flank_vtu(tmp_path / "gear.vtu", grid, {"pattern": np.ones((5, 4))})
    mesh = meshio.read(tmp_path / "gear.vtu")
    np.testing.assert_allclose(mesh.points, grid.points.reshape(-1, 3), atol=1e-15)
    assert mesh.cells_dict["quad"].shape == (12, 4)
    np.testing.assert_allclose(mesh.point_data["normal"], grid.normals.reshape(-1, 3), atol=1e-15)


def test_limit_normal_lies_in_the_pitch_plane_for_zero_offset():
    """Spiral bevel: the meshing roots merge (ratio -> 1) as the pressure angle goes to 0."""
    import dataclasses
    ratios = [pinion_generator(dataclasses.replace(blank("B"), pressure_angle_concave=np.radians(d)),
                               "concave").limit_ratio(np.zeros((1, 2)))[0] for d in (20.0, 5.0, 0.5)]
    assert ratios[0] < ratios[1] < ratios[2] and ratios[2] > 0.999


def test_coast_flank_near_the_limit_normal_is_rejected():
    """Gear set A on eq 2.2's branch: the 23 deg coast normal is 1.8 deg off the limit normal."""
    with pytest.raises(ValueError, match="limit normal.*pitch_apexes = 'crossing'"):
        pinion_flank_grid(blank("A"), "convex")


@pytest.mark.parametrize("change", [{"pressure_angle_convex": np.radians(10.0)},
                                    {"pressure_angle_convex": np.radians(16.0)},
                                    {"pressure_angle_convex": np.radians(30.0)},
                                    {"cutter_radius": 0.06}, {"cutter_radius": 0.4}])
def test_no_coast_pressure_angle_or_cutter_rescues_eq_2_2_branch(change):
    """Beyond R the limit normal (24.8 deg) spoils the coast flank whatever its pressure angle or
    cutter radius: each stops with a message naming the pitch-cone choice."""
    import dataclasses
    with pytest.raises(ValueError, match="pitch_apexes = 'crossing'"):
        pinion_flank_grid(dataclasses.replace(blank("A"), **change), "convex", n_l=7, n_h=5)


def closed_form_limit_angle(b):
    """Limit pressure angle of the concave pinion flank from the cone data alone [rad].

    Crossing branch (s = +1): the limit pressure angle of ISO 23509:2016 (bevel and hypoid gear
    geometry, pitch-cone parameters), ``alpha_lim = -atan(tan(d1) tan(d2) / cos(zeta_mp)
    (R_m1 sin(b_m1) - R_m2 sin(b_m2)) / (R_m1 tan(d1) + R_m2 tan(d2)))``, an independent published
    closed form. Beyond branch (s = -1): the same from n . K = 0 (K = w1 x v2 - w2 x v1 in the
    pitch plane) with both apexes beyond R, which flips the sign of the R_m2 terms. Here d are
    the pitch angles in (0, pi/2), zeta the angle between the generators, b the spiral angles
    of the lengthwise tangent (the sliding direction at R) from them."""
    r = b.mean_point
    t = b.sliding_velocity(r) / np.linalg.norm(b.sliding_velocity(r))
    pc, gc = b.pinion_cone(), b.gear_cone()
    e1, e2 = (r - pc.apex) / pc.mean_cone_distance, (r - gc.apex) / gc.mean_cone_distance
    b1, b2 = np.arccos(abs(e1 @ t)), np.arccos(abs(e2 @ t))
    zeta = np.arccos(abs(e1 @ e2))
    d1, d2 = (min(c.angle, np.pi - c.angle) for c in (pc, gc))
    a1, a2 = pc.mean_cone_distance, gc.mean_cone_distance
    s = 1.0 if b.pitch_apexes == "crossing" else -1.0
    return -np.arctan(np.tan(d1) * np.tan(d2) * (a1 * np.sin(b1) - s * a2 * np.sin(b2))
                      / (np.cos(zeta) * (a2 * np.tan(d2) + s * a1 * np.tan(d1))))


@pytest.mark.parametrize("apexes,expected_deg", [("beyond", 24.76), ("crossing", 1.18)])
def test_limit_pressure_angle_of_both_pitch_cone_branches(apexes, expected_deg):
    """The limit normal at R: ISO 23509's closed form from the cone data (crossing branch), the
    merged roots of the equation of meshing at that pressure angle, and its distance from the
    pitch plane on each branch (set A's 23 deg coast flank is 1.8 deg from it beyond R)."""
    import dataclasses
    b = blank("A", pitch_apexes=apexes)
    alpha = limit_pressure_angle(b, "convex")
    assert limit_pressure_angle(b, "concave") == pytest.approx(-alpha, abs=1e-12)
    assert -alpha == pytest.approx(closed_form_limit_angle(b), abs=1e-10)
    assert np.degrees(alpha) == pytest.approx(expected_deg, abs=0.01)
    at_limit = dataclasses.replace(b, pressure_angle_convex=alpha)
    assert pinion_generator(at_limit, "convex").limit_ratio(np.zeros((1, 2)))[0] == pytest.approx(
        1.0, abs=1e-12)


def test_crossing_branch_apexes_and_radii():
    """Gleason layout of set A: the table's pitch radii and pinion pitch angle at R, both
    apexes within 10 mm of the crossing point, the gear pitch angle within 0.15 deg of the table."""
    b = blank("A", pitch_apexes="crossing")
    r, g = b.mean_point, GEAR_SETS["A"]
    assert np.hypot(r[0], r[2]) == pytest.approx(g["pinion"]["pitch_radius"], abs=1e-12)
    assert np.hypot(r[1], r[2] - b.offset) == pytest.approx(g["gear"]["pitch_radius"], abs=1e-12)
    pc, gc = b.pinion_cone(), b.gear_cone()
    assert pc.angle == pytest.approx(g["pinion"]["pitch_angle"], abs=1e-12)
    assert abs(np.degrees(gc.angle - g["gear"]["pitch_angle"])) < 0.15
    assert np.linalg.norm(pc.apex) < 0.01
    assert np.linalg.norm(gc.apex - b.gear_axis_point) < 0.01
    # eq 2.2's branch: the apexes beyond R, the gear cone of internal type
    beyond = blank("A")
    assert beyond.pinion_cone().apex[1] > r[1] and beyond.gear_cone().angle > np.pi / 2


def shape_operator_curvatures(grid):
    """Principal curvatures [1/m] of a flank grid from its points and normals (differences)."""
    p, n = grid.points, grid.normals
    dp = [np.gradient(p, axis=k) for k in (0, 1)]
    dn = [np.gradient(n, axis=k) for k in (0, 1)]
    first = np.stack([np.stack([np.sum(a * b, -1) for b in dp], -1) for a in dp], -2)
    second = -np.stack([np.stack([np.sum(a * b, -1) for b in dn], -1) for a in dp], -2)
    second = 0.5 * (second + np.swapaxes(second, -1, -2))
    return np.real(np.linalg.eigvals(np.linalg.solve(first, second)))   # shape operator I^-1 II


@pytest.mark.parametrize("method", ["face_milled", "face_hobbed"])
@pytest.mark.parametrize("side", ["concave", "convex"])
def test_gleason_layout_pinion_flanks_are_regular(method, side):
    """Set A, crossing branch, drive and coast: the equation of meshing holds at every pinion
    point, and the envelope map (gear surface parameters -> pinion flank) has a Jacobian of one
    sign well away from 0 with finite principal curvatures (no edge of regression)."""
    b = blank("A", method, "crossing")
    gen = pinion_generator(b, side)
    grid = pinion_flank_grid(b, side)
    phi2 = gen.contact_angle(grid.params)[0]
    assert np.abs(meshing_residual(b, grid.points, grid.normals, phi2 / b.ratio)).max() < 1e-15
    assert gen.limit_ratio(grid.params).max() < 0.7
    steps = (np.array([1e-6, 0.0]), np.array([0.0, 1e-7]))
    dp = [(gen.points(grid.params + h) - gen.points(grid.params - h)) / (2 * h.sum())
          for h in steps]
    dg = [(gen.gear.points(grid.params + h) - gen.gear.points(grid.params - h)) / (2 * h.sum())
          for h in steps]
    _, n_g = gen.gear.surface(grid.params)
    jac = (np.sum(np.cross(*dp) * grid.normals, -1) / np.sum(np.cross(*dg) * n_g, -1))
    assert np.all(jac < 0) and 0.5 < np.abs(jac).min() and np.abs(jac).max() < 4.0
    kappa = shape_operator_curvatures(grid)[1:-1, 1:-1]
    assert np.abs(kappa).max() < 100.0          # radii of curvature > 10 mm everywhere


@pytest.mark.parametrize("method", ["face_milled", "face_hobbed"])
def test_depth_taper_and_lengthwise_curve(method):
    """Face milling: tapered depth, circular lengthwise curve of the cutter radius; face hobbing:
    uniform depth; both: the crown-gear tooth has the design spiral angle at the mean point."""
    b = blank("B", method)
    grid = gear_flank_grid(b, "convex", n_l=5, n_h=3)
    depth = grid.height[:, -1] - grid.height[:, 0]
    if method == "face_milled":
        np.testing.assert_allclose(depth / grid.cone_distance[:, 0], depth[2] / grid.cone_distance[2, 0])
    else:
        np.testing.assert_allclose(depth, depth[2], rtol=1e-12)
    gen = gear_generator(b, "convex")
    th = np.linspace(-0.2, 0.2, 401)
    pitch_line = gen.crown(np.stack([np.zeros_like(th), th], axis=-1))[0]
    tangent = np.gradient(pitch_line, th, axis=0)[200]
    assert np.degrees(np.arccos(abs(tangent[0]) / np.linalg.norm(tangent))) == pytest.approx(
        np.degrees(b.gear_spiral_angle), abs=1e-4)
    if method == "face_milled":
        radius = np.linalg.norm(pitch_line - gen.centre, axis=-1)
        np.testing.assert_allclose(radius, b.cutter_radius, rtol=1e-12)
