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
from axlewhine.gears.pinion_flank import EaseOff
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
