"""The housing of one case from its merged parameters: the parametric CAD or the user's own
housing (``housing.source``), its FE mesh and its BEM skin (the FE model is
:mod:`axlewhine.case.housing_fe`, kept apart so that the BEM stage imports no FE solver)."""

from __future__ import annotations

from axlewhine.fem.tet_mesh import TetMesh
from axlewhine.housing.carrier import CarrierGeometry
from axlewhine.housing.geometry import HousingGeometry, mesh_housing
from axlewhine.housing.imported import ImportedHousing, Seat, mesh_step, mesh_step_skin, read_volume_mesh
from axlewhine.housing.skin import SkinMesh, mesh_skin


def housing_geometry(config: dict) -> HousingGeometry:
    """Housing dimensions from the project configuration (plain dict of the YAML).

    ``housing.geometry`` selects the differential carrier (``carrier``: ``housing.carrier`` and
    ``housing.mounting``) or the plain bowl and nose (``bowl``). Uses ``housing`` (sizes, fillet),
    ``layout`` (bearing positions), ``bearings`` (outer-raceway
    diameters and widths for the seats) and the offset of the active gear set.

    Parameters
    ----------
    config : dict
        Merged configuration (SI units).

    Returns
    -------
    HousingGeometry or CarrierGeometry
    """
    h, lay, b = config["housing"], config["layout"], config["bearings"]
    tube = {"tube_outer_radius": h["tube_outer_radius"], "tube_length": h["tube_length"]}
    carrier = {}
    if h["geometry"] == "carrier":
        c = h["carrier"]
        carrier = {k: c[k] for k in ("cover_plane_y", "cover_flange_width", "cover_flange_thickness",
                                     "cover_depth", "cover_thickness", "rib_thickness", "rib_height",
                                     "nose_boss_thickness")}
        carrier["mounting"] = h["mounting"]
        if h["mounting"] == "faces":
            tube = {"tube_outer_radius": c["tube_flange_radius"], "tube_length": c["tube_flange_thickness"]}
    details = {k: h[k] for k in ("end_wall_thickness", "fillet_radius", "seat_relief", "shoulder_depth",
                                 "boss_thickness", "flange_radius", "flange_thickness")}
    return (CarrierGeometry if carrier else HousingGeometry)(
        offset=config["gear_sets"][config["gear_set"]]["offset"],
        bowl_inner_radius=h["bowl_inner_radius"], bowl_length=h["bowl_length"],
        bowl_centre_x=h["bowl_centre_x"], wall_thickness=h["wall_thickness"],
        nose_outer_radius=h["nose_outer_radius"], nose_length=h["nose_length"],
        **tube,
        pinion_bearing_y=tuple(lay["pinion_bearing_y"]),
        pinion_seat_radius=(0.5 * b["pinion_head"]["outer_raceway_diameter"],
                            0.5 * b["pinion_tail"]["outer_raceway_diameter"]),
        pinion_seat_width=(b["pinion_head"]["width"], b["pinion_tail"]["width"]),
        gear_bearing_x=tuple(lay["gear_bearing_x"]),
        gear_seat_radius=0.5 * b["gear"]["outer_raceway_diameter"],
        gear_seat_width=b["gear"]["width"],
        **details, **carrier,
    )


def imported_housing(config: dict) -> ImportedHousing:
    """The user's housing of ``housing.import`` (file, length_unit, seats, fixed_group,
    fixed_boxes [m], nose_point [m])."""
    imp = config["housing"]["import"]
    seats = tuple(Seat(tuple(s["centre"]), tuple(s["axis"]), s["radius"], s["width"]) for s in imp["seats"])
    boxes = tuple((tuple(lo), tuple(hi)) for lo, hi in imp["fixed_boxes"])
    return ImportedHousing(path=imp["file"], length_unit=imp["length_unit"], seats=seats,
                           fixed_group=imp["fixed_group"], fixed_boxes=boxes,
                           nose_point=tuple(imp["nose_point"]))


def housing_source(config: dict) -> HousingGeometry | ImportedHousing:
    """The case's housing by ``housing.source``: the parametric geometry or the imported one."""
    return housing_geometry(config) if config["housing"]["source"] == "parametric" else imported_housing(config)


def housing_mesh(config: dict) -> TetMesh:
    """The FE mesh of the case's housing (10-node tetrahedra with the housing's groups) at
    ``housing.mesh_size`` [m]; a volume-mesh file is used as it is."""
    source = config["housing"]["source"]
    if source == "parametric":
        return mesh_housing(housing_geometry(config), float(config["housing"]["mesh_size"]))
    if source == "step":
        return mesh_step(imported_housing(config), float(config["housing"]["mesh_size"]))
    return read_volume_mesh(imported_housing(config))


def bem_skin(config: dict, element_size: float, fe_skin: SkinMesh) -> SkinMesh:
    """The BEM skin of the case's housing at ``element_size`` [m]: remeshed from the CAD
    (parametric or STEP), or the FE skin itself for a volume-mesh file (no CAD to remesh)."""
    source = config["housing"]["source"]
    if source == "parametric":
        return mesh_skin(housing_geometry(config), element_size)
    if source == "step":
        return mesh_step_skin(imported_housing(config), element_size)
    return fe_skin


def housing_files(config: dict) -> list[str]:
    """The files the housing is read from (none for the parametric one): inputs of its jobs."""
    return [] if config["housing"]["source"] == "parametric" else [config["housing"]["import"]["file"]]
