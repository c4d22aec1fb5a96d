"""Pitch-cone mesh model (eq 2.1-2.4): geometry checks of verification.md."""

import numpy as np
import pytest

from axlewhine.frames import mesh_vector, to_body_frames
from axlewhine.gears.pitch_cone import mesh_point, pitch_cone_mesh

SET_A = dict(offset=0.0318, gear_pitch_radius=0.168, pinion_pitch_angle=0.295,
             gear_pitch_angle=1.269, pinion_spiral_angle=0.803,
             pressure_angle_concave=np.radians(20.0), pressure_angle_convex=np.radians(23.0))
CASES = [(h, d) for h in ("left", "right") for d in ("drive", "coast")]


def spin_arms(mesh, offset=0.0318):
    """lambda_py and lambda_gy: mesh-point speed along L per unit spin of each body."""
    body = to_body_frames(mesh.point, mesh.line_of_action, 0.175, 0.03, offset)
    return mesh_vector(body.r_pinion, body.l_pinion)[4], mesh_vector(body.r_gear, body.l_gear)[4]


def test_gear_set_a_mesh_point_matches_spec_and_radii():
    """Eq 2.2 is a tangency of the two pitch cones (apexes beyond R, checked numerically)."""
    r = mesh_point(0.0318, 0.168, 0.295, 1.269)
    np.testing.assert_allclose(r, [0.04837, 0.16433, -0.00313], atol=5e-6)
    assert np.hypot(r[1], r[2] - 0.0318) == pytest.approx(0.168, rel=1e-12)
    # pinion mean pitch radius 0.048 m in Table 3.1 (rounded pitch angles give 0.0485)
    assert np.hypot(r[0], r[2]) == pytest.approx(0.048, abs=0.001)


def pitch_plane_normal(point, offset=0.0318):
    """Unit normal of the plane spanned by the pinion and gear velocities at R, toward the gear."""
    v_p = np.cross([0.0, 1.0, 0.0], point)
    v_g = np.cross([1.0, 0.0, 0.0], point - np.array([0.0, 0.0, offset]))
    c = np.cross(v_p, v_g)
    c /= np.linalg.norm(c)
    radial = np.array([point[0], 0.0, point[2]])
    return c if c @ radial > 0 else -c


@pytest.mark.parametrize("hand,direction", CASES)
def test_line_of_action_is_unit_and_tilted_by_the_pressure_angle(hand, direction):
    m = pitch_cone_mesh(**SET_A, pinion_hand=hand, direction=direction)
    assert np.linalg.norm(m.line_of_action) == pytest.approx(1.0, abs=1e-14)
    # L leaves the pitch plane of the relative motion at the pressure angle, toward the gear
    c = pitch_plane_normal(m.point)
    assert m.line_of_action @ c == pytest.approx(np.sin(m.pressure_angle), abs=1e-12)
    # and is normal to the tooth's lengthwise direction, at the spiral angle in that plane
    x, _, z = m.point
    r_p = np.hypot(x, z)
    circ = np.array([-z, 0.0, x]) / r_p
    gen = np.cross(c, circ)
    b_p = SET_A["pinion_spiral_angle"]
    dots = [abs(m.line_of_action @ (np.cos(b_p) * gen + s * np.sin(b_p) * circ)) for s in (1, -1)]
    assert min(dots) < 1e-12


def test_both_flanks_satisfy_the_equation_of_meshing_with_one_ratio():
    """n . v12 = 0 at the pitch point: lambda_g / lambda_p is the same for every flank."""
    ratios = []
    for hand, direction in CASES:
        lp, lg = spin_arms(pitch_cone_mesh(**SET_A, pinion_hand=hand, direction=direction))
        ratios.append(abs(lg / lp))
    np.testing.assert_allclose(ratios, ratios[0], rtol=1e-12)
    # the kinematic ratio of the pitch cones is close to 43/10 (the table's rounded data)
    assert ratios[0] == pytest.approx(43 / 10, rel=0.05)


@pytest.mark.parametrize("hand,direction", CASES)
def test_drive_and_coast_sign_table(hand, direction):
    """Forward drive pushes the gear with the pinion turning +Y (lambda_py > 0); coast the reverse."""
    m = pitch_cone_mesh(**SET_A, pinion_hand=hand, direction=direction)
    lp, _ = spin_arms(m)
    assert (lp > 0) == (direction == "drive")
    expected_flank = {("left", "drive"): "concave", ("left", "coast"): "convex",
                      ("right", "drive"): "convex", ("right", "coast"): "concave"}
    assert m.flank == expected_flank[(hand, direction)]


def test_spiral_bevel_limit_zero_offset():
    g_p = np.arctan(14 / 45)
    m = pitch_cone_mesh(0.0, 0.15, g_p, np.pi / 2 - g_p, 0.48, np.radians(20), np.radians(23))
    np.testing.assert_allclose(m.point, [0.15 * 14 / 45, 0.15, 0.0], atol=1e-14)
    assert m.pinion_radius == pytest.approx(0.15 * 14 / 45, rel=1e-12)
    lp, lg = spin_arms(m, offset=0.0)
    # equal spiral angles at zero offset: the ratio is exactly the pitch-radius ratio 45/14
    assert abs(lg / lp) == pytest.approx(45 / 14, rel=1e-9)
    # both cones have their apex at the crossing point: L leaves their common tangent plane
    # (normal (cos g_p, -sin g_p, 0), toward the gear) at the pressure angle
    pitch_normal = np.array([np.cos(g_p), -np.sin(g_p), 0.0])
    assert m.line_of_action @ pitch_normal == pytest.approx(np.sin(np.radians(20)), abs=1e-12)
    generator = np.array([np.sin(g_p), np.cos(g_p), 0.0])
    assert abs(pitch_normal @ generator) < 1e-15


@pytest.mark.parametrize("kwargs,match", [
    (dict(offset=-0.01), "offset"),
    (dict(gear_pitch_angle=1.4), "pitch angles"),
    (dict(offset=0.0), "spiral bevel"),
    (dict(pressure_angle_concave=2.0), "pressure angle"),
])
def test_bad_blank_data_is_rejected(kwargs, match):
    with pytest.raises(ValueError, match=match):
        pitch_cone_mesh(**{**SET_A, **kwargs})


def test_eq_2_2_is_a_tangency_of_the_pitch_cones():
    """Pitch cones through R with apexes beyond R share their normal at R (eq 2.2)."""
    x, y, z = r = mesh_point(0.0318, 0.168, 0.295, 1.269)
    g_p, g_g, e = 0.295, 1.269, 0.0318
    r_p, r_g = np.hypot(x, z), np.hypot(y, z - e)
    apex_p = np.array([0.0, y + r_p / np.tan(g_p), 0.0])
    apex_g = np.array([x + r_g / np.tan(g_g), 0.0, e])
    # outward cone normals: radial part cos(gamma), axial part toward the apex sin(gamma)
    n_p = np.cos(g_p) * np.array([x, 0.0, z]) / r_p + np.sin(g_p) * np.sign(apex_p[1] - y) * np.array([0, 1, 0])
    n_g = np.cos(g_g) * np.array([0.0, y, z - e]) / r_g + np.sin(g_g) * np.sign(apex_g[0] - x) * np.array([1, 0, 0])
    # one tangent plane at R (the outward normals coincide: eq 2.2 takes the branch whose cones
    # touch with both apexes beyond R; see the pitch_cone module docstring)
    np.testing.assert_allclose(np.cross(n_p, n_g), 0.0, atol=1e-12)
    assert abs(n_p @ n_g) == pytest.approx(1.0, abs=1e-12)
    assert apex_p[1] == pytest.approx(0.32385, abs=1e-4)
    # and both generators through R lie in the pitch plane of eq 2.4
    c = pitch_plane_normal(r)
    for apex in (apex_p, apex_g):
        g = (apex - r) / np.linalg.norm(apex - r)
        assert abs(c @ g) < 1e-12
