"""Loaded-TCA inputs of one case from its merged parameters (``tooth_contact`` and
``loaded_contact``; the documented choices are in config/config.yaml)."""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, fields, replace

import numpy as np

from axlewhine.gears.blank import HypoidBlank
from axlewhine.gears.hertz import contact_modulus
from axlewhine.gears.ltca import (
    ContactCells,
    RollAngleCompliance,
    RollAngleResult,
    loaded_tca,
    roll_angle_cells,
)
from axlewhine.gears.pinion_flank import E_Y
from axlewhine.gears.solid_compliance import SolidCompliance, hypoid_sectors
from axlewhine.gears.solid_sector import SectorLayout
from axlewhine.gears.spur_limit import virtual_pair
from axlewhine.gears.tca import TcaResult, unloaded_tca
from axlewhine.gears.tca_mesh import mesh_cycle_roll_angles
from axlewhine.gears.tooth_compliance import ToothCompliance, tooth_compliance
from axlewhine.gears.vectors import rotate

from .tooth_contact import tca_case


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
    pinion, gear : ToothCompliance or SolidCompliance
        Far-field compliance (cached influence matrices): virtual spur teeth or solid sectors
        (``loaded_contact.compliance``).
    modulus : float
        Contact modulus E* [Pa].
    cells_at : callable
        Roll angle [rad] -> :class:`ContactCells` (the same at every torque, built once).
    compliance_at : RollAngleCompliance
        Compliance of the cells per roll angle, assembled by the first solve and reused at
        every further torque.
    """

    blank: HypoidBlank
    roll_angles: np.ndarray
    tca: TcaResult
    pinion: ToothCompliance | SolidCompliance
    gear: ToothCompliance | SolidCompliance
    modulus: float
    cells_at: Callable[[float], ContactCells]
    compliance_at: RollAngleCompliance

    def solve(self, torque: float, progress: bool = True,
              start: list[np.ndarray] | None = None) -> list[RollAngleResult]:
        """Loaded TCA over the mesh cycle at pinion torque ``torque`` [N m]; each roll angle's
        contact solve started from the loaded cell centres ``start`` of a nearby geometry
        (``loaded_tca``) if given."""
        return loaded_tca(self.cells_at, self.roll_angles, self.pinion, self.gear, self.modulus,
                          float(torque), progress, self.compliance_at, start)


def sector_layout(solid: dict, blank: HypoidBlank, pairs: tuple[int, ...]) -> SectorLayout:
    """The solid sectors' layout from ``loaded_contact.solid`` (``solid``): enough teeth for
    the tooth pairs ``pairs`` of the TCA, the rim depth in normal modules of the blank, the
    web's layers and the cut faces (the members' mounting surfaces: :func:`web_depths`)."""
    return SectorLayout(teeth=max(solid["teeth"], 2 * max(abs(k) for k in pairs) + 1),
                        across=solid["across"], gap=solid["gap"], fillet=solid["fillet"],
                        rim=solid["rim"], rim_depth=solid["rim_depth"] * blank.mean_normal_module,
                        flare=solid["flare"], web=solid["web"], cyclic=solid["cuts"] == "cyclic")


def web_depths(solid: dict, blank: HypoidBlank) -> tuple[float, float]:
    """(pinion, gear) smallest web depths below the rim [m] from ``loaded_contact.solid``."""
    return tuple(solid[f"{body}_web_depth"] * blank.mean_normal_module
                 for body in ("pinion", "gear"))


@functools.lru_cache(maxsize=4)
def solid_teeth(*args) -> tuple[SolidCompliance, SolidCompliance]:
    """:func:`~axlewhine.gears.solid_compliance.hypoid_sectors` of ``args``, once per geometry
    in a process: a Monte-Carlo's samples and a sensitivity's contact steps keep the blank and
    the sector, so they share its flank grids, its cached influence coefficients (one read of
    the cache files) and the one warning that the pinion's other flank is not generated. The
    members are shared: their arrays are read-only."""
    teeth = hypoid_sectors(*args)
    for member in teeth:
        for f in fields(member):
            if isinstance(value := getattr(member, f.name), np.ndarray):
                value.setflags(write=False)
    return teeth


def ltca_case(params: dict, method: str, cache_dir: str, tca_start: np.ndarray | None = None) -> LtcaCase:
    """Unloaded TCA, tooth compliance (from or into ``cache_dir``) and contact cells of a case,
    for the gear cutting ``method`` (``face_milled`` or ``face_hobbed``); the TCA's ray casts
    started from ``tca_start`` (the ``ray_hits`` of a nearby case's TCA) if given."""
    lc = params["loaded_contact"]
    fe = lc["fe"]
    case = tca_case(params, method)
    case = replace(case, n_l=lc["grid"]["lengthwise"], n_h=lc["grid"]["profile"])
    blank = case.blank
    gear_set = params["gear_sets"][params["gear_set"]]
    alpha = blank.pressure_angle_concave if case.side == "concave" else blank.pressure_angle_convex
    vp, vg = virtual_pair(blank, gear_set["pinion"]["spiral_angle"], alpha, fe["clearance"],
                          fe["rim_depth"])
    e, nu = lc["youngs_modulus"], lc["poisson_ratio"]
    if lc["compliance"] == "solid":
        so = lc["solid"]
        teeth = solid_teeth(blank, case.side, sector_layout(so, blank, case.pairs),
                            so["stations"], so["profile"],
                            so["n_arc"], so["n_face"], fe["clearance"] * blank.mean_normal_module,
                            e, nu, cache_dir, so["opposite_flank"], web_depths(so, blank))
    else:
        teeth = [tooth_compliance(g.section(), g.flank_radii, fe["n_arc"], fe["n_face"], e, nu,
                                  fe["mesh_size"], fe["flank_mesh_size"], cache_dir=cache_dir)
                 for g in (vp, vg)]
    rolls = mesh_cycle_roll_angles(blank.pinion_teeth, case.n_roll)
    tca = unloaded_tca(blank, case.side, rolls, case.ease_off, case.misalignment, case.pairs,
                       case.n_l, case.n_h, case.compound, start=tca_start)
    cells = roll_angle_cells(tca, blank.pinion_teeth, vp.pitch_radius, vg.pitch_radius,
                             lc["reach"], tuple(lc["refine"]))
    modulus = contact_modulus(e, nu, e, nu)
    return LtcaCase(blank, rolls, tca, *teeth, modulus, cells,
                    RollAngleCompliance(cells, *teeth, modulus))


def rest_cells(case: LtcaCase, results: list[RollAngleResult]) -> dict[str, np.ndarray]:
    """The contact cells of every roll angle on the pinion at rest (each turned back by its
    pair's roll angle), for the loaded pattern: ``position`` and ``rest_position`` (N, 3) [m],
    the pinion blank coordinates ``cone_distance`` and ``height`` (N,) [m] and the cells'
    ``pressure`` (N,) [Pa]."""
    position = np.concatenate([r.cells.positions for r in results])
    turn = np.concatenate([r.roll_angle + 2.0 * np.pi * case.tca.pairs[r.cells.pair]
                           / case.blank.pinion_teeth for r in results])
    cone_distance, height = case.blank.pinion_cone().blank_coordinates(position)
    area = 4.0 * np.prod(results[0].cells.half_size)
    return dict(position=position, rest_position=rotate(position, E_Y, -turn),
                cone_distance=cone_distance, height=height,
                pressure=np.concatenate([r.solution.forces for r in results]) / area)
