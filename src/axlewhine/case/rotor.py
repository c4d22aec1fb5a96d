"""Build the mesh model and the geared rotor of one study case from its merged parameters."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from ..dynamics.axle_substructures import (
    bearing_link,
    flexible_housing,
    outer_ring_map,
    propeller_shaft,
    support_damping,
)
from ..dynamics.lumped import Body, GearedRotor, build_rotor, diagonal_support, scaled_support
from ..dynamics.substructures import attach
from ..fem.reduced_model import CraigBamptonModel
from ..frames import GEAR_AXES, BodyMesh, mesh_vector, to_body_frames
from ..gears.excitation import N_HARMONICS, MeshExcitation
from ..gears.mesh_table import MeshTable, excitation_from_table, pitch_cone_table
from ..gears.pitch_cone import PitchConeMesh, pitch_cone_mesh
from .case import SUBSTRUCTURE_ROLES, needs_roles, substructure_roles
from .checks import flexible_housing_needs_two_port


def gear_set(params: dict) -> dict:
    """Blank data of the case's gear set."""
    return params["gear_sets"][params["gear_set"]]


def spin_speed(params: dict) -> float:
    """Pinion speed Omega [rad/s]."""
    return params["operating"]["speed_rpm"] * np.pi / 30.0


def pitch_cone(params: dict) -> tuple[PitchConeMesh, BodyMesh]:
    """Pitch-cone mesh point and line of action in the fixed and the body frames."""
    gs = gear_set(params)
    mesh = pitch_cone_mesh(
        gs["offset"], gs["gear"]["pitch_radius"], gs["pinion"]["pitch_angle"],
        gs["gear"]["pitch_angle"], gs["pinion"]["spiral_angle"],
        np.radians(gs["pressure_angle_concave_deg"]), np.radians(gs["pressure_angle_convex_deg"]),
        gs["pinion"]["hand"], params["operating"]["direction"])
    lay = params["layout"]
    body = to_body_frames(mesh.point, mesh.line_of_action, lay["pinion_body_centre_y"],
                          lay["gear_body_centre_x"], gs["offset"])
    return mesh, body


def harmonics_from_entries(entries: list[dict], n_orders: int | None = None) -> np.ndarray:
    """Complex coefficients from config entries ``{order, amplitude, phase}``.

    Parameters
    ----------
    entries : list of dict
        Harmonic order (>= 1), peak amplitude [m or -], phase [rad].
    n_orders : int, optional
        Length of the result (default the highest order).
    """
    top = max((int(e["order"]) for e in entries), default=0)
    out = np.zeros(max(top, n_orders or 0), complex)
    for e in entries:
        order = int(e["order"])
        if order < 1:
            raise ValueError(f"harmonic order = {order}: expected >= 1")
        out[order - 1] += e["amplitude"] * np.exp(1j * e["phase"])
    return out


def configured_excitation(params: dict) -> MeshExcitation:
    """Mesh stiffness and TE harmonics given in config (for models without their own)."""
    m = params["mesh"]
    return MeshExcitation(gear_set(params)["pinion"]["teeth"], m["stiffness"],
                          harmonics_from_entries(m["stiffness_harmonics"]),
                          harmonics_from_entries(m["te_harmonics"]))


def ltca_excitation(table: MeshTable | None, params: dict) -> MeshExcitation:
    """k_m and eps0 harmonics of the loaded TCA's single-point rows (``mesh.excitation: ltca``)."""
    if table is None:
        raise ValueError("mesh.excitation = 'ltca' needs the loaded-TCA mesh table of the case")
    return excitation_from_table(table, gear_set(params)["pinion"]["teeth"], N_HARMONICS)[2]


def case_mesh_table(params: dict, contact: MeshTable | None = None,
               ltca: MeshTable | None = None) -> MeshTable:
    """The condensed mesh table of the case's mesh model.

    Parameters
    ----------
    params : dict
        Case parameters.
    contact : MeshTable, optional
        The contact stage's table: required for ``unloaded_tca``, whose mesh point, line of
        action and unloaded TE it carries, and for ``ltca``, which carries everything (single-
        and multi-point rows).
    ltca : MeshTable, optional
        The loaded-TCA table of the case at its torque, for ``mesh.excitation: ltca``: the
        pitch cone then takes k_m(phi) and eps0(phi) from its single-point rows (the mesh
        point and line of action stay fixed), the unloaded TCA takes k_m(phi); with
        ``mesh.excitation: config`` both take them from ``mesh.stiffness`` and the harmonics.
    """
    model = params["mesh"]["model"]
    from_ltca = params["mesh"]["excitation"] == "ltca" and model != "ltca"
    if model == "pitch_cone":
        _, body = pitch_cone(params)
        if from_ltca:
            if ltca is None:
                raise ValueError("mesh.excitation = 'ltca' needs the loaded-TCA mesh table")
            t = ltca.rows()
            return replace(t, **{f: np.repeat(np.asarray(getattr(body, f), float)[None], len(t.k_m), 0)
                                 for f in ("r_pinion", "l_pinion", "r_gear", "l_gear")})
        h_p = mesh_vector(body.r_pinion, body.l_pinion)
        return pitch_cone_table(body, configured_excitation(params),
                                params["operating"]["torque"] / abs(h_p[4]))
    if model == "unloaded_tca":
        if contact is None:
            raise ValueError("mesh.model = 'unloaded_tca' needs the unloaded TCA mesh table")
        t = contact.rows()
        teeth = gear_set(params)["pinion"]["teeth"]
        if from_ltca:
            k = ltca_excitation(ltca, params).stiffness((t.roll_angle - ltca.rows().roll_angle[0]) * teeth)
        else:
            k = configured_excitation(params).stiffness(t.roll_angle * teeth)
        h_p = mesh_vector(t.r_pinion.mean(axis=0), t.l_pinion.mean(axis=0))
        force = params["operating"]["torque"] / abs(h_p[4])
        return replace(t, k_m=k, e_L=t.eps0 + force / k)
    if model == "ltca":
        if contact is None:
            raise ValueError("mesh.model = 'ltca' needs the condensed loaded-TCA mesh table")
        return contact
    raise ValueError(f"mesh.model = {model!r}: expected 'pitch_cone', 'unloaded_tca' or 'ltca'")


def body(params: dict, name: str, support: np.ndarray) -> Body:
    """Pinion or gear body from the system parameters.

    Parameters
    ----------
    params : dict
        Case parameters.
    name : {"pinion", "gear"}
    support : ndarray (5, 5)
        Lumped support stiffness (:func:`support_stiffness`) [N/m, N, N m/rad].
    """
    b = params["system"][name]
    return Body(b["mass"], b["polar_inertia"], b["bending_inertia"], support,
                b["shaft_torsional_stiffness"])


def support_stiffness(params: dict, shaft_bearing: dict | None) -> dict[str, np.ndarray]:
    """Support matrices per body for the case's ``system.support_model``, scaled by
    ``system.<body>.support_scale`` (:func:`~axlewhine.dynamics.lumped.scaled_support`).

    Parameters
    ----------
    params : dict
        Case parameters.
    shaft_bearing : dict or None
        Arrays of the shaft-bearing stage (``support_stiffness_pinion``, ``..._gear``, or
        ``simply_supported_stiffness_*`` for ``simply_supported``: the bearings' translational
        stiffness alone); given unless the support model is ``table`` (:func:`rotor` checks the
        roles).
    """
    model = params["system"]["support_model"]
    stem = "simply_supported_stiffness" if model == "simply_supported" else "support_stiffness"
    out = {}
    for name in ("pinion", "gear"):
        b = params["system"][name]
        if model == "table":
            s = b["support"]
            k = diagonal_support(s["lateral"], s["axial"], s["bending"])
        else:
            k = np.asarray(shaft_bearing[f"{stem}_{name}"], float)
            asym = np.abs(k - k.T).max() / np.abs(k).max()
            if asym > 1e-6:
                raise ValueError(f"K_SB of the {name} is not symmetric (relative asymmetry "
                                 f"{asym:.2e})")
        scale = b["support_scale"]
        out[name] = scaled_support(0.5 * (k + k.T), scale["lateral"], scale["axial"],
                                   scale["bending"])
    return out


def with_propeller_shaft(params: dict, model: GearedRotor, shaft_cb: dict) -> GearedRotor:
    """Attach the Craig-Bampton propeller shaft through the universal joint (eq 6.42).

    Parameters
    ----------
    params : dict
        Case parameters (``propeller_shaft``, ``system.gyroscopic``).
    model : GearedRotor
        The 14-DOF model, the housing attached or not.
    shaft_cb : dict
        Arrays of the shaft stage (``M, K, G, T, boundary_dofs, boundary_labels, n_boundary,
        modal_frequencies_hz``).
    """
    cb = CraigBamptonModel(
        M=shaft_cb["M"], K=shaft_cb["K"], G=shaft_cb["G"], T=shaft_cb["T"],
        boundary_dofs=shaft_cb["boundary_dofs"], n_boundary=int(shaft_cb["n_boundary"]),
        modal_frequencies_hz=shaft_cb["modal_frequencies_hz"])
    ps = params["propeller_shaft"]
    return attach(model, propeller_shaft(
        cb, ps["coupling_stiffness"], ps["coupling_lever"],
        modal_damping_ratio=ps["modal_damping_ratio"],
        boundary_labels=[str(s) for s in shaft_cb["boundary_labels"]],
        gyroscopic=params["system"]["gyroscopic"]))


#: Body axes (columns, in the fixed frame) and the housing bearings (sleeves) of each body.
BODY_FRAMES = {"pinion": (np.eye(3), (0, 1)), "gear": (GEAR_AXES.T, (2, 3))}


def with_housing(params: dict, model: GearedRotor, shaft_bearing: dict,
                 housing_cb: dict) -> GearedRotor:
    """Put the bodies on the flexible housing through their shaft-bearing two-ports (eq 7.14).

    ``model`` must be built without grounded supports. Each body's two-port [body centre; outer
    rings] joins the body to the housing's bearing-sleeve centres, the outer ring of bearing k
    moving rigidly with sleeve centre k (offset from the sleeve centre to the bearing's load
    centre, rotated into the body frame); damping and the housing's modal damping as in
    :mod:`axlewhine.dynamics.axle_substructures`.

    Parameters
    ----------
    params : dict
        Case parameters (``system``, ``housing``).
    model : GearedRotor
        Model without supports (``build_rotor(..., grounded=False)``), shaft attached or not.
    shaft_bearing : dict
        Shaft-bearing arrays (``two_port_stiffness_pinion``/``_gear``, ``bearing_centres``).
    housing_cb : dict
        Housing Craig-Bampton arrays (``M``, ``K``, ``n_boundary``, ``sleeve_centres``;
        boundary coordinates bearing 1-4 x (u, theta), fixed frame).
    """
    M_h, K_h = np.asarray(housing_cb["M"], float), np.asarray(housing_cb["K"], float)
    nb = int(housing_cb["n_boundary"])
    if nb != 24:
        raise ValueError(f"housing CB n_boundary = {nb}: expected 24 (bearings 1-4 x 6 DOF)")
    missing = {"two_port_stiffness_pinion", "bearing_centres"} - set(shaft_bearing)
    if missing:
        raise ValueError(f"shaft-bearing results lack {sorted(missing)}: rerun the shaft_bearing rule")
    links = []
    for name, (axes, bearings) in BODY_FRAMES.items():
        k2 = np.asarray(shaft_bearing[f"two_port_stiffness_{name}"], float)
        b = params["system"][name]
        m_sup = np.diag([b["mass"]] * 3 + [b["bending_inertia"]] * 2)
        rings = np.vstack([outer_ring_map(M_h.shape[0], j, shaft_bearing["bearing_centres"][j]
                                          - housing_cb["sleeve_centres"][j], axes)
                           for j in bearings])
        c2 = support_damping(k2, m_sup, params["system"]["support_damping_ratio"])
        links.append(bearing_link(name, k2, rings, c2))
    return attach(model, flexible_housing(M_h, K_h, params["housing"]["modal_damping_ratio"],
                                          links))


def rotor(params: dict, table: MeshTable,
          substructures: Mapping[str, dict] | None = None) -> tuple[GearedRotor, MeshExcitation]:
    """The geared rotor and its mesh excitation from the case parameters and mesh table.

    ``substructures`` holds, by role, the arrays of the optional inputs the case needs
    (:func:`~axlewhine.case.case.substructure_roles`, the same function the rules ask):
    ``shaft_bearing`` the shaft-bearing stage's (``system.support_model: shaft_bearing``),
    ``shaft_cb`` the propeller-shaft stage's (``propeller_shaft.coupled``), ``housing_cb`` the
    housing's Craig-Bampton model (``system.housing: flexible``, eq 7.14).
    """
    if (reason := flexible_housing_needs_two_port(params)) is not None:
        raise ValueError(reason)
    given = needs_roles(substructures, substructure_roles(params), "the geared rotor")
    shaft_bearing, shaft_cb, housing_cb = (given.get(r) for r in SUBSTRUCTURE_ROLES)
    flexible = housing_cb is not None
    supports = support_stiffness(params, shaft_bearing)
    teeth = gear_set(params)["pinion"]["teeth"]
    h_p, h_g, excitation = excitation_from_table(table, teeth, N_HARMONICS)
    s = params["system"]
    torque = params["operating"]["torque"]
    # torque acts in the direction that loads the flank: positive spin arm in drive
    signed_torque = torque * np.sign(h_p[4])
    model = build_rotor(body(params, "pinion", supports["pinion"]),
                        body(params, "gear", supports["gear"]), s["driver_inertia"],
                        s["load_inertia"], h_p, h_g, excitation.k_mean, s["mesh_damping_ratio"],
                        s["support_damping_ratio"], spin_speed(params), signed_torque,
                        gyroscopic=s["gyroscopic"], grounded=not flexible)
    if shaft_cb is not None:
        model = with_propeller_shaft(params, model, shaft_cb)
    if flexible:
        model = with_housing(params, model, shaft_bearing, housing_cb)
    return model, excitation
