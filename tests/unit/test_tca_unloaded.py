"""Unloaded TCA: conjugate limit, ease-off TE, pitch-cone agreement, misalignment, table."""

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.pinion_flank import EaseOff, Misalignment
from axlewhine.gears.pitch_cone import pitch_cone_mesh
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles, tca_mesh_frame

with open("config/config.yaml") as fh:
    CFG = yaml.safe_load(fh)
ROLLS = np.linspace(-np.pi, np.pi, 9) / 10
EASE = EaseOff(lengthwise=0.05, profile=0.4)


def blank(name="A", method="face_milled"):
    return hypoid_blank(CFG["gear_sets"][name], method=method)


@pytest.fixture(scope="module")
def eased():
    return unloaded_tca(blank(), roll_angles=ROLLS, ease_off=EASE, n_l=15, n_h=9)


@pytest.mark.parametrize("name,method", [("A", "face_milled"), ("A", "face_hobbed"),
                                         ("B", "face_milled")])
def test_conjugate_flanks_have_zero_te_and_line_contact(name, method):
    b = blank(name, method)
    rolls = np.linspace(-np.pi, np.pi, 5) / b.pinion_teeth
    r = unloaded_tca(b, roll_angles=rolls, n_l=15, n_h=9)
    assert np.abs(r.transmission_error).max() < 1e-9
    # line contact: the marking-compound region is as long as the flank allows
    cap = np.hypot(np.ptp(r.pinion.cone_distance), np.ptp(r.pinion.height))
    assert np.all(r.ellipse_axes[:, 0] > 0.5 * cap)


def test_ease_off_gives_parabolic_te_following_the_crowning(eased):
    te = eased.transmission_error
    inner = np.abs(ROLLS) < 0.25       # same pair, away from the hand-over
    fit = np.polyfit(ROLLS[inner], te[inner], 2)
    resid = te[inner] - np.polyval(fit, ROLLS[inner])
    assert fit[0] < 0 and np.abs(resid).max() < 0.02 * np.ptp(te[inner])
    double = unloaded_tca(blank(), roll_angles=ROLLS[inner],
                          ease_off=EaseOff(2 * EASE.lengthwise, 2 * EASE.profile), n_l=15, n_h=9)
    ratio = double.transmission_error / np.where(te[inner] == 0, np.nan, te[inner])
    np.testing.assert_allclose(ratio[np.isfinite(ratio)], 2.0, rtol=0.03)


def test_mean_contact_point_agrees_with_pitch_cone(eased):
    g = CFG["gear_sets"]["A"]
    pc = pitch_cone_mesh(g["offset"], g["gear"]["pitch_radius"], g["pinion"]["pitch_angle"],
                         g["gear"]["pitch_angle"], g["pinion"]["spiral_angle"],
                         np.radians(g["pressure_angle_concave_deg"]),
                         np.radians(g["pressure_angle_convex_deg"]), "left", "drive")
    i = np.argmin(np.abs(ROLLS))
    assert np.linalg.norm(eased.contact_point[i] - pc.point) < 3e-3
    assert np.degrees(np.arccos(eased.contact_normal[i] @ pc.line_of_action)) < 5.0


def contact_shift(b, side, mis):
    """Move of the mean-roll-angle contact on the pinion flank (dL, dh) [m] by a misalignment."""
    run = [unloaded_tca(b, side, np.array([0.0]), EASE, m, pairs=(0,), n_l=11, n_h=7)
           for m in (Misalignment(), mis)]
    return run[1].contact_blank[0] - run[0].contact_blank[0]


def test_offset_change_moves_drive_and_coast_patterns_lengthwise_apart():
    """Gleason's V check (spiral bevel set B, both flanks): a change of offset moves the drive
    and coast patterns lengthwise in opposite directions (here +0.1 mm: drive toward the toe)."""
    b = blank("B")
    drive = contact_shift(b, "concave", Misalignment(offset=1e-4))
    coast = contact_shift(b, "convex", Misalignment(offset=1e-4))
    assert drive[0] < -1e-3 and coast[0] > 1e-3


def test_pinion_axial_shift_moves_both_patterns_the_same_way_in_profile():
    """Gleason's H check (set B): withdrawing the pinion along its axis moves both flanks'
    patterns in profile the same way (here toward the pinion root, 0.8 mm per 0.1 mm)."""
    b = blank("B")
    out = Misalignment(pinion_axial=-1e-4 * np.sign(b.pitch_plane_normal[1]))
    drive, coast = contact_shift(b, "concave", out), contact_shift(b, "convex", out)
    assert drive[1] * coast[1] > 0 and min(abs(drive[1]), abs(coast[1])) > 2e-4


def test_mesh_table_format(eased):
    table = tca_mesh_frame(eased, 0.175, 0.03, CFG["gear_sets"]["A"]["offset"])
    cols = ["roll_angle", "pair"] + [f"{p}_{a}" for p in ("Rp", "Lp", "Rg", "Lg")
                                     for a in "xyz"] + ["k_m", "eps0", "e_L"]
    assert list(table.columns) == cols and len(table) == len(ROLLS)
    lp = table[["Lp_x", "Lp_y", "Lp_z"]].to_numpy()
    np.testing.assert_allclose(np.linalg.norm(lp, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(table[["Lg_x", "Lg_y", "Lg_z"]].to_numpy(), axis=1),
                               1.0, atol=1e-12)
    assert table["k_m"].isna().all() and table["e_L"].isna().all()
    # eased pinion: the gear lags, eps0 >= 0, zero at the mean point, microns at the ends
    assert (table["eps0"] >= -1e-15).all() and table["eps0"].max() > 1e-6
    # pinion frame point: fixed-frame point minus the body centre on the pinion axis
    np.testing.assert_allclose(table["Rp_y"].to_numpy(), eased.contact_point[:, 1] - 0.175)


def test_mesh_cycle_roll_angles_span_one_cycle_without_endpoint():
    phi = mesh_cycle_roll_angles(10, 8)
    assert phi[0] == pytest.approx(-np.pi / 10) and np.diff(phi) == pytest.approx(2 * np.pi / 80)


def test_spur_limit_has_a_fixed_line_of_action_and_zero_te():
    """Cylindrical blanks, zero spiral, straight teeth: involute spur gears."""
    from test_flank_generation import spur_blank
    b = spur_blank()
    r = unloaded_tca(b, roll_angles=np.linspace(-0.25, 0.25, 5), pairs=(-1, 0, 1), n_l=5, n_h=9)
    assert np.abs(r.transmission_error).max() < 1e-9
    # the line of action is fixed in space, at the pressure angle to the pitch-point velocity
    n = r.contact_normal
    assert np.degrees(np.arccos(np.clip(n @ n[2], -1, 1))).max() < 0.05
    v = np.cross([0.0, 1.0, 0.0], b.mean_point)
    assert abs(n[2] @ v / np.linalg.norm(v)) == pytest.approx(np.cos(np.radians(20.0)), abs=1e-3)


def test_unloaded_te_is_the_ease_off_at_the_contact_over_the_gear_arm(eased):
    """Near the conjugate contact line the gear lags by delta(contact) / lambda_g."""
    b = blank()
    a_m = b.pinion_cone().mean_cone_distance
    ease = EASE(eased.contact_blank[:, 0] - a_m, eased.contact_blank[:, 1])
    inner = np.abs(ROLLS) < 0.25
    np.testing.assert_allclose(-eased.transmission_error[inner] * eased.gear_arm[inner],
                               ease[inner], rtol=0.05, atol=2e-8)


@pytest.fixture(scope="module", params=["face_milled", "face_hobbed"])
def set_b(request):
    """Unloaded TCA of gear set B over one mesh cycle with the config's tooth_contact values."""
    from axlewhine.case.tooth_contact import tca_case
    c = tca_case({**CFG, "gear_set": "B"}, request.param)
    rolls = mesh_cycle_roll_angles(c.blank.pinion_teeth, c.n_roll)
    return c, unloaded_tca(c.blank, c.side, rolls, c.ease_off, c.misalignment, c.pairs, c.n_l,
                           c.n_h, c.compound)


def test_set_b_te_follows_the_ease_off_with_gear_tip_edge_contact(set_b):
    """Set B (14x45): parabolic TE of ~40 urad from the ease-off, no interference anywhere on the
    flank; at the start of the mesh cycle the contact runs onto the gear-tip reach of the pinion
    flank and is held there as an edge contact."""
    c, r = set_b
    from axlewhine.gears.pinion_flank import GEAR_TIP_REACH
    b = c.blank
    a_m = b.pinion_cone().mean_cone_distance
    assert 30e-6 < np.ptp(r.transmission_error) < 45e-6 and np.all(r.transmission_error < 1e-12)
    # TE is the ease-off at the contact over the gear arm (eq 2.5 near the contact line)
    ease = c.ease_off(r.contact_blank[:, 0] - a_m, r.contact_blank[:, 1])
    mean = np.argmin(np.abs(r.roll_angle))
    np.testing.assert_allclose(-r.transmission_error * r.gear_arm, ease - ease[mean],
                               atol=0.05 * ease.max())
    # contact inside the active flank; every pinion cell clear of the gear (no interference)
    eta = r.contact_blank[:, 1] / b.depth_scale(r.contact_blank[:, 0], a_m)
    assert np.all(np.abs(r.contact_blank[:, 0] - a_m) <= b.pinion_face_width / 2 + 1e-12)
    low = -GEAR_TIP_REACH * b.gear_addendum
    assert np.all((eta >= low - 1e-12) & (eta <= b.working_depth - b.gear_addendum))
    assert np.nanmin(r.separation) > -1e-12
    # edge contacts: in profile only, on the gear-tip reach, at the start of the cycle
    edge = r.edge_contact.any(axis=1)
    assert 1 <= edge.sum() <= 6 and not r.edge_contact[:, 0].any()
    np.testing.assert_allclose(eta[edge], low, atol=1e-12)
    assert np.all(r.roll_angle[edge] < 0) and np.all(eta[~edge] > low + 1e-5)


def test_set_b_edge_contact_is_independent_of_the_cell_grid(set_b):
    """The refined (edge) contact is a property of the flanks, not of the pinion cells."""
    c, r = set_b
    edge = r.edge_contact.any(axis=1)
    fine = unloaded_tca(c.blank, c.side, r.roll_angle[edge], c.ease_off, c.misalignment, (0,),
                        2 * c.n_l + 1, 2 * c.n_h + 1, c.compound)
    np.testing.assert_allclose(fine.transmission_error, r.transmission_error[edge], atol=1e-12)
    np.testing.assert_allclose(fine.contact_blank, r.contact_blank[edge], atol=1e-7)
    assert fine.edge_contact.any(axis=1).all()


@pytest.fixture(scope="module")
def gleason():
    """Set A on the crossing branch (Gleason layout): the conjugate and eased coast flank."""
    b = hypoid_blank(CFG["gear_sets"]["A"], pitch_apexes="crossing")
    return b, {ease: unloaded_tca(b, "convex", ROLLS, ease, n_l=15, n_h=9)
               for ease in (EaseOff(), EASE, EaseOff(2 * EASE.lengthwise, 2 * EASE.profile))}


def test_gleason_coast_conjugate_flanks_have_zero_te_and_line_contact(gleason):
    b, runs = gleason
    r = runs[EaseOff()]
    assert np.abs(r.transmission_error).max() < 1e-9
    cap = np.hypot(np.ptp(r.pinion.cone_distance), np.ptp(r.pinion.height))
    assert np.all(r.ellipse_axes[:, 0] > 0.5 * cap)
    # the pinion drives this flank backwards: the gear arm of the contact normal is negative
    assert np.all(r.gear_arm < 0)


def test_gleason_coast_te_is_parabolic_and_follows_the_crowning(gleason):
    """Coast: the eased pinion lets the gear run ahead (TE >= 0), a parabola over the same pair,
    twice the crowning gives twice the TE, and TE = ease-off at the contact over the gear arm."""
    b, runs = gleason
    te, te2 = runs[EASE].transmission_error, runs[EaseOff(2 * EASE.lengthwise,
                                                          2 * EASE.profile)].transmission_error
    inner = np.abs(ROLLS) < 0.25
    fit = np.polyfit(ROLLS[inner], te[inner], 2)
    assert fit[0] > 0 and np.all(te > -1e-12)
    assert np.abs(te[inner] - np.polyval(fit, ROLLS[inner])).max() < 0.02 * np.ptp(te[inner])
    ratio = te2[inner] / np.where(te[inner] == 0, np.nan, te[inner])
    np.testing.assert_allclose(ratio[np.isfinite(ratio)], 2.0, rtol=0.03)
    a_m = b.pinion_cone().mean_cone_distance
    c = runs[EASE]
    ease = EASE(c.contact_blank[:, 0] - a_m, c.contact_blank[:, 1])
    np.testing.assert_allclose(te[inner] * -c.gear_arm[inner], ease[inner], rtol=0.05, atol=2e-8)


def test_gleason_mean_contact_at_the_pitch_point_with_the_coast_pressure_angle(gleason):
    """Mean contact of the eased coast flank (ease-off zero at R): at R, the crossing-branch mean
    point, its normal at the convex pressure angle to the pitch plane, normal to the sliding."""
    b, runs = gleason
    r = runs[EASE]
    i = np.argmin(np.abs(ROLLS))
    assert np.linalg.norm(r.contact_point[i] - b.mean_point) < 1e-4
    n = r.contact_normal[i]
    c = b.pitch_plane_normal
    assert np.degrees(np.arcsin(abs(n @ c))) == pytest.approx(
        CFG["gear_sets"]["A"]["pressure_angle_convex_deg"], abs=1e-3)
    v = b.sliding_velocity(r.contact_point[i])
    assert abs(n @ v) / np.linalg.norm(v) < 1e-4       # the eased normal, a few um off R


@pytest.mark.parametrize("side,direction", [("concave", "drive"), ("convex", "coast")])
def test_spiral_bevel_mean_contact_is_the_closed_form_pitch_point_and_line_of_action(side,
                                                                                    direction):
    """Spiral-bevel limit (set B, E = 0), both flanks: the eased TCA's mean contact lies at the
    closed-form pitch point (eq 2.2's E -> 0 limit, apexes at the crossing point) and its normal
    along eq 2.4's line of action, to 0.05 mm and 0.05 deg: the envelope, generated
    numerically, and the closed form agree."""
    g = CFG["gear_sets"]["B"]
    b = blank("B")
    r = unloaded_tca(b, side, np.array([0.0]), EASE, pairs=(0,), n_l=11, n_h=7)
    pc = pitch_cone_mesh(g["offset"], g["gear"]["pitch_radius"], g["pinion"]["pitch_angle"],
                         g["gear"]["pitch_angle"], g["pinion"]["spiral_angle"],
                         np.radians(g["pressure_angle_concave_deg"]),
                         np.radians(g["pressure_angle_convex_deg"]), "left", direction)
    assert np.linalg.norm(r.contact_point[0] - pc.point) < 5e-5
    assert np.degrees(np.arccos(min(1.0, r.contact_normal[0] @ pc.line_of_action))) < 0.05


def test_gleason_layout_v_and_h_checks_of_the_hypoid():
    """Gleason's V and H checks on the hypoid set A (crossing branch, both flanks): +0.1 mm of
    offset moves the drive pattern toward the toe and the coast pattern toward the heel (2.3 mm
    each); withdrawing the pinion 0.1 mm moves both patterns toward the pinion root (1.0 mm)."""
    b = hypoid_blank(CFG["gear_sets"]["A"], pitch_apexes="crossing")
    out = Misalignment(pinion_axial=-1e-4 * np.sign(b.pitch_plane_normal[1]))
    move = {}
    for side in ("concave", "convex"):
        run = [unloaded_tca(b, side, np.array([0.0]), EASE, m, pairs=(0,), n_l=11, n_h=7)
               .contact_blank[0] for m in (Misalignment(), Misalignment(offset=1e-4), out)]
        move[side] = (run[1] - run[0], run[2] - run[0])
    assert move["concave"][0][0] < -1.5e-3 and move["convex"][0][0] > 1.5e-3
    assert move["concave"][1][1] < -5e-4 and move["convex"][1][1] < -5e-4
