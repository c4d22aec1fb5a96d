"""Loaded TCA of gear set A on solid sectors (coarse layout): balance, load dependence,
periodicity, and the teeth's coupling through the rim.

The coarse sectors keep the test short; the production layout is loaded_contact.solid.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.hertz import contact_modulus, line_contact
from axlewhine.gears.ltca import (
    SPLIT_SHARES,
    ContactCells,
    cell_compliance,
    compliance_split,
    cycle_split,
    roll_angle_cells,
    solve_roll_angle,
    torque_sweep,
)
from axlewhine.gears.pinion_flank import EaseOff
from axlewhine.gears.solid_compliance import hypoid_sectors
from axlewhine.gears.solid_sector import SectorLayout
from axlewhine.gears.spur_limit import SpurPair, virtual_pair
from axlewhine.gears.tca import unloaded_tca
from axlewhine.gears.tooth_compliance import tooth_compliance

CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config/config.yaml").read_text())
SET = CFG["gear_sets"]["A"]
BLANK = hypoid_blank(SET)
MN = BLANK.mean_normal_module
E, NU = 2.06e11, 0.3
E_STAR = contact_modulus(E, NU, E, NU)
CYCLE = 2 * np.pi / BLANK.pinion_teeth
ROLLS = np.array([-0.2, 0.0, 0.25, -0.2 + 1.0]) * CYCLE  # the last one is the first plus a cycle


LAYOUT = SectorLayout(across=2, gap=2, fillet=1, rim=2, rim_depth=2.5 * MN)


@pytest.fixture(scope="module")
def sector_cache(tmp_path_factory):
    return tmp_path_factory.mktemp("sector_cache")


@pytest.fixture(scope="module")
def model(sector_cache):
    teeth = hypoid_sectors(BLANK, "concave", LAYOUT, 9, 4, 3, 4, 0.25 * MN, E, NU, sector_cache)
    vp, vg = virtual_pair(BLANK, SET["pinion"]["spiral_angle"], BLANK.pressure_angle_concave)
    tca = unloaded_tca(BLANK, roll_angles=ROLLS, ease_off=EaseOff(0.06, 0.8), n_l=41, n_h=17)
    cells = roll_angle_cells(tca, BLANK.pinion_teeth, vp.pitch_radius, vg.pitch_radius, 120e-6)
    return cells, teeth


@pytest.fixture(scope="module")
def sweep(model):
    cells, teeth = model
    return torque_sweep(cells, ROLLS, *teeth, E_STAR, [100.0, 350.0, 700.0], progress=False)


def iso_mesh_stiffness(pinion, gear) -> float:
    """ISO 6336-1 mean mesh stiffness [N/m] of the virtual spur pair (ISO 10300-1: a bevel or
    hypoid set as the virtual cylindrical gears of its mean normal section): c' = C_M C_B / q'
    (eq 9.3, zero shift; C_M = 0.8, C_B = 0.975 for real gears on the ISO 53 rack),
    c_gamma = c' (0.75 eps_alpha + 0.25), on the smaller face width."""
    q = 0.04723 + 0.15551 / pinion.teeth + 0.25791 / gear.teeth
    eps = SpurPair(pinion, gear).contact_ratio
    c_gamma = 0.8 * 0.975 / q * (0.75 * eps + 0.25) * 1e9     # N/(mm um) -> N/m per m
    return c_gamma * min(pinion.face_width, gear.face_width)


@pytest.mark.slow
def test_mean_stiffness_against_virtual_spur_and_iso(model, sweep, tmp_path_factory):
    """Mean k_m of the solid sectors against the virtual spur teeth (same cells, same near
    field) and against ISO 6336-1 on the ISO 10300 virtual gears, at 100-700 N m.

    Bands fixed by the physics, not by the result: the solid bodies add the rim and blank down
    to the mounting and free sector cuts to the same contact, so they are softer than the
    virtual spur teeth clamped at their rim cuts (ratio < 1), but the shared contact near field
    holds about half of the compliance (ratio > 0.6); ISO's value is the full-face line contact
    of unmodified flanks, which the ease-off localises to a patch, so the solid k_m stays below
    it (ratio < 1) and rises towards it with the torque as the patch spreads.
    """
    cells, _ = model
    vp, vg = virtual_pair(BLANK, SET["pinion"]["spiral_angle"], BLANK.pressure_angle_concave)
    cache = tmp_path_factory.getbasetemp() / "virtual_spur_cache"  # test_ltca_hypoid's teeth
    spur = [tooth_compliance(g.section(), g.flank_radii, 3, 4, E, NU, 8e-3, 4e-3, cache_dir=cache)
            for g in (vp, vg)]
    torques = sorted(sweep)
    spur_sweep = torque_sweep(cells, ROLLS[:3], *spur, E_STAR, torques, progress=False)
    k_solid = np.array([np.mean([r.single.k_m for r in sweep[t][:3]]) for t in torques])
    k_spur = np.array([np.mean([r.single.k_m for r in spur_sweep[t]]) for t in torques])
    ratio_spur, ratio_iso = k_solid / k_spur, k_solid / iso_mesh_stiffness(vp, vg)
    assert np.all((ratio_spur > 0.6) & (ratio_spur < 1.0)), ratio_spur
    assert np.all((ratio_iso > 0.2) & (ratio_iso < 1.0)), ratio_iso
    assert np.all(np.diff(ratio_iso) > 0.0)
    # a virtual spur tooth is one FE body: its whole share is the teeth share, no rim/blank share
    r = spur_sweep[350.0][1]
    split = compliance_split(r.cells, r.solution.forces, *spur, E_STAR)
    assert all(np.isnan(split[f"{body}_{region}"]) for body in ("pinion", "gear")
               for region in ("rim", "web"))
    shares = [split[k] for k in ("contact", "pinion_teeth", "gear_teeth")]
    assert all(v > 0.0 for v in shares)
    assert sum(shares) == pytest.approx(1.0, abs=1e-12)
    assert split["work_N_m"] == pytest.approx(r.solution.forces @ cell_compliance(
        r.cells, *spur, E_STAR) @ r.solution.forces, rel=1e-12)


@pytest.mark.slow
def test_force_and_moment_balance(sweep):
    for torque, res in sweep.items():
        for r in res:
            f, c = r.solution.forces, r.cells
            assert np.sum(c.arms * f) == pytest.approx(torque, rel=1e-6)
            assert (np.cross(c.positions, c.normals).T @ f)[1] == pytest.approx(torque, rel=1e-6)


@pytest.mark.slow
def test_stiffness_and_pairs_grow_with_torque(sweep):
    k = np.array([[r.single.k_m for r in res] for res in sweep.values()])
    pairs = np.array([[r.loaded_pairs for r in res] for res in sweep.values()])
    area = np.array([[r.contact_area for r in res] for res in sweep.values()])
    assert np.all(np.diff(k, axis=0) > 0.0)
    assert np.all(np.diff(pairs, axis=0) >= 0)
    assert np.all(np.diff(area, axis=0) > 0.0)
    assert np.all((k > 1e8) & (k < 2e9))  # N/m: the order of automotive hypoid sets


@pytest.mark.slow
def test_periodic_up_to_the_sector_truncation(sweep):
    """One mesh cycle later the same contact sits one tooth further along the sector, nearer its
    free cut, so the solid model repeats only up to the sector's truncation (a full body would
    repeat exactly): k_m and the loaded TE within 2 % at 350 N m."""
    a, b = sweep[350.0][0].single, sweep[350.0][-1].single
    assert b.k_m == pytest.approx(a.k_m, rel=0.02)
    assert b.e_L == pytest.approx(a.e_L, rel=0.02)


@pytest.mark.slow
def test_neighbouring_teeth_couple_through_the_rim(model):
    """The far field couples cells of different pairs (positive, smaller than within a pair),
    where the virtual spur teeth have none."""
    cells, teeth = model
    c = cells(ROLLS[1])
    comp = cell_compliance(c, *teeth, E_STAR)
    same = c.pair[:, None] == c.pair[None, :]
    assert np.all(comp[~same] > 0.0)
    assert comp[~same].max() < comp[same].max()
    np.testing.assert_allclose(comp, comp.T, rtol=0, atol=1e-12 * np.abs(comp).max())


@pytest.mark.slow
def test_region_energies_sum_to_the_fe_compliance_and_split_the_work(model, sweep):
    """U^T K_r U over the rim/blank and the teeth add up to f^T K^-1 f (energy balance of the
    FE solution, to round-off); the work shares of a contact solution are positive and sum to 1."""
    _, teeth = model
    for body in teeth:
        np.testing.assert_allclose(body.region_energy.sum(axis=0), body.fe, rtol=1e-7,
                                   atol=1e-9 * np.abs(body.fe).max())
    r = sweep[350.0][1]
    split = compliance_split(r.cells, r.solution.forces, *teeth, E_STAR)
    # (this sector has no web: its rim's bottom is the clamp, the web shares are NaN)
    finite = [k for k in SPLIT_SHARES if not k.endswith("_web")]
    assert all(np.isnan(split[k]) for k in SPLIT_SHARES if k not in finite)
    shares = [split[k] for k in finite]
    assert all(v > 0.0 for v in shares)
    assert sum(shares) == pytest.approx(1.0, abs=1e-12)
    assert split["work_N_m"] == pytest.approx(r.solution.forces @ cell_compliance(
        r.cells, *teeth, E_STAR) @ r.solution.forces, rel=1e-12)
    # over the cycle: a work-weighted mean of the roll angles' shares, so between their extremes
    per_angle = [compliance_split(q.cells, q.solution.forces, *teeth, E_STAR) for q in sweep[350.0]]
    cycle = cycle_split(sweep[350.0], *teeth, E_STAR)
    assert sum(cycle[k] for k in finite) == pytest.approx(1.0, abs=1e-12)
    for k in finite:
        values = [s[k] for s in per_angle]
        assert min(values) - 1e-12 <= cycle[k] <= max(values) + 1e-12


@pytest.mark.slow
def test_hertz_line_contact_through_the_solid_path(model):
    """A cylinder pair (R = 20 and 30 mm) as contact cells of one tooth pair through the solid
    path (cell_compliance with the sectors, solve_roll_angle): with the sectors' far field set
    to zero (Hertz is the half-space limit), the mid-face row's pressure matches Hertz at that
    row's own line load, p^2 = p0^2 (1 - x^2/a^2): a and p0 within 2 %. The face is 40 a long,
    so mid-face is plane strain; the free ends carry more (the end rise), hence the row's load."""
    _, teeth = model
    rigid = [dataclasses.replace(t, far_field=np.zeros_like(t.far_field)) for t in teeth]
    r1, r2 = 0.02, 0.03
    hz0 = line_contact(1.0e5, r1, r2, E, NU, E, NU)
    x = np.linspace(-1.4, 1.4, 41) * hz0.half_width
    y = np.linspace(-20.0, 20.0, 41) * hz0.half_width
    dx, dy = x[1] - x[0], y[1] - y[0]
    across, face = (g.ravel() for g in np.meshgrid(x, y, indexing="ij"))
    n = across.size
    arm = 0.05  # m: cells at z = arm with normals along x have the arm n . (Y x r) = z
    cells = ContactCells(
        positions=np.column_stack([across, face, np.full(n, arm)]),
        normals=np.tile([1.0, 0.0, 0.0], (n, 1)),
        separation=across**2 / (2.0 * hz0.effective_radius), pair=np.zeros(n, int),
        pinion_radius=np.full(n, r1), gear_radius=np.full(n, r2), face=face, across=across,
        half_size=np.array([dx / 2.0, dy / 2.0]), tooth=np.zeros(n, int))
    res = solve_roll_angle(0.0, cells, *rigid, E_STAR, 1.0e5 * (y[-1] - y[0] + dy) * arm)
    p = (res.solution.forces / (dx * dy)).reshape(x.size, y.size)[:, y.size // 2]
    hz = line_contact(p.sum() * dx, r1, r2, E, NU, E, NU)
    on = p > 0.0
    slope, intercept = np.polyfit(x[on] ** 2, p[on] ** 2, 1)
    assert np.sqrt(intercept) == pytest.approx(hz.peak_pressure, rel=0.02)
    assert np.sqrt(-intercept / slope) == pytest.approx(hz.half_width, rel=0.02)


def test_solid_teeth_are_built_once_per_geometry(model, sector_cache, monkeypatch):
    """loaded_contact.solid_teeth: the same members as hypoid_sectors (array for array), one
    build per geometry (a second call does not rebuild), a changed blank rebuilds, and the
    shared members cannot be written."""
    from axlewhine.case import loaded_contact

    args = (BLANK, "concave", LAYOUT, 9, 4, 3, 4, 0.25 * MN, E, NU, sector_cache)
    loaded_contact.solid_teeth.cache_clear()
    try:
        first = loaded_contact.solid_teeth(*args)
        for mine, theirs in zip(first, model[1]):
            for f in dataclasses.fields(mine):
                a, b = getattr(mine, f.name), getattr(theirs, f.name)
                assert np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b
        builds = []
        monkeypatch.setattr(loaded_contact, "hypoid_sectors", lambda *a: builds.append(a) or first)
        assert loaded_contact.solid_teeth(*args) is first
        assert builds == []
        other = dataclasses.replace(BLANK, offset=1.01 * BLANK.offset)
        loaded_contact.solid_teeth(other, *args[1:])
        assert len(builds) == 1 and builds[0][0] == other
        with pytest.raises(ValueError, match="read-only"):
            first[0].far_field[0, 0] = 0.0
    finally:
        loaded_contact.solid_teeth.cache_clear()
