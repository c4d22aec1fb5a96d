"""Design studies of a study file: ``sensitivity:`` (normalised derivatives of the outputs by
central differences) and ``robustness:`` (Monte-Carlo over assembly tolerances).

A study file with one of these keys runs its cases as usual and, in one job, perturbs its first
case in-process (:mod:`axlewhine.case.evaluate`). The parameters are configuration key paths;
when the plan is built, :func:`parse_design` checks the structure and :func:`check_design` each
key against the merged case (a leaf of the config, a number, a non-zero baseline for a relative
step, the unit of the schema), so a wrong entry stops before any job with a message naming the
key, the value and what was expected.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from axlewhine.gears.excitation import N_HARMONICS
from axlewhine.housing.morph import MORPH_KEYS

from .case import contact_roles, substructure_roles
from .leaves import get
from .loading import DESIGN_KINDS
from .stages import OWN_OUTPUT_LEAVES, stage_leaves

#: Stages whose results a design study takes from their cached jobs (the loaded contact, the
#: housing FE and BEM, the propeller shaft's Craig-Bampton model): a parameter they read would
#: need its own cases.
CACHED_STAGES = ("unloaded_tca", "loaded_tca", "mesh_condensation", "housing_mesh",
                 "housing_modes", "housing_cb", "acoustic_transfer", "shaft_cb")
#: The cached stages of a robustness study, which solves each sample's contact itself.
CONTACT_FREE = CACHED_STAGES[3:]

DISTRIBUTIONS = ("normal", "uniform")


class DesignError(ValueError):
    """A design-study entry is wrong; the message names the key, the value and what was expected."""


@dataclass(frozen=True)
class Sensitivity:
    """Central-difference sensitivities of the outputs to ``parameters``.

    Attributes
    ----------
    parameters : tuple of str
        Configuration key paths (numeric leaves, non-zero at the baseline unless stepped by
        absolute amounts).
    steps : tuple of float
        Two relative steps h (x (1 +- h)) [-]; the elasticities of both must agree.
    relative_tolerance, absolute_tolerance : float
        Agreement of the two steps' normalised derivatives: |s1 - s2| <= rel max(|s1|, |s2|)
        + abs [-, or dB per 10 % for the levels].
    absolute : dict
        Key -> ``steps`` (two absolute steps, x +- h), ``per`` (the reference change the slope
        is given per) and ``unit`` (the schema's) [the key's unit]: parameters entered as
        ``{key, steps, per, unit}``, for zero baselines (assembly errors, ease-off bias).
    """

    parameters: tuple[str, ...]
    steps: tuple[float, float]
    relative_tolerance: float
    absolute_tolerance: float
    absolute: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Tolerance:
    """The scatter of one parameter about its baseline value.

    Attributes
    ----------
    key : str
        Configuration key path.
    distribution : {"normal", "uniform"}
    sigma : float
        Standard deviation of ``normal`` [unit].
    limits : tuple of float
        (low, high) offsets of ``uniform`` [unit].
    unit : str
        Unit of the key (must be the schema's).
    """

    key: str
    distribution: str
    unit: str
    sigma: float = 0.0
    limits: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Robustness:
    """Monte-Carlo over assembly tolerances.

    Attributes
    ----------
    samples : int
        Monte-Carlo samples.
    seed : int
        Seed of ``numpy.random.default_rng`` (runs are identical).
    torques : tuple of float
        Pinion torques of the distributions [N m].
    percentiles : tuple of float
        Percentiles reported [%].
    bootstrap : int
        Bootstrap resamples of each percentile's standard error.
    tolerances : tuple of Tolerance
    """

    samples: int
    seed: int
    torques: tuple[float, ...]
    percentiles: tuple[float, ...]
    bootstrap: int
    tolerances: tuple[Tolerance, ...]


def _number(value, where: str, key: str, low: float | None = None, positive: bool = False
            ) -> float:
    """``value`` as a finite float, or an error naming ``key``."""
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if ok and positive and value <= 0:
        ok = False
    if ok and low is not None and value < low:
        ok = False
    if not ok:
        what = "a positive number" if positive else "a finite number"
        what += f" >= {low}" if low is not None else ""
        raise DesignError(f"{where}: key '{key}' = {value!r}: expected {what}")
    return float(value)


def _mapping(value, where: str, key: str, allowed: set[str], required: set[str]) -> Mapping:
    if not isinstance(value, Mapping):
        raise DesignError(f"{where}: key '{key}' = {value!r}: expected a mapping")
    unknown, missing = set(value) - allowed, required - set(value)
    if unknown or missing:
        raise DesignError(f"{where}: key '{key}': unknown keys {sorted(unknown)}, missing keys "
                          f"{sorted(missing)}: expected keys {sorted(allowed)}")
    return value


def _key_list(value, where: str, key: str) -> tuple[str, ...]:
    if (not isinstance(value, list) or not value
            or not all(isinstance(v, str) and v for v in value) or len(set(value)) != len(value)):
        raise DesignError(f"{where}: key '{key}' = {value!r}: expected a non-empty list of "
                          "distinct configuration key paths")
    return tuple(value)


def _two_steps(value, where: str, key: str, limit: float | None) -> tuple[float, float]:
    """Two different positive steps (below ``limit`` if given), or an error naming ``key``."""
    if not isinstance(value, list) or len(value) != 2:
        raise DesignError(f"{where}: key '{key}' = {value!r}: expected two steps")
    h = tuple(_number(s, where, key, positive=True) for s in value)
    if h[0] == h[1] or (limit is not None and max(h) >= limit):
        raise DesignError(f"{where}: key '{key}' = {value!r}: expected two different steps"
                          + (f" below {limit}" if limit is not None else ""))
    return h


def _parameter_entries(value, where: str) -> tuple[tuple[str, ...], dict]:
    """The parameter keys of ``sensitivity.parameters`` and the absolute-step entries."""
    if not isinstance(value, list):
        raise DesignError(f"{where}: key 'sensitivity.parameters' = {value!r}: expected a list")
    keys, absolute = [], {}
    for i, entry in enumerate(value):
        if isinstance(entry, Mapping):
            name = f"sensitivity.parameters.{i}"
            e = _mapping(entry, where, name, {"key", "steps", "per", "unit"},
                         {"key", "steps", "per", "unit"})
            if not isinstance(e["key"], str) or not isinstance(e["unit"], str):
                raise DesignError(f"{where}: key '{name}': expected a key path and a unit "
                                  f"(strings), got {e['key']!r}, {e['unit']!r}")
            absolute[e["key"]] = {"steps": _two_steps(e["steps"], where, f"{name}.steps", None),
                                  "per": _number(e["per"], where, f"{name}.per", positive=True),
                                  "unit": e["unit"]}
            entry = e["key"]
        keys.append(entry)
    return _key_list(keys, where, "sensitivity.parameters"), absolute


def parse_sensitivity(data, where: str) -> Sensitivity:
    """The ``sensitivity:`` entry of a study file (structure only; keys: :func:`check_design`)."""
    d = _mapping(data, where, "sensitivity", {"parameters", "steps", "tolerance"},
                 {"parameters", "steps", "tolerance"})
    h = _two_steps(d["steps"], where, "sensitivity.steps", 0.5)
    tol = _mapping(d["tolerance"], where, "sensitivity.tolerance", {"relative", "absolute"},
                   {"relative", "absolute"})
    keys, absolute = _parameter_entries(d["parameters"], where)
    return Sensitivity(keys, h,
                       _number(tol["relative"], where, "sensitivity.tolerance.relative", low=0),
                       _number(tol["absolute"], where, "sensitivity.tolerance.absolute", low=0),
                       absolute)


def _tolerance(entry, where: str, i: int) -> Tolerance:
    key = f"robustness.tolerances.{i}"
    e = _mapping(entry, where, key, {"key", "distribution", "sigma", "limits", "unit"},
                 {"key", "distribution", "unit"})
    kind = e["distribution"]
    if kind not in DISTRIBUTIONS:
        raise DesignError(f"{where}: key '{key}.distribution' = {kind!r}: expected one of "
                          f"{list(DISTRIBUTIONS)}")
    if not isinstance(e["key"], str) or not isinstance(e["unit"], str):
        raise DesignError(f"{where}: key '{key}': expected a key path and a unit (strings), got "
                          f"{e['key']!r}, {e['unit']!r}")
    if kind == "normal":
        if "sigma" not in e or "limits" in e:
            raise DesignError(f"{where}: key '{key}': a normal distribution takes 'sigma' only")
        return Tolerance(e["key"], kind, e["unit"],
                         sigma=_number(e["sigma"], where, f"{key}.sigma", positive=True))
    lim = e.get("limits")
    if "sigma" in e or not isinstance(lim, list) or len(lim) != 2:
        raise DesignError(f"{where}: key '{key}.limits' = {lim!r}: a uniform distribution takes "
                          "'limits' [low, high] only")
    low, high = (_number(v, where, f"{key}.limits") for v in lim)
    if not low < high:
        raise DesignError(f"{where}: key '{key}.limits' = {lim!r}: expected low < high")
    return Tolerance(e["key"], kind, e["unit"], limits=(low, high))


def parse_robustness(data, where: str) -> Robustness:
    """The ``robustness:`` entry of a study file (structure only; keys: :func:`check_design`)."""
    keys = {"samples", "seed", "torques", "percentiles", "bootstrap", "tolerances"}
    d = _mapping(data, where, "robustness", keys, keys)
    ints = {}
    for k, low in (("samples", 10), ("seed", 0), ("bootstrap", 20)):
        v = d[k]
        if not isinstance(v, int) or isinstance(v, bool) or v < low:
            raise DesignError(f"{where}: key 'robustness.{k}' = {v!r}: expected an integer >= {low}")
        ints[k] = v
    torques = d["torques"]
    if not isinstance(torques, list) or not torques:
        raise DesignError(f"{where}: key 'robustness.torques' = {torques!r}: expected a non-empty "
                          "list of torques [N m]")
    pct = d["percentiles"]
    if not isinstance(pct, list) or not pct:
        raise DesignError(f"{where}: key 'robustness.percentiles' = {pct!r}: expected a list")
    pct = tuple(_number(p, where, "robustness.percentiles", low=0) for p in pct)
    if max(pct) > 100:
        raise DesignError(f"{where}: key 'robustness.percentiles' = {list(pct)}: expected 0-100")
    tols = d["tolerances"]
    if not isinstance(tols, list) or not tols:
        raise DesignError(f"{where}: key 'robustness.tolerances' = {tols!r}: expected a non-empty "
                          "list of {key, distribution, sigma | limits, unit}")
    parsed = tuple(_tolerance(t, where, i) for i, t in enumerate(tols))
    _key_list([t.key for t in parsed], where, "robustness.tolerances.*.key")
    return Robustness(ints["samples"], ints["seed"],
                      tuple(_number(t, where, "robustness.torques", positive=True)
                            for t in torques), pct, ints["bootstrap"], parsed)


def morph_keys(parameters) -> tuple[str, ...]:
    """The sensitivity parameters that are housing morphs, in order."""
    return tuple(k for k in parameters if k in MORPH_KEYS)


def parse_design(data: Mapping, where: str) -> dict:
    """The design entries of a study file's mapping ``data``: kind -> parsed entry."""
    parsers = {"sensitivity": parse_sensitivity, "robustness": parse_robustness}
    return {kind: parsers[kind](data[kind], where) for kind in DESIGN_KINDS if kind in data}


def schema_unit(schema: Mapping, path: str) -> str | None:
    """The ``unit`` the schema gives the leaf ``path`` (None if it gives none)."""
    node = schema
    for part in path.split("."):
        node = node.get("properties", {}).get(part)
        if node is None:
            return None
    return node.get("unit")


def _numeric_leaf(params: Mapping, key: str, where: str, what: str) -> float:
    try:
        value = get(params, key)
    except (KeyError, TypeError):
        raise DesignError(f"{where}: {what} '{key}': not a key of the case's configuration; "
                          "expected a dotted key path of a numeric leaf "
                          "(e.g. bearings.axial_clearance_mm)") from None
    if isinstance(value, Mapping) or isinstance(value, bool) or not isinstance(value, (int, float)):
        raise DesignError(f"{where}: {what} '{key}' = {value!r}: expected a numeric leaf of the "
                          "configuration")
    return float(value)


def cached_reader(params: Mapping, key: str, stages: tuple[str, ...] = CACHED_STAGES
                  ) -> str | None:
    """The first of ``stages`` (of :data:`CACHED_STAGES`) the case runs that reads ``key`` for
    a result the study takes from its job (None if none; the leaves a stage reads for its own
    outputs only, :data:`axlewhine.case.stages.OWN_OUTPUT_LEAVES`, do not count)."""
    runs = set(CACHED_STAGES) - {"unloaded_tca", "loaded_tca", "mesh_condensation",
                                 "shaft_cb", "housing_cb"}
    tables = set(contact_roles(params).values())
    runs |= {"unloaded_tca"} if "unloaded" in tables else set()
    runs |= {"loaded_tca", "mesh_condensation"} if "ltca" in tables else set()
    runs |= set(substructure_roles(params)) & {"shaft_cb", "housing_cb"}
    for stage in stages:
        own = OWN_OUTPUT_LEAVES.get(stage, ())
        if stage in runs and any(key == leaf or key.startswith(leaf + ".")
                                 for leaf in stage_leaves(stage, params) if leaf not in own):
            return stage
    return None


def _check_morph(params: Mapping, key: str, sens: Sensitivity, where: str) -> None:
    """A housing morph parameter (:mod:`axlewhine.housing.morph`) needs the parametric carrier,
    relative steps, and a rigid housing in the dynamics (the reanalysis gives the forced
    response's basis, not a Craig-Bampton model)."""
    h = params["housing"]
    setting = (h["source"], h["geometry"])
    if setting != ("parametric", "carrier"):
        raise DesignError(f"{where}: sensitivity parameter '{key}' with housing.source = "
                          f"{setting[0]!r}, housing.geometry = {setting[1]!r}: expected "
                          "'parametric' and 'carrier' (the morph moves the carrier's mesh)")
    if key in sens.absolute:
        raise DesignError(f"{where}: sensitivity parameter '{key}': expected relative steps "
                          "(a plain key), got an absolute-step entry")
    if "housing_cb" in substructure_roles(params):
        raise DesignError(f"{where}: sensitivity parameter '{key}' with system.housing = "
                          f"{params['system']['housing']!r}: expected a rigid housing in the "
                          "dynamics (the reanalysis gives the forced response's basis only)")


def check_design(design: dict, params: Mapping, schema: Mapping, where: str) -> None:
    """Check every key of the design entries against the merged case ``params`` (the study's
    first case) and the schema's units."""
    sens = design.get("sensitivity")
    if sens is not None:
        # on the loaded-TCA mesh each evaluation can solve its own contact (robustness's path)
        cached = CONTACT_FREE if params["mesh"]["model"] == "ltca" else CACHED_STAGES
        for key in sens.parameters:
            value = _numeric_leaf(params, key, where, "sensitivity parameter")
            if key in sens.absolute:
                unit, given = schema_unit(schema, key), sens.absolute[key]["unit"]
                if unit is not None and given != unit:
                    raise DesignError(f"{where}: sensitivity parameter '{key}' unit = {given!r}: "
                                      f"expected the key's unit {unit!r}")
            elif value == 0.0:
                raise DesignError(f"{where}: sensitivity parameter '{key}' = 0 at the baseline: "
                                  "expected a non-zero value (the steps are relative), or an "
                                  "entry {key, steps, per, unit} with absolute steps")
            if key in MORPH_KEYS:
                _check_morph(params, key, sens, where)
            elif (stage := cached_reader(params, key, cached)) is not None:
                raise DesignError(f"{where}: sensitivity parameter '{key}' is read by stage "
                                  f"'{stage}', whose result the study takes from its cached job: "
                                  "expected a parameter of the per-case chain, or of the contact "
                                  "with mesh.model 'ltca', or a housing morph "
                                  f"{list(MORPH_KEYS)}")
    rob = design.get("robustness")
    if rob is not None:
        setting = (params["mesh"]["model"], params["tooth_contact"]["mounting"])
        if setting != ("ltca", "system"):
            raise DesignError(f"{where}: robustness with mesh.model = {setting[0]!r}, "
                              f"tooth_contact.mounting = {setting[1]!r}: expected 'ltca' and "
                              "'system' (each sample's loaded contact on the system mounting)")
        rolls = params["tooth_contact"]["roll_angles"]
        # harmonics_from_samples keeps fewer than n // 2 harmonics of n samples
        if rolls < 2 * (N_HARMONICS + 1):
            raise DesignError(f"{where}: robustness with tooth_contact.roll_angles = {rolls}: "
                              f"expected at least {2 * (N_HARMONICS + 1)} (the dynamics take "
                              f"{N_HARMONICS} TE harmonics from each sample's mesh table)")
        for t in rob.tolerances:
            _numeric_leaf(params, t.key, where, "robustness tolerance")
            if (stage := cached_reader(params, t.key, CONTACT_FREE)) is not None:
                raise DesignError(f"{where}: robustness tolerance '{t.key}' is read by stage "
                                  f"'{stage}', whose result the study takes from its cached job: "
                                  "expected a parameter of the contact or the per-case chain")
            unit = schema_unit(schema, t.key)
            if unit is not None and t.unit != unit:
                raise DesignError(f"{where}: robustness tolerance '{t.key}' unit = {t.unit!r}: "
                                  f"expected the key's unit {unit!r}")
