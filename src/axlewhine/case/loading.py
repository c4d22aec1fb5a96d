"""Configuration: baseline, study cases as overrides, merging and validation.

A study file ``config/studies/<study>.yaml`` holds a description, optional ``common`` overrides
applied to every case, and named ``cases``, each a dictionary of overrides of the baseline.
An operating-map study holds a ``map`` block instead of ``cases``: it is stored as read and
expanded into cases by the plan (:func:`axlewhine.case.operating_map.expand_study`).
Every override key must exist in the baseline, and every merged case must satisfy the schema,
so a misspelt key or a negative mass stops the workflow before any job starts. Every number
must be finite (the schema's bounds let NaN through), a YAML mapping may not repeat a key (YAML
would keep the last one silently), and a case may override only the gear set it runs on.
"""

from __future__ import annotations

import copy
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import jsonschema
import yaml

from .figures import FIGURE_FAMILIES
from .leaves import leaf_paths

NAME = re.compile(r"^[a-z0-9_]+$")
#: Top-level keys of a study file that make it a design study (:mod:`axlewhine.case.design_study`,
#: which the plan parses them with).
DESIGN_KINDS = ("sensitivity", "robustness")


class ConfigError(ValueError):
    """A configuration error; the message names the key, the value and what was expected."""


@dataclass(frozen=True)
class Study:
    """A named study: its description and its cases (override dictionaries).

    Attributes
    ----------
    name : str
        Study name (file stem).
    description : str
        What the study shows.
    cases : dict
        Case name -> overrides of the baseline (``common`` already merged in).
    figures : tuple of str
        Figure families drawn for the study (default ``("dynamics",)``).
    map : dict or None
        The ``map`` block of an operating-map study, as read: the plan expands it into
        ``cases`` (:func:`axlewhine.case.operating_map.expand_study`), so that this module does
        not import the map's (the code digest of every script that imports it stays put).
    common : dict
        The study's ``common`` overrides (already merged into ``cases``; a map's cases, made by
        the plan, get them there).
    design : dict
        Design-study entries, kind -> entry: as read, then parsed by the plan
        (:func:`axlewhine.case.design_study.parse_design`).
    """

    name: str
    description: str
    cases: dict
    figures: tuple = ("dynamics",)
    map: dict | None = None
    design: dict = field(default_factory=dict)
    common: dict = field(default_factory=dict)


class UniqueKeyLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """A safe YAML loader that refuses a mapping repeating a key (plain YAML keeps the last);
    on libyaml's parser where PyYAML has it (about ten times faster than the pure-Python one:
    the workflow reads every study file whenever it starts)."""

    def __init__(self, stream):
        super().__init__(stream)
        self.name = getattr(stream, "name", "<yaml>")  # the file, for messages (libyaml has none)

    def construct_mapping(self, node, deep=False):
        """The mapping of ``node``; a repeated key raises :class:`ConfigError` naming it."""
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise ConfigError(f"{self.name}: duplicate key '{key}' at line {line} (first at "
                                  f"line {seen[key]}): expected each key once in a mapping")
            seen[key] = line
        return super().construct_mapping(node, deep)


def load_yaml(path: str | Path) -> dict:
    """Read a YAML mapping, naming the file in any error (a repeated key is one)."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"configuration file {path} does not exist")
    with open(path) as fh:
        data = yaml.load(fh, Loader=UniqueKeyLoader)
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level, got {type(data).__name__}")
    return data


def merge(base: dict, overrides: dict, where: str = "", _path: str = "") -> dict:
    """Deep-merge ``overrides`` into a copy of ``base``; unknown keys are errors.

    Parameters
    ----------
    base : dict
        Baseline parameters.
    overrides : dict
        Nested overrides; a mapping merges key by key, any other value replaces.
    where : str
        What the overrides come from, for the error message.
    """
    out = copy.deepcopy(base)
    for key, value in overrides.items():
        path = f"{_path}.{key}" if _path else str(key)
        if key not in base:
            raise ConfigError(f"{where}: unknown key '{path}' (not in the baseline config; "
                              f"expected one of {sorted(base)})")
        if isinstance(base[key], dict):
            if not isinstance(value, dict):
                raise ConfigError(f"{where}: key '{path}' = {value!r}: expected a mapping")
            out[key] = merge(base[key], value, where, path)
        else:
            out[key] = copy.deepcopy(value)
    return out


def non_finite(tree, path: str = "") -> list[tuple[str, float]]:
    """Every NaN or infinite number of a nested mapping/list, as (dotted key, value).

    List items are named by their index, as in the schema's messages
    (``mesh.te_harmonics.1.amplitude``).
    """
    if isinstance(tree, dict):
        items = tree.items()
    elif isinstance(tree, list):
        items = enumerate(tree)
    else:
        return [(path, tree)] if isinstance(tree, float) and not math.isfinite(tree) else []
    return [bad for key, value in items
            for bad in non_finite(value, f"{path}.{key}" if path else str(key))]


def validate(params: dict, schema: dict, where: str = "config") -> None:
    """Validate against the JSON schema and require every number finite; raise ConfigError
    naming the key path of every error.

    JSON Schema cannot state finiteness: a NaN compares false with every bound, so it passes
    ``minimum`` and ``maximum`` alike; the leaves are walked here instead.
    """
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(params), key=lambda e: list(e.absolute_path))
    lines = [f"  key '{key}' = {value}: expected a finite number"
             for key, value in non_finite(params)]
    for e in errors:
        key = ".".join(str(p) for p in e.absolute_path) or "<top level>"
        lines.append(f"  key '{key}': {e.message}")
    if lines:
        raise ConfigError(f"{where}: invalid configuration\n" + "\n".join(lines))


def load_study(path: str | Path) -> Study:
    """Read a study file and merge its ``common`` overrides into every case."""
    path = Path(path)
    data = load_yaml(path)
    unknown = set(data) - {"description", "common", "cases", "figures", "map", *DESIGN_KINDS}
    if unknown:
        raise ConfigError(f"{path}: unknown top-level keys {sorted(unknown)} "
                          f"(expected description, common, cases, figures, map, "
                          f"{', '.join(DESIGN_KINDS)})")
    figures = tuple(data.get("figures", ("dynamics",)))
    bad = [f for f in figures if f not in FIGURE_FAMILIES]
    if bad or not figures:
        raise ConfigError(f"{path}: key 'figures' = {list(figures)}: expected a non-empty list of "
                          f"{list(FIGURE_FAMILIES)}")
    cases = data.get("cases")
    if "map" in data:
        if "cases" in data:
            raise ConfigError(f"{path}: keys 'map' and 'cases' both given: expected one of them")
        cases = {}
    elif not isinstance(cases, dict) or not cases:
        raise ConfigError(f"{path}: key 'cases' must be a non-empty mapping of case name -> overrides")
    common = data.get("common") or {}
    merged = {}
    for name, overrides in cases.items():
        if not NAME.match(str(name)):
            raise ConfigError(f"{path}: case name '{name}' must match {NAME.pattern}")
        merged[name] = merge_overrides(common, overrides or {})
    design = {kind: data[kind] for kind in DESIGN_KINDS if kind in data}
    return Study(path.stem, str(data.get("description", "")), merged, figures, data.get("map"),
                 design, copy.deepcopy(common))


def merge_overrides(common: dict, overrides: dict) -> dict:
    """Combine two override dictionaries (case values win)."""
    out = copy.deepcopy(common)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge_overrides(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_studies(config: dict, study_dir: str | Path) -> dict[str, Study]:
    """Load the studies listed in ``config['run']['studies']``."""
    study_dir = Path(study_dir)
    studies = {}
    for name in config["run"]["studies"]:
        path = study_dir / f"{name}.yaml"
        if not path.is_file():
            available = sorted(p.stem for p in study_dir.glob("*.yaml"))
            raise ConfigError(f"config key 'run.studies': unknown study '{name}' "
                              f"(no {path}; available: {available})")
        studies[name] = load_study(path)
    return studies


def case_params(config: dict, study: Study, case: str, schema: dict) -> dict:
    """Merged, validated parameters of one case.

    Parameters
    ----------
    config : dict
        Baseline configuration (``run`` excluded from the result).
    study : Study
    case : str
        Case name; an unknown case is an error naming the study's cases.
    schema : dict
        JSON schema of the configuration.
    """
    if case not in study.cases:
        raise ConfigError(f"study '{study.name}': unknown case '{case}' "
                          f"(expected one of {sorted(study.cases)})")
    where = f"study '{study.name}', case '{case}'"
    params = merge(config, study.cases[case], where)
    validate(params, schema, where)
    unused = {k: v for k, v in study.cases[case].get("gear_sets", {}).items()
              if k != params["gear_set"]}
    if unused:
        keys = leaf_paths({"gear_sets": unused})
        raise ConfigError(f"{where}: overrides {keys} of a gear set the case does not run on "
                          f"(gear_set = {params['gear_set']!r}): expected overrides of "
                          f"gear_sets.{params['gear_set']} only (set gear_set to use another)")
    params.pop("run")
    return params


def key_table(schema: dict) -> str:
    """Markdown table of every leaf key of the schema: dotted key, unit, range, description."""
    defs = schema.get("$defs", {})
    rows = []

    def resolve(node):
        while "$ref" in node:
            node = {**defs[node["$ref"].rsplit("/", 1)[-1]],
                    **{k: v for k, v in node.items() if k != "$ref"}}
        return node

    def bounds(node):
        lo = node.get("minimum", node.get("exclusiveMinimum"))
        hi = node.get("maximum", node.get("exclusiveMaximum"))
        if "enum" in node:
            return " / ".join(str(v) for v in node["enum"])
        return "" if lo is None and hi is None else f"{'' if lo is None else lo} .. {'' if hi is None else hi}"

    def walk(node, path):
        node = resolve(node)
        if node.get("type") == "array" and "properties" in resolve(node.get("items", {})):
            walk(node["items"], f"{path}[]")
            return
        props = node.get("properties")
        if props is None:
            item = resolve(node.get("items", {}))
            rng = bounds(item) if node.get("type") == "array" else bounds(node)
            rows.append(f"| `{path}` | {node.get('unit', '')} | {rng} | {node.get('description', '')} |")
            return
        for key, sub in props.items():
            walk(sub, f"{path}.{key}" if path else key)

    walk(schema, "")
    return "\n".join(["| key | unit | range | description |", "| --- | --- | --- | --- |", *rows])
