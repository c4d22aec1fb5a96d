"""Identify an unpublished shaft and bearing layout from a published K_SB diagonal.

The source publishes the lumped support stiffness of each body (Table 6.1: lateral, axial and
bending terms, the diagonal of K_SB, eq 6.23-6.24) but not the shafts, bearing positions or
mounting that give it. This module parametrises the layout of :mod:`axle_layout` by a few
physical quantities (bearing load-centre positions, seat, spacer, hub and case diameters, the
pair end play) and finds, within stated bounds, the values whose shaft-bearing model reproduces
the published diagonal: least squares on log stiffness (``scipy.optimize.least_squares``,
bounded trust region), residual r = ln(K_model / K_table) per diagonal DOF (x, y, z, th_x,
th_z of each body; lateral x and z both against the lateral term, th_x and th_z against the
bending term).

A term no layout within the bounds reaches is reported with its rigid-shaft bound: the same
model with the shaft modulus raised ``RIGID_FACTOR`` times at the stiffest end play, i.e. the
bearings alone. With the tilt held, the lateral diagonal of a rigid shaft is the sum of its
bearings' radial stiffness, which no shaft geometry can exceed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from axlewhine.bearings.axle_layout import (
    ShaftLayout,
    body_mesh_loads,
    gear_layout,
    layout_model,
    pinion_layout,
)
from axlewhine.bearings.geometry import TaperedRollerBearing
from axlewhine.bearings.shaft_bearing import point_load, solve_shaft_bearing

#: Fitted quantities, SI units: pinion and gear body centres on Y_f and X_f [m]; pinion bearing
#: 1 (head) load centre on Y_f [m], bearing 1-2 spacing [m], bearing seat and spacer diameters
#: [m]; gear bearing 3 and 4 load centres on X_f [m], carrier hub and case outer diameters [m];
#: bearing pair end play [m] (negative: preload), one value for both pairs (config
#: ``bearings.axial_clearance_mm``).
PARAMETERS = ("pinion_body_centre_y", "gear_body_centre_x", "pinion_head_bearing_y",
              "pinion_bearing_spacing", "pinion_seat_diameter", "pinion_spacer_diameter",
              "gear_bearing_3_x", "gear_bearing_4_x", "gear_hub_diameter", "gear_case_diameter", "axial_clearance")
#: The Table 6.1 term each K_SB diagonal DOF (x, y, z, th_x, th_z) is compared with.
DOF_TERMS = ("lateral", "axial", "lateral", "bending", "bending")
TERMS = ("lateral", "axial", "bending")
#: Shaft-modulus factor of the rigid-shaft bound [-]: chosen, K_SB approaches the rigid limit
#: as 1 / factor, and 1e5 is within 3e-4 of it (tests/unit/test_shaft_bearing.py).
RIGID_FACTOR = 1.0e5
#: Equilibrium tolerance of the rigid-shaft bound [-] (a stiff shaft conditions it worse).
RIGID_TOLERANCE = 1.0e-8
#: Residual of a layout whose shaft-bearing equilibrium does not converge [-].
FAILED_RESIDUAL = 10.0


@dataclass(frozen=True)
class FixedGeometry:
    """Layout dimensions the fit keeps (chosen, the pinion head from the gear set).

    Attributes
    ----------
    pinion_head : tuple of 4 float
        Pinion head segment (start, end, outer diameter, bore) on Y_f [m].
    pinion_seat_half_length : float
        Half length of each bearing seat about its load centre [m].
    pinion_flange_y : float
        Companion-flange end of the spline, where the driveline holds the torque [m].
    pinion_spline_diameter : float
        Spline diameter [m].
    gear_hub_overhang : float
        Hub length outboard of each differential bearing's load centre [m].
    gear_hub_inboard : float
        Hub length inboard of each load centre, to the case [m].
    gear_hub_bore : float
        Hub bore (axle shaft) [m].
    gear_case_bore_ratio : float
        Case bore / case outer diameter [-].
    """

    pinion_head: tuple[float, float, float, float]
    pinion_seat_half_length: float
    pinion_flange_y: float
    pinion_spline_diameter: float
    gear_hub_overhang: float
    gear_hub_inboard: float
    gear_hub_bore: float
    gear_case_bore_ratio: float


@dataclass(frozen=True)
class AxleLayout:
    """Everything the fit changes, in the config's terms (fixed frame, SI).

    Attributes
    ----------
    pinion_body_centre_y, gear_body_centre_x : float
        Body centres on Y_f and X_f [m].
    pinion_bearing_y : tuple of 2 float
        Load centres of bearings 1, 2 on Y_f [m].
    pinion_shaft : tuple of (start, end, outer diameter, bore)
        Pinion shaft segments on Y_f [m].
    gear_bearing_x : tuple of 2 float
        Load centres of bearings 3, 4 on X_f [m].
    gear_carrier : tuple of (start, end, outer diameter, bore)
        Carrier segments on X_f [m].
    axial_clearance : float
        End play of each bearing pair [m] (negative: preload).
    """

    pinion_body_centre_y: float
    gear_body_centre_x: float
    pinion_bearing_y: tuple[float, float]
    pinion_shaft: tuple[tuple[float, float, float, float], ...]
    gear_bearing_x: tuple[float, float]
    gear_carrier: tuple[tuple[float, float, float, float], ...]
    axial_clearance: float


def axle_layout(values: Mapping[str, float], fixed: FixedGeometry) -> AxleLayout:
    """The layout of a parameter set (:data:`PARAMETERS` -> value [m]).

    Raises
    ------
    ValueError
        If the segments would not be contiguous and ordered (a spacing shorter than two
        seats, a head bearing on the pinion head, bearings 3 and 4 overlapping the case).
    """
    y1 = values["pinion_head_bearing_y"]
    y2 = y1 + values["pinion_bearing_spacing"]
    s, head = fixed.pinion_seat_half_length, fixed.pinion_head
    seat, spacer = values["pinion_seat_diameter"], values["pinion_spacer_diameter"]
    pinion = ((*head,), (head[1], y1 + s, seat, 0.0), (y1 + s, y2 - s, spacer, 0.0),
              (y2 - s, y2 + s, seat, 0.0),
              (y2 + s, fixed.pinion_flange_y, fixed.pinion_spline_diameter, 0.0))
    x3, x4 = values["gear_bearing_3_x"], values["gear_bearing_4_x"]
    hub, case = values["gear_hub_diameter"], values["gear_case_diameter"]
    a, b = fixed.gear_hub_overhang, fixed.gear_hub_inboard
    carrier = ((x3 - a, x3 + b, hub, fixed.gear_hub_bore),
               (x3 + b, x4 - b, case, fixed.gear_case_bore_ratio * case),
               (x4 - b, x4 + a, hub, fixed.gear_hub_bore))
    for name, rows in (("pinion shaft", pinion), ("gear carrier", carrier)):
        if any(r[1] <= r[0] for r in rows):
            raise ValueError(f"{name} segments {[r[:2] for r in rows]} m from {dict(values)}: "
                             "expected each segment to end after it starts")
    return AxleLayout(values["pinion_body_centre_y"], values["gear_body_centre_x"], (y1, y2),
                      pinion, (x3, x4), carrier, values["axial_clearance"])


@dataclass(frozen=True)
class FitProblem:
    """The shaft-bearing systems of both bodies at the operating point, but their layout.

    Attributes
    ----------
    bearings : tuple of 3 TaperedRollerBearing
        Pinion head, pinion tail and differential bearings.
    bearing_model : str
        ``"rigid_ring"`` or ``"flexible_ring"``.
    youngs_modulus, poisson_ratio : float
        Shaft and carrier material [Pa], [-].
    housing_youngs_modulus, housing_poisson_ratio : float
        Housing behind the cups [Pa], [-].
    mesh_point, line_of_action : ndarray, shape (3,)
        Mesh point [m] and unit line of action (pinion into gear) in the fixed frame.
    torque : float
        Pinion torque [N m].
    offset : float
        Hypoid offset E [m].
    fixed : FixedGeometry
        Dimensions the fit keeps.
    tolerance : float
        Relative residual of the shaft-bearing equilibrium [-].
    max_iterations : int
        Its iteration limit [-].
    """

    bearings: tuple[TaperedRollerBearing, TaperedRollerBearing, TaperedRollerBearing]
    bearing_model: str
    youngs_modulus: float
    poisson_ratio: float
    housing_youngs_modulus: float
    housing_poisson_ratio: float
    mesh_point: np.ndarray
    line_of_action: np.ndarray
    torque: float
    offset: float
    fixed: FixedGeometry
    tolerance: float = 1e-11
    max_iterations: int = 80

    def shaft_layouts(self, layout: AxleLayout, modulus_factor: float = 1.0
                      ) -> tuple[ShaftLayout, ShaftLayout]:
        """Pinion and gear :class:`ShaftLayout` of ``layout`` (shaft modulus scaled)."""
        e = self.youngs_modulus * modulus_factor
        head, tail, gear = self.bearings
        return (pinion_layout(head, tail, layout.pinion_body_centre_y, layout.pinion_bearing_y,
                              layout.pinion_shaft, e, self.poisson_ratio),
                gear_layout(gear, layout.gear_body_centre_x, layout.gear_bearing_x,
                            layout.gear_carrier, e, self.poisson_ratio))

    def support_stiffness(self, layout: AxleLayout, modulus_factor: float = 1.0
                          ) -> tuple[np.ndarray, np.ndarray]:
        """K_SB (5 x 5) of the pinion and the gear at the operating point.

        Raises
        ------
        RuntimeError
            If a shaft-bearing equilibrium does not converge (its message names the state).
        """
        out = []
        loads = body_mesh_loads(self.mesh_point, self.line_of_action, self.torque,
                                layout.pinion_body_centre_y, layout.gear_body_centre_x, self.offset)
        points = (loads.pinion_point, loads.gear_point)
        forces = (loads.pinion_force, loads.gear_force)
        for lay, point, force in zip(self.shaft_layouts(layout, modulus_factor), points, forces):
            model = layout_model(lay, self.bearing_model, layout.axial_clearance,
                                 self.housing_youngs_modulus, self.housing_poisson_ratio,
                                 float(point[1]))
            sol = solve_shaft_bearing(model, point_load(model, point, force),
                                      tol=self.tolerance, max_iter=self.max_iterations)
            out.append(sol.support_stiffness)
        return out[0], out[1]


def table_diagonal(lateral: float, axial: float, bending: float) -> np.ndarray:
    """The K_SB diagonal (x, y, z, th_x, th_z) a Table 6.1 row stands for [N/m, N m/rad]."""
    terms = {"lateral": lateral, "axial": axial, "bending": bending}
    return np.array([terms[t] for t in DOF_TERMS], float)


def log_residuals(k_pinion: np.ndarray, k_gear: np.ndarray, targets: Mapping[str, np.ndarray]
                  ) -> np.ndarray:
    """ln(K_SB diagonal / target) of the pinion's then the gear's five DOFs [-].

    Parameters
    ----------
    k_pinion, k_gear : ndarray, shape (5, 5)
        K_SB of each body.
    targets : mapping
        ``"pinion"``, ``"gear"`` -> target diagonal, shape (5,) (:func:`table_diagonal`)
        [N/m, N m/rad].
    """
    out = []
    for body, k in (("pinion", k_pinion), ("gear", k_gear)):
        d = np.diag(k)
        if np.any(d <= 0.0):
            raise ValueError(f"K_SB diagonal of the {body} {d.tolist()}: expected positive")
        out.append(np.log(d / np.asarray(targets[body], float)))
    return np.concatenate(out)


@dataclass(frozen=True)
class FitResult:
    """Identified layout and how well it reproduces the table.

    Attributes
    ----------
    values : dict
        Fitted parameter -> value [m].
    layout : AxleLayout
        The identified layout.
    support_stiffness : dict
        ``"pinion"``, ``"gear"`` -> K_SB (5 x 5) of the identified layout.
    residuals : ndarray, shape (10,)
        ln(K / K_table) of the pinion's and the gear's five diagonal DOFs [-].
    rigid_shaft_diagonal : dict
        Body -> K_SB diagonal with a rigid shaft at the stiffest end play of the bounds.
    at_bound : tuple of str
        Free parameters at (within 1e-6 of the span of) a bound.
    evaluations : int
        Model evaluations of the optimiser.
    """

    values: dict[str, float]
    layout: AxleLayout
    support_stiffness: dict[str, np.ndarray]
    residuals: np.ndarray
    rigid_shaft_diagonal: dict[str, np.ndarray]
    at_bound: tuple[str, ...]
    evaluations: int


def fit_layout(problem: FitProblem, targets: Mapping[str, np.ndarray],
               bounds: Mapping[str, Sequence[float]]) -> FitResult:
    """Least squares on log stiffness over the parameters within ``bounds``.

    Parameters
    ----------
    problem : FitProblem
        Bearings, material, operating load.
    targets : mapping
        Target K_SB diagonal per body (see :func:`log_residuals`) [N/m, N m/rad].
    bounds : mapping
        Every parameter of :data:`PARAMETERS` -> (lower, upper) [m]; lower == upper holds it
        there. The fit starts at the middle of the bounds.

    Returns
    -------
    FitResult
    """
    from scipy.optimize import least_squares  # here: the shaft-bearing jobs import this module, never fit

    missing = sorted(set(PARAMETERS) - set(bounds))
    if missing:
        raise ValueError(f"layout fit bounds lack {missing}: expected one (lower, upper) for "
                         f"each of {PARAMETERS}")
    if bad := {p: list(bounds[p]) for p in PARAMETERS if not bounds[p][0] <= bounds[p][1]}:
        raise ValueError(f"layout fit bounds {bad}: expected lower <= upper")
    free = [p for p in PARAMETERS if bounds[p][1] > bounds[p][0]]
    start = {p: 0.5 * (bounds[p][0] + bounds[p][1]) for p in PARAMETERS}
    lo = np.array([bounds[p][0] for p in free], float)
    hi = np.array([bounds[p][1] for p in free], float)
    span = hi - lo

    def values_of(z: np.ndarray) -> dict[str, float]:
        return {**{p: float(start[p]) for p in PARAMETERS},
                **dict(zip(free, (lo + span * z).tolist()))}

    def residual(z: np.ndarray) -> np.ndarray:
        try:
            layout = axle_layout(values_of(z), problem.fixed)
            return log_residuals(*problem.support_stiffness(layout), targets)
        except (RuntimeError, ValueError):
            return np.full(2 * len(DOF_TERMS), FAILED_RESIDUAL)

    z, nfev = np.full(len(free), 0.5), 0
    if free:
        sol = least_squares(residual, z, bounds=(0.0, 1.0), method="trf", x_scale=1.0,
                            diff_step=1e-7, xtol=1e-12, ftol=1e-12, gtol=1e-12,
                            max_nfev=100 * len(free))
        z, nfev = sol.x, int(sol.nfev)
    values = values_of(z)
    layout = axle_layout(values, problem.fixed)
    k_p, k_g = problem.support_stiffness(layout)
    stiffest = replace(layout, axial_clearance=bounds["axial_clearance"][0])
    rigid = replace(problem, tolerance=max(problem.tolerance, RIGID_TOLERANCE)).support_stiffness(
        stiffest, RIGID_FACTOR)
    at_bound = tuple(p for p, zp in zip(free, z) if min(zp, 1.0 - zp) < 1e-6)
    return FitResult(values=values, layout=layout, support_stiffness={"pinion": k_p, "gear": k_g},
                     residuals=log_residuals(k_p, k_g, targets),
                     rigid_shaft_diagonal={"pinion": np.diag(rigid[0]),
                                           "gear": np.diag(rigid[1])},
                     at_bound=at_bound, evaluations=nfev)


def term_report(result: FitResult, targets: Mapping[str, np.ndarray]) -> list[dict]:
    """One row per Table 6.1 term: target, the model's DOF values, residual, reachability.

    The residual of a term is its largest |ln(K / K_table)| over its DOFs, signed. A term is
    ``unreachable`` when the target lies beyond the rigid-shaft bound (the bearings alone at
    the stiffest end play); ``shortfall`` is then target / bound [-].
    """
    rows = []
    for b, body in enumerate(("pinion", "gear")):
        d = np.diag(result.support_stiffness[body])
        r = result.residuals[5 * b:5 * b + 5]
        for term in TERMS:
            idx = [i for i, t in enumerate(DOF_TERMS) if t == term]
            worst = idx[int(np.argmax(np.abs(r[idx])))]
            target = float(targets[body][idx[0]])
            bound = float(min(result.rigid_shaft_diagonal[body][idx]))
            rows.append({"body": body, "term": term, "target": target,
                         "model": [float(d[i]) for i in idx],
                         "log_residual": float(r[worst]),
                         "relative_error": float(np.exp(r[worst]) - 1.0),
                         "rigid_shaft_bound": bound,
                         "reachable": bool(target <= bound),
                         "shortfall": float(target / bound) if target > bound else 1.0})
    return rows
