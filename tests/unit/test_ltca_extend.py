"""The edge extension of the LTCA separation field (gears/ltca.py ``_extend``): the front-only
gather gives, bit for bit, the layer-by-layer whole-grid sweep it replaced (the reference below,
the code before session 11), on valid regions of the shapes the TCA grids have and on
irregular ones."""

import numpy as np
import pytest
from scipy.ndimage import binary_dilation

from axlewhine.gears.ltca import _extend


def _shifted(a, axis, by, fill):
    """``a`` shifted so that node i holds a[i - by] along ``axis`` (``fill`` off the grid)."""
    out = np.full_like(a, fill)
    n = a.shape[axis]
    if abs(by) >= n:
        return out
    src, dst = [slice(None)] * a.ndim, [slice(None)] * a.ndim
    src[axis] = slice(0, n - by) if by > 0 else slice(-by, n)
    dst[axis] = slice(by, n) if by > 0 else slice(0, n + by)
    out[tuple(dst)] = a[tuple(src)]
    return out


def reference_extend(values, valid, quadratic_layers=2):
    """The whole-grid sweep, each layer over every node (before session 11)."""
    out = np.where(valid, values, 0.0).astype(float)
    known = valid.copy()
    layer = 0
    while not known.all():
        layer += 1
        total, count = np.zeros_like(out), np.zeros_like(out)
        for axis in (0, 1):
            for step in (1, -1):
                got = [_shifted(known, axis, step * m, False) for m in (1, 2, 3)]
                val = [_shifted(out, axis, step * m, 0.0) for m in (1, 2, 3)]
                quad = got[0] & got[1] & got[2] & (layer <= quadratic_layers)
                lin = got[0] & got[1] & ~quad
                est = np.where(quad, 3.0 * val[0] - 3.0 * val[1] + val[2],
                               np.where(lin, 2.0 * val[0] - val[1], val[0]))
                use = ~known & got[0]
                total += np.where(use, est, 0.0)
                count += use
        front = count > 0
        if not front.any():
            raise ValueError("no valid node to extend the field from")
        out[front] = total[front] / count[front]
        known = known | front
    return out


def _masks(rng):
    """Valid regions: a gear flank ending inside a 41 x 17 grid (a corner cut and a slanted
    edge, as the TCA's), a lone node, a full grid, and grown random blobs with holes."""
    face, h = np.meshgrid(np.linspace(-1, 1, 41), np.linspace(0, 1, 17), indexing="ij")
    yield (h <= 0.75) & (face <= 0.55)
    yield h <= 0.9 - 0.3 * face
    lone = np.zeros((41, 17), bool)
    lone[20, 8] = True
    yield lone
    yield np.ones((41, 17), bool)
    for shape in ((41, 17), (5, 4), (13, 29)):
        for _ in range(4):
            seed = rng.random(shape) < 0.03
            seed.flat[rng.integers(seed.size)] = True
            yield binary_dilation(seed, iterations=int(rng.integers(0, 4))) & (rng.random(shape) < 0.9) | seed


def test_extension_is_the_whole_grid_sweep_bit_for_bit():
    rng = np.random.default_rng(7)
    count = 0
    for valid in _masks(rng):
        values = rng.normal(size=valid.shape) * 1e-5 + 3e-5
        values[~valid] = np.nan
        got = _extend(values, valid)
        assert np.array_equal(got, reference_extend(values, valid))
        assert np.array_equal(got[valid], values[valid])
        count += 1
    assert count == 16


def test_extension_without_a_valid_node_raises():
    with pytest.raises(ValueError, match="no valid node"):
        _extend(np.zeros((4, 3)), np.zeros((4, 3), bool))
