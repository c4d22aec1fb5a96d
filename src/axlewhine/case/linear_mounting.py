"""The system mounting of a Monte-Carlo sample with the loop's mesh load linearised about the
baseline (issue 21: the 100-sample robustness study within 10 minutes).

The mounting loop (:func:`axlewhine.case.system_contact.system_contact`) takes one thing from
each of its loaded contacts: the cycle-mean mesh point and line of action. They depend on the
total misalignment alone (assembly errors plus deflections; the preload moves only the
deflection), smoothly. A central secant of them over the assembly-tolerance range at the
baseline's fixed point (8 reduced contacts per torque, once) stands in for the 2-3 reduced
contacts every sample's loop would solve; the loop itself (deflections, tolerances) is the
same, and the sample's final contact is solved in full at the fixed point it finds.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from axlewhine.bearings.axle_layout import body_mesh_loads, layout_model
from axlewhine.bearings.system_mounting import MeshLoad, axle_deflection, mounting_fixed_point

from .bearings import PAIRS, pair_clearance, shaft_layouts
from .loaded_contact import ltca_case
from .system_contact import MISALIGNMENT_KEYS, SystemContact, displaced, mesh_load

#: Secant half-steps of (Delta E, Delta H, Delta Q [m], Delta Sigma [rad]): about the 2 sigma
#: assembly tolerances of an automotive hypoid axle (config/studies/ch8_robustness.yaml), so the
#: secant spans the range the samples fall in.
STEPS = np.array([2.5e-5, 2.5e-5, 2.5e-5, 3.0e-4])


def misalignment(params: dict) -> np.ndarray:
    """The assembly errors ``tooth_contact.misalignment`` as (Delta E, Delta H, Delta Q [m],
    Delta Sigma [rad])."""
    mis = params["tooth_contact"]["misalignment"]
    return np.array([float(mis[k]) for k in MISALIGNMENT_KEYS])


@dataclass(frozen=True)
class LinearMeshLoad:
    """Mesh load affine in the total misalignment e (4,) [m, rad] about ``centre``.

    Attributes
    ----------
    centre : ndarray, shape (4,)
        Total misalignment of the fit [m, rad].
    point, direction : ndarray, shape (3,)
        Mesh point [m] and line of action [-] at ``centre``.
    d_point, d_direction : ndarray, shape (3, 4)
        Their derivatives by e [m/m, m/rad; 1/m, 1/rad].
    """

    centre: np.ndarray
    point: np.ndarray
    direction: np.ndarray
    d_point: np.ndarray
    d_direction: np.ndarray

    def __call__(self, total: np.ndarray) -> MeshLoad:
        """Mesh load at the total misalignment ``total`` (4,) [m, rad] (unit line of action)."""
        de = np.asarray(total, float) - self.centre
        direction = self.direction + self.d_direction @ de
        return MeshLoad(point=self.point + self.d_point @ de, line_of_action=direction / np.linalg.norm(direction))


def secant_points(centre: np.ndarray, steps: np.ndarray = STEPS) -> list[np.ndarray]:
    """The 8 total misalignments of the central secant, (+k, -k) per component k [m, rad]."""
    return [centre + s * h * np.eye(4)[k] for k, h in enumerate(steps) for s in (1.0, -1.0)]


def fit(centre: np.ndarray, loads: Iterable[MeshLoad], steps: np.ndarray = STEPS) -> LinearMeshLoad:
    """:class:`LinearMeshLoad` from the mesh loads at :func:`secant_points` (in that order);
    its value at ``centre`` [m, rad] is their mean, exact for an affine load."""
    loads = list(loads)
    pts = np.array([m.point for m in loads]).reshape(4, 2, 3)
    dirs = np.array([m.line_of_action for m in loads]).reshape(4, 2, 3)
    return LinearMeshLoad(
        np.asarray(centre, float),
        pts.mean(axis=(0, 1)),
        dirs.mean(axis=(0, 1)),
        ((pts[:, 0] - pts[:, 1]) / (2 * steps[:, None])).T,
        ((dirs[:, 0] - dirs[:, 1]) / (2 * steps[:, None])).T,
    )


def reduced_mesh_load(params: dict, method: str, cache_dir: str, torque: float, total: np.ndarray) -> MeshLoad:
    """Mesh load of the loop's reduced contact (``tooth_contact.system.iteration_roll_angles``)
    at the total misalignment ``total`` (4,) [m, rad], pinion torque ``torque`` [N m]."""
    reduced = displaced(params, np.asarray(total, float) - misalignment(params))
    reduced["tooth_contact"]["roll_angles"] = params["tooth_contact"]["system"]["iteration_roll_angles"]
    return mesh_load(ltca_case(reduced, method, cache_dir).solve(torque, False))


def sample_contact(
    params: dict,
    method: str,
    cache_dir: str,
    torque: float,
    load_at: Callable[[np.ndarray], MeshLoad],
    seat_flexibility: np.ndarray | None,
    start: np.ndarray,
    tca_start: np.ndarray | None = None,
    loaded_start: list[np.ndarray] | None = None,
) -> SystemContact:
    """Loaded contact of a sample at ``torque`` [N m] on the system mounting, the loop's mesh
    load taken from ``load_at`` (total misalignment [m, rad] -> :class:`MeshLoad`), started from
    the deflection ``start`` (4,) [m, rad]; ``seat_flexibility`` as in ``system_contact``; the
    final contact's unloaded TCA started from ``tca_start`` (the baseline's ``ray_hits``), its
    contact solves from ``loaded_start`` (the baseline's loaded cell centres per roll angle,
    ``axlewhine.gears.ltca.loaded_points``)."""
    lay, b, h = params["layout"], params["bearings"], params["housing"]
    s, sb = params["tooth_contact"]["system"], params["shaft_bearing"]
    offset = params["gear_sets"][params["gear_set"]]["offset"]
    layouts, assembly = shaft_layouts(params), misalignment(params)

    def loads(load: MeshLoad):
        return body_mesh_loads(
            load.point, load.line_of_action, torque, lay["pinion_body_centre_y"], lay["gear_body_centre_x"], offset
        )

    def deflect(load: MeshLoad):
        body = loads(load)
        models = [
            layout_model(
                layout, b["model"], pair_clearance(params, pair), h["youngs_modulus"], h["poisson_ratio"], float(pt[1])
            )
            for layout, pair, pt in zip(layouts, PAIRS, (body.pinion_point, body.gear_point))
        ]
        return axle_deflection(*models, body, seat_flexibility, sb["tolerance"], sb["max_iterations"])

    def force(load: MeshLoad):
        body = loads(load)
        return np.concatenate([body.pinion_force, np.cross(body.pinion_point, body.pinion_force)])

    fixed = mounting_fixed_point(
        lambda m: load_at(assembly + m),
        deflect,
        force,
        start,
        s["tolerance_misalignment"],
        s["tolerance_force"],
        s["max_iterations"],
    )
    case = ltca_case(displaced(params, fixed.misalignment), method, cache_dir, tca_start)
    return SystemContact(case, case.solve(torque, start=loaded_start), fixed)
