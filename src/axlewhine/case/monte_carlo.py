"""Monte-Carlo over parameter tolerances: seeded draws and percentiles with their standard error.

The draws come from ``numpy.random.default_rng(seed)``, so a run is repeatable sample for sample.
A percentile's sampling error is estimated by the bootstrap (resampling the outputs with
replacement, the standard deviation of the resampled percentile), which needs no assumption on
the output's distribution; it falls as 1/sqrt(samples), and a study reports it beside each
percentile so a reader sees whether the samples suffice.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from .design_study import Tolerance
from .leaves import get
from .sensitivity import with_leaf


def draw_offsets(tolerances: Sequence[Tolerance], samples: int, rng: np.random.Generator
                 ) -> np.ndarray:
    """Offsets of each parameter from its baseline, (samples, n_tolerances) [each key's unit]."""
    cols = []
    for t in tolerances:
        if t.distribution == "normal":
            cols.append(rng.normal(0.0, t.sigma, samples))
        elif t.distribution == "uniform":
            cols.append(rng.uniform(t.limits[0], t.limits[1], samples))
        else:
            raise ValueError(f"tolerance of '{t.key}': distribution {t.distribution!r}: expected "
                             "'normal' or 'uniform'")
    return np.column_stack(cols)


def offset_params(params: Mapping, keys: Sequence[str], offsets: np.ndarray) -> dict:
    """A deep copy of ``params`` with ``offsets`` added to the leaves ``keys``."""
    out = dict(params)
    for key, d in zip(keys, np.asarray(offsets, float)):
        out = with_leaf(out, key, float(get(out, key)) + float(d))
    return out


def percentiles_with_error(values: np.ndarray, percentiles: Sequence[float], resamples: int,
                           rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Percentiles of ``values`` and their bootstrap standard errors.

    Parameters
    ----------
    values : numpy.ndarray
        Output samples, (n,).
    percentiles : sequence of float
        Percentiles [%].
    resamples : int
        Bootstrap resamples.
    rng : numpy.random.Generator

    Returns
    -------
    estimate, standard_error : numpy.ndarray
        (n_percentiles,) each, in the unit of ``values``.
    """
    v = np.asarray(values, float)
    q = np.asarray(percentiles, float)
    boot = rng.choice(v, size=(resamples, v.size), replace=True)
    return np.percentile(v, q), np.percentile(boot, q, axis=1).std(axis=1, ddof=1)
