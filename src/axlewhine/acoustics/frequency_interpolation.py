"""Adaptive frequency interpolation of acoustic transfer vectors within a BEM band.

The exterior acoustic problem has no resonance on the real frequency axis (Burton-Miller removes
the fictitious interior ones), so a microphone's ATV is a smooth function of frequency once its
propagation delay from the radiator is removed: ATV(f) exp(+i k r) (e^{+i w t}) varies on the scale of
k x (radiator size), not k x (microphone distance). The BEM is then solved at a subset of the
band's lines (nodes) and the rest is read from a cubic spline through the nodes. Nodes are added
where a leave-one-out test fails: the spline through the other nodes must predict each node within
the tolerance. That test sees twice the local node spacing, so it overestimates the error of the
final interpolation: by 4-7x on the housing's bands (cubic spline error ~ h^4 would give 16x).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


def propagation_delay(frequencies_hz: np.ndarray, points: np.ndarray, centre: np.ndarray,
                      sound_speed: float) -> np.ndarray:
    """exp(-i k r): an outgoing wave's phase from ``centre`` to each point (e^{+i w t}).

    Dividing a transfer vector by this factor leaves its slowly varying part.

    Parameters
    ----------
    frequencies_hz : numpy.ndarray
        Line frequencies (n_f,), in Hz.
    points : numpy.ndarray
        Field points (n_p, 3), in m.
    centre : numpy.ndarray
        Acoustic centre of the radiator (3,), in m.
    sound_speed : float
        Speed of sound, in m/s.

    Returns
    -------
    numpy.ndarray
        Complex (n_f, n_p).
    """
    r = np.linalg.norm(np.asarray(points, dtype=float) - np.asarray(centre, dtype=float), axis=1)
    k = 2.0 * np.pi * np.asarray(frequencies_hz, dtype=float) / sound_speed
    return np.exp(-1j * k[:, None] * r[None, :])


def _relative_error(estimate: np.ndarray, exact: np.ndarray) -> float:
    """Frobenius norm of the difference relative to that of ``exact``."""
    return float(np.linalg.norm(estimate - exact) / max(np.linalg.norm(exact), np.finfo(float).tiny))


def _initial_nodes(n: int, x: np.ndarray, spacing: float, required: np.ndarray) -> set[int]:
    """Evenly spread line indices, about ``spacing`` apart in x, at least four, ends included."""
    count = max(4, int(np.ceil((x[-1] - x[0]) / spacing)) + 1)
    spread = np.rint(np.linspace(0, n - 1, min(count, n))).astype(int)
    return set(spread.tolist()) | set(np.flatnonzero(required).tolist())


def interpolate_adaptively(
    x: np.ndarray,
    evaluate: Callable[[int], np.ndarray],
    *,
    required: np.ndarray,
    spacing: float,
    tolerance: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Values at every point of ``x``, evaluated at adaptively chosen nodes and splined between.

    Parameters
    ----------
    x : numpy.ndarray
        Strictly increasing abscissae (n,), e.g. frequencies [Hz].
    evaluate : callable
        ``evaluate(i)`` returns the (complex) array at ``x[i]``; called once per node.
    required : numpy.ndarray
        Boolean (n,): points that must be nodes (e.g. map frequencies).
    spacing : float
        Initial node spacing, in the unit of x (> 0).
    tolerance : float
        Largest accepted leave-one-out relative error (Frobenius norm) of a node; 0 evaluates
        every point.

    Returns
    -------
    values : numpy.ndarray
        (n, ...) values, exact at the nodes.
    nodes : numpy.ndarray
        Boolean (n,), True where ``evaluate`` was called.
    leave_one_out : numpy.ndarray
        (n,) leave-one-out relative error of each interior node; NaN elsewhere.
    """
    # here, not at module level: the sound power jobs import this module for the delay only
    from scipy.interpolate import CubicSpline

    x = np.asarray(x, dtype=float)
    n = x.size
    if n > 1 and not np.all(np.diff(x) > 0):
        raise ValueError(f"x: expected strictly increasing values, got {x}")
    if not spacing > 0:
        raise ValueError(f"spacing: expected > 0, got {spacing}")
    if not tolerance >= 0:
        raise ValueError(f"tolerance: expected >= 0, got {tolerance}")
    required = np.asarray(required, dtype=bool)
    nodes = set(range(n)) if tolerance == 0 or n < 5 else _initial_nodes(n, x, spacing, required)
    known: dict[int, np.ndarray] = {}
    loo = np.full(n, np.nan)
    while True:
        for i in sorted(nodes - known.keys()):
            known[i] = np.asarray(evaluate(i))
        order = sorted(nodes)
        add: set[int] = set()
        for j in range(1, len(order) - 1):
            others = order[:j] + order[j + 1:]
            if len(others) < 3:  # a leave-one-out test needs a parabola at least
                add |= set(range(n)) - nodes
                break
            spline = CubicSpline(x[others], np.stack([known[i] for i in others]), axis=0)
            loo[order[j]] = _relative_error(spline(x[order[j]]), known[order[j]])
            if loo[order[j]] > tolerance:
                add |= {(a + b) // 2 for a, b in ((order[j - 1], order[j]), (order[j], order[j + 1])) if b - a > 1}
        if not add:
            break
        nodes |= add
    order = sorted(nodes)
    values = np.empty((n,) + known[order[0]].shape, dtype=np.result_type(*[known[i] for i in order]))
    for i in order:
        values[i] = known[i]
    rest = np.setdiff1d(np.arange(n), order)
    if rest.size:
        values[rest] = CubicSpline(x[order], np.stack([known[i] for i in order]), axis=0)(x[rest])
    mask = np.zeros(n, dtype=bool)
    mask[order] = True
    return values, mask, loo
