"""The propeller shaft (eq 6.42) and the flexible housing (eq 7.14) as substructures.

Both attach to the geared rotor through :func:`axlewhine.dynamics.substructures.attach`:

* the Craig-Bampton propeller shaft through the universal joint, a spring between the shaft's
  joint-end x, z and the pinion's (x_p, z_p, th_px, th_pz); the shaft turns with the pinion, so
  its G is per unit pinion speed too;
* the Craig-Bampton housing through each body's shaft-bearing two-port between the body centre
  (x, y, z, th_x, th_z) and its outer rings, each moving rigidly with a bearing-sleeve centre of
  the housing.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..fem.modal_damping import modal_damping_matrix
from ..fem.reduced_model import CraigBamptonModel
from ..frames import frame_rotation_map, rigid_point_map
from ..shafts.ujoint import ujoint_stiffness
from .lumped import GEAR_SUPPORT, LABELS, N_DOF, PINION_SUPPORT, SUPPORTED, critical_damping
from .substructures import Link, Substructure, two_port_link

__all__ = ["PINION_LATERAL", "propeller_shaft", "outer_ring_map", "support_damping",
           "bearing_link", "flexible_housing"]

#: 14-DOF indices of (x_p, z_p, th_px, th_pz), the pinion DOFs the universal joint acts on.
PINION_LATERAL = np.array([LABELS.index(n) for n in ("x_p", "z_p", "th_px", "th_pz")])
#: 14-DOF indices of each body's supported DOFs (x, y, z, th_x, th_z).
BODY_SUPPORT = {"pinion": PINION_SUPPORT, "gear": GEAR_SUPPORT}


def propeller_shaft(shaft: CraigBamptonModel, coupling_stiffness: float, lever: float, *,
                    modal_damping_ratio: float = 0.0,
                    boundary_labels: Sequence[str] | None = None,
                    lateral: Sequence[tuple[int, int]] = ((0, 1), (2, 3)),
                    gyroscopic: bool = True) -> Substructure:
    """The reduced propeller shaft on its universal joint to the pinion.

    Parameters
    ----------
    shaft : CraigBamptonModel
        Shaft model with G (per unit shaft speed, equal to the pinion speed), e.g. from
        :func:`axlewhine.shafts.propeller.reduce_shaft`.
    coupling_stiffness : float
        Universal-joint lateral stiffness K_coup [N/m]; 0 decouples the systems.
    lever : float
        Joint position along +y from the pinion mass centre, L [m].
    modal_damping_ratio : float
        Viscous damping ratio [-] of the shaft's fixed-interface modes (modal mass 1, so
        2 zeta omega_i on the diagonal [1/s]); the boundary DOFs stay undamped.
    boundary_labels : sequence of str, optional
        Names of the shaft boundary coordinates (default ``shaft_b{i}``); the modal ones are
        ``shaft_mode_{i}``.
    lateral : sequence of (int, int)
        Reduced shaft coordinates (x, z) of each retained node, the joint end first; the
        default matches :func:`axlewhine.shafts.propeller.reduce_shaft`.
    gyroscopic : bool
        Keep the shaft's gyroscopic matrix; False leaves G zero.

    Returns
    -------
    Substructure
    """
    if shaft.G is None:
        raise ValueError("shaft CraigBamptonModel has no G: reduce the shaft with its "
                         "gyroscopic matrix")
    if not 0.0 <= modal_damping_ratio < 1.0:
        raise ValueError(f"shaft modal_damping_ratio must be in [0, 1), got {modal_damping_ratio}")
    nb, n_red = shaft.n_boundary, shaft.M.shape[0]
    pairs = np.asarray(lateral, dtype=int).reshape(-1, 2)
    if pairs.size == 0 or pairs.min() < 0 or pairs.max() >= nb:
        raise ValueError(f"shaft lateral must index shaft boundary DOFs in [0, {nb - 1}], got "
                         f"{pairs.tolist()}")
    if boundary_labels is None:
        boundary_labels = [f"shaft_b{i}" for i in range(nb)]
    if len(boundary_labels) != nb:
        raise ValueError(f"shaft boundary_labels has {len(boundary_labels)} names for "
                         f"{nb} boundary DOFs")
    C = np.zeros((n_red, n_red))
    omega = 2 * np.pi * shaft.modal_frequencies_hz
    C[nb:, nb:] = np.diag(2.0 * modal_damping_ratio * omega)
    # universal joint on [shaft joint-end x, z; pinion x, z, th_x, th_z]
    pinion = np.zeros((6, N_DOF))
    pinion[np.arange(2, 6), PINION_LATERAL] = 1.0
    joint = np.zeros((6, n_red))
    joint[[0, 1], pairs[0]] = 1.0
    labels = tuple(boundary_labels) + tuple(f"shaft_mode_{i + 1}" for i in range(n_red - nb))
    return Substructure(M=shaft.M, K=shaft.K, C=C,
                        G=shaft.G if gyroscopic else np.zeros_like(shaft.G),
                        links=(Link(ujoint_stiffness(coupling_stiffness, lever), pinion, joint),),
                        labels=labels, whirl_pairs=tuple(map(tuple, pairs.tolist())))


def outer_ring_map(n_housing: int, sleeve: int, offset: np.ndarray,
                   body_axes: np.ndarray) -> np.ndarray:
    """Outer-ring motion (x, y, z, th_x, th_z) in the body frame per unit housing coordinate.

    The ring moves rigidly with bearing-sleeve centre ``sleeve``, whose (u, theta) in the fixed
    frame are the housing coordinates 6 sleeve ... 6 sleeve + 5.

    Parameters
    ----------
    n_housing : int
        Number of housing coordinates.
    sleeve : int
        Index of the sleeve centre among the housing's boundary nodes.
    offset : ndarray (3,)
        From the sleeve centre to the bearing's load centre, fixed frame [m].
    body_axes : ndarray (3, 3)
        Columns: the body axes in the fixed frame [-].

    Returns
    -------
    ndarray (5, n_housing)
        [-, m].
    """
    select = np.zeros((6, n_housing))
    select[:, 6 * sleeve:6 * sleeve + 6] = np.eye(6)
    return (frame_rotation_map(body_axes) @ rigid_point_map(offset) @ select)[SUPPORTED]


def support_damping(two_port_stiffness: np.ndarray, support_mass: np.ndarray,
                    damping_ratio: float) -> np.ndarray:
    """Two-port damping: the rigid-housing support damping C_SB on the body's motion relative
    to the quasi-static position its outer rings impose, P v = x_c + K_SB^-1 K_co x_o, so a
    rigid housing gives back exactly the grounded model.

    Parameters
    ----------
    two_port_stiffness : ndarray (d, d)
        Two-port stiffness [body centre (5); outer rings] [N/m, N, N m/rad]; K_SB its first
        5 x 5 block.
    support_mass : ndarray (5, 5)
        Diagonal mass of the body's supported DOFs [kg, kg m^2].
    damping_ratio : float
        Support damping ratio [-].

    Returns
    -------
    ndarray (d, d)
        P^T C_SB P [N s/m, N m s/rad].
    """
    k_cc, k_co = two_port_stiffness[:5, :5], two_port_stiffness[:5, 5:]
    p = np.hstack([np.eye(5), np.linalg.solve(k_cc, k_co)])
    return p.T @ critical_damping(k_cc, support_mass, damping_ratio) @ p


def bearing_link(body: str, two_port_stiffness: np.ndarray, ring_map: np.ndarray,
                 damping: np.ndarray) -> Link:
    """A body's shaft-bearing two-port [body centre; outer rings] to the housing.

    Parameters
    ----------
    body : {"pinion", "gear"}
        The body; its centre is its supported lumped DOFs (x, y, z, th_x, th_z).
    two_port_stiffness : ndarray (5 + d_o, 5 + d_o)
        Two-port stiffness, body centre first [N/m, N, N m/rad].
    ring_map : ndarray (d_o, n_housing)
        Outer rings per unit housing coordinate, e.g. stacked :func:`outer_ring_map` [-, m].
    damping : ndarray like ``two_port_stiffness``
        Two-port damping, e.g. :func:`support_damping` [N s/m, N m s/rad].

    Returns
    -------
    Link
        Recorded as the body's support when attached.
    """
    centre = np.zeros((5, N_DOF))
    centre[np.arange(5), BODY_SUPPORT[body]] = 1.0
    return two_port_link(two_port_stiffness, centre, ring_map, damping, support=body)


def flexible_housing(M: np.ndarray, K: np.ndarray, modal_damping_ratio: float,
                     links: Sequence[Link], labels: Sequence[str] | None = None) -> Substructure:
    """The Craig-Bampton housing on its bearing links.

    The housing carries ``modal_damping_ratio`` in each of its own normal modes (sleeve centres
    free): its first modes are mostly interface motion, and damping only the fixed-interface
    modes would leave them nearly undamped (0.00-0.06 % for the 9 modes of the parametric
    housing below 1 kHz, against 2 %).

    Parameters
    ----------
    M, K : ndarray (n_h, n_h)
        Housing mass [kg, kg m^2] and stiffness [N/m, N m/rad] (Craig-Bampton: sleeve-centre
        DOFs, then fixed-interface modes).
    modal_damping_ratio : float
        Damping ratio of each housing mode [-].
    links : sequence of Link
        The bearings, e.g. :func:`bearing_link` per body.
    labels : sequence of str, optional
        Coordinate names (default ``housing_{i}``).

    Returns
    -------
    Substructure
        Non-rotating: G = 0.
    """
    n = M.shape[0]
    labels = tuple(f"housing_{i}" for i in range(n)) if labels is None else tuple(labels)
    return Substructure(M=M, K=K, C=modal_damping_matrix(M, K, modal_damping_ratio),
                        G=np.zeros((n, n)), links=tuple(links), labels=labels)
