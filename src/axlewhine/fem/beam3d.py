"""Static 3-D Timoshenko frame elements for straight stepped shafts (6 DOF per node).

The shaft axis is local y (the spin axis of every body frame). Node DOFs are
(u_x, u_y, u_z, th_x, th_y, th_z). Small rotations: a point on the axis moved by th about the
node gives th x r, so bending in the x-y plane has slope du_x/dy = -th_z and bending in the z-y
plane has slope du_z/dy = +th_x. Each plane uses the two-node Timoshenko element with the shear
parameter Phi = 12 E I / (kappa G A L^2) (Przemieniecki, *Theory of Matrix Structural Analysis*,
1968, section 5.6), which is exact for nodal loads on a uniform segment; axial and torsional
terms are the bar and shaft elements E A / L and G J / L.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: DOFs per node.
NODE_DOFS = 6


@dataclass(frozen=True)
class CircularSection:
    """Properties of a solid or hollow circular cross-section.

    Attributes
    ----------
    area : float
        A [m^2].
    second_moment : float
        I about a diameter [m^4].
    polar_moment : float
        J = 2 I [m^4].
    shear_coefficient : float
        Timoshenko kappa (Cowper 1966) [-].
    """

    area: float
    second_moment: float
    polar_moment: float
    shear_coefficient: float


def circular_section(outer_diameter: float, inner_diameter: float,
                     poisson_ratio: float) -> CircularSection:
    """Section properties of a tube (``inner_diameter = 0`` for a solid shaft).

    Parameters
    ----------
    outer_diameter : float
        Outside diameter [m].
    inner_diameter : float
        Bore [m], 0 <= bore < outer diameter.
    poisson_ratio : float
        Poisson ratio [-] (for Cowper's shear coefficient).

    Returns
    -------
    CircularSection
    """
    if not outer_diameter > 0.0:
        raise ValueError(f"outer_diameter = {outer_diameter!r} m: expected > 0")
    if not 0.0 <= inner_diameter < outer_diameter:
        raise ValueError(f"inner_diameter = {inner_diameter!r} m: expected in [0, outer_diameter)")
    ro, ri = 0.5 * outer_diameter, 0.5 * inner_diameter
    area = np.pi * (ro**2 - ri**2)
    second = np.pi * (ro**4 - ri**4) / 4.0
    m2 = (ri / ro) ** 2
    nu = poisson_ratio
    kappa = 6.0 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)
    return CircularSection(area=float(area), second_moment=float(second),
                           polar_moment=float(2.0 * second), shear_coefficient=float(kappa))


def _bending(length: float, ei: float, phi: float) -> np.ndarray:
    """Timoshenko plane bending stiffness for DOFs (w1, slope1, w2, slope2)."""
    L = length
    c = ei / (L**3 * (1.0 + phi))
    return c * np.array([
        [12.0, 6 * L, -12.0, 6 * L],
        [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
        [-12.0, -6 * L, 12.0, -6 * L],
        [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2],
    ])


def beam_element_stiffness(length: float, youngs_modulus: float, poisson_ratio: float,
                           section: CircularSection) -> np.ndarray:
    """12x12 stiffness of a straight Timoshenko shaft element along y.

    Parameters
    ----------
    length : float
        Element length [m].
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-]; G = E / (2 (1 + nu)).
    section : CircularSection
        Cross-section.

    Returns
    -------
    ndarray, shape (12, 12)
        Stiffness in the node DOF order (u_x, u_y, u_z, th_x, th_y, th_z) x 2.
    """
    if not length > 0.0:
        raise ValueError(f"element length = {length!r} m: expected > 0")
    if not youngs_modulus > 0.0:
        raise ValueError(f"youngs_modulus = {youngs_modulus!r} Pa: expected > 0")
    e, g = youngs_modulus, youngs_modulus / (2.0 * (1.0 + poisson_ratio))
    ei = e * section.second_moment
    phi = 12.0 * ei / (section.shear_coefficient * g * section.area * length**2)
    k = np.zeros((12, 12))
    bend = _bending(length, ei, phi)
    # x-y plane: (u_x, -th_z); z-y plane: (u_z, +th_x).
    for dofs, sign in (((0, 5, 6, 11), -1.0), ((2, 3, 8, 9), 1.0)):
        t = np.array([1.0, sign, 1.0, sign])
        k[np.ix_(dofs, dofs)] += t[:, None] * bend * t[None, :]
    bar = np.array([[1.0, -1.0], [-1.0, 1.0]])
    k[np.ix_((1, 7), (1, 7))] += e * section.area / length * bar
    k[np.ix_((4, 10), (4, 10))] += g * section.polar_moment / length * bar
    return k


@dataclass(frozen=True)
class ShaftSegment:
    """A uniform stretch of a stepped shaft.

    Attributes
    ----------
    start, end : float
        Axial coordinates of the ends along the body y axis [m].
    outer_diameter : float
        [m].
    inner_diameter : float
        Bore [m] (0 for solid).
    """

    start: float
    end: float
    outer_diameter: float
    inner_diameter: float


def assemble_beam(nodes: np.ndarray, segments: list[ShaftSegment], youngs_modulus: float,
                   poisson_ratio: float) -> np.ndarray:
    """Global stiffness of a stepped shaft meshed by the given nodes.

    Parameters
    ----------
    nodes : ndarray, shape (n,)
        Strictly increasing axial node coordinates [m]; every segment boundary must be a node and
        the nodes must span the segments exactly.
    segments : list of ShaftSegment
        Contiguous uniform segments, in order.
    youngs_modulus : float
        E [Pa].
    poisson_ratio : float
        nu [-].

    Returns
    -------
    ndarray, shape (6 n, 6 n)
        Stiffness [N/m, N, N m/rad].
    """
    nodes = np.asarray(nodes, dtype=float)
    if nodes.ndim != 1 or nodes.size < 2 or np.any(np.diff(nodes) <= 0.0):
        raise ValueError(f"nodes = {nodes!r}: expected >= 2 strictly increasing coordinates")
    if not segments:
        raise ValueError("segments = []: expected at least one shaft segment")
    for a, b in zip(segments[:-1], segments[1:]):
        if not np.isclose(a.end, b.start, rtol=0.0, atol=1e-12):
            raise ValueError(f"segment ends {a.end} and starts {b.start}: expected contiguous")
    for y in [segments[0].start] + [s.end for s in segments]:
        if not np.any(np.isclose(nodes, y, rtol=0.0, atol=1e-12)):
            raise ValueError(f"segment boundary y = {y} m is not a node of {nodes.tolist()}")
    if not (np.isclose(nodes[0], segments[0].start, atol=1e-12)
            and np.isclose(nodes[-1], segments[-1].end, atol=1e-12)):
        raise ValueError(f"nodes span [{nodes[0]}, {nodes[-1]}] m: expected the segments' "
                         f"[{segments[0].start}, {segments[-1].end}] m")
    n = nodes.size
    k = np.zeros((NODE_DOFS * n, NODE_DOFS * n))
    for e in range(n - 1):
        mid = 0.5 * (nodes[e] + nodes[e + 1])
        seg = next(s for s in segments if s.start <= mid <= s.end)
        sec = circular_section(seg.outer_diameter, seg.inner_diameter, poisson_ratio)
        ke = beam_element_stiffness(nodes[e + 1] - nodes[e], youngs_modulus, poisson_ratio, sec)
        idx = np.arange(NODE_DOFS * e, NODE_DOFS * (e + 2))
        k[np.ix_(idx, idx)] += ke
    return k
