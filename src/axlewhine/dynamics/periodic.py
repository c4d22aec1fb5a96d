"""Periodic steady state of the nonlinear mesh model by shooting, with time integration kept.

Shooting: Newton on the one-mesh-period map z = (x, v) -> z(T) of the same trapezoidal step as
the time integration, its Jacobian (the monodromy matrix) from the variational equations of the
discrete step. Chosen over harmonic balance because the backlash force is only piecewise smooth:
at contact loss its Fourier series converges slowly (harmonic balance would need many harmonics
and an alternating frequency-time loop), whereas the shooting map is that of the time
integration itself, so its orbit is the time integration's steady state to the Newton tolerance,
and its monodromy gives the Floquet multipliers that tell whether that orbit is the one a time
integration would settle on. The free rotation of the drivetrain makes the map singular along
the rigid mode; the Newton step is the minimum-norm least-squares one.

Time integration stays for what is not T-periodic: bearing K(t) over the roller passes
(incommensurate with the mesh period), rattle or period doubling (no stable T-periodic orbit);
there :func:`steady_state` falls back to it and logs why.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, fields

import numpy as np

from .lumped import GearedRotor
from .nonlinear import MeshLaw, NewmarkStep, TimeResponse, integrate, static_equilibrium, time_response

log = logging.getLogger(__name__)

METHODS = ("time_integration", "shooting")


@dataclass(frozen=True)
class PeriodicOrbit:
    """Result of the shooting method.

    Attributes
    ----------
    response : TimeResponse or None
        One mesh period, steps 0..N (the last equals the first to the tolerance), if converged.
    reason : str
        Empty if a stable periodic orbit was found, else why not.
    shooting_iterations : int
        Newton iterations on the period map.
    residual : float
        Scaled periodicity residual of the last iterate [-].
    multipliers : ndarray
        Floquet multipliers (eigenvalues of the monodromy matrix) of the last iterate.
    """

    response: TimeResponse | None
    reason: str
    shooting_iterations: int
    residual: float
    multipliers: np.ndarray


def _one_period(stepper: NewmarkStep, n: int, x0: np.ndarray, v0: np.ndarray):
    """States over one period from (x0, v0) and the monodromy d(x, v)(T) / d(x0, v0)."""
    dof = x0.size
    a, f, da_dx, da_dv = stepper.start(x0, v0)
    tangent = np.vstack([np.eye(2 * dof), np.hstack([da_dx, da_dv])])
    xs, vs = np.empty((n + 1, dof)), np.empty((n + 1, dof))
    fm = np.empty((n + 1, f.size))
    xs[0], vs[0], fm[0] = x0, v0, f
    x, v, iterations = x0, v0, 0
    for i in range(1, n + 1):
        x, v, a, f, its, tangent = stepper.step(i, x, v, a, tangent)
        xs[i], vs[i], fm[i] = x, v, f
        iterations += its
    return xs, vs, fm, tangent[:2 * dof], iterations


def _scaled_residual(xs: np.ndarray, vs: np.ndarray) -> float:
    """max |z(T) - z(0)| relative to the orbit's peak-to-peak range, displacements and
    velocities separately [-]."""
    rx = np.max(np.abs(xs[-1] - xs[0])) / max(np.max(np.ptp(xs, axis=0)), 1e-300)
    rv = np.max(np.abs(vs[-1] - vs[0])) / max(np.max(np.ptp(vs, axis=0)), 1e-300)
    return float(max(rx, rv))


def shoot(rotor: GearedRotor, excitation, law: MeshLaw, steps_per_cycle: int,
          load: bool = True, tol: float = 1e-9, max_iter: int = 12,
          stability_margin: float = 1e-4) -> PeriodicOrbit:
    """Periodic orbit of one mesh period by Newton shooting from the static equilibrium.

    Parameters
    ----------
    rotor, excitation, law, steps_per_cycle, load
        As for :func:`axlewhine.dynamics.nonlinear.integrate`.
    tol : float
        Scaled periodicity residual of convergence (see :func:`_scaled_residual`) [-].
    max_iter : int
        Newton iterations on the period map before giving up.
    stability_margin : float
        An orbit with a Floquet multiplier |mu| > 1 + margin is unstable (the rigid drivetrain
        rotation contributes multipliers of 1 to round-off) [-].
    """
    t_start = time.perf_counter()
    stepper = NewmarkStep(rotor, excitation, law, steps_per_cycle, load)
    x = static_equilibrium(rotor, law, stepper.f_static, stepper.springs.at(0.0))
    v = np.zeros_like(x)
    dof, newton = x.size, 0
    residual, multipliers = np.inf, np.zeros(0)
    for it in range(1, max_iter + 1):
        xs, vs, fm, monodromy, its = _one_period(stepper, steps_per_cycle, x, v)
        newton += its
        residual = _scaled_residual(xs, vs)
        multipliers = np.linalg.eigvals(monodromy)
        log.info("shooting iteration %d: periodicity residual %.3e", it, residual)
        if residual <= tol:
            worst = float(np.max(np.abs(multipliers)))
            if worst > 1.0 + stability_margin:
                return PeriodicOrbit(None, f"the periodic orbit is unstable (Floquet multiplier "
                                     f"|mu| = {worst:.6f} > 1 + {stability_margin:g})", it,
                                     residual, multipliers)
            t = np.arange(steps_per_cycle + 1) * stepper.dt
            resp = time_response(rotor, t, xs, vs, fm, newton, time.perf_counter() - t_start)
            return PeriodicOrbit(resp, "", it, residual, multipliers)
        r = np.concatenate([xs[-1] - x, vs[-1] - v])
        dz = np.linalg.lstsq(monodromy - np.eye(2 * dof), -r, rcond=None)[0]
        x, v = x + dz[:dof], v + dz[dof:]
    return PeriodicOrbit(None, f"shooting did not converge in {max_iter} Newton iterations "
                         f"(periodicity residual {residual:.3e} > {tol:g})", max_iter, residual,
                         multipliers)


@dataclass(frozen=True)
class SteadyState:
    """Steady record of whole mesh cycles, as the time integration's settled cycles.

    Attributes
    ----------
    response : TimeResponse
        Steps of ``mesh_cycles - settle_cycles`` whole cycles, the end point excluded, at the
        times of the time integration's kept cycles.
    method : str
        Method that produced it: time_integration or shooting.
    reason : str
        Why the shooting method was not used, if it was asked for; else empty.
    """

    response: TimeResponse
    method: str
    reason: str


def steady_state(rotor: GearedRotor, excitation, law: MeshLaw, method: str, mesh_cycles: int,
                 settle_cycles: int, steps_per_cycle: int,
                 support_variation: Callable[[float], np.ndarray] | None = None) -> SteadyState:
    """Steady response by ``method``; shooting falls back to time integration (logged) when
    there is no stable mesh-periodic orbit to find.

    Parameters
    ----------
    method : str
        ``time_integration`` (integrate ``mesh_cycles``, keep those after ``settle_cycles``) or
        ``shooting`` (the periodic orbit repeated over the same kept cycles).
    mesh_cycles, settle_cycles, steps_per_cycle : int
        Cycles integrated, leading cycles discarded, steps per cycle [-].
    support_variation : callable, optional
        Bearing K(t) (not mesh-periodic: time integration).
    """
    if method not in METHODS:
        raise ValueError(f"steady-state method {method!r}: expected one of {METHODS}")
    keep = (mesh_cycles - settle_cycles) * steps_per_cycle
    reason = ""
    if method == "shooting":
        if support_variation is not None:
            reason = "bearing K(t) over the roller passes is not periodic in the mesh period"
        else:
            orbit = shoot(rotor, excitation, law, steps_per_cycle)
            reason = orbit.reason
            if orbit.response is not None:
                log.info("shooting: periodic orbit in %d Newton iterations (residual %.2e, "
                         "largest Floquet multiplier %.6f) in %.2f s", orbit.shooting_iterations,
                         orbit.residual, np.max(np.abs(orbit.multipliers)),
                         orbit.response.wall_time)
                return SteadyState(_repeat(orbit.response, keep, settle_cycles * steps_per_cycle),
                                   "shooting", "")
        log.warning("shooting not used, falling back to time integration: %s", reason)
    resp = integrate(rotor, excitation, law, mesh_cycles, steps_per_cycle,
                     support_variation=support_variation)
    log.info("integrated %d mesh cycles in %.2f s (%d Newton iterations)", mesh_cycles,
             resp.wall_time, resp.newton_iterations)
    start = settle_cycles * steps_per_cycle
    return SteadyState(_slice(resp, slice(start, start + keep)), "time_integration", reason)


def _slice(resp: TimeResponse, index) -> TimeResponse:
    """The samples ``index`` (an index array or slice) of every time history (each array field,
    so a history added to :class:`TimeResponse` is sliced too; None and scalars kept)."""
    return TimeResponse(**{f.name: v[index] if isinstance(v := getattr(resp, f.name), np.ndarray)
                           else v for f in fields(resp)})


def _repeat(period: TimeResponse, n: int, first_step: int) -> TimeResponse:
    """n samples of the periodic orbit (one period of N + 1 samples) from step ``first_step``."""
    steps = period.time.size - 1
    out = _slice(period, (first_step + np.arange(n)) % steps)
    dt = period.time[1] - period.time[0]
    return TimeResponse(**{**out.__dict__, "time": (first_step + np.arange(n)) * dt})
