"""The housing CAD of one case from its merged parameters (the FE model is
:mod:`axlewhine.case.housing_fe`, kept apart so that the BEM stage imports no FE solver)."""

from __future__ import annotations

from axlewhine.housing.geometry import HousingGeometry


def housing_geometry(config: dict) -> HousingGeometry:
    """Housing dimensions from the project configuration (plain dict of the YAML).

    Uses ``housing`` (sizes, fillet), ``layout`` (bearing positions), ``bearings`` (outer-raceway
    diameters and widths for the seats) and the offset of the active gear set.

    Parameters
    ----------
    config : dict
        Merged configuration (SI units).

    Returns
    -------
    HousingGeometry
    """
    h, lay, b = config["housing"], config["layout"], config["bearings"]
    details = {k: h[k] for k in ("end_wall_thickness", "fillet_radius", "seat_relief", "shoulder_depth",
                                 "boss_thickness", "flange_radius", "flange_thickness")}
    return HousingGeometry(
        offset=config["gear_sets"][config["gear_set"]]["offset"],
        bowl_inner_radius=h["bowl_inner_radius"], bowl_length=h["bowl_length"],
        bowl_centre_x=h["bowl_centre_x"], wall_thickness=h["wall_thickness"],
        nose_outer_radius=h["nose_outer_radius"], nose_length=h["nose_length"],
        tube_outer_radius=h["tube_outer_radius"], tube_length=h["tube_length"],
        pinion_bearing_y=tuple(lay["pinion_bearing_y"]),
        pinion_seat_radius=(0.5 * b["pinion_head"]["outer_raceway_diameter"],
                            0.5 * b["pinion_tail"]["outer_raceway_diameter"]),
        pinion_seat_width=(b["pinion_head"]["width"], b["pinion_tail"]["width"]),
        gear_bearing_x=tuple(lay["gear_bearing_x"]),
        gear_seat_radius=0.5 * b["gear"]["outer_raceway_diameter"],
        gear_seat_width=b["gear"]["width"],
        **details,
    )
