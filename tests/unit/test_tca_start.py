"""Unloaded TCA started from a nearby geometry's ray hits (the robustness samples' warm start):
the same contact as the cold start, and a start of another grid refused."""

import numpy as np
import pytest
import yaml

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.pinion_flank import EaseOff, Misalignment
from axlewhine.gears.tca import unloaded_tca

with open("config/config.yaml") as fh:
    CFG = yaml.safe_load(fh)
BLANK = hypoid_blank(CFG["gear_sets"]["A"], method="face_milled")
ROLLS = np.linspace(-np.pi, np.pi, 5) / 10
PAIRS = (-1, 0, 1)
EASE = EaseOff(lengthwise=0.05, profile=0.4)
# a robustness sample's size: 2 sigma of the assembly tolerances (ch8_robustness)
MOVED = Misalignment(offset=2.5e-5, pinion_axial=-2.5e-5, gear_axial=2.5e-5, shaft_angle=3e-4)


def test_a_start_from_the_baseline_gives_the_cold_start_contact():
    base = unloaded_tca(BLANK, roll_angles=ROLLS, ease_off=EASE, pairs=PAIRS, n_l=15, n_h=9)
    cold = unloaded_tca(BLANK, roll_angles=ROLLS, ease_off=EASE, misalignment=MOVED, pairs=PAIRS, n_l=15, n_h=9)
    warm = unloaded_tca(
        BLANK, roll_angles=ROLLS, ease_off=EASE, misalignment=MOVED, pairs=PAIRS, n_l=15, n_h=9, start=base.ray_hits
    )
    # the misalignment moves the TE by micro-radians: the comparison can see a wrong start
    assert np.abs(cold.transmission_error - base.transmission_error).max() > 1e-6
    # both converge to the 1e-13 m contact tolerance (over R_G ~ 0.1 m: 1e-12 rad)
    assert np.abs(warm.transmission_error - cold.transmission_error).max() < 1e-11
    assert np.abs(warm.contact_point - cold.contact_point).max() < 1e-9
    assert np.array_equal(np.isfinite(warm.separation), np.isfinite(cold.separation))
    assert np.nanmax(np.abs(warm.separation - cold.separation)) < 1e-12
    assert np.array_equal(warm.pattern, cold.pattern)


def test_a_start_of_another_grid_is_refused():
    # the ray hits of a 5 x 3 grid (one pair, 3 roll angles + the mean point) on a 7 x 3 grid
    with pytest.raises(ValueError, match="start of shape"):
        unloaded_tca(
            BLANK, roll_angles=ROLLS[:3], ease_off=EASE, pairs=(0,), n_l=7, n_h=3, start=np.zeros((4, 1, 15, 2))
        )
