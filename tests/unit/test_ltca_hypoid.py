"""Loaded TCA of gear set A (hypoid): balance, periodicity, load dependence, mesh point.

Coarse FE teeth keep the test short; the production settings are in scripts/loaded_tca.py.
"""

from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import loaded_tca, roll_angle_cells, torque_sweep
from axlewhine.gears.pinion_flank import EaseOff, Misalignment
from axlewhine.gears.pitch_cone import mesh_point
from axlewhine.gears.spur_limit import virtual_pair
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tooth_compliance import tooth_compliance

CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
SET = CFG["gear_sets"]["A"]
BLANK = hypoid_blank(SET)
E, NU = 2.06e11, 0.3
E_STAR = contact_modulus(E, NU, E, NU)
CYCLE = 2 * np.pi / BLANK.pinion_teeth
ROLLS = np.array([-0.2, 0.0, 0.25, -0.2 + 1.0]) * CYCLE  # the last one is the first plus a cycle


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    cache = tmp_path_factory.getbasetemp() / "virtual_spur_cache"  # shared with test_ltca_solid
    vp, vg = virtual_pair(BLANK, SET["pinion"]["spiral_angle"], BLANK.pressure_angle_concave)
    teeth = [tooth_compliance(g.section(), g.flank_radii, 3, 4, E, NU, 8e-3, 4e-3, cache_dir=cache)
             for g in (vp, vg)]
    tca = unloaded_tca(BLANK, roll_angles=ROLLS, ease_off=EaseOff(0.06, 0.8), n_l=41, n_h=17)
    cells = roll_angle_cells(tca, BLANK.pinion_teeth, vp.pitch_radius, vg.pitch_radius, 120e-6)
    return cells, teeth


@pytest.fixture(scope="module")
def rated(model):
    cells, teeth = model
    return loaded_tca(cells, ROLLS, *teeth, E_STAR, 350.0, progress=False)


def test_force_and_moment_balance(rated):
    for r in rated:
        f, c = r.solution.forces, r.cells
        assert np.sum(c.arms * f) == pytest.approx(350.0, rel=1e-6)
        moment = np.cross(c.positions, c.normals).T @ f
        assert moment[1] == pytest.approx(350.0, rel=1e-6)
        # The condensed force on its mesh point carries the moment up to the pure couple along
        # L that a single force cannot (eq 5.4); it stays below 0.5 % of the torque.
        st = r.single
        couple = moment - np.cross(st.point, st.force * st.direction)
        assert np.linalg.norm(np.cross(couple, st.direction)) < 1e-9 * np.linalg.norm(moment)
        assert abs(couple[1]) < 5e-3 * 350.0
        total = sum(p.force * p.direction for p in r.pairs.values())
        assert total == pytest.approx(c.normals.T @ f, rel=1e-6)


def test_periodic_over_one_mesh_cycle(rated):
    a, b = rated[0].single, rated[-1].single
    assert b.k_m == pytest.approx(a.k_m, rel=1e-6)
    assert b.e_L == pytest.approx(a.e_L, rel=1e-6)
    assert b.point == pytest.approx(a.point, abs=1e-9)


def test_mesh_point_near_pitch_cone_point(rated):
    """Mean loaded mesh point within a few mm of eq 2.2; line of action along the mean normal."""
    ref = np.array(mesh_point(BLANK.offset, BLANK.gear_pitch_radius, BLANK.pinion_pitch_angle,
                              BLANK.gear_pitch_angle))
    for r in rated:
        assert np.linalg.norm(r.single.point - ref) < 5e-3
    k = np.array([r.single.k_m for r in rated])
    assert np.all((k > 1e8) & (k < 2e9))  # N/m: the order of automotive hypoid sets


def test_contact_grows_with_torque(model):
    cells, teeth = model
    sweep = torque_sweep(cells, ROLLS[:3], *teeth, E_STAR, [20.0, 100.0, 350.0, 1000.0],
                         progress=False)
    area = np.array([[r.contact_area for r in res] for res in sweep.values()])
    pairs = np.array([[r.loaded_pairs for r in res] for res in sweep.values()])
    k = np.array([[r.single.k_m for r in res] for res in sweep.values()])
    assert np.all(np.diff(area, axis=0) > 0.0)
    assert np.all(np.diff(pairs, axis=0) >= 0) and pairs[-1].sum() > pairs[0].sum()
    assert np.all(np.diff(k, axis=0) > 0.0)


def test_extension_continues_a_quadratic_field_to_the_edge():
    """Refined cells within one grid cell of the gear-flank edge see the field as if it went on:
    the one-sided extension (quadratic, then linear) keeps the edge cells of a quadratic field
    within 2e-3 of its range, ten times closer than the constant (nearest-value) fill."""
    from scipy.ndimage import binary_erosion, distance_transform_edt

    from axlewhine.gears.ltca import _bilinear_mask, _extend, _refine

    face, h = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(0, 1, 11), indexing="ij")
    field = 3.0 * (h - 0.6) ** 2 + 0.5 * face**2 + 0.4 * face * h
    valid = (h <= 0.75) & (face <= 0.55)            # the gear flank ends inside the grid
    edge = _bilinear_mask(valid, (2, 3)) & ~_bilinear_mask(binary_erosion(valid), (2, 3))
    exact = _refine(field, (2, 3))[edge]
    near = distance_transform_edt(~valid, return_distances=False, return_indices=True)
    err_ext = np.max(np.abs(_refine(_extend(field, valid), (2, 3))[edge] - exact))
    err_near = np.max(np.abs(_refine(field[tuple(near)], (2, 3))[edge] - exact))
    scale = np.ptp(field[valid])
    assert edge.sum() > 20
    assert _extend(field, valid)[valid] == pytest.approx(field[valid], abs=0.0)
    assert err_ext <= 2e-3 * scale
    assert err_near >= 10.0 * err_ext


@pytest.fixture(scope="module")
def end_loaded(model):
    """Gear set A with its pinion moved 0.4 mm along its axis (Delta H) at 2 kN m: the pattern
    runs to the edges of the flank."""
    _, teeth = model
    vp, vg = virtual_pair(BLANK, SET["pinion"]["spiral_angle"], BLANK.pressure_angle_concave)
    tca = unloaded_tca(BLANK, roll_angles=ROLLS[:2], ease_off=EaseOff(0.06, 0.8), n_l=41, n_h=17,
                       misalignment=Misalignment(pinion_axial=4e-4))
    cells = roll_angle_cells(tca, BLANK.pinion_teeth, vp.pitch_radius, vg.pitch_radius, 220e-6)
    return cells, loaded_tca(cells, ROLLS[:2], *teeth, E_STAR, 2000.0, progress=False)


def test_edge_contact_carries_load_with_torque_balance(end_loaded):
    _, res = end_loaded
    area = 4.0 * np.prod(res[0].cells.half_size)
    loaded_edge = 0
    for r in res:
        f, c = r.solution.forces, r.cells
        assert np.sum(c.arms * f) == pytest.approx(2000.0, rel=1e-6)
        p_edge = f[c.edge & (f > 0.0)] / area
        assert np.all(np.isfinite(p_edge)) and np.all(p_edge > 0.0)
        assert np.all(p_edge < 5e9)                   # Pa: a contact pressure, no singularity
        loaded_edge += p_edge.size
    assert loaded_edge > 0


def test_unloaded_edge_cells_leave_the_interior_solution_unchanged(model):
    """Where no edge cell carries load (light load, a roll angle with the contact line inside
    the flank), the solution is the one of the interior cells alone (the cells before edge
    contact) to round-off. (Elsewhere the ends of the contact lines reach the flank's edges
    from the lightest load on: the edge cells carry about 15 % of the load of this set.)"""
    from dataclasses import fields, replace

    from axlewhine.gears.ltca import solve_roll_angle

    cells, teeth = model
    c = cells(ROLLS[2])
    full = solve_roll_angle(ROLLS[2], c, *teeth, E_STAR, 20.0)
    assert c.edge.any() and not np.any(full.solution.forces[c.edge] > 0.0)
    keep = ~c.edge
    sub = replace(c, **{f.name: getattr(c, f.name)[keep] for f in fields(c)
                        if isinstance(getattr(c, f.name), np.ndarray)
                        and getattr(c, f.name).shape[:1] == keep.shape})
    alone = solve_roll_angle(ROLLS[2], sub, *teeth, E_STAR, 20.0)
    assert alone.single.k_m == pytest.approx(full.single.k_m, rel=1e-9)
    assert alone.single.e_L == pytest.approx(full.single.e_L, rel=1e-9)
    assert alone.solution.forces == pytest.approx(full.solution.forces[keep], rel=1e-9,
                                                  abs=1e-9 * 20.0)
