"""Cross-key checks of one case: rules between config keys that the JSON schema cannot state.

They run when the workflow's DAG is built, on every merged case, so an impossible combination
stops before any job (not after an 80 s, 4.5 GB housing job) with the keys named, the values
and what is expected. The schema checks each key on its own; these check keys together.

Beside the errors, :data:`WARNINGS` flag inputs that are legal but outside a model's validity
(a housing mesh too coarse for its wall, a torque beyond the teeth's capacity): the plan logs
them once and each case's parameter record keeps its own.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection, Mapping
from pathlib import Path

from .lines import case_lines
from .loading import ConfigError


def flexible_housing_needs_two_port(p: Mapping) -> str | None:
    """Why the case's housing and support models do not fit together, or None."""
    s = p["system"]
    if s["housing"] == "flexible" and s["support_model"] != "shaft_bearing":
        return (f"system.housing = 'flexible' with system.support_model = {s['support_model']!r}: "
                "expected system.support_model 'shaft_bearing' (the flexible housing joins the "
                "bodies through the shaft-bearing two-port)")
    return None


def _support_scale_on_lumped_supports(p: Mapping) -> str | None:
    s = p["system"]
    scaled = {b: s[b]["support_scale"] for b in ("pinion", "gear")
              if any(v != 1.0 for v in s[b]["support_scale"].values())}
    if s["housing"] == "flexible" and scaled:
        return (f"system.<body>.support_scale = {scaled} with system.housing = 'flexible': "
                "expected 1.0 (the scale acts on the lumped supports; the flexible housing "
                "joins the bodies through the unscaled shaft-bearing two-port)")
    return None


def _multi_point_needs_ltca(p: Mapping) -> str | None:
    if p["dynamics"]["nonlinear"]["mesh_points"] == "multi" and p["mesh"]["model"] != "ltca":
        return (f"dynamics.nonlinear.mesh_points = 'multi' with mesh.model = "
                f"{p['mesh']['model']!r}: expected mesh.model 'ltca' (only the loaded TCA "
                "condenses per tooth pair)")
    return None


def _bearing_k_t_on_grounded_shaft_bearing(p: Mapping) -> str | None:
    s = p["system"]
    if p["dynamics"]["nonlinear"]["bearing_stiffness"] == "time_varying" and (
            s["support_model"] != "shaft_bearing" or s["housing"] != "rigid"):
        return ("dynamics.nonlinear.bearing_stiffness = 'time_varying' with "
                f"system.support_model = {s['support_model']!r}, system.housing = "
                f"{s['housing']!r}: expected 'shaft_bearing' on a 'rigid' housing (the bearings' "
                "K(t) varies the grounded K_SB)")
    return None


def _settle_below_cycles(p: Mapping) -> str | None:
    nl = p["dynamics"]["nonlinear"]
    if nl["settle_cycles"] >= nl["mesh_cycles"]:
        return (f"dynamics.nonlinear.settle_cycles = {nl['settle_cycles']} with "
                f"dynamics.nonlinear.mesh_cycles = {nl['mesh_cycles']}: expected settle_cycles "
                "below mesh_cycles (the cycles after the settling ones are analysed)")
    return None


def _frf_within_basis(p: Mapping) -> str | None:
    h = p["housing"]
    if h["frf_max_hz"] > h["response_cutoff_hz"]:
        return (f"housing.frf_max_hz = {h['frf_max_hz']:g} Hz with housing.response_cutoff_hz = "
                f"{h['response_cutoff_hz']:g} Hz: expected frf_max_hz at most response_cutoff_hz "
                "(the FRF is built from the response basis)")
    return None


def _lines_within_basis(p: Mapping) -> str | None:
    try:
        top = float(case_lines(p).frequency_hz.max())
    except ValueError as err:
        return str(err)
    cutoff = p["housing"]["response_cutoff_hz"]
    if top > cutoff:
        return (f"acoustics.spectrum: the highest line is {top:g} Hz with "
                f"housing.response_cutoff_hz = {cutoff:g} Hz: expected every line at most the "
                "response cut-off (raise housing.response_cutoff_hz or lower "
                "acoustics.spectrum.band_hz / orders)")
    return None


def _left_hand_pinion(p: Mapping) -> str | None:
    gs = p["gear_set"]
    if p["gear_sets"][gs]["pinion"]["hand"] != "left":
        return (f"gear_sets.{gs}.pinion.hand = {p['gear_sets'][gs]['pinion']['hand']!r}: "
                "expected 'left' (the tooth-contact geometry is built for the left-hand, "
                "below-centre pinion of the project layout)")
    return None


#: Largest relative difference of the members' normal base pitch r cos(beta) / N accepted
#: [-]. Published sets: A 2.7 % (10x43, Tables 3.1/4.1), B 0.0007 % (14x45, Table 7.1); one
#: pinion tooth more or fewer is 6.6-12 % (A) and 6.7-7.1 % (B), doubling it ~49 %.
PITCH_TOLERANCE = 0.05


def _imported_housing_named(p: Mapping) -> str | None:
    """Why an imported housing (``housing.source`` step or mesh) cannot be read, or None."""
    h = p["housing"]
    if h["source"] == "parametric":
        return None
    imp = h["import"]
    suffixes = {"step": (".step", ".stp"), "mesh": (".msh", ".inp", ".bdf", ".nas", ".vtu")}[h["source"]]
    if not imp["file"].lower().endswith(suffixes):
        return (f"housing.import.file = {imp['file']!r} with housing.source = {h['source']!r}: "
                f"expected a file ending in {' or '.join(suffixes)}")
    if not Path(imp["file"]).is_file():
        return f"housing.import.file = {imp['file']!r}: no such file (relative to the project directory)"
    if not imp["fixed_group"] and not imp["fixed_boxes"]:
        return ("housing.import.fixed_group = '' and housing.import.fixed_boxes = []: expected a "
                "group of the file or at least one box naming the fixed interface")
    return None


def _teeth_fit_pitch(p: Mapping) -> str | None:
    gs = p["gear_set"]
    members = {m: p["gear_sets"][gs][m] for m in ("pinion", "gear")}
    pitch = {m: d["pitch_radius"] * math.cos(d["spiral_angle"]) / d["teeth"]
             for m, d in members.items()}
    diff = abs(pitch["pinion"] - pitch["gear"]) / max(pitch.values())
    if diff > PITCH_TOLERANCE:
        values = ", ".join(f"gear_sets.{gs}.{m}.{k} = {members[m][k]:g}"
                           for m in members for k in ("teeth", "pitch_radius", "spiral_angle"))
        return (f"{values}: the normal pitches r cos(beta) / N of pinion and gear differ by "
                f"{100 * diff:.1f} % ({1e3 * pitch['pinion']:.4f} vs {1e3 * pitch['gear']:.4f} "
                f"mm): expected at most {100 * PITCH_TOLERANCE:g} % (the teeth of a pair share "
                "one pitch; check the tooth counts)")
    return None


def _bearings_in_order(p: Mapping) -> str | None:
    lay = p["layout"]
    (y1, y2), (x3, x4) = lay["pinion_bearing_y"], lay["gear_bearing_x"]
    yc, xc = lay["pinion_body_centre_y"], lay["gear_body_centre_x"]
    out = []
    if not yc < y1 < y2:
        out.append(f"layout.pinion_bearing_y = {[y1, y2]} with layout.pinion_body_centre_y = "
                   f"{yc:g} m: expected body centre < bearing 1 (head) < bearing 2 (tail) "
                   "along Y_f (the overhung pinion)")
    if not x3 < xc < x4:
        out.append(f"layout.gear_bearing_x = {[x3, x4]} with layout.gear_body_centre_x = "
                   f"{xc:g} m: expected bearing 3 < body centre < bearing 4 along X_f (the "
                   "straddled gear)")
    return "; ".join(out) or None


#: Check -> the workflow parts it concerns (``always``, or a figure family the study draws:
#: a check of the housing response applies only where a housing response is computed).
CHECKS: tuple[tuple[Callable[[Mapping], str | None], frozenset[str]], ...] = (
    (flexible_housing_needs_two_port, frozenset({"always"})),
    (_multi_point_needs_ltca, frozenset({"always"})),
    (_support_scale_on_lumped_supports, frozenset({"always"})),
    (_settle_below_cycles, frozenset({"always"})),
    (_bearing_k_t_on_grounded_shaft_bearing, frozenset({"always"})),
    (_frf_within_basis, frozenset({"housing"})),
    (_lines_within_basis, frozenset({"housing", "acoustics"})),
    (_left_hand_pinion, frozenset({"contact", "tca"})),
    (_teeth_fit_pitch, frozenset({"always"})),
    (_bearings_in_order, frozenset({"always"})),
    (_imported_housing_named, frozenset({"housing", "acoustics", "housing_fe"})),
)

#: Quadratic elements the housing mesh must put through each wall (issue 19): with two, the
#: wall's bending is carried by two quadratic fields, not by one flattened tet (one element of
#: twice the wall's thickness stiffened the round-one housing's modes by 9-28 % at 11x).
ELEMENTS_THROUGH_WALL = 2
#: The walls of the parametric housing by their keys (``housing.carrier.*`` on the carrier).
_WALLS = ("wall_thickness", "end_wall_thickness", "flange_thickness")
_CARRIER_WALLS = ("cover_flange_thickness", "cover_thickness", "rib_thickness", "tube_flange_thickness")
#: Allowable tooth-root bending stress of the torque bound [Pa]: chosen, a short-life level
#: of carburized gear steel; with BENDING_FACTOR an order of magnitude, not a rating.
ALLOWABLE_BENDING_STRESS = 5.0e8
#: Bending geometry factor J of the bound (Lewis-type, bevel-gear order) [-]: chosen.
BENDING_FACTOR = 0.25


def pinion_torque_bound(gear_set: Mapping) -> float:
    """Pinion torque at which the mean tooth-root bending stress reaches its allowable [N m].

    ``T = sigma_allow J b m_n r_p``: tangential force ``T / r_p`` on the narrower face ``b``,
    normal module ``m_n = 2 r_p cos(beta_p) / N_p``, one tooth carrying it. It is a bound of
    the bending capacity for a warning (about 1900 N m for set A, 1400 N m for set B), not a
    gear rating: load sharing, dynamic and life factors are left out.

    Parameters
    ----------
    gear_set : Mapping
        One entry of ``gear_sets`` (pinion and gear ``pitch_radius`` [m], ``face_width``
        [m], pinion ``spiral_angle`` [rad] and ``teeth``).
    """
    pinion, gear = gear_set["pinion"], gear_set["gear"]
    r = pinion["pitch_radius"]
    module = 2.0 * r * math.cos(pinion["spiral_angle"]) / pinion["teeth"]
    width = min(pinion["face_width"], gear["face_width"])
    return ALLOWABLE_BENDING_STRESS * BENDING_FACTOR * width * module * r


def housing_walls(h: Mapping) -> dict[str, float]:
    """The wall thicknesses of the parametric housing ``h`` (the ``housing`` block) by key [m]."""
    walls = {f"housing.{k}": h[k] for k in _WALLS}
    if h["geometry"] == "carrier":
        walls |= {f"housing.carrier.{k}": h["carrier"][k] for k in _CARRIER_WALLS}
    return walls


def _mesh_resolves_wall(p: Mapping) -> str | None:
    h = p["housing"]
    if h["source"] != "parametric":
        return None
    thin = {k: t for k, t in housing_walls(h).items() if h["mesh_size"] > t / ELEMENTS_THROUGH_WALL}
    if not thin:
        return None
    named = ", ".join(f"{k} = {t:g} m" for k, t in sorted(thin.items(), key=lambda kv: kv[1]))
    return (f"housing.mesh_size = {h['mesh_size']:g} m: fewer than {ELEMENTS_THROUGH_WALL} quadratic "
            f"elements through the walls {named} (expected mesh_size <= "
            f"{min(thin.values()) / ELEMENTS_THROUGH_WALL:g} m); the housing modes are stiffer than "
            "converged (see the housing's two-size modal convergence)")


def _torque_within_teeth(p: Mapping) -> str | None:
    gs = p["gear_set"]
    bound = pinion_torque_bound(p["gear_sets"][gs])
    torque = p["operating"]["torque"]
    if torque > bound:
        return (f"operating.torque = {torque:g} N m on gear_sets.{gs}: beyond the tooth bending "
                f"bound {bound:.0f} N m (checks.pinion_torque_bound): the linear contact and "
                "material models are outside their validity")
    return None


#: Warning -> the workflow parts it concerns (as CHECKS; ``housing_fe`` when the case runs the
#: housing FE for its dynamics).
WARNINGS: tuple[tuple[Callable[[Mapping], str | None], frozenset[str]], ...] = (
    (_mesh_resolves_wall, frozenset({"housing", "acoustics", "housing_fe"})),
    (_torque_within_teeth, frozenset({"always"})),
)


def _broken(rules, params: Mapping, parts: Collection[str]) -> list[str]:
    active = {"always", *parts}
    return [msg for rule, scope in rules if scope & active and (msg := rule(params))]


def case_warnings(params: Mapping, parts: Collection[str]) -> tuple[str, ...]:
    """The :data:`WARNINGS` a case raises: legal inputs outside a model's validity.

    Parameters
    ----------
    params : Mapping
        Merged, schema-valid case parameters.
    parts : collection of str
        The parts of the workflow the case runs (as :func:`check_case`).
    """
    return tuple(_broken(WARNINGS, params, parts))


def check_case(params: Mapping, where: str, parts: Collection[str]) -> None:
    """Raise :class:`ConfigError` listing every cross-key rule the case breaks.

    Parameters
    ----------
    params : Mapping
        Merged, schema-valid case parameters.
    where : str
        The case, for the message (``study 'ch3', case 'baseline'``).
    parts : collection of str
        The parts of the workflow the case runs: its study's figure families, and ``tca`` when
        its mesh model needs the tooth contact.
    """
    errors = _broken(CHECKS, params, parts)
    if errors:
        raise ConfigError(f"{where}: inconsistent configuration\n" +
                          "\n".join(f"  {e}" for e in errors))
