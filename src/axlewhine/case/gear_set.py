"""The hypoid blank of a ``gear_sets.<name>`` section (tooth numbers, radii [m], angles [rad] and
pressure angles [deg])."""

from __future__ import annotations

import numpy as np

from axlewhine.gears.blank import HypoidBlank


def hypoid_blank(gear_set: dict, method: str = "face_milled", cutter_radius: float | None = None,
                 blade_groups: int = 5, working_depth_factor: float = 1.7,
                 gear_addendum_fraction: float = 0.22, pitch_apexes: str = "beyond") -> HypoidBlank:
    """Blank from a ``gear_sets.<name>`` config section and the cutting choices.

    Parameters
    ----------
    gear_set : dict
        The config section (``offset`` [m], ``pressure_angle_concave_deg``,
        ``pressure_angle_convex_deg`` [deg], ``pinion`` and ``gear`` with ``teeth``,
        ``pitch_radius`` [m], ``pitch_angle`` [rad], ``face_width`` [m], and the gear's
        ``spiral_angle`` [rad]).
    method : {"face_milled", "face_hobbed"}
        Gear cutting method.
    cutter_radius : float, optional
        Cutter radius [m]; 0.1143 (face milled) or 0.088 (face hobbed) if None.
    blade_groups : int
        Face-hobbing blade groups [-].
    working_depth_factor : float
        Working depth in mean normal modules [-].
    gear_addendum_fraction : float
        Gear addendum as a fraction of the working depth [-].
    pitch_apexes : {"beyond", "crossing"}
        Tangency branch of the pitch cones (see ``HypoidBlank``).

    Returns
    -------
    HypoidBlank
    """
    p, g = gear_set["pinion"], gear_set["gear"]
    return HypoidBlank.from_depth_factors(
        pinion_teeth=int(p["teeth"]), gear_teeth=int(g["teeth"]), offset=gear_set["offset"],
        gear_pitch_radius=g["pitch_radius"], pinion_pitch_angle=p["pitch_angle"],
        gear_pitch_angle=g["pitch_angle"], gear_spiral_angle=g["spiral_angle"],
        pinion_face_width=p["face_width"], gear_face_width=g["face_width"],
        pressure_angle_concave=np.radians(gear_set["pressure_angle_concave_deg"]),
        pressure_angle_convex=np.radians(gear_set["pressure_angle_convex_deg"]),
        method=method, cutter_radius=cutter_radius, blade_groups=blade_groups,
        working_depth_factor=working_depth_factor, gear_addendum_fraction=gear_addendum_fraction,
        pitch_apexes=pitch_apexes, pinion_pitch_radius=p["pitch_radius"])
