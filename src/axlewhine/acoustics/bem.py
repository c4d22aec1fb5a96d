"""Exterior Neumann Helmholtz problem by a Burton-Miller boundary element method.

Formulation (bempp-cl operator definitions, normal n out of the body into the air): the
exterior Calderon identities for a radiating field p with Neumann data g = dp/dn give

    (1/2 I - K) p = -V g                      (fails at interior Dirichlet eigenvalues)
    W p = -(1/2 I + K') g                     (fails at interior Neumann eigenvalues)

and their Burton-Miller combination with coupling eta = i/k,

    (1/2 I - K + eta W) p = -(V + eta (1/2 I + K')) g,

which is uniquely solvable at every frequency (no irregular frequencies). Pressure and normal
velocity are continuous piecewise-linear (P1, one value per skin vertex), so K' = K^T. The
Galerkin matrices come from `assembly` (bempp-cl's operator definitions and quadrature rules,
assembled in one cached pass). The system is solved by one LU factorisation per frequency,
which then serves any number of right-hand sides (modes, cases) without iterations. The field
at exterior points is p(x) = (D p)(x) - (S g)(x).

Time convention: the project writes u(t) = Re(U e^{+i w t}); the kernel e^{ikr}/(4 pi r)
belongs to e^{-i w t}. A physical field has amplitude conj(U) in that convention, so the module
conjugates the velocity on the way in and the pressure on the way out. With e^{-i w t}, the
momentum equation gives dp/dn = i w rho v_n.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse

from axlewhine.acoustics.assembly import helmholtz_matrices, p1_geometry
from axlewhine.acoustics.meshes import check_closed_surface


@dataclass(frozen=True, eq=False)
class ExteriorProblem:
    """Burton-Miller system of one closed skin at one frequency, LU-factorised.

    Attributes
    ----------
    frequency : float
        Frequency [Hz].
    wavenumber : float
        k = 2 pi f / c in rad/m.
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].
    vertices, triangles : numpy.ndarray
        The skin mesh, (n, 3) in m and (m, 3).
    lu : tuple
        scipy LU factors of the Burton-Miller matrix A (acting on the P1 surface pressure).
    rhs : numpy.ndarray
        B, shape (n, n): A p = B g (bempp-cl convention, g = dp/dn at the vertices).
    mass : scipy.sparse.csr_matrix
        P1 mass matrix [m^2].
    """

    frequency: float
    wavenumber: float
    density: float
    sound_speed: float
    vertices: np.ndarray
    triangles: np.ndarray
    lu: tuple
    rhs: np.ndarray
    mass: scipy.sparse.csr_matrix

    @property
    def n_vertices(self) -> int:
        """Number of skin vertices (P1 DOFs)."""
        return int(len(self.vertices))


@dataclass(frozen=True)
class RadiationSolution:
    """Radiated field of one normal-velocity distribution at one frequency (e^{+i w t} amplitudes).

    Attributes
    ----------
    frequency : float
        Frequency [Hz].
    surface_pressure : numpy.ndarray
        Complex pressure amplitude at the skin vertices [Pa], shape (n_vertices,).
    field_pressure : numpy.ndarray
        Complex pressure amplitude at the field points [Pa], shape (n_points,).
    power : float
        Radiated sound power by the surface intensity, 1/2 Re int p v_n^* dS, in W.
    """

    frequency: float
    surface_pressure: np.ndarray
    field_pressure: np.ndarray
    power: float


def assemble_exterior_problem(
    vertices: np.ndarray, triangles: np.ndarray, frequency: float, density: float, sound_speed: float
) -> ExteriorProblem:
    """Assemble and LU-factorise the Burton-Miller system of a closed skin at one frequency.

    Parameters
    ----------
    vertices : numpy.ndarray
        Skin vertex coordinates, shape (n, 3), in m.
    triangles : numpy.ndarray
        Triangles, shape (m, 3), closed with outward normals (checked).
    frequency : float
        Frequency in Hz (> 0).
    density : float
        Air density in kg/m^3 (> 0).
    sound_speed : float
        Speed of sound in m/s (> 0).

    Returns
    -------
    ExteriorProblem
        The factorised system.
    """
    for name, value in (("frequency", frequency), ("density", density), ("sound_speed", sound_speed)):
        if not value > 0.0:
            raise ValueError(f"{name}: expected > 0, got {value}")
    vertices = np.ascontiguousarray(vertices, dtype=float)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64)
    check_closed_surface(vertices, triangles)
    k = 2.0 * np.pi * frequency / sound_speed
    ops = helmholtz_matrices(vertices, triangles, k)
    eta = 1j / k
    half_mass = 0.5 * ops.mass.toarray()
    lhs = ops.hypersingular
    lhs *= eta
    lhs -= ops.double
    lhs += half_mass
    rhs = ops.single
    rhs *= -1.0
    rhs -= eta * (half_mass + ops.double.T)
    lu = scipy.linalg.lu_factor(lhs, overwrite_a=True, check_finite=False)
    return ExteriorProblem(
        float(frequency), float(k), float(density), float(sound_speed), vertices, triangles, lu, rhs, ops.mass
    )


def neumann_data(problem: ExteriorProblem, normal_velocity: np.ndarray) -> np.ndarray:
    """Neumann data dp/dn in the bempp (e^{-i w t}) convention from the project's normal velocity.

    Parameters
    ----------
    problem : ExteriorProblem
        The assembled problem.
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude (e^{+i w t}) in m/s at the vertices, shape
        (n_vertices,) or (n_vertices, n_rhs).

    Returns
    -------
    numpy.ndarray
        g = i w rho conj(v_n) in Pa/m, same shape.
    """
    v = np.asarray(normal_velocity)
    if v.shape[0] != problem.n_vertices or v.ndim > 2:
        raise ValueError(
            f"normal_velocity: expected shape ({problem.n_vertices},) or ({problem.n_vertices}, n) at the "
            f"vertices, got {v.shape}"
        )
    omega = 2.0 * np.pi * problem.frequency
    return 1j * omega * problem.density * np.conj(v)


def surface_pressure_bempp(problem: ExteriorProblem, g: np.ndarray) -> np.ndarray:
    """Surface pressure in the bempp convention for Neumann data g (one LU back-substitution).

    Parameters
    ----------
    problem : ExteriorProblem
        The factorised problem.
    g : numpy.ndarray
        Neumann data in Pa/m, shape (n_vertices,) or (n_vertices, n_rhs).

    Returns
    -------
    numpy.ndarray
        P1 surface pressure coefficients [Pa], same shape.
    """
    return scipy.linalg.lu_solve(problem.lu, problem.rhs @ g, check_finite=False)


def solve_radiation(problem: ExteriorProblem, normal_velocity: np.ndarray, points: np.ndarray) -> RadiationSolution:
    """Solve the exterior problem for one normal velocity and evaluate the field.

    Parameters
    ----------
    problem : ExteriorProblem
        The factorised problem.
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude (e^{+i w t}) in m/s at the vertices.
    points : numpy.ndarray
        Exterior field points, shape (n_points, 3), in m.

    Returns
    -------
    RadiationSolution
        Surface pressure, field pressure (e^{+i w t} amplitudes) and intensity power.
    """
    v = np.asarray(normal_velocity)
    if v.shape != (problem.n_vertices,):
        raise ValueError(f"normal_velocity: expected shape ({problem.n_vertices},) at the vertices, got {v.shape}")
    g = neumann_data(problem, v)
    p_s = surface_pressure_bempp(problem, g)
    double, single = potential_matrices(problem, points)
    surface = np.conj(p_s)
    return RadiationSolution(
        frequency=problem.frequency,
        surface_pressure=surface,
        field_pressure=np.conj(double @ p_s - single @ g),
        power=intensity_power(problem, surface, v),
    )


def intensity_power(problem: ExteriorProblem, surface_pressure: np.ndarray, normal_velocity: np.ndarray) -> float:
    """Radiated sound power by the surface intensity, W = 1/2 Re int p v_n^* dS.

    Parameters
    ----------
    problem : ExteriorProblem
        The problem giving the mesh (mass matrix).
    surface_pressure : numpy.ndarray
        Complex P1 pressure amplitude at the vertices [Pa].
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude at the vertices [m/s].

    Returns
    -------
    float
        Power [W].
    """
    return 0.5 * float(np.real(np.conj(np.asarray(normal_velocity)) @ (problem.mass @ np.asarray(surface_pressure))))


def potential_matrices(problem: ExteriorProblem, points: np.ndarray, chunk: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Double- and single-layer potential matrices of the P1 basis at exterior points.

    Integrated with bempp-cl's regular Gauss rule (order 4), as its potential operators are.

    Parameters
    ----------
    problem : ExteriorProblem
        The problem (mesh, wavenumber).
    points : numpy.ndarray
        Exterior points, shape (n_p, 3), in m, away from the skin (smooth integrands).
    chunk : int
        Points handled per vectorised block.

    Returns
    -------
    double : numpy.ndarray
        D[j, i] = int dG(x_j, y)/dn_y phi_i(y) dS, shape (n_p, n_vertices), bempp convention.
    single : numpy.ndarray
        S[j, i] = int G(x_j, y) phi_i(y) dS, shape (n_p, n_vertices).
    """
    from bempp_cl.api.integration import triangle_gauss

    pts = check_field_points(points)
    (s, t), weights = triangle_gauss.rule(4)
    geo = p1_geometry(problem.vertices, problem.triangles)
    basis = np.stack([1.0 - s - t, s, t], axis=1)  # (nq, 3)
    y = np.einsum("qa,mac->mqc", basis, geo["corners"]).reshape(-1, 3)
    w = (2.0 * geo["areas"][:, None] * weights[None, :]).ravel()
    n_y = np.repeat(geo["normals"], len(weights), axis=0)
    n_q, n_v = len(weights), problem.n_vertices
    rows = np.repeat(np.arange(len(y)), 3)
    cols = np.repeat(geo["elements"], n_q, axis=0).ravel()
    to_dofs = scipy.sparse.csr_matrix(
        (np.tile(basis, (len(geo["elements"]), 1)).ravel(), (rows, cols)), shape=(len(y), n_v)
    )
    k = problem.wavenumber
    double = np.empty((len(pts), n_v), dtype=complex)
    single = np.empty((len(pts), n_v), dtype=complex)
    for start in range(0, len(pts), chunk):
        x = pts[start : start + chunk]
        diff = y[None, :, :] - x[:, None, :]
        r = np.linalg.norm(diff, axis=2)
        green = np.exp(1j * k * r) / (4.0 * np.pi * r) * w
        dgreen = green * (1j * k - 1.0 / r) * np.einsum("pqi,qi->pq", diff, n_y) / r
        double[start : start + chunk] = (to_dofs.T @ dgreen.T).T
        single[start : start + chunk] = (to_dofs.T @ green.T).T
    return double, single


def check_field_points(points: np.ndarray) -> np.ndarray:
    """Field points as a contiguous float array, checked to have shape (n_points, 3).

    Parameters
    ----------
    points : numpy.ndarray
        Points [m].

    Returns
    -------
    numpy.ndarray
        The points, float, shape (n_points, 3).
    """
    pts = np.ascontiguousarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points: expected shape (n_points, 3), got {pts.shape}")
    return pts
