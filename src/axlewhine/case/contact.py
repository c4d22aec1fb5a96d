"""Tooth-contact inputs of one case from its merged parameters: the unloaded TCA
(``tooth_contact``) and the loaded TCA (``tooth_contact`` and ``loaded_contact``); the documented
choices are in config/config.yaml."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import ContactCells, RollAngleResult, hypoid_cells, loaded_tca
from axlewhine.gears.pinion_flank import EaseOff, Misalignment
from axlewhine.gears.spur_limit import virtual_pair
from axlewhine.gears.tca import TcaResult, unloaded_tca
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles
from axlewhine.gears.tooth_compliance import ToothCompliance, tooth_compliance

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
    blank = HypoidBlank.from_gear_set(
        gear_set, method=method, cutter_radius=tc["cutter_radius"][method],
        blade_groups=tc["blade_groups"], working_depth_factor=tc["working_depth_factor"],
        gear_addendum_fraction=tc["gear_addendum_fraction"],
        pitch_apexes=tc["pitch_apexes"])
    return TcaCase(blank=blank, side="concave" if direction == "drive" else "convex",
                   ease_off=EaseOff(**tc["ease_off"]), misalignment=Misalignment(**tc["misalignment"]),
                   n_l=tc["grid"]["lengthwise"], n_h=tc["grid"]["profile"],
                   n_roll=tc["roll_angles"], pairs=tuple(tc["pairs"]),
                   compound=tc["marking_compound"])



@dataclass(frozen=True)
class LtcaCase:
    """Everything the loaded TCA of one case needs at any torque.

    Attributes
    ----------
    blank : HypoidBlank
        Blank and cutting choices.
    roll_angles : numpy.ndarray
        Pinion roll angles over one mesh cycle [rad].
    tca : TcaResult
        Unloaded TCA on the loaded-contact grid.
    pinion, gear : ToothCompliance
        Far-field tooth compliance of the virtual spur teeth (cached influence matrices).
    modulus : float
        Contact modulus E* [Pa].
    cells_at : callable
        Roll angle [rad] -> :class:`ContactCells`.
    """

    blank: HypoidBlank
    roll_angles: np.ndarray
    tca: TcaResult
    pinion: ToothCompliance
    gear: ToothCompliance
    modulus: float
    cells_at: Callable[[float], ContactCells]

    def solve(self, torque: float, progress: bool = True) -> list[RollAngleResult]:
        """Loaded TCA over the mesh cycle at pinion torque ``torque`` [N m]."""
        return loaded_tca(self.cells_at, self.roll_angles, self.pinion, self.gear, self.modulus,
                          float(torque), progress)


def ltca_case(params: dict, cache_dir: str) -> LtcaCase:
    """Unloaded TCA, tooth compliance (from or into ``cache_dir``) and contact cells of a case."""
    lc = params["loaded_contact"]
    fe = lc["fe"]
    case = tca_case(params)
    case = replace(case, n_l=lc["grid"]["lengthwise"], n_h=lc["grid"]["profile"])
    blank = case.blank
    gear_set = params["gear_sets"][params["gear_set"]]
    alpha = blank.pressure_angle_concave if case.side == "concave" else blank.pressure_angle_convex
    vp, vg = virtual_pair(blank, gear_set["pinion"]["spiral_angle"], alpha, fe["clearance"],
                          fe["rim_depth"])
    e, nu = lc["youngs_modulus"], lc["poisson_ratio"]
    teeth = [tooth_compliance(g.section(), g.flank_radii, fe["n_arc"], fe["n_face"], e, nu,
                              fe["mesh_size"], fe["flank_mesh_size"], cache_dir=cache_dir)
             for g in (vp, vg)]
    rolls = mesh_cycle_roll_angles(blank.pinion_teeth, case.n_roll)
    tca = unloaded_tca(blank, case.side, rolls, case.ease_off, case.misalignment, case.pairs,
                       case.n_l, case.n_h, case.compound)
    index = {float(p): i for i, p in enumerate(rolls)}

    def cells(phi):
        return hypoid_cells(tca, index[float(phi)], blank.pinion_teeth, vp.pitch_radius,
                            vg.pitch_radius, lc["reach"], tuple(lc["refine"]))

    return LtcaCase(blank, rolls, tca, *teeth, contact_modulus(e, nu, e, nu), cells)
