"""What each stage reads of a case: the leaf paths of the merged configuration, per rule.

A rule receives exactly these leaves (:func:`stage_params`), so an edit reruns exactly the jobs
whose stage reads it: editing gear set B reruns no gear-set-A job, editing
``dynamics.nonlinear.*`` reruns only the nonlinear chain. A stage that reads a key it does not
declare fails with a ``KeyError`` naming the key (the selection holds nothing else), and
``tests/unit/test_case_stages.py`` holds each declaration against the leaves its code reads.

Some reads depend on the case (the diagonal supports only with ``system.support_model:
table``; the housing damping only on a flexible housing), so a declaration is a function of the
case parameters. The tooth-contact stages run per cutting method (a wildcard), so they take it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from .leaves import select

#: Per-housing stages (shared by every case on one housing geometry): their leaves make the key.
HOUSING_STAGES = ("housing_mesh", "housing_modes", "housing_cb", "housing_frf")

_GEOMETRY = (
    "housing.bowl_inner_radius", "housing.bowl_length", "housing.bowl_centre_x",
    "housing.wall_thickness", "housing.nose_outer_radius", "housing.nose_length",
    "housing.tube_outer_radius", "housing.tube_length", "housing.end_wall_thickness",
    "housing.fillet_radius", "housing.seat_relief", "housing.shoulder_depth",
    "housing.boss_thickness", "housing.flange_radius", "housing.flange_thickness",
    "layout.pinion_bearing_y", "layout.gear_bearing_x",
    "bearings.pinion_head.outer_raceway_diameter", "bearings.pinion_head.width",
    "bearings.pinion_tail.outer_raceway_diameter", "bearings.pinion_tail.width",
    "bearings.gear.outer_raceway_diameter", "bearings.gear.width",
)
_MATERIAL = ("housing.youngs_modulus", "housing.poisson_ratio", "housing.density")
_BODY_CENTRES = ("layout.pinion_body_centre_y", "layout.gear_body_centre_x")
_SPEED = ("operating.speed_rpm",)


def _gear_set(p: Mapping, *fields: str) -> tuple[str, ...]:
    """The case's gear-set key and the named fields of its gear set (``""`` = all of it)."""
    stem = f"gear_sets.{p['gear_set']}"
    return ("gear_set", *(f"{stem}.{f}" if f else stem for f in fields))


def _geometry(p: Mapping) -> tuple[str, ...]:
    """Leaves of the housing CAD (:func:`axlewhine.case.housing.housing_geometry`), or of the
    user's housing file and its named seats (:func:`axlewhine.case.housing.imported_housing`)."""
    if p["housing"]["source"] != "parametric":
        return ("housing.source", "housing.import")
    carrier = ("housing.mounting", "housing.carrier") if p["housing"]["geometry"] == "carrier" else ()
    return ("housing.source", *_GEOMETRY, *_gear_set(p, "offset"), "housing.geometry", *carrier)


def _tca(p: Mapping, method: str) -> tuple[str, ...]:
    """Leaves of the unloaded TCA inputs (:func:`axlewhine.case.tooth_contact.tca_case`)."""
    tc = "tooth_contact"
    return (*_gear_set(p, ""), "operating.direction", f"{tc}.working_depth_factor",
            f"{tc}.gear_addendum_fraction", f"{tc}.cutter_radius.{method}", f"{tc}.blade_groups",
            f"{tc}.pitch_apexes", f"{tc}.grid", f"{tc}.roll_angles", f"{tc}.pairs",
            f"{tc}.marking_compound", f"{tc}.ease_off", f"{tc}.misalignment")


def _ltca(p: Mapping, method: str) -> tuple[str, ...]:
    """Leaves of the loaded TCA inputs at any torque (:func:`axlewhine.case.loaded_contact.ltca_case`)."""
    lc = "loaded_contact"
    return (*_tca(p, method), f"{lc}.youngs_modulus", f"{lc}.poisson_ratio", f"{lc}.grid",
            f"{lc}.refine", f"{lc}.reach", f"{lc}.fe", f"{lc}.compliance", f"{lc}.solid")


def _mounting(p: Mapping) -> tuple[str, ...]:
    """Leaves of the loaded contact's mounting (:func:`axlewhine.case.system_contact.system_contact`)."""
    tc = "tooth_contact"
    if p[tc]["mounting"] == "rigid":
        return (f"{tc}.mounting",)
    return (f"{tc}.mounting", f"{tc}.system", "system.housing", *_shaft_bearing(p))


def _lines(p: Mapping) -> tuple[str, ...]:
    """Leaves of the case's spectrum lines (:func:`axlewhine.case.lines.case_lines`)."""
    return ("acoustics.spectrum", "dynamics.frequency_max_hz", "dynamics.n_frequencies",
            *_SPEED, *_gear_set(p, "pinion.teeth"))


def _mesh_model(p: Mapping) -> tuple[str, ...]:
    m = p["mesh"]
    out = ["mesh.model", "mesh.excitation", "operating.torque", "operating.speed_rpm",
           *_gear_set(p, "pinion.teeth")]
    # the pitch-cone mesh point is written to the summary of every model
    out += [*_gear_set(p, "offset", "gear.pitch_radius", "pinion.pitch_angle", "gear.pitch_angle",
                       "pinion.spiral_angle", "pressure_angle_concave_deg",
                       "pressure_angle_convex_deg", "pinion.hand"),
            "operating.direction", *_BODY_CENTRES]
    if m["excitation"] == "config" and m["model"] != "ltca":
        # the configured excitation (an unloaded TCA keeps its own TE, but the excitation
        # object is built whole)
        out += ["mesh.stiffness", "mesh.stiffness_harmonics", "mesh.te_harmonics"]
    return tuple(out)


def _shaft_bearing(p: Mapping) -> tuple[str, ...]:
    b = "bearings"
    return ("operating.torque", *_BODY_CENTRES, "layout.pinion_bearing_y", "layout.gear_bearing_x",
            "layout.bearing_spacing_scale",
            *_gear_set(p, "offset"), f"{b}.model", f"{b}.axial_clearance_mm", f"{b}.pair_axial_clearance_mm",
            f"{b}.youngs_modulus", f"{b}.poisson_ratio", f"{b}.crown_drop_mm", f"{b}.slices",
            f"{b}.pinion_head", f"{b}.pinion_tail", f"{b}.gear", "housing.youngs_modulus",
            "housing.poisson_ratio", "shaft_bearing")


def _rotor(p: Mapping) -> tuple[str, ...]:
    """Leaves of the geared rotor (:func:`axlewhine.case.rotor.rotor`)."""
    s = "system"
    out = [*_gear_set(p, "pinion.teeth"), "operating.speed_rpm", "operating.torque",
           f"{s}.driver_inertia", f"{s}.load_inertia", f"{s}.mesh_damping_ratio",
           f"{s}.support_damping_ratio", f"{s}.gyroscopic", f"{s}.support_model", f"{s}.housing",
           "propeller_shaft.coupled"]
    for body in ("pinion", "gear"):
        out += [f"{s}.{body}.{k}" for k in ("mass", "polar_inertia", "bending_inertia",
                                            "shaft_torsional_stiffness", "support_scale")]
        if p[s]["support_model"] == "table":
            out.append(f"{s}.{body}.support")
    if p["propeller_shaft"]["coupled"]:
        out += ["propeller_shaft.coupling_stiffness", "propeller_shaft.coupling_lever",
                "propeller_shaft.modal_damping_ratio"]
    if p[s]["housing"] == "flexible":
        out.append("housing.modal_damping_ratio")
    return tuple(out)


#: Stage (rule) name -> function (case parameters, cutting method) -> leaf paths it reads.
STAGES: dict[str, Callable[[Mapping, str], tuple[str, ...]]] = {
    # the record of a case: everything it uses, so not the gear sets it does not run on
    "case_params": lambda p, m: (*(k for k in p if k != "gear_sets"), *_gear_set(p, "")),
    "tooth_surfaces": _tca,
    "unloaded_tca": lambda p, m: (*_tca(p, m), *_BODY_CENTRES),
    "loaded_tca": lambda p, m: tuple(dict.fromkeys((*_ltca(p, m), "operating.torque",
                                                    *_mounting(p)))),
    "ltca_torque_sweep": lambda p, m: (*_ltca(p, m), "loaded_contact.sweep_torques"),
    "mesh_condensation": lambda p, m: _BODY_CENTRES,
    "mesh_model": lambda p, m: _mesh_model(p),
    "shaft_bearing": lambda p, m: _shaft_bearing(p),
    # the bearings of the shaft-bearing stage, at its static state
    "roller_stress": lambda p, m: _shaft_bearing(p),
    # the layout identified from the case's diagonal supports (Table 6.1)
    "support_fit": lambda p, m: (*_shaft_bearing(p), "system.pinion.support",
                                 "system.gear.support", "support_fit"),
    # both bearing models of bearings.time_variation.models, not bearings.model
    "bearing_stiffness": lambda p, m: (*(k for k in _shaft_bearing(p) if k != "bearings.model"),
                                       "bearings.time_variation"),
    # dynamics.modes_max_hz only when set (an operating map's), so no other case's modes rerun
    "dynamics_modes": lambda p, m: (*_rotor(p), "dynamics.frequency_max_hz",
                                    *(("dynamics.modes_max_hz",) if p["dynamics"]["modes_max_hz"] else ())),
    "dynamics_lti": lambda p, m: (*_rotor(p), "dynamics.frequency_max_hz",
                                  "dynamics.n_frequencies", "dynamics.gyro_speed",
                                  "dynamics.lti_excitation"),
    "dynamics_nonlinear": lambda p, m: (*_rotor(p), "dynamics.nonlinear",
                                        "dynamics.spectrum_max_hz", *_gear_set(p, "backlash_mm")),
    "nonlinear_bearing_forces": lambda p, m: ("dynamics.spectrum_max_hz",),
    "shaft_cb": lambda p, m: tuple(f"propeller_shaft.{k}" for k in (
        "sections", "coupling_stiffness", "cutoff_hz", "far_end_stiffness", "element_length",
        "campbell_speeds_rpm")),
    "housing_mesh": lambda p, m: (*_geometry(p), "housing.mesh_size"),
    "housing_modes": lambda p, m: (*_geometry(p), *_MATERIAL, "housing.cutoff_hz",
                                   "housing.response_cutoff_hz", "housing.modal_damping_ratio"),
    "housing_cb": lambda p, m: (*_geometry(p), *_MATERIAL, "housing.cutoff_hz",
                                "housing.modal_damping_ratio"),
    "housing_frf": lambda p, m: ("housing.frf_max_hz", "housing.frf_step_hz"),
    # not a per-housing stage of HOUSING_STAGES: its keys do not name the housing
    "housing_convergence": lambda p, m: (*_geometry(p), *_MATERIAL, "housing.mesh_size",
                                         "housing.convergence"),
    "housing_response": lambda p, m: _lines(p),
    "acoustic_transfer": lambda p, m: (*_geometry(p), "acoustics.sphere_radius",
                                       "acoustics.maps.n_polar", "acoustics.maps.n_azimuth",
                                       "acoustics.density", "acoustics.sound_speed",
                                       "acoustics.bem.interpolation"),
    "sound_power": lambda p, m: tuple(f"acoustics.{k}" for k in (
        "pressure", "temperature_c", "density", "sound_speed")),
    # the design studies perturb the whole case in-process (axlewhine.case.evaluate)
    "design_sensitivity": lambda p, m: (*(k for k in p if k != "gear_sets"), *_gear_set(p, "")),
    "design_robustness": lambda p, m: (*(k for k in p if k != "gear_sets"), *_gear_set(p, "")),
}


#: Leaves a stage reads only for outputs of its own that no later stage takes, by stage: the
#: shaft_cb job's stand-alone Campbell diagram puts the shaft on its joint spring
#: (``propeller_shaft.coupling_stiffness``) at ``campbell_speeds_rpm``; the Craig-Bampton model
#: the coupling takes from it reads neither. The joint of the coupling is the rotor's
#: (``_rotor``, the dynamics stages, where the shaft is coupled), so a design study may step it
#: on the cached shaft model.
OWN_OUTPUT_LEAVES: dict[str, tuple[str, ...]] = {
    "shaft_cb": ("propeller_shaft.coupling_stiffness", "propeller_shaft.campbell_speeds_rpm"),
}


def stage_leaves(stage: str, params: Mapping, method: str | None = None) -> tuple[str, ...]:
    """Leaf paths ``stage`` reads of a case (``method``: the cutting method of contact stages)."""
    if stage not in STAGES:
        raise KeyError(f"unknown stage {stage!r}: expected one of {sorted(STAGES)}")
    return STAGES[stage](params, method or params["tooth_contact"]["method"])


def stage_params(stage: str, params: Mapping, method: str | None = None) -> dict:
    """The case parameters ``stage`` reads, and nothing else (a nested dict)."""
    return select(params, stage_leaves(stage, params, method))


def housing_leaves(params: Mapping) -> tuple[str, ...]:
    """Every leaf the per-housing stages read: the housing's identity."""
    return tuple(dict.fromkeys(leaf for s in HOUSING_STAGES for leaf in stage_leaves(s, params)))
