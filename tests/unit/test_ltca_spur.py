"""Loaded TCA in the spur-gear limit: ISO 6336 stiffness order, contact steps, periodicity,
force and moment balance, load dependence.

Reference: ISO 6336-1:2019, section 9 (single stiffness c'_th = 1/q' from eq 9.3 with the
coefficients of its Table 9.1; mesh stiffness c_gamma_alpha = c' (0.75 eps_alpha + 0.25)).
"""

import numpy as np
import pytest

from axlewhine.gears.excitation import harmonics_from_samples
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import loaded_tca, torque_sweep
from axlewhine.gears.spur_limit import SpurGear, SpurPair
from axlewhine.gears.tooth_compliance import tooth_compliance

E, NU = 2.06e11, 0.3
B = 0.02
PAIR = SpurPair(SpurGear(20, 4e-3, np.radians(20.0), B, 0.01), SpurGear(40, 4e-3, np.radians(20.0), B, 0.01))
E_STAR = contact_modulus(E, NU, E, NU)
TORQUE = 200.0  # N m: 70 N/mm line load on one pair, a typical ISO 6336 test load


@pytest.fixture(scope="module")
def teeth(tmp_path_factory):
    cache = tmp_path_factory.mktemp("tooth_cache")
    (rp, rg) = PAIR.flank_radii()
    return tuple(
        tooth_compliance(g.section(), r, 5, 6, E, NU, 4e-3, 2e-3, cache_dir=cache)
        for g, r in ((PAIR.pinion, rp), (PAIR.gear, rg))
    )


def cells(phi, relief=0.0):
    return PAIR.contact_cells(phi, 16, 9, 0.4e-3, tip_relief=relief, relief_length=2e-3)


@pytest.fixture(scope="module")
def cycle(teeth):
    phis = np.arange(21) / 21 * PAIR.mesh_cycle
    return phis, loaded_tca(cells, phis, *teeth, E_STAR, TORQUE, progress=False)


def iso_single_stiffness(z1, z2):
    """c'_th [N/(mm um)] of ISO 6336-1 eq 9.3, zero profile shift, spur."""
    q = 0.04723 + 0.15551 / z1 + 0.25791 / z2
    return 1.0 / q


def test_spur_stiffness_in_iso_range_with_contact_steps(cycle):
    _, res = cycle
    k = np.array([r.single.k_m for r in res]) / B / 1e9  # N/(mm um)
    pairs = np.array([r.loaded_pairs for r in res])
    assert set(pairs.tolist()) == {1, 2}
    single, double = k[pairs == 1], k[pairs == 2]
    # Single-pair stiffness c' inside the ISO range and near the ISO theoretical value.
    assert 12.0 <= single.mean() <= 22.0
    c_th = iso_single_stiffness(20, 40)
    assert single.mean() == pytest.approx(c_th, rel=0.15)
    # Mean mesh stiffness against c_gamma_alpha,th = c'_th (0.75 eps + 0.25): 24.0 N/(mm um)
    # here, above ISO's 12-22 for real gears, which carry C_M = 0.8 and C_B = 0.975 (-> 18.7).
    # The FE rim segment is clamped on its radial cuts (rigid neighbours, no foundation
    # compliance), the theoretical model's assumption; with free cuts it drops to about 8.
    c_gamma = c_th * (0.75 * PAIR.contact_ratio + 0.25)
    assert k.mean() == pytest.approx(c_gamma, rel=0.15)
    # Steps: double contact far stiffer than single contact.
    assert double.min() > 1.4 * single.max()
    # Share of double contact over the cycle follows the contact ratio (21 samples).
    assert np.mean(pairs == 2) == pytest.approx(PAIR.contact_ratio - 1.0, abs=1.5 / 21)


def test_force_and_moment_balance(cycle):
    _, res = cycle
    for r in res:
        f, c = r.solution.forces, r.cells
        assert np.sum(c.arms * f) == pytest.approx(TORQUE, rel=1e-6)
        force = c.normals.T @ f
        moment = np.cross(c.positions, c.normals).T @ f
        st = r.single
        assert st.force * st.direction == pytest.approx(force, rel=1e-6)
        # Condensed force on its mesh point: same moment about the pinion axis (torque) and
        # about the gear axis (gear torque = T z2/z1 for parallel normals).
        assert np.cross(st.point, st.force * st.direction)[1] == pytest.approx(moment[1], rel=1e-6)
        assert moment[1] == pytest.approx(TORQUE, rel=1e-6)
        o2 = np.array([0.0, 0.0, PAIR.centre_distance])
        gear_moment = np.cross(c.positions - o2, c.normals).T @ f
        gear_t = np.cross(st.point - o2, st.force * st.direction)[1]
        assert gear_t == pytest.approx(gear_moment[1], rel=1e-6)
        # Gear torque T z2/z1, to the O(band / r_b) of the parallel normals across the band.
        assert -gear_t == pytest.approx(TORQUE * 40 / 20, rel=1e-3)
        total = sum(p.force * p.direction for p in r.pairs.values())
        assert total == pytest.approx(force, rel=1e-6)


def test_periodic_over_one_mesh_cycle(teeth, cycle):
    phis, res = cycle
    shifted = loaded_tca(cells, phis[[0, 7, 15]] + PAIR.mesh_cycle, *teeth, E_STAR, TORQUE, progress=False)
    for i, r in zip([0, 7, 15], shifted):
        assert r.single.k_m == pytest.approx(res[i].single.k_m, rel=1e-9)
        assert r.single.e_L == pytest.approx(res[i].single.e_L, rel=1e-9)
        # The same physical tooth carries the next pair label one cycle later.
        assert {p - 1: s.k_m for p, s in res[i].pairs.items()} == pytest.approx(
            {p: s.k_m for p, s in r.pairs.items()}, rel=1e-9
        )
    mean, h = harmonics_from_samples([r.single.e_L for r in res], 3)
    amp = np.abs(h)
    assert amp[0] > amp[1] > 0.0
    assert 0.0 < amp[0] < mean


def test_contact_grows_with_torque(teeth):
    """With tip relief: more loaded pairs and a larger contact area as the torque rises."""
    phis = np.array([0.02, 0.06, 0.15, 0.245, 0.29])
    sweep = torque_sweep(lambda p: cells(p, relief=10e-6), phis, *teeth, E_STAR,
                         [20.0, 100.0, 400.0, 1200.0], progress=False)
    area = np.array([[r.contact_area for r in res] for res in sweep.values()])
    npairs = np.array([[r.loaded_pairs for r in res] for res in sweep.values()])
    assert np.all(np.diff(area, axis=0) >= 0.0)
    assert np.all(np.diff(npairs, axis=0) >= 0)
    assert npairs[0].sum() < npairs[-1].sum()
    k = np.array([[r.single.k_m for r in res] for res in sweep.values()]).mean(axis=1)
    assert np.all(np.diff(k) > 0.0)  # stiffening with load (Hertz and relief engagement)
