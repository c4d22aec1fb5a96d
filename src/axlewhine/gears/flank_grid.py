"""Flank point grids over the active flank, in blank coordinates (cone distance, height).

A tooth surface is given as a map from its two generating parameters (blade height z [m], cutter
angle theta [rad]) to points; the grid is the set of surface points at prescribed cone distances
and heights, found by a vectorized Newton solve started from the nearest point of a coarse
parameter sweep.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.spatial import cKDTree

from axlewhine.gears.blank import Cone

#: Finite-difference steps for the surface parameters (blade height [m], cutter angle [rad]).
PARAM_STEPS = np.array([1e-6, 1e-7])
#: Parameter offsets of the Newton solve's difference stencil: +-step 0, +-step 1.
STENCIL = np.array([[PARAM_STEPS[0], 0.0], [-PARAM_STEPS[0], 0.0],
                    [0.0, PARAM_STEPS[1]], [0.0, -PARAM_STEPS[1]]])


@dataclass(frozen=True)
class FlankGrid:
    """Points of one flank on a (lengthwise x profile) grid, body at rest, fixed-frame axes.

    Attributes
    ----------
    points : ndarray, shape (n_l, n_h, 3)
        Flank points [m] (fixed frame, roll angle zero).
    normals : ndarray, shape (n_l, n_h, 3)
        Unit normals pointing out of the tooth material.
    cone_distance, height : ndarray, shape (n_l, n_h)
        Blank coordinates L and h of the points [m].
    params : ndarray, shape (n_l, n_h, 2)
        Generating parameters (blade height [m], cutter angle [rad]).
    member : str
        ``"gear"`` or ``"pinion"``.
    side : str
        ``"concave"`` or ``"convex"`` flank of that member.
    """

    points: np.ndarray
    normals: np.ndarray
    cone_distance: np.ndarray
    height: np.ndarray
    params: np.ndarray
    member: str
    side: str


def blank_targets(cone: Cone, face_width: float, low: float, high: float,
                  depth_scale: Callable[[np.ndarray], np.ndarray], n_l: int,
                  n_h: int) -> tuple[np.ndarray, np.ndarray]:
    """Cone distances and heights of an (n_l, n_h) grid over the active flank [m].

    Parameters
    ----------
    cone : Cone
        Pitch cone of the member.
    face_width : float
        Face width [m].
    low, high : float
        Active heights at the mean point, below (negative) and above the pitch cone [m].
    depth_scale : callable
        Depth relative to the mean point as a function of the cone distance (taper) [-].
    n_l, n_h : int
        Grid points lengthwise and in profile.
    """
    if n_l < 2 or n_h < 2:
        raise ValueError(f"grid size ({n_l}, {n_h}): expected at least 2 x 2 points")
    cd = cone.mean_cone_distance + face_width * np.linspace(-0.5, 0.5, n_l)
    frac = np.linspace(0.0, 1.0, n_h)
    scale = depth_scale(cd)[:, None]
    return np.broadcast_to(cd[:, None], (n_l, n_h)).copy(), scale * (low + (high - low) * frac)


def solve_blank_points(surface: Callable[[np.ndarray], np.ndarray], cone: Cone,
                       cone_distance: np.ndarray, height: np.ndarray,
                       z_range: tuple[float, float], theta_span: float, tol: float = 1e-13,
                       max_iter: int = 30) -> np.ndarray:
    """Surface parameters of the points at given blank coordinates (vectorized Newton).

    Parameters
    ----------
    surface : callable
        ``surface(params) -> points``, params of shape (..., 2) [m, rad], points (..., 3) [m].
    cone : Cone
        Pitch cone defining the blank coordinates.
    cone_distance, height : ndarray
        Target blank coordinates [m].
    z_range : tuple of float
        Blade-height range of the coarse parameter sweep [m].
    theta_span : float
        Half range of the cutter angle in the sweep [rad].
    tol : float
        Tolerance on the blank-coordinate residual [m].
    max_iter : int
        Newton iterations allowed.

    Returns
    -------
    ndarray, shape cone_distance.shape + (2,)
        Parameters (blade height [m], cutter angle [rad]).
    """
    zz, tt = np.meshgrid(np.linspace(*z_range, 41), np.linspace(-theta_span, theta_span, 61),
                         indexing="ij")
    coarse = np.stack([zz, tt], axis=-1)
    lh = np.stack(cone.blank_coordinates(surface(coarse)), axis=-1)
    # largest step between neighbouring sweep points: the reach of a nearest-point guess
    reach = max(np.nanmax(np.linalg.norm(np.diff(lh, axis=k), axis=-1)) for k in (0, 1))
    keep = _unfolded(lh[..., 1], int(np.argmin(np.abs(zz[:, 0])))) & np.isfinite(lh).all(-1)
    target = np.stack([np.ravel(cone_distance), np.ravel(height)], axis=-1)
    dist, near = cKDTree(lh[keep]).query(target)
    if np.any(dist > 2.0 * reach):
        raise ValueError("flank grid: blank coordinates outside the generated surface "
                         f"(parameter sweep z in {z_range} m, theta = +-{theta_span} rad); "
                         "expected the active flank inside the cutter's reach")
    guess = coarse[keep][near]
    return newton_blank_points(surface, cone, target, guess, tol, max_iter).reshape(
        np.shape(cone_distance) + (2,))


def newton_blank_points(surface: Callable[[np.ndarray], np.ndarray], cone: Cone,
                        target: np.ndarray, guess: np.ndarray, tol: float = 1e-13,
                        max_iter: int = 30) -> np.ndarray:
    """Newton solve of ``blank_coordinates(surface(x)) = target`` from a guess.

    Parameters
    ----------
    surface : callable
        ``surface(params) -> points`` [m].
    cone : Cone
        Pitch cone of the blank coordinates.
    target : ndarray, shape (n, 2)
        Cone distances and heights [m].
    guess : ndarray, shape (n, 2)
        Starting parameters [m, rad].
    tol : float
        Residual tolerance [m].
    max_iter : int
        Iterations allowed.
    """
    x = np.array(guess, float)
    for _ in range(max_iter):
        res = np.stack(cone.blank_coordinates(surface(x)), axis=-1) - target
        if not np.isfinite(res).all():
            raise RuntimeError("flank grid Newton left the generated surface (no contact "
                               "solution); expected the active flank inside the cutter's reach")
        if np.max(np.abs(res)) < tol:
            return x
        x = x - np.linalg.solve(_jacobian(surface, cone, x), res[..., None])[..., 0]
    raise RuntimeError(f"flank grid Newton did not converge: residual {np.max(np.abs(res)):.3e} m "
                       f"after {max_iter} iterations, expected < {tol} m")


def _unfolded(height: np.ndarray, start: int) -> np.ndarray:
    """Mask of a parameter sweep's rows up to the first fold of the height map (envelope edge).

    Along the blade height (axis 0) the flank height changes monotonically until the envelope
    folds (undercut); rows beyond the first reversal, counted outward from ``start``, are dropped.
    """
    dh = np.diff(height, axis=0)
    ref = np.sign(np.median(dh))
    good = np.sign(dh) == ref
    keep = np.zeros(height.shape, bool)
    keep[start] = True
    up = np.cumprod(good[start:], axis=0).astype(bool)
    keep[start + 1:] = up
    down = np.cumprod(good[:start][::-1], axis=0).astype(bool)[::-1]
    keep[:start] = down
    return keep


def _jacobian(surface, cone, x):
    """d(blank coordinates) / d(params) by central differences, the four neighbours of every
    point in one surface call."""
    lh = np.stack(cone.blank_coordinates(surface(x[None] + STENCIL[:, None])), axis=-1)
    jac = np.empty(x.shape + (2,))
    for k in range(2):
        jac[..., k] = (lh[2 * k] - lh[2 * k + 1]) / (2.0 * PARAM_STEPS[k])
    return jac
