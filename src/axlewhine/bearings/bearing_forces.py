"""Dynamic bearing forces at the real bearings from the 14-DOF response (DBF).

The shaft-bearing model gives, per bearing k, the linear map B_k (6 x 5) from the body-centre
displacement (x, y, z, th_x, th_z) to the force and moment the shaft puts on that bearing
(Fx horizontal, Fy axial, Fz vertical, Mx, My = 0, Mz, body axes). Dynamic bearing forces
follow from complex displacement spectra as F_k(omega) = B_k q_body(omega).

14-DOF order: {theta_D, x_p, y_p, z_p, th_px, th_py, th_pz, x_g, y_g, z_g, th_gx, th_gy, th_gz,
theta_L}; the spin rotations th_py, th_gy carry no bearing force.
"""

from __future__ import annotations

import numpy as np

#: Columns of the pinion and gear body-centre DOFs (x, y, z, th_x, th_z) in the 14-DOF vector.
PINION_COLUMNS = np.array([1, 2, 3, 4, 6])
GEAR_COLUMNS = np.array([7, 8, 9, 10, 12])


def dynamic_bearing_forces(force_maps: np.ndarray, body_displacement: np.ndarray) -> np.ndarray:
    """Forces at the real bearings for (complex) body-centre displacement spectra.

    Parameters
    ----------
    force_maps : ndarray, shape (k, 6, 5)
        B_k of each bearing of the body [N/m, N/rad, N m/m, N m/rad].
    body_displacement : ndarray, shape (n, 5)
        Body-centre displacements (x, y, z, th_x, th_z) per frequency [m, rad].

    Returns
    -------
    ndarray, shape (n, k, 6)
        (Fx, Fy, Fz, Mx, My, Mz) at each bearing per frequency [N, N m].
    """
    maps = np.asarray(force_maps)
    q = np.asarray(body_displacement)
    if maps.ndim != 3 or maps.shape[1:] != (6, 5):
        raise ValueError(f"force_maps shape {maps.shape}: expected (k, 6, 5)")
    if q.ndim != 2 or q.shape[1] != 5:
        raise ValueError(f"body_displacement shape {q.shape}: expected (n, 5)")
    return np.einsum("kij,nj->nki", maps, q)


def system_bearing_forces(response: np.ndarray, pinion_maps: np.ndarray,
                          gear_maps: np.ndarray) -> np.ndarray:
    """Forces at bearings 1-4 from 14-DOF response spectra.

    Parameters
    ----------
    response : ndarray, shape (n, 14)
        Complex 14-DOF displacement spectra [m, rad].
    pinion_maps : ndarray, shape (2, 6, 5)
        B_1, B_2 (pinion head, tail).
    gear_maps : ndarray, shape (2, 6, 5)
        B_3, B_4 (gear bearings).

    Returns
    -------
    ndarray, shape (n, 4, 6)
        (Fx, Fy, Fz, Mx, My, Mz) in each body's axes at bearings 1, 2, 3, 4 [N, N m].
    """
    x = np.asarray(response)
    if x.ndim != 2 or x.shape[1] != 14:
        raise ValueError(f"response shape {x.shape}: expected (n, 14)")
    return np.concatenate([dynamic_bearing_forces(pinion_maps, x[:, PINION_COLUMNS]),
                           dynamic_bearing_forces(gear_maps, x[:, GEAR_COLUMNS])], axis=1)


def distribute_support_force(force_maps: np.ndarray, support_stiffness: np.ndarray,
                             support_force: np.ndarray) -> np.ndarray:
    """Forces at the real bearings carrying a lumped support force of the body.

    The shaft-bearing model spreads a load F at the body centre over its bearings as
    B_k K_SB^-1 F; for a response on the K_SB supports this is B_k q plus the share of the
    support damping force, and for the diagonal Table 6.1 supports it distributes their
    reaction as the real shaft would. The bearing forces always sum to F.

    Parameters
    ----------
    force_maps : ndarray, shape (k, 6, 5)
        B_k of each bearing of the body.
    support_stiffness : ndarray, shape (5, 5)
        K_SB of the body [N/m, N, N m/rad].
    support_force : ndarray, shape (n, 5)
        Lumped support force (Fx, Fy, Fz, Mx, Mz) per frequency or time [N, N m].

    Returns
    -------
    ndarray, shape (n, k, 6)
        (Fx, Fy, Fz, Mx, My, Mz) at each bearing [N, N m].
    """
    f = np.asarray(support_force)
    if f.ndim != 2 or f.shape[1] != 5:
        raise ValueError(f"support_force shape {f.shape}: expected (n, 5)")
    return dynamic_bearing_forces(force_maps, np.linalg.solve(support_stiffness, f.T).T)


def two_port_bearing_forces(two_port_maps: np.ndarray, two_port_stiffness: np.ndarray,
                            force_maps: np.ndarray, support_force: np.ndarray,
                            ports: np.ndarray) -> np.ndarray:
    """Forces at the real bearings of a body on a moving (flexible) housing.

    The stiffness part is K_b,k (inner_k - outer_k) = G_k v from the two-port coordinates
    v = [body centre; outer rings]; the rest of the support force (the support damping acting
    beside K_SB) is spread as on a rigid housing, B_k K_SB^-1 (F - (K_2p v)[:5]). With the outer
    rings at rest this is :func:`distribute_support_force` exactly; the bearing forces always
    sum to F.

    Parameters
    ----------
    two_port_maps : ndarray, shape (k, 6, d)
        G_k [N/m, N/rad, N m/m, N m/rad].
    two_port_stiffness : ndarray, shape (d, d)
        K_2p, its body block K_SB [N/m, N, N m/rad].
    force_maps : ndarray, shape (k, 6, 5)
        B_k of the grounded model.
    support_force : ndarray, shape (n, 5)
        Force (Fx, Fy, Fz, Mx, Mz) the body puts on its two-port per frequency [N, N m].
    ports : ndarray, shape (n, d)
        Two-port coordinates per frequency [m, rad].

    Returns
    -------
    ndarray, shape (n, k, 6)
        (Fx, Fy, Fz, Mx, My, Mz) at each bearing [N, N m].
    """
    g, k2, v = np.asarray(two_port_maps), np.asarray(two_port_stiffness), np.asarray(ports)
    d = k2.shape[0]
    if g.ndim != 3 or g.shape[1:] != (6, d) or v.ndim != 2 or v.shape[1] != d:
        raise ValueError(f"two_port_maps {g.shape}, ports {v.shape}: expected (k, 6, {d}) and "
                         f"(n, {d}) for a {d} x {d} two-port")
    rest = np.asarray(support_force) - v @ k2[:5].T
    return np.einsum("kij,nj->nki", g, v) + distribute_support_force(force_maps, k2[:5, :5], rest)


def body_bearing_forces(shaft_bearing, body: str, bearings: slice, support_force: np.ndarray,
                        ports: np.ndarray | None = None) -> np.ndarray:
    """Forces at one body's real bearings from its support force, on a rigid or flexible housing.

    Rigid housing (``ports`` None): the support force spread over the bearings,
    :func:`distribute_support_force`. Flexible housing: from the coupled model's two-port
    coordinates (body centre and outer rings), :func:`two_port_bearing_forces`. Both maps are
    linear, so they apply to spectra (per frequency) and to time histories (per sample) alike.

    Parameters
    ----------
    shaft_bearing : mapping of str to ndarray
        The shaft-bearing arrays: ``force_maps``, ``support_stiffness_<body>`` and, for a
        flexible housing, ``two_port_force_maps``, ``two_port_stiffness_<body>``.
    body : str
        ``pinion`` or ``gear``.
    bearings : slice
        The body's bearings among 1-4 (rows of the force maps).
    support_force : ndarray, shape (n, 5)
        Force the body puts on its supports [N, N m].
    ports : ndarray, shape (n, d), optional
        Two-port coordinates [m, rad] on a flexible housing.

    Returns
    -------
    ndarray, shape (n, 2, 6)
        (Fx, Fy, Fz, Mx, My, Mz) at each bearing [N, N m].
    """
    maps = shaft_bearing["force_maps"][bearings]
    if ports is None:
        return distribute_support_force(maps, shaft_bearing[f"support_stiffness_{body}"], support_force)
    return two_port_bearing_forces(shaft_bearing["two_port_force_maps"][bearings],
                                   shaft_bearing[f"two_port_stiffness_{body}"], maps, support_force,
                                   ports)


#: Each body and the slice of its bearings among bearings 1-4.
BODIES = (("pinion", slice(0, 2)), ("gear", slice(2, 4)))


def lti_bearing_forces(lti: dict, sb: dict) -> np.ndarray:
    """Forces (orders, frequencies, 4, 6) at bearings 1-4 [N, N m] from the LTI arrays
    (``<body>_support``, on a flexible housing ``<body>_ports``) and the shaft-bearing arrays,
    order by order through :func:`body_bearing_forces`."""
    def order_forces(body, bearings):
        ports = lti.get(f"{body}_ports")
        return np.stack([body_bearing_forces(sb, body, bearings, f,
                                             None if ports is None else ports[o])
                         for o, f in enumerate(lti[f"{body}_support"])])
    return np.concatenate([order_forces(body, k) for body, k in BODIES], axis=2)
