"""Normalised sensitivities by central differences in the logarithm of a parameter.

For a parameter x and step h the derivative of an output y with respect to ln x is
(g(x (1 + h)) - g(x (1 - h))) / ln((1 + h) / (1 - h)), with g = ln y for an amplitude (the
elasticity d ln y / d ln x, [-]) and g = L for a level in dB; a level's slope is reported as
dB per 10 % of x, dL/d ln x * ln 1.1. The difference is centred in ln x, so its error is of
order h^2; two steps that agree show the step is inside the smooth range and above round-off.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Mapping

from .leaves import get

#: ln 1.1: a level's slope per unit ln x -> dB per 10 % of x.
PER_TEN_PERCENT = math.log(1.1)


def with_leaf(tree: Mapping, path: str, value) -> dict:
    """A deep copy of ``tree`` with the leaf at the dotted ``path`` set to ``value``."""
    out = copy.deepcopy(dict(tree))
    *parents, leaf = path.split(".")
    node = out
    for key in parents:
        node = node[key]
    if leaf not in node:
        raise KeyError(f"config key {path!r} is missing")
    node[leaf] = value
    return out


def scaled(params: Mapping, key: str, factor: float) -> dict:
    """A deep copy of ``params`` with the leaf ``key`` multiplied by ``factor``."""
    return with_leaf(params, key, float(get(params, key)) * factor)


def normalised_slope(minus: float, plus: float, step: float, kind: str) -> float:
    """The normalised central difference of an output (values at x (1 -+ step)).

    Parameters
    ----------
    minus, plus : float
        Output at x (1 - step) and x (1 + step) [its unit; dB for a level].
    step : float
        Relative step h [-].
    kind : {"level", "amplitude"}
        ``level``: dB per 10 % of x; ``amplitude``: d ln y / d ln x (both values must be > 0).
    """
    span = math.log((1.0 + step) / (1.0 - step))
    if kind == "level":
        return (plus - minus) / span * PER_TEN_PERCENT
    if minus <= 0.0 or plus <= 0.0:
        raise ValueError(f"elasticity of an amplitude needs positive values, got {minus}, {plus}")
    return (math.log(plus) - math.log(minus)) / span


def absolute_slope(minus: float, plus: float, step: float, per: float, kind: str) -> float:
    """The central difference of an output at x -+ ``step`` (a parameter whose baseline may be
    zero), per ``per`` of x: dB per ``per`` for a level, d ln y per ``per`` for an amplitude.

    Parameters
    ----------
    minus, plus : float
        Output at x - step and x + step [its unit; dB for a level].
    step, per : float
        Absolute step and the reference change the slope is given per [the key's unit].
    kind : {"level", "amplitude"}
    """
    if kind == "level":
        return (plus - minus) / (2.0 * step) * per
    if minus <= 0.0 or plus <= 0.0:
        raise ValueError(f"log-slope of an amplitude needs positive values, got {minus}, {plus}")
    return (math.log(plus) - math.log(minus)) / (2.0 * step) * per


def agree(a: float, b: float, relative: float, absolute: float) -> bool:
    """Whether two steps' slopes agree: |a - b| <= relative max(|a|, |b|) + absolute."""
    return abs(a - b) <= relative * max(abs(a), abs(b)) + absolute


def perturbed(params: Mapping, key: str, steps: tuple[float, ...],
              per: float | None = None) -> list[dict]:
    """The parameter sets of the central differences of ``key``: per step h, x (1 - h) and
    x (1 + h) (relative steps), or x - h and x + h with ``per`` (absolute steps), in order."""
    x = float(get(params, key))
    if per is None and x == 0.0:
        raise ValueError(f"sensitivity parameter '{key}' = 0: relative steps need a non-zero value")
    if per is None:
        return [scaled(params, key, f) for h in steps for f in (1.0 - h, 1.0 + h)]
    return [with_leaf(params, key, v) for h in steps for v in (x - h, x + h)]


def _slopes(values: list[Mapping[str, float]], steps: tuple[float, ...],
            kinds: Mapping[str, str], per: float | None) -> dict[str, list[float]]:
    """Slopes of each output at each step from the outputs at :func:`perturbed`'s sets."""
    out = {name: [] for name in kinds}
    for i, h in enumerate(steps):
        lo, hi = values[2 * i], values[2 * i + 1]
        for name, kind in kinds.items():
            out[name].append(normalised_slope(lo[name], hi[name], h, kind) if per is None
                             else absolute_slope(lo[name], hi[name], h, per, kind))
    return out


def parameter_sensitivity(outputs: Callable[[dict], Mapping[str, float]], params: Mapping,
                          key: str, steps: tuple[float, ...], kinds: Mapping[str, str],
                          per: float | None = None) -> dict[str, list[float]]:
    """Normalised slopes of every output to the parameter ``key`` at each step.

    Parameters
    ----------
    outputs : callable
        Case parameters -> output name -> value.
    params : Mapping
        Baseline case parameters.
    key : str
        Dotted key path of the parameter (non-zero at the baseline).
    steps : tuple of float
        Relative steps [-]; with ``per``, absolute steps [the key's unit].
    kinds : Mapping
        Output name -> ``level`` or ``amplitude`` (:func:`normalised_slope`).
    per : float, optional
        Absolute steps: the reference change the slopes are given per (:func:`absolute_slope`).

    Returns
    -------
    dict
        Output name -> slope at each step, in the order of ``steps``.
    """
    return _slopes([outputs(p) for p in perturbed(params, key, steps, per)], steps, kinds, per)


def sensitivity_table(outputs: Callable[[dict], Mapping[str, float]], params: Mapping,
                      parameters: tuple[str, ...], steps: tuple[float, float],
                      kinds: Mapping[str, str], relative: float, absolute: float,
                      progress: Callable[[int, str], None] | None = None,
                      absolute_steps: Mapping[str, Mapping] | None = None,
                      run: Callable = map) -> list[dict]:
    """One row per parameter and output: the slopes at both steps and whether they agree.

    Parameters
    ----------
    outputs, params, steps, kinds
        As :func:`parameter_sensitivity`.
    parameters : tuple of str
        Dotted key paths.
    relative, absolute : float
        Agreement tolerances of the two steps (:func:`agree`).
    progress : callable, optional
        Called with (index, key) before each parameter's outputs are read.
    absolute_steps : Mapping, optional
        Key -> ``steps`` (two absolute steps), ``per`` and ``unit``, for the parameters stepped
        by absolute amounts (zero baselines); the others take the relative ``steps``.
    run : callable, optional
        ``run(outputs, sets)`` maps ``outputs`` over every parameter set of the study, in
        order (``map``; a process pool's ``map`` evaluates them side by side, the same rows).

    Returns
    -------
    list of dict
        ``parameter``, ``value`` (baseline), ``output``, ``kind``, ``slope`` (the smaller
        step's), ``slope_step1``, ``slope_step2``, ``steps_agree``, ``per`` (what the slope is
        given per: ``+10 %`` or the absolute reference change and unit), ``rank`` (by |slope|
        within the output, 1 = most influential).
    """
    absolute_steps = absolute_steps or {}
    plan = []
    for key in parameters:
        own = absolute_steps.get(key)
        h = steps if own is None else tuple(own["steps"])
        plan.append((key, own, h, None if own is None else float(own["per"])))
    values = iter(run(outputs, [p for key, _, h, per in plan
                                for p in perturbed(params, key, h, per)]))
    rows = []
    for i, (key, own, h, per_value) in enumerate(plan):
        if progress is not None:
            progress(i, key)
        slopes = _slopes([next(values) for _ in range(2 * len(h))], h, kinds, per_value)
        small = int(min(range(len(h)), key=lambda j: h[j]))
        per = "+10 %" if own is None else f"{own['per']:g} {own['unit']}"
        for name, kind in kinds.items():
            s = slopes[name]
            rows.append({"parameter": key, "value": float(get(params, key)), "output": name,
                         "kind": kind, "slope": s[small], "slope_step1": s[0],
                         "slope_step2": s[1], "steps_agree": agree(s[0], s[1], relative, absolute),
                         "per": per})
    for name in kinds:
        mine = sorted((r for r in rows if r["output"] == name), key=lambda r: -abs(r["slope"]))
        for rank, r in enumerate(mine, start=1):
            r["rank"] = rank
    return rows
