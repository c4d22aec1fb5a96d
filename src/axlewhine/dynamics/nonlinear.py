"""Nonlinear time-varying response: backlash and periodic mesh stiffness (eq 3.5), in time.

The mesh is one spring (single point) or one spring per tooth pair (multi-point, eq 5.1-5.5),
each with its own mesh vector, k_m, eps0 and backlash; the net mesh force is their sum.

Newmark average acceleration (trapezoidal rule): unconditionally stable, no numerical damping,
and exactly energy-conserving for the linear undamped (also gyroscopic) system. The mesh forces
enter only through delta_j = H_j . x, so each step reduces to P equations in the spring
deflections, solved by Newton on the piecewise-linear forces (no event detection for the dead
zone).

Backlash: ``backlash`` is half the total backlash b_c of eq 3.5. Eq 3.5 switches the damping
force on at the contact boundary, which makes the mesh force jump there; here the damping is
ramped in over a penetration ``damping_ramp`` so that the force is continuous, a documented
regularisation (the limit ``damping_ramp -> 0`` is eq 3.5).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..gears.excitation import MeshExcitation, MultiPointMesh, SinglePointMesh, SpringState
from .lumped import GEAR, PINION, SPIN, GearedRotor

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TimeResponse:
    """Sampled time response.

    Attributes
    ----------
    time : ndarray (nt,)
        Time [s].
    displacement, velocity : ndarray (nt, 14)
        Generalised displacements [m, rad] and velocities.
    dte : ndarray (nt,)
        Dynamic transmission error [m].
    dmf : ndarray (nt,)
        Mesh force, the sum over the springs [N].
    pair_dmf : ndarray (nt, P)
        Force of each mesh spring (tooth pair; P = 1 for the single-point mesh) [N].
    pinion_support, gear_support : ndarray (nt, 5)
        Lumped support forces and moments on the ground [N, N m].
    newton_iterations : int
        Total Newton iterations over the run.
    wall_time : float
        Integration cost [s].
    """

    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    dte: np.ndarray
    dmf: np.ndarray
    pair_dmf: np.ndarray
    pinion_support: np.ndarray
    gear_support: np.ndarray
    newton_iterations: int
    wall_time: float
    #: two-port coordinates of each body's supports on a flexible housing (nt, d), else None
    pinion_ports: np.ndarray | None = None
    gear_ports: np.ndarray | None = None


@dataclass(frozen=True)
class MeshLaw:
    """Backlash mesh-force law of eq 3.5 with a continuous damping ramp.

    Attributes
    ----------
    backlash : float
        Half the total backlash b_c [m] (0 with ``linear``).
    damping_ramp : float
        Penetration over which the mesh damping is switched on [m].
    linear : bool
        No separation: F = k (u) + c u' for every u (eq 5.13).
    """

    backlash: float = 0.0
    damping_ramp: float = 1e-8
    linear: bool = False

    def __post_init__(self):
        if self.backlash < 0.0:
            raise ValueError(f"backlash = {self.backlash} m: expected >= 0")
        if not self.linear and not self.damping_ramp > 0.0:
            raise ValueError(f"damping_ramp = {self.damping_ramp} m: expected > 0")

    def force(self, u: float, u_dot: float, k: float, c: float) -> tuple[float, float, float]:
        """Mesh force and its partial derivatives with respect to u and u'.

        Parameters
        ----------
        u : float
            Relative mesh deflection delta - eps0 [m].
        u_dot : float
            Its rate [m/s].
        k, c : float
            Mesh stiffness [N/m] and damping [N s/m].
        """
        if self.linear:
            return k * u + c * u_dot, k, c
        b = self.backlash
        if abs(u) <= b:
            return 0.0, 0.0, 0.0
        pen = u - b if u > 0 else u + b
        r = min(abs(pen) / self.damping_ramp, 1.0)
        dr = (np.sign(pen) / self.damping_ramp) if r < 1.0 else 0.0
        return k * pen + c * r * u_dot, k + c * dr * u_dot, c * r


def _mesh_matrix(state: SpringState, n_dof: int, gear_spin_ratio: float) -> np.ndarray:
    """Rows {0, h_p, -h_g, 0, ...} of every spring: delta_j = H_j . x (eq 3.6), shape (P, n).

    The gear spin arm of every spring is its pinion spin arm over the rotor's gear spin ratio,
    lambda_gy = lambda_py / R, so that a rigid rotation of the drivetrain deflects no spring
    (conjugate action). The condensed pair points of an LTCA meet this to about 0.2 %, which
    times the static wind-up of the drivetrain (some 0.05 rad, carried by the spin coordinates)
    would be microns of spurious deflection. For the single-point mesh it changes nothing
    (R is defined by its arms).
    """
    h = np.zeros((len(state.k), n_dof))
    h[:, PINION], h[:, GEAR] = state.h_pinion, -state.h_gear
    h[:, GEAR[SPIN]] = -state.h_pinion[:, SPIN] / gear_spin_ratio
    return h


def _springs(rotor: GearedRotor, mesh) -> SinglePointMesh | MultiPointMesh:
    """A MeshExcitation acts at the rotor's mean mesh point (the single-point mesh)."""
    if isinstance(mesh, MeshExcitation):
        return SinglePointMesh(rotor.h[PINION], -rotor.h[GEAR], mesh)
    return mesh


def pair_damping(rotor: GearedRotor, k: np.ndarray) -> np.ndarray:
    """Mesh damping of each spring [N s/m]: eq 6.20 at the total instantaneous stiffness,
    shared among the springs in proportion to their stiffness (one ratio c/k for the mesh).

    Parameters
    ----------
    rotor : GearedRotor
        Its ``c_mesh`` belongs to its mean stiffness ``k_mesh``.
    k : ndarray (P,)
        Spring stiffnesses [N/m].
    """
    total = float(np.sum(k))
    if total <= 0.0:
        return np.zeros_like(k)
    return rotor.c_mesh * np.sqrt(total / rotor.k_mesh) * k / total


class NewmarkStep:
    """The trapezoidal step of the mesh-spring equations, shared by the time integration and the
    shooting method (which also propagates its tangent, the variational equations).

    Parameters are those of :func:`integrate`.
    """

    def __init__(self, rotor: GearedRotor, excitation, law: MeshLaw, steps_per_cycle: int,
                 load: bool = True, tol: float = 1e-12, max_iter: int = 50,
                 support_variation: Callable[[float], np.ndarray] | None = None):
        if steps_per_cycle < 8:
            raise ValueError(f"steps_per_cycle = {steps_per_cycle}: expected >= 8")
        self.rotor, self.law, self.tol, self.max_iter = rotor, law, tol, max_iter
        self.springs = _springs(rotor, excitation)
        self.w_mesh = self.springs.pinion_teeth * rotor.spin_speed
        self.dt = 2 * np.pi / self.w_mesh / steps_per_cycle
        self.steps_per_cycle = steps_per_cycle
        self.m = rotor.M
        self.d = rotor.C_structure + rotor.spin_speed * rotor.G
        self.k_s = rotor.K_structure
        self.f_static = rotor.static_load if load else np.zeros(self.m.shape[0])
        self.support_variation = support_variation
        self.s_inv = self._s_inv(0)

    def _k_at(self, i: int) -> np.ndarray:
        if self.support_variation is None:
            return self.k_s
        return self.k_s + self.support_variation(i * self.dt)

    def _s_inv(self, i: int) -> np.ndarray:
        dt = self.dt
        return np.linalg.inv(4 / dt ** 2 * self.m + 2 / dt * self.d + self._k_at(i))

    def mesh_state(self, i: int):
        """Mesh matrix H, stiffnesses, unloaded TE and its rate of the springs at step i."""
        # the phase of the step within its cycle, exactly periodic in the step count (w_mesh i dt
        # drifts by round-off from cycle to cycle, which flips a spring sampled at a jump of
        # its stiffness, e.g. a tooth pair's engagement limit, on or off from cycle to cycle)
        st = self.springs.at(2 * np.pi * (i % self.steps_per_cycle) / self.steps_per_cycle)
        return (_mesh_matrix(st, self.m.shape[0], self.rotor.gear_spin_ratio), st.k, st.eps0,
                st.eps0_slope * self.w_mesh)

    def forces(self, u, u_dot, k, c):
        """Spring forces [N] and their derivatives in u [N/m] and u' [N s/m]."""
        out = np.array([self.law.force(*args) for args in zip(u, u_dot, k, c)])
        return out[:, 0], out[:, 1], out[:, 2]

    def start(self, x: np.ndarray, v: np.ndarray, i: int = 0):
        """Acceleration of the equation of motion at state (x, v), step i, and spring forces.

        Returns a, f and, for the tangent, da/dx and da/dv.
        """
        h, k, e, e_dot = self.mesh_state(i)
        f, df_du, df_dv = self.forces(h @ x - e, h @ v - e_dot, k, pair_damping(self.rotor, k))
        a = np.linalg.solve(self.m, self.f_static - self.d @ v - self._k_at(i) @ x - h.T @ f)
        da_dx = -np.linalg.solve(self.m, self._k_at(i) + h.T @ (df_du[:, None] * h))
        da_dv = -np.linalg.solve(self.m, self.d + h.T @ (df_dv[:, None] * h))
        return a, f, da_dx, da_dv

    def step(self, i: int, x: np.ndarray, v: np.ndarray, a: np.ndarray,
             tangent: np.ndarray | None = None):
        """Advance (x, v, a) from step i - 1 to step i.

        Returns x, v, a, the spring forces, the Newton iterations and, if ``tangent`` (the
        derivatives of (x, v, a) stacked, shape (3 n, q)) is given, its value at step i.
        """
        dt, m, d = self.dt, self.m, self.d
        h, k, e, e_dot = self.mesh_state(i)
        c = pair_damping(self.rotor, k)   # eq 6.20 at the instantaneous stiffness
        if self.support_variation is not None:
            self.s_inv = self._s_inv(i)
        s_inv = self.s_inv
        b_mat = s_inv @ h.T
        w = h @ b_mat
        rhs = self.f_static + m @ (4 / dt ** 2 * (x + dt * v) + a) + d @ (2 / dt * x + v)
        a_vec = s_inv @ rhs
        d0 = h @ a_vec
        delta_n, delta_dot_n = h @ x, h @ v
        delta = d0.copy()
        eye = np.eye(len(k))
        for it in range(self.max_iter):
            delta_dot = 2 / dt * (delta - delta_n) - delta_dot_n
            f, df_du, df_dv = self.forces(delta - e, delta_dot - e_dot, k, c)
            res = delta - d0 + w @ f
            step = np.linalg.solve(eye + w * (df_du + df_dv * 2 / dt)[None, :], res)
            delta -= step
            if np.max(np.abs(step)) <= self.tol * max(np.max(np.abs(delta)), 1e-9):
                break
        else:
            raise RuntimeError(f"mesh-force Newton did not converge at step {i} (t = {i * dt:.6e} s) "
                               f"in {self.max_iter} iterations; residual {np.max(np.abs(res)):.3e} m")
        delta_dot = 2 / dt * (delta - delta_n) - delta_dot_n
        f, df_du, df_dv = self.forces(delta - e, delta_dot - e_dot, k, c)
        x_new = a_vec - b_mat @ f
        a_new = 4 / dt ** 2 * (x_new - x - dt * v) - a
        v_new = 2 / dt * (x_new - x) - v
        if tangent is not None:
            tangent = self._tangent(tangent, h, s_inv, b_mat, w, df_du, df_dv)
        return x_new, v_new, a_new, f, it + 1, tangent

    def _tangent(self, tangent, h, s_inv, b_mat, w, df_du, df_dv):
        """Derivative of the step (variational equation of the discrete map)."""
        dt, m, d = self.dt, self.m, self.d
        n = m.shape[0]
        dx, dv, da = tangent[:n], tangent[n:2 * n], tangent[2 * n:]
        da_vec = s_inv @ (m @ (4 / dt ** 2 * (dx + dt * dv) + da) + d @ (2 / dt * dx + dv))
        ddn, dddn = h @ dx, h @ dv
        lhs = np.eye(len(df_du)) + w * (df_du + df_dv * 2 / dt)[None, :]
        ddelta = np.linalg.solve(lhs, h @ da_vec + w @ (df_dv[:, None] * (2 / dt * ddn + dddn)))
        df = df_du[:, None] * ddelta + df_dv[:, None] * (2 / dt * (ddelta - ddn) - dddn)
        dx_new = da_vec - b_mat @ df
        return np.vstack([dx_new, 2 / dt * (dx_new - dx) - dv,
                          4 / dt ** 2 * (dx_new - dx - dt * dv) - da])


def integrate(rotor: GearedRotor, excitation, law: MeshLaw, mesh_cycles: int,
              steps_per_cycle: int, x0: np.ndarray | None = None, v0: np.ndarray | None = None,
              load: bool = True, tol: float = 1e-12, max_iter: int = 50,
              support_variation: Callable[[float], np.ndarray] | None = None) -> TimeResponse:
    """Integrate M x'' + (C_s + Omega G) x' + (K_s + dK_s(t)) x + sum_j H_j F_j = F_static.

    Each mesh spring j (the single point, or one per tooth pair) has its own mesh vector H_j,
    stiffness, unloaded TE and backlash law; the step solves the P spring deflections
    delta_j = H_j . x together by Newton (P = 1 for the single-point mesh).

    Parameters
    ----------
    rotor : GearedRotor
        Model; its mean speed Omega sets the mesh frequency N_p Omega / 2 pi.
    excitation : MeshExcitation, SinglePointMesh or MultiPointMesh
        Mesh springs over the mesh phase theta = w_mesh t; a MeshExcitation (k_m(theta),
        eps0(theta)) acts at the rotor's mean mesh vector.
    law : MeshLaw
        Mesh-force law of every spring (backlash, damping ramp, or linear).
    mesh_cycles : int
        Number of mesh cycles to integrate.
    steps_per_cycle : int
        Time steps per mesh cycle.
    x0, v0 : ndarray (14,), optional
        Initial state; default the static equilibrium of the springs at theta = 0, at rest.
    load : bool
        Apply the static torques T_D, T_L.
    tol : float
        Newton tolerance on delta, relative to max(|delta|, 1e-9 m) [-].
    max_iter : int
        Newton iteration cap; a step that does not converge raises RuntimeError.
    support_variation : callable, optional
        t [s] -> dK_s(t), the supports' stiffness variation about K_s (e.g. the bearings' K(t)
        over the roller passes, :func:`axlewhine.dynamics.roller_pass.support_variation`)
        [N/m, N, N m/rad]; the trapezoidal step then uses K_s + dK_s at its end time. The
        support forces of the response stay those of the mean K_s.
    """
    t_start = time.perf_counter()
    stepper = NewmarkStep(rotor, excitation, law, steps_per_cycle, load, tol, max_iter,
                          support_variation)
    n_steps = int(mesh_cycles) * steps_per_cycle
    if x0 is None:
        x0 = static_equilibrium(rotor, law, stepper.f_static, stepper.springs.at(0.0))
    x = np.array(x0, float)
    v = np.zeros_like(x) if v0 is None else np.array(v0, float)
    a, f_m = stepper.start(x, v)[:2]
    xs = np.empty((n_steps + 1, x.size))
    vs = np.empty_like(xs)
    fm = np.empty((n_steps + 1, f_m.size))
    xs[0], vs[0], fm[0] = x, v, f_m
    iterations = 0
    report = max(n_steps // 10, 1)
    for i in range(1, n_steps + 1):
        x, v, a, f, its, _ = stepper.step(i, x, v, a)
        iterations += its
        xs[i], vs[i], fm[i] = x, v, f
        if i % report == 0:
            log.info("nonlinear mesh: step %d / %d (%.0f %%)", i, n_steps, 100 * i / n_steps)
    return time_response(rotor, np.arange(n_steps + 1) * stepper.dt, xs, vs, fm, iterations,
                     time.perf_counter() - t_start)


def static_equilibrium(rotor: GearedRotor, law: MeshLaw, f_static: np.ndarray,
                       springs: SpringState | None = None) -> np.ndarray:
    """Static deflection, in contact on the drive side.

    Without ``springs``: under the mean mesh stiffness, no TE. With ``springs``: under those
    springs with their unloaded TE (every spring with k > 0 in drive-side contact). The free
    rotation of the drivetrain is removed by the minimum-norm solution.
    """
    if springs is None:
        k = rotor.K
        rhs = f_static + (0.0 if law.linear else rotor.k_mesh * law.backlash) * rotor.h
    else:
        h = _mesh_matrix(springs, len(f_static), rotor.gear_spin_ratio)
        shift = springs.eps0 + (0.0 if law.linear else law.backlash)
        k = rotor.K_structure + h.T @ (springs.k[:, None] * h)
        rhs = f_static + h.T @ (springs.k * shift)
    return np.linalg.lstsq(k, rhs, rcond=None)[0]


def time_response(rotor, t, xs, vs, fm, iterations, wall):
    """The :class:`TimeResponse` of displacement and velocity histories ``xs``, ``vs`` [m, rad,
    m/s, rad/s] and pair mesh forces ``fm`` [N] at times ``t`` [s]: DTE, DMF, support forces
    and, on a flexible housing, each body's two-port coordinates."""
    return TimeResponse(
        time=t, displacement=xs, velocity=vs, dte=xs @ rotor.h, dmf=fm.sum(axis=1), pair_dmf=fm,
        pinion_support=rotor.support_force("pinion", xs, vs),
        gear_support=rotor.support_force("gear", xs, vs),
        newton_iterations=iterations, wall_time=wall,
        **{f"{b}_ports": None if (link := rotor.support_link(b)) is None else xs @ link.ports.T
           for b in ("pinion", "gear")},
    )
