"""The compiled layer loop of :func:`axlewhine.gears.ltca._extend` (numba, cached on disk; a
module of its own so that only the jobs that extend a separation field load numba)."""

import numba
import numpy as np


@numba.njit(cache=True, inline="always")
def _known_value(out, known, i, j):
    """(True, out[i, j]) at a known node inside the grid, else (False, 0.0)."""
    if 0 <= i < out.shape[0] and 0 <= j < out.shape[1] and known[i, j]:
        return True, out[i, j]
    return False, 0.0


@numba.njit(cache=True)
def extend_layers(out, known, quadratic_layers):
    """Fill ``out`` (n_l, n_h) in place off the nodes ``known`` (updated in place), layer by
    layer as :func:`axlewhine.gears.ltca._extend` describes, the directions summed in the order
    axis 0 forwards, backwards, axis 1 forwards, backwards; False if some node cannot be
    reached."""
    n_l, n_h = out.shape
    new = np.zeros((n_l, n_h))
    front = np.zeros((n_l, n_h), dtype=np.bool_)
    steps = ((1, 0), (-1, 0), (0, 1), (0, -1))
    left = n_l * n_h - known.sum()
    layer = 0
    while left > 0:
        layer += 1
        grew = False
        for i in range(n_l):
            for j in range(n_h):
                if known[i, j]:
                    continue
                total = 0.0
                count = 0
                for d in range(4):
                    di, dj = steps[d]
                    g0, v0 = _known_value(out, known, i - di, j - dj)
                    if not g0:
                        continue
                    g1, v1 = _known_value(out, known, i - 2 * di, j - 2 * dj)
                    g2, v2 = _known_value(out, known, i - 3 * di, j - 3 * dj)
                    if g1 and g2 and layer <= quadratic_layers:
                        est = 3.0 * v0 - 3.0 * v1 + v2
                    elif g1:
                        est = 2.0 * v0 - v1
                    else:
                        est = v0
                    total += est
                    count += 1
                if count > 0:
                    new[i, j] = total / count
                    front[i, j] = True
                    grew = True
        if not grew:
            return False
        for i in range(n_l):
            for j in range(n_h):
                if front[i, j]:
                    out[i, j] = new[i, j]
                    known[i, j] = True
                    front[i, j] = False
                    left -= 1
    return True
