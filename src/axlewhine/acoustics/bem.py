"""Exterior Neumann Helmholtz problem by a Burton-Miller boundary element method (bempp-cl).

Formulation (bempp-cl operator definitions, normal n out of the body into the air): the
exterior Calderon identities for a radiating field p with Neumann data g = dp/dn give

    (1/2 I - K) p = -V g                      (fails at interior Dirichlet eigenvalues)
    W p = -(1/2 I + K') g                     (fails at interior Neumann eigenvalues)

and their Burton-Miller combination with coupling eta = i/k,

    (1/2 I - K + eta W) p = -(V + eta (1/2 I + K')) g,

which is uniquely solvable at every frequency (no irregular frequencies). Pressure and data are
continuous piecewise-linear (P1) on the skin; the normal velocity may be P1 (per vertex) or
piecewise constant (DP0, per element). The field at exterior points is p(x) = (D p)(x) - (S g)(x).

Time convention: the project writes u(t) = Re(U e^{+i w t}); bempp-cl's kernel e^{ikr}/(4 pi r)
belongs to e^{-i w t}. A physical field has amplitude conj(U) in the bempp convention, so the
module conjugates the velocity on the way in and the pressure on the way out. With e^{-i w t},
the momentum equation gives dp/dn = i w rho v_n.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from axlewhine.acoustics.meshes import check_closed_surface

VELOCITY_LOCATIONS = {"vertices": ("P", 1), "elements": ("DP", 0)}


@dataclass(frozen=True)
class ExteriorProblem:
    """Burton-Miller operators of one closed skin at one frequency (bempp-cl objects inside).

    Attributes
    ----------
    frequency : float
        Frequency in Hz.
    wavenumber : float
        k = 2 pi f / c in rad/m.
    density : float
        Air density in kg/m^3.
    sound_speed : float
        Speed of sound in m/s.
    vertices, triangles : numpy.ndarray
        The skin mesh, (n, 3) in m and (m, 3).
    velocity_on : str
        "vertices" (P1 velocity) or "elements" (DP0 velocity).
    pressure_space, velocity_space : bempp_cl.api.space.Space
        P1 space of the surface pressure and space of the normal velocity.
    lhs, rhs : bempp_cl.api.assembly.BoundaryOperator
        Burton-Miller operator acting on p, and the operator acting on g on the right-hand side.
    """

    frequency: float
    wavenumber: float
    density: float
    sound_speed: float
    vertices: np.ndarray
    triangles: np.ndarray
    velocity_on: str
    pressure_space: object
    velocity_space: object
    lhs: object
    rhs: object

    @property
    def n_velocity(self) -> int:
        """Number of normal-velocity values (vertices or elements)."""
        return int(self.velocity_space.global_dof_count)


@dataclass(frozen=True)
class RadiationSolution:
    """Radiated field of one normal-velocity distribution at one frequency (e^{+i w t} amplitudes).

    Attributes
    ----------
    frequency : float
        Frequency in Hz.
    surface_pressure : numpy.ndarray
        Complex pressure amplitude at the skin vertices in Pa, shape (n_vertices,).
    field_pressure : numpy.ndarray
        Complex pressure amplitude at the field points in Pa, shape (n_points,).
    power : float
        Radiated sound power by the surface intensity, 1/2 Re int p v_n^* dS, in W.
    iterations : int
        GMRES iterations used.
    """

    frequency: float
    surface_pressure: np.ndarray
    field_pressure: np.ndarray
    power: float
    iterations: int


def assemble_exterior_problem(
    vertices: np.ndarray,
    triangles: np.ndarray,
    frequency: float,
    density: float,
    sound_speed: float,
    velocity_on: str = "vertices",
) -> ExteriorProblem:
    """Build the Burton-Miller operators of a closed skin at one frequency.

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
    velocity_on : str
        "vertices" for a P1 normal velocity, "elements" for one value per triangle.

    Returns
    -------
    ExteriorProblem
        Operators ready for `solve_radiation` and `atv.transfer_matrix` (assembled lazily by
        bempp-cl on first use, then kept).
    """
    import bempp_cl.api as bempp
    from bempp_cl.api.operators.boundary import helmholtz, sparse

    for name, value in (("frequency", frequency), ("density", density), ("sound_speed", sound_speed)):
        if not value > 0.0:
            raise ValueError(f"{name}: expected > 0, got {value}")
    if velocity_on not in VELOCITY_LOCATIONS:
        raise ValueError(f"velocity_on: expected one of {sorted(VELOCITY_LOCATIONS)}, got {velocity_on!r}")
    vertices = np.ascontiguousarray(vertices, dtype=float)
    triangles = np.ascontiguousarray(triangles, dtype=np.uint32)
    check_closed_surface(vertices, triangles.astype(np.int64))
    k = 2.0 * np.pi * frequency / sound_speed
    grid = bempp.Grid(vertices.T.copy(), triangles.T.copy())
    p1 = bempp.function_space(grid, "P", 1)
    vel = bempp.function_space(grid, *VELOCITY_LOCATIONS[velocity_on])
    eta = 1j / k
    lhs = 0.5 * sparse.identity(p1, p1, p1) - helmholtz.double_layer(p1, p1, p1, k) + eta * helmholtz.hypersingular(p1, p1, p1, k)
    rhs = -helmholtz.single_layer(vel, p1, p1, k) - eta * (
        0.5 * sparse.identity(vel, p1, p1) + helmholtz.adjoint_double_layer(vel, p1, p1, k)
    )
    return ExteriorProblem(
        frequency=float(frequency),
        wavenumber=float(k),
        density=float(density),
        sound_speed=float(sound_speed),
        vertices=vertices,
        triangles=triangles.astype(np.int64),
        velocity_on=velocity_on,
        pressure_space=p1,
        velocity_space=vel,
        lhs=lhs,
        rhs=rhs,
    )


def neumann_data(problem: ExteriorProblem, normal_velocity: np.ndarray) -> np.ndarray:
    """Neumann data dp/dn in the bempp (e^{-i w t}) convention from the project's normal velocity.

    Parameters
    ----------
    problem : ExteriorProblem
        The assembled problem.
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude (e^{+i w t}) in m/s, per vertex or element.

    Returns
    -------
    numpy.ndarray
        g = i w rho conj(v_n) in Pa/m.
    """
    v = np.asarray(normal_velocity)
    if v.shape != (problem.n_velocity,):
        raise ValueError(f"normal_velocity: expected shape ({problem.n_velocity},) on the {problem.velocity_on}, got {v.shape}")
    omega = 2.0 * np.pi * problem.frequency
    return 1j * omega * problem.density * np.conj(v)


def solve_radiation(
    problem: ExteriorProblem, normal_velocity: np.ndarray, points: np.ndarray, tol: float = 1e-8, maxiter: int = 500
) -> RadiationSolution:
    """Solve the exterior problem for one normal velocity (GMRES) and evaluate the field.

    Parameters
    ----------
    problem : ExteriorProblem
        The assembled problem.
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude (e^{+i w t}) in m/s, per vertex or element.
    points : numpy.ndarray
        Exterior field points, shape (n_points, 3), in m.
    tol : float
        Relative residual of GMRES (mass-matrix preconditioned strong form).
    maxiter : int
        Largest number of GMRES iterations.

    Returns
    -------
    RadiationSolution
        Surface pressure, field pressure (e^{+i w t} amplitudes) and intensity power.

    Raises
    ------
    RuntimeError
        If GMRES does not reach `tol` within `maxiter` iterations.
    """
    import bempp_cl.api as bempp
    from bempp_cl.api.operators.potential import helmholtz as potential

    g = bempp.GridFunction(problem.velocity_space, coefficients=neumann_data(problem, normal_velocity))
    p_fun, info, iterations = bempp.gmres(
        problem.lhs, problem.rhs * g, tol=tol, maxiter=maxiter, restart=maxiter, use_strong_form=True, return_iteration_count=True
    )
    if info != 0:
        raise RuntimeError(f"GMRES: no convergence to tol={tol} in maxiter={maxiter} iterations at {problem.frequency} Hz (info {info})")
    pts = check_field_points(points)
    k = problem.wavenumber
    field = potential.double_layer(problem.pressure_space, pts.T, k).evaluate(p_fun) - potential.single_layer(
        problem.velocity_space, pts.T, k
    ).evaluate(g)
    surface = np.conj(p_fun.coefficients)
    return RadiationSolution(
        frequency=problem.frequency,
        surface_pressure=surface,
        field_pressure=np.conj(field.ravel()),
        power=intensity_power(problem, surface, normal_velocity),
        iterations=int(iterations),
    )


def intensity_power(problem: ExteriorProblem, surface_pressure: np.ndarray, normal_velocity: np.ndarray) -> float:
    """Radiated sound power by the surface intensity, W = 1/2 Re int p v_n^* dS.

    Parameters
    ----------
    problem : ExteriorProblem
        The problem giving the mesh and spaces.
    surface_pressure : numpy.ndarray
        Complex P1 pressure amplitude at the vertices in Pa.
    normal_velocity : numpy.ndarray
        Complex outward normal velocity amplitude in m/s, per vertex or element.

    Returns
    -------
    float
        Power in W.
    """
    from bempp_cl.api.operators.boundary import sparse

    mass = sparse.identity(problem.pressure_space, problem.velocity_space, problem.velocity_space).weak_form()
    return 0.5 * float(np.real(np.conj(np.asarray(normal_velocity)) @ (mass @ np.asarray(surface_pressure))))


def check_field_points(points: np.ndarray) -> np.ndarray:
    """Field points as a contiguous float array, checked to have shape (n_points, 3).

    Parameters
    ----------
    points : numpy.ndarray
        Points in m.

    Returns
    -------
    numpy.ndarray
        The points, float, shape (n_points, 3).
    """
    pts = np.ascontiguousarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points: expected shape (n_points, 3), got {pts.shape}")
    return pts
