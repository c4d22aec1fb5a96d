"""Propeller shaft FE model: sections of hollow tube, Timoshenko elements, end supports.

Node 0 is the universal joint at the pinion flange; the shaft runs along +y from there to the
transmission output (the far end). Each node carries (x, z, th_x, th_z). The far end sits on a
second universal joint into the transmission, modelled as a translational spring in x and z
with free rotations (a U-joint passes no bending moment); the joint end is left free here and is
tied to the pinion by :func:`axlewhine.dynamics.axle_substructures.propeller_shaft`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, replace

import numpy as np

from axlewhine.fem.craig_bampton import CraigBamptonModel, craig_bampton
from axlewhine.shafts.timoshenko import NODE_DOFS, timoshenko_element

__all__ = ["ShaftModel", "TubeSection", "assemble_propeller_shaft", "reduce_shaft"]


@dataclass(frozen=True)
class TubeSection:
    """One hollow-tube section of the shaft.

    Attributes
    ----------
    length : float
        Section length [m].
    outer_radius : float
        Tube outer radius [m].
    wall_thickness : float
        Tube wall thickness [m].
    density : float
        Material density [kg/m^3].
    youngs_modulus : float
        Young's modulus [Pa].
    poisson_ratio : float
        Poisson ratio [-].
    """

    length: float
    outer_radius: float
    wall_thickness: float
    density: float
    youngs_modulus: float
    poisson_ratio: float


@dataclass(frozen=True)
class ShaftModel:
    """Assembled shaft FE model.

    Attributes
    ----------
    M, K, G : numpy.ndarray
        Mass, stiffness (end springs included) and gyroscopic (per unit spin speed) matrices,
        4 n_nodes square, DOF 4 i + j for node i and DOF j of (x, z, th_x, th_z).
    node_y : numpy.ndarray
        Node positions along the shaft axis [m], node 0 at the universal joint.
    labels : tuple of str
        DOF labels ``"shaft_n{i}_{dof}"``.
    """

    M: np.ndarray
    K: np.ndarray
    G: np.ndarray
    node_y: np.ndarray
    labels: tuple[str, ...]

    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.node_y.size)

    def dof(self, node: int, name: str) -> int:
        """Global index of DOF ``name`` (x, z, th_x, th_z) at ``node`` (negative: from the end)."""
        return 4 * (node % self.n_nodes) + NODE_DOFS.index(name)

    def node_dofs(self, node: int) -> np.ndarray:
        """The four global DOF indices of ``node`` (negative counts from the far end)."""
        return 4 * (node % self.n_nodes) + np.arange(4)


def assemble_propeller_shaft(sections: Sequence[TubeSection], *, max_element_length: float = 0.025,
                   joint_stiffness: float = 0.0, far_end_stiffness: float = 0.0) -> ShaftModel:
    """Assemble the shaft of consecutive tube sections from the joint end.

    Parameters
    ----------
    sections : sequence of TubeSection
        Sections in order from the universal joint.
    max_element_length : float
        Largest element length [m]; each section gets ceil(length / this) equal elements.
        The default 0.025 m puts the Table 6.2 shaft's whirl frequencies below 2 kHz within
        0.05 % of the mesh-converged values.
    joint_stiffness : float
        Translational spring to ground in x and z at the joint end [N/m] (0: free; use the
        U-joint stiffness to model a rigid pinion for the stand-alone shaft).
    far_end_stiffness : float
        Translational spring to ground in x and z at the far (transmission) end [N/m].

    Returns
    -------
    ShaftModel
    """
    if not sections:
        raise ValueError("propeller shaft needs at least one section, got none")
    if not max_element_length > 0:
        raise ValueError(f"max_element_length must be > 0 m, got {max_element_length}")
    for name, k in (("joint_stiffness", joint_stiffness), ("far_end_stiffness", far_end_stiffness)):
        if not (np.isfinite(k) and k >= 0):
            raise ValueError(f"{name} must be a finite stiffness >= 0 N/m, got {k}")
    elements, element_lengths = [], []
    for i, section in enumerate(sections):
        n_el = int(np.ceil(section.length / max_element_length - 1e-9))
        if n_el < 1:
            raise ValueError(f"propeller shaft section {i} length must be > 0 m, got "
                             f"{section.length}")
        element = replace(section, length=section.length / n_el)
        elements += [timoshenko_element(**asdict(element))] * n_el
        element_lengths += [element.length] * n_el
    n_nodes = len(elements) + 1
    n = 4 * n_nodes
    M, K, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    for e, el in enumerate(elements):
        sl = slice(4 * e, 4 * e + 8)
        M[sl, sl] += el.M
        K[sl, sl] += el.K
        G[sl, sl] += el.G
    for node, k in ((0, joint_stiffness), (n_nodes - 1, far_end_stiffness)):
        K[4 * node, 4 * node] += k
        K[4 * node + 1, 4 * node + 1] += k
    labels = tuple(f"shaft_n{i}_{d}" for i in range(n_nodes) for d in NODE_DOFS)
    return ShaftModel(M=M, K=K, G=G, node_y=np.concatenate([[0.0], np.cumsum(element_lengths)]),
                      labels=labels)


def reduce_shaft(shaft: ShaftModel, cutoff_hz: float) -> CraigBamptonModel:
    """Craig-Bampton model of the shaft with the lateral translations of both end nodes retained.

    The interface DOFs are (x, z) at the joint end and at the far end: both ends sit on
    universal joints that pass forces but no bending moment, so the end rotations stay interior
    and the fixed-interface modes are pinned-pinned-like, close to the coupled shaft's modes
    (below cut-off / 2 the reduced whirl frequencies match the full model's to < 0.1 %).

    Parameters
    ----------
    shaft : ShaftModel
        Assembled shaft (joint end free or sprung; the far-end spring stays in K).
    cutoff_hz : float
        Fixed-interface modes kept up to this frequency [Hz] (4 kHz in the source).

    Returns
    -------
    CraigBamptonModel
        Coordinates [joint x, joint z, far-end x, far-end z, modes]; labels of the boundary
        coordinates: ``[shaft.labels[i] for i in model.boundary_dofs]``.
    """
    boundary = np.r_[shaft.node_dofs(0)[:2], shaft.node_dofs(-1)[:2]]
    return craig_bampton(shaft.M, shaft.K, boundary, cutoff_hz=cutoff_hz, G=shaft.G)
