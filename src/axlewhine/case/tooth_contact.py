"""Unloaded-TCA inputs of one case from its merged parameters (``tooth_contact``; the
documented choices are in config/config.yaml)."""

from __future__ import annotations

from dataclasses import dataclass

from axlewhine.case.gear_set import hypoid_blank
from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.pinion_flank import EaseOff, Misalignment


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
    ``tooth_contact``); ``method`` overrides ``tooth_contact.method``."""
    tc = params["tooth_contact"]
    method = method or tc["method"]
    gear_set = params["gear_sets"][params["gear_set"]]
    if gear_set["pinion"]["hand"] != "left":
        raise ValueError(f"pinion hand = {gear_set['pinion']['hand']!r}: the TCA geometry is "
                         "built for the left-hand (below-centre) pinion of the project layout")
    direction = params["operating"]["direction"]
    if direction not in ("drive", "coast"):
        raise ValueError(f"operating.direction = {direction!r}: expected 'drive' or 'coast'")
    blank = hypoid_blank(
        gear_set, method=method, cutter_radius=tc["cutter_radius"][method],
        blade_groups=tc["blade_groups"], working_depth_factor=tc["working_depth_factor"],
        gear_addendum_fraction=tc["gear_addendum_fraction"],
        pitch_apexes=tc["pitch_apexes"])
    return TcaCase(blank=blank, side="concave" if direction == "drive" else "convex",
                   ease_off=EaseOff(**tc["ease_off"]), misalignment=Misalignment(**tc["misalignment"]),
                   n_l=tc["grid"]["lengthwise"], n_h=tc["grid"]["profile"],
                   n_roll=tc["roll_angles"], pairs=tuple(tc["pairs"]),
                   compound=tc["marking_compound"])
