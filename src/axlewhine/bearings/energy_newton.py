"""Damped Newton minimisation of a convex elastic energy (bearing and shaft-bearing statics).

Rollers are compression-only springs whose load derives from a convex potential (the integral of
Q = K delta^(10/9) over the approach, linear in the displacements), so static equilibrium is the
minimum of a convex total energy Pi(x) = U(x) - f . x. Newton steps on its gradient (the
residual force) with a backtracking line search on Pi converge from any start; a Levenberg
shift on the diagonal handles a singular tangent (rollers out of contact at the start).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la


class NotConverged(RuntimeError):
    """The iteration of :func:`minimise_energy` did not converge; ``x`` is its last iterate
    [m, rad], for a caller to tell the physical state that kept it from converging."""

    def __init__(self, message: str, x: np.ndarray):
        super().__init__(message)
        self.x = x


@dataclass(frozen=True)
class NewtonResult:
    """Converged state of :func:`minimise_energy`.

    Attributes
    ----------
    x : ndarray
        Equilibrium displacements [m, rad].
    gradient : ndarray
        Residual force at ``x`` [N, N m].
    hessian : ndarray
        Tangent stiffness at ``x`` [N/m, N m/rad, N/rad].
    iterations : int
        Newton iterations taken [-].
    """

    x: np.ndarray
    gradient: np.ndarray
    hessian: np.ndarray
    iterations: int


def _newton_direction(hessian: np.ndarray, gradient: np.ndarray) -> np.ndarray:
    """Solve H d = -g, shifting the diagonal (Levenberg) until H is positive definite."""
    diag = np.abs(np.diag(hessian)).copy()
    floor = max(diag.max(), 1.0) * 1e-12
    diag[diag < floor] = max(diag.max(), 1.0)
    shift = 0.0
    for _ in range(30):
        try:
            factor = la.cho_factor(hessian + shift * np.diag(diag), check_finite=False)
            return -la.cho_solve(factor, gradient, check_finite=False)
        except la.LinAlgError:
            shift = 1e-8 if shift == 0.0 else shift * 10.0
    raise RuntimeError("minimise_energy: tangent stiffness not positive definite after shifts")


def minimise_energy(evaluate: Callable[[np.ndarray], tuple[float, np.ndarray, np.ndarray]],
                    x0: np.ndarray, residual_scale: np.ndarray, tol: float, max_iter: int,
                    name: str) -> NewtonResult:
    """Minimise a convex energy by Newton steps with a backtracking line search.

    Parameters
    ----------
    evaluate : callable
        x -> (Pi [J], gradient [N, N m], Hessian); the gradient is the residual force.
    x0 : ndarray
        Start [m, rad].
    residual_scale : ndarray
        Per-DOF divisor making the residual dimensionless (a force for translations, a force
        times a length for rotations) [N, N m].
    tol : float
        Converged when max |gradient / residual_scale| <= tol [-].
    max_iter : int
        Maximum Newton iterations [-].
    name : str
        Problem name for the error message.

    Returns
    -------
    NewtonResult

    Raises
    ------
    NotConverged
        If the iteration does not converge (a RuntimeError holding the last iterate).
    """
    x = np.array(x0, dtype=float)
    energy, grad, hess = evaluate(x)
    for it in range(max_iter + 1):
        res = np.max(np.abs(grad / residual_scale))
        if res <= tol:
            return NewtonResult(x=x, gradient=grad, hessian=hess, iterations=it)
        if it == max_iter:
            break
        step = _newton_direction(hess, grad)
        slope = float(grad @ step)
        t = 1.0
        for _ in range(50):
            trial = x + t * step
            e_new, g_new, h_new = evaluate(trial)
            decrease = e_new <= energy + 1e-4 * t * slope + 1e-13 * abs(energy)
            if decrease or np.max(np.abs(g_new / residual_scale)) < res:
                break
            t *= 0.5
        else:
            raise RuntimeError(f"{name}: line search failed at iteration {it}, residual {res:.3e}")
        x, energy, grad, hess = trial, e_new, g_new, h_new
    raise NotConverged(f"{name}: no convergence in max_iter = {max_iter} iterations, "
                       f"scaled residual {res:.3e} > tol = {tol:.1e}", x)
