"""Rotating Timoshenko shaft finite element for hollow circular sections (Nelson 1980).

Translational and rotary inertia, shear deformation and the gyroscopic matrix, two nodes with
four bending DOF each. The shaft axis is the body y axis (the project's spin-axis convention);
node DOF order (x, z, th_x, th_z). Small-rotation kinematics in the right-handed frame give
dz/dy = th_x and dx/dy = -th_z for a shear-free section.

The equation of motion is M q'' + Omega G q' + K q = f with Omega [rad/s] the spin about +y;
for a rigid disk this convention reads G[th_x, th_z] = -I_p, G[th_z, th_x] = +I_p.

Element matrices are integrated (Gauss-Legendre, exact for these polynomials) from Nelson's
shear-dependent interpolation, which is exact for a static Timoshenko beam. Its frequencies
converge as h² once the element shear parameter phi = 12 EI / (kappa G A L²) is large (thin
tubes, short elements: the interpolation turns linear), measured on closed forms in the tests.
Section properties and Cowper's shear coefficient come from :func:`axlewhine.fem.beam3d
.circular_section`, the same as the static shaft-bearing frames.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from axlewhine.fem.beam3d import circular_section

__all__ = ["ElementMatrices", "timoshenko_element", "NODE_DOFS"]

#: Per-node DOF names, in order.
NODE_DOFS = ("x", "z", "th_x", "th_z")

_GAUSS_XI, _GAUSS_W = np.polynomial.legendre.leggauss(5)
_GAUSS_XI = 0.5 * (_GAUSS_XI + 1.0)
_GAUSS_W = 0.5 * _GAUSS_W

# Plane coordinates [w1, psi1, w2, psi2] (psi = dw/ds for zero shear) from node DOFs
# [x1, z1, th_x1, th_z1, x2, z2, th_x2, th_z2]: plane 1 (w = z, psi = th_x), plane 2
# (w = x, psi = -th_z).
_S1 = np.zeros((4, 8))
_S1[[0, 1, 2, 3], [1, 2, 5, 6]] = 1.0
_S2 = np.zeros((4, 8))
_S2[[0, 1, 2, 3], [0, 3, 4, 7]] = [1.0, -1.0, 1.0, -1.0]


@dataclass(frozen=True)
class ElementMatrices:
    """Element matrices, 8 x 8 in the DOF order of two nodes (x, z, th_x, th_z).

    Attributes
    ----------
    M : numpy.ndarray
        Mass matrix, translational plus rotary inertia [kg, kg m, kg m²].
    K : numpy.ndarray
        Bending plus shear stiffness [N/m, N, N m/rad].
    G : numpy.ndarray
        Gyroscopic matrix per unit spin speed [kg m²], skew-symmetric.
    """

    M: np.ndarray
    K: np.ndarray
    G: np.ndarray


def _positive(name: str, value: float, unit: str) -> float:
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a positive finite number [{unit}], got {value}")
    return float(value)


def _shape_functions(xi: np.ndarray, length: float, phi: float):
    """Nelson's translation N_w, its s-derivative, rotation N_psi and its s-derivative.

    Each is (n_points, 4) over the plane DOFs [w1, psi1, w2, psi2]; phi = 12 EI / (kappa G A L²).
    """
    L, c = length, 1.0 / (1.0 + phi)
    x2, x3 = xi**2, xi**3
    n_w = c * np.stack([1 - 3 * x2 + 2 * x3 + phi * (1 - xi),
                        L * (xi - 2 * x2 + x3 + 0.5 * phi * (xi - x2)),
                        3 * x2 - 2 * x3 + phi * xi,
                        L * (-x2 + x3 + 0.5 * phi * (x2 - xi))], axis=1)
    dn_w = c / L * np.stack([-6 * xi + 6 * x2 - phi,
                             L * (1 - 4 * xi + 3 * x2 + 0.5 * phi * (1 - 2 * xi)),
                             6 * xi - 6 * x2 + phi,
                             L * (-2 * xi + 3 * x2 + 0.5 * phi * (2 * xi - 1))], axis=1)
    n_psi = c * np.stack([6.0 / L * (x2 - xi),
                          1 - 4 * xi + 3 * x2 + phi * (1 - xi),
                          6.0 / L * (xi - x2),
                          -2 * xi + 3 * x2 + phi * xi], axis=1)
    dn_psi = c / L * np.stack([6.0 / L * (2 * xi - 1),
                               -4 + 6 * xi - phi,
                               6.0 / L * (1 - 2 * xi),
                               -2 + 6 * xi + phi], axis=1)
    return n_w, dn_w, n_psi, dn_psi


def timoshenko_element(length: float, outer_radius: float, wall_thickness: float,
                       density: float, youngs_modulus: float,
                       poisson_ratio: float) -> ElementMatrices:
    """Mass, stiffness and gyroscopic matrices of one rotating Timoshenko shaft element.

    Parameters
    ----------
    length : float
        Element length [m].
    outer_radius : float
        Outer radius of the tube [m].
    wall_thickness : float
        Wall thickness [m] (equal to the outer radius for a solid shaft).
    density : float
        Mass density [kg/m³].
    youngs_modulus : float
        Young's modulus [Pa].
    poisson_ratio : float
        Poisson's ratio [-]; shear modulus E / (2 (1 + nu)).

    Returns
    -------
    ElementMatrices
        8 x 8 M, K and G (per unit spin speed) in node DOF order (x, z, th_x, th_z).
    """
    L = _positive("length", length, "m")
    rho = _positive("density", density, "kg/m^3")
    E = _positive("youngs_modulus", youngs_modulus, "Pa")
    ro = _positive("outer_radius", outer_radius, "m")
    t = _positive("wall_thickness", wall_thickness, "m")
    if t > ro:
        raise ValueError(f"wall_thickness {t} m must not exceed outer_radius {ro} m")
    sec = circular_section(2.0 * ro, 2.0 * (ro - t), poisson_ratio)  # Cowper kappa, I_p = 2 I
    G_shear = E / (2.0 * (1.0 + poisson_ratio))
    kga = sec.shear_coefficient * G_shear * sec.area
    ei = E * sec.second_moment
    phi = 12.0 * ei / (kga * L**2)

    n_w, dn_w, n_psi, dn_psi = _shape_functions(_GAUSS_XI, L, phi)
    wq = _GAUSS_W * L
    gamma = dn_w - n_psi  # shear strain per DOF (constant along the element)

    def integral(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.einsum("q,qi,qj->ij", wq, a, b)

    k_plane = ei * integral(dn_psi, dn_psi) + kga * integral(gamma, gamma)
    rot = integral(n_psi, n_psi)
    m_plane = rho * sec.area * integral(n_w, n_w) + rho * sec.second_moment * rot
    p_plane = rho * sec.polar_moment * rot

    def to_nodes(a: np.ndarray) -> np.ndarray:
        return _S1.T @ a @ _S1 + _S2.T @ a @ _S2

    gyro = _S1.T @ p_plane @ _S2 - _S2.T @ p_plane @ _S1
    return ElementMatrices(M=to_nodes(m_plane), K=to_nodes(k_plane), G=gyro)
