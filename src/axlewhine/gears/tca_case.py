"""Unloaded-TCA inputs of one case from its merged parameters (proposed ``tooth_contact`` keys).

Defaults (documented choices, used while the keys are absent from the config):
face-milled gear, working depth 1.7 mean normal modules, gear addendum 0.22 of it, cutter radius
0.1143 m (face milled) / 0.088 m with 5 blade groups (face hobbed), 21 x 11 pinion cells,
21 roll angles per mesh cycle, tooth pairs -2..2, marking compound 6.35 um, pinion ease-off
0.05 1/m lengthwise and 0.4 1/m profile crowning (about 14 um at the toe/heel and 5 um at the
tip of gear set A), no misalignment.
"""

from __future__ import annotations

from dataclasses import dataclass

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.pinion_flank import EaseOff, Misalignment

DEFAULTS = {
    "method": "face_milled", "working_depth_factor": 1.7, "gear_addendum_fraction": 0.22,
    "cutter_radius": {"face_milled": 0.1143, "face_hobbed": 0.088}, "blade_groups": 5,
    "grid": {"lengthwise": 21, "profile": 11}, "roll_angles": 21, "pairs": [-2, -1, 0, 1, 2],
    "marking_compound": 6.35e-6, "ease_off": {"lengthwise": 0.05, "profile": 0.4, "bias": 0.0},
    "misalignment": {"offset": 0.0, "pinion_axial": 0.0, "gear_axial": 0.0, "shaft_angle": 0.0},
}


@dataclass(frozen=True)
class TcaCase:
    """Everything an unloaded TCA of one case needs.

    Attributes
    ----------
    blank : HypoidBlank
        Blank and cutting choices.
    side : str
        Loaded pinion flank.
    ease_off : EaseOff
        Pinion ease-off.
    misalignment : Misalignment
        Assembly errors.
    n_l, n_h : int
        Pinion contact-cell grid.
    n_roll : int
        Roll angles per mesh cycle.
    pairs : tuple of int
        Tooth pairs in reach.
    compound : float
        Marking-compound thickness [m].
    """

    blank: HypoidBlank
    side: str
    ease_off: EaseOff
    misalignment: Misalignment
    n_l: int
    n_h: int
    n_roll: int
    pairs: tuple[int, ...]
    compound: float


def tca_case(params: dict, method: str | None = None) -> TcaCase:
    """TCA inputs from merged case parameters (``gear_set``, ``gear_sets``, ``operating``,
    optional ``tooth_contact``); ``method`` overrides ``tooth_contact.method``."""
    tc = {**DEFAULTS, **params.get("tooth_contact", {})}
    method = method or tc["method"]
    gear_set = params["gear_sets"][params["gear_set"]]
    if gear_set["pinion"]["hand"] != "left":
        raise ValueError(f"pinion hand = {gear_set['pinion']['hand']!r}: the TCA geometry is "
                         "built for the left-hand (below-centre) pinion of the project layout")
    direction = params["operating"]["direction"]
    if direction not in ("drive", "coast"):
        raise ValueError(f"operating.direction = {direction!r}: expected 'drive' or 'coast'")
    blank = HypoidBlank.from_gear_set(
        gear_set, method=method, cutter_radius=tc["cutter_radius"][method],
        blade_groups=tc["blade_groups"], working_depth_factor=tc["working_depth_factor"],
        gear_addendum_fraction=tc["gear_addendum_fraction"])
    return TcaCase(blank=blank, side="concave" if direction == "drive" else "convex",
                   ease_off=EaseOff(**tc["ease_off"]), misalignment=Misalignment(**tc["misalignment"]),
                   n_l=tc["grid"]["lengthwise"], n_h=tc["grid"]["profile"],
                   n_roll=tc["roll_angles"], pairs=tuple(tc["pairs"]),
                   compound=tc["marking_compound"])
