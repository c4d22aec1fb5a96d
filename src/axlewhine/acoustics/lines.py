"""Spectral lines of a case's sound-power spectrum: which TE order at which mesh frequency.

The LTI stage gives, for each TE harmonic order n, the response to that harmonic at the physical
frequency n f_m over a grid of mesh frequencies f_m. A sound-power spectrum picks lines from it:

- a *sweep* (``at_operating_speed: false``): for each order n, the physical frequencies of
  the band grid ``band_hz[0]:step_hz:band_hz[1]`` whose mesh frequency f/n is a point of the LTI
  grid (a run-up, as the DTE/DMF spectra are plotted);
- the *operating point* (``at_operating_speed: true``): the harmonics n f_m of the operating
  mesh frequency that fall in the band (one speed, as the ch3 analysis at 3000 rpm);
- an *order map* (``speeds_rpm`` given): for each order n, n f_m at the mesh frequency f_m of
  every speed of the map (order x speed lines, the band and its step are not used).

The housing response and the BEM stage both read the lines from here, so their frequency lists
agree by construction.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

#: Largest distance of a requested mesh frequency from an LTI grid point, relative to the grid step.
GRID_TOLERANCE = 1e-6


@dataclass(frozen=True)
class SpectrumLines:
    """Lines of a sound-power spectrum.

    Attributes
    ----------
    orders : numpy.ndarray
        TE harmonic order of each line, shape (n_lines,).
    mesh_index : numpy.ndarray
        Index of the line's mesh frequency in the LTI grid, shape (n_lines,).
    mesh_frequency_hz : numpy.ndarray
        Mesh frequency of each line [Hz], shape (n_lines,).
    frequency_hz : numpy.ndarray
        Physical frequency n f_m of each line [Hz], shape (n_lines,).
    """

    orders: np.ndarray
    mesh_index: np.ndarray
    mesh_frequency_hz: np.ndarray
    frequency_hz: np.ndarray


def spectrum_lines(
    grid_hz: np.ndarray,
    operating_mesh_hz: float,
    *,
    orders: Sequence[int],
    band_hz: Sequence[float],
    step_hz: float,
    at_operating_speed: bool,
    map_mesh_hz: Sequence[float] = (),
) -> SpectrumLines:
    """Lines of a sound-power spectrum (the ``acoustics.spectrum`` settings).

    Parameters
    ----------
    grid_hz : numpy.ndarray
        LTI mesh-frequency grid [Hz], uniform, shape (n,).
    operating_mesh_hz : float
        Mesh frequency at the operating speed [Hz].
    orders : sequence of int
        TE harmonic orders [-].
    band_hz : sequence of 2 float
        Band [low, high] [Hz].
    step_hz : float
        Step of the band grid [Hz] (sweep only).
    at_operating_speed : bool
        The operating point's harmonics (True) or a sweep over the band grid (False).
    map_mesh_hz : sequence of float
        Mesh frequencies of an order map's speeds [Hz]; if given, every order at each of them
        (order x speed lines) and the band settings are not used.

    Returns
    -------
    SpectrumLines
        Sorted by physical frequency, then order.

    Raises
    ------
    ValueError
        If a line's mesh frequency is not on the LTI grid, the band is empty or reversed.
    """
    low, high = (float(v) for v in band_hz)
    if not 0.0 <= low < high:
        raise ValueError(f"acoustics.spectrum.band_hz: expected 0 <= low < high, got {band_hz}")
    step = float(grid_hz[1] - grid_hz[0]) if grid_hz.size > 1 else float(grid_hz[0])
    rows = []
    for order in orders:
        if len(map_mesh_hz):
            freqs = order * np.asarray(map_mesh_hz, dtype=float)
        elif at_operating_speed:
            freqs = np.array([order * operating_mesh_hz])
            freqs = freqs[(freqs >= low) & (freqs <= high)]
        else:
            n = int(np.floor((high - low) / step_hz + 1e-9)) + 1
            freqs = low + step_hz * np.arange(n)
            freqs = freqs[freqs > 0.0]
        for f in freqs:
            f_mesh = f / order
            k = int(np.rint(f_mesh / step)) - 1
            if k < 0 or k >= grid_hz.size or abs(grid_hz[k] - f_mesh) > GRID_TOLERANCE * step:
                raise ValueError(
                    f"acoustics.spectrum: order {order} at {f:g} Hz needs mesh frequency {f_mesh:g} Hz, "
                    f"which is not on the LTI grid (step {step:g} Hz up to {grid_hz[-1]:g} Hz; "
                    "see dynamics.frequency_max_hz and dynamics.n_frequencies)"
                )
            rows.append((f, order, k))
    if not rows:
        raise ValueError(f"acoustics.spectrum: no line of orders {orders} falls in band {band_hz} Hz")
    rows.sort()
    freqs, orders, index = (np.array(col) for col in zip(*rows))
    return SpectrumLines(
        orders=orders.astype(int),
        mesh_index=index.astype(int),
        mesh_frequency_hz=grid_hz[index],
        frequency_hz=freqs.astype(float),
    )
