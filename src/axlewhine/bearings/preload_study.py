"""Chapter-4 bearing preload study: stiffness, loaded rollers and contact stress vs clearance.

Preload only means something for a bearing pair on a shaft: a single bearing under a given load
just shifts axially by the clearance. Each case therefore solves the statically indeterminate
shaft-bearing system (:mod:`axlewhine.bearings.shaft_bearing`) under the mesh load with the
pair's axial clearance, at every cage position of two roller-pass periods of the tracked bearing
(all cages are turned by the same angle: the cage speed ratio of the two bearings differs by a
few per cent only), warm-starting each step from the previous one. Per step and bearing it
tabulates the diagonal bearing stiffness, the number of loaded rollers, the maximum roller load
and the peak Hertz pressure and von Mises stress.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from tqdm import tqdm

from axlewhine.bearings.axle_layout import ShaftLayout, layout_model
from axlewhine.bearings.shaft_bearing import point_load, solve_shaft_bearing
from axlewhine.bearings.tapered_roller import cage_positions, state_row

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class PreloadCase:
    """Tables of one preload case.

    Attributes
    ----------
    steps : pandas.DataFrame
        One row per cage step and bearing: ``step``, ``period_fraction`` [-], ``cage_angle``
        [rad], ``bearing`` (1-based within the layout), ``k_x, k_y, k_z, k_th_x, k_th_z``
        [N/m, N m/rad], ``loaded_rollers``, ``max_roller_load`` [N], ``max_pressure`` and
        ``max_von_mises`` [Pa], ``iterations``.
    summary : pandas.DataFrame
        One row per bearing: the step means of the stiffness terms, the min and max number of
        loaded rollers, the maxima of the stresses over the steps, and the static bearing load
        (``load_x, load_y, load_z`` [N]) at the first step.
    """

    steps: pd.DataFrame
    summary: pd.DataFrame


def preload_case(layout: ShaftLayout, mesh_point: np.ndarray, mesh_force: np.ndarray,
                 end_play: float, model: str, housing_youngs_modulus: float,
                 housing_poisson_ratio: float, periods: int = 2, steps_per_period: int = 21,
                 tracked_bearing: int = 0) -> PreloadCase:
    """Run one preload case: the shaft-bearing system over two roller-pass periods.

    Parameters
    ----------
    layout : ShaftLayout
        Shaft with its bearing pair (e.g. the pinion of :func:`axle_layout.pinion_layout`).
    mesh_point : ndarray, shape (3,)
        Mesh point in the body frame [m].
    mesh_force : ndarray, shape (3,)
        Mesh force on the body [N].
    end_play : float
        Axial clearance of the pair [m] (negative = preload).
    model : str
        ``"rigid_ring"`` or ``"flexible_ring"``.
    housing_youngs_modulus : float
        Housing modulus behind the cups [Pa].
    housing_poisson_ratio : float
        Housing Poisson ratio [-].
    periods : int
        Roller-pass periods of the tracked bearing [-].
    steps_per_period : int
        Steps per period [-].
    tracked_bearing : int
        Index of the bearing whose roller-pass period sets the steps.

    Returns
    -------
    PreloadCase
    """
    sb = layout_model(layout, model, end_play, housing_youngs_modulus, housing_poisson_ratio,
                      float(mesh_point[1]))
    load = point_load(sb, mesh_point, mesh_force)
    cages = cage_positions(layout.bearings[tracked_bearing], periods, steps_per_period)
    rows, start, first = [], None, None
    for step, cage in enumerate(cages):
        sol = solve_shaft_bearing(sb, load, cage, start=start)
        start = sol.displacement.ravel()
        first = sol if first is None else first
        for k, (mb, q) in enumerate(zip(sb.bearings, sol.bearing_displacements)):
            rows.append({"step": step, "period_fraction": step / steps_per_period,
                         "cage_angle": float(cage), "bearing": k + 1,
                         **state_row(mb, q, cage), "iterations": sol.iterations})
    steps = pd.DataFrame(rows)
    agg = {f"k_{n}": "mean" for n in ("x", "y", "z", "th_x", "th_z")}
    agg.update(max_roller_load="max", max_pressure="max", max_von_mises="max")
    summary = steps.groupby("bearing").agg(agg)
    summary["min_loaded_rollers"] = steps.groupby("bearing")["loaded_rollers"].min()
    summary["max_loaded_rollers"] = steps.groupby("bearing")["loaded_rollers"].max()
    for i, axis in enumerate("xyz"):
        summary[f"load_{axis}"] = first.bearing_loads[:, i]
    return PreloadCase(steps=steps, summary=summary.reset_index())


def preload_study(layout: ShaftLayout, mesh_point: np.ndarray, mesh_force: np.ndarray,
                  end_plays: Sequence[float], models: Sequence[str], housing_youngs_modulus: float,
                  housing_poisson_ratio: float, periods: int = 2,
                  steps_per_period: int = 21) -> PreloadCase:
    """All preload cases for all bearing models, stacked with ``model`` and ``clearance_mm``.

    Parameters
    ----------
    layout, mesh_point, mesh_force, housing_youngs_modulus, housing_poisson_ratio,
    periods, steps_per_period
        As in :func:`preload_case`.
    end_plays : sequence of float
        Pair axial clearances [m] (the source's {+0.02, 0, -0.02, -0.05, -0.1} mm).
    models : sequence of str
        Bearing models.

    Returns
    -------
    PreloadCase
        Both tables with two leading columns ``model`` and ``clearance_mm``.
    """
    steps, summaries = [], []
    t0 = time.perf_counter()
    for model in models:
        for c in tqdm(end_plays, desc=f"preload {model}", leave=False):
            case = preload_case(layout, mesh_point, mesh_force, c, model,
                                housing_youngs_modulus, housing_poisson_ratio, periods,
                                steps_per_period)
            for table, out in ((case.steps, steps), (case.summary, summaries)):
                out.append(table.assign(model=model, clearance_mm=c * 1e3))
    log.info("preload study: %d cases in %.2f s", len(models) * len(end_plays),
             time.perf_counter() - t0)
    lead = ["model", "clearance_mm"]

    def order(frames):
        table = pd.concat(frames, ignore_index=True)
        return table[lead + [c for c in table.columns if c not in lead]]

    return PreloadCase(steps=order(steps), summary=order(summaries))
