"""Cross-key checks of one case: rules between config keys that the JSON schema cannot state.

They run when the workflow's DAG is built, on every merged case, so an impossible combination
stops before any job (not after an 80 s, 4.5 GB housing job) with the keys named, the values
and what is expected. The schema checks each key on its own; these check keys together.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping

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


def _multi_point_needs_ltca(p: Mapping) -> str | None:
    if p["dynamics"]["nonlinear"]["mesh_points"] == "multi" and p["mesh"]["model"] != "ltca":
        return (f"dynamics.nonlinear.mesh_points = 'multi' with mesh.model = "
                f"{p['mesh']['model']!r}: expected mesh.model 'ltca' (only the loaded TCA "
                "condenses per tooth pair)")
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


#: Check -> the workflow parts it concerns (``always``, or a figure family the study draws:
#: a check of the housing response applies only where a housing response is computed).
CHECKS: tuple[tuple[Callable[[Mapping], str | None], frozenset[str]], ...] = (
    (flexible_housing_needs_two_port, frozenset({"always"})),
    (_multi_point_needs_ltca, frozenset({"always"})),
    (_settle_below_cycles, frozenset({"always"})),
    (_frf_within_basis, frozenset({"housing"})),
    (_lines_within_basis, frozenset({"housing", "acoustics"})),
    (_left_hand_pinion, frozenset({"contact", "tca"})),
)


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
    active = {"always", *parts}
    errors = [msg for check, scope in CHECKS if scope & active and (msg := check(params))]
    if errors:
        raise ConfigError(f"{where}: inconsistent configuration\n" +
                          "\n".join(f"  {e}" for e in errors))
