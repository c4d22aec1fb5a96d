"""Fixed-frame loads at the housing's 24 sleeve DOFs at each spectrum line of a case, from its
dynamic bearing forces (linear per TE harmonic, or the nonlinear histories' mesh harmonics)."""

from __future__ import annotations

import numpy as np

from axlewhine.acoustics.lines import SpectrumLines
from axlewhine.housing.forced_response import harmonic_phasors, housing_loads


def line_loads(forces: dict[str, np.ndarray], lines: SpectrumLines, source: str = "bearing forces"
               ) -> np.ndarray:
    """Fixed-frame loads at the 24 sleeve DOFs for each spectrum line, (n_l, 24) [N, N m].

    Parameters
    ----------
    forces : dict
        The bearing forces NPZ arrays (``orders``, ``mesh_frequency_hz``, ``bearing_forces``).
    lines : SpectrumLines
        The case's lines (TE order, index on the LTI mesh-frequency grid).
    source : str
        Name of the forces file, for messages.
    """
    if "time" in forces:
        return housing_loads(nonlinear_line_forces(forces, lines, source))
    orders = [int(n) for n in np.asarray(forces["orders"])]
    missing = sorted(set(lines.orders.tolist()) - set(orders))
    if missing:
        raise ValueError(f"acoustics.spectrum.orders: orders {missing} are not in the LTI "
                         f"response ({source} has orders {orders}); the mesh model's TE "
                         "harmonics set the orders available")
    grid = np.asarray(forces["mesh_frequency_hz"], dtype=float)
    if grid.size <= lines.mesh_index.max() or not np.allclose(
            grid[lines.mesh_index], lines.mesh_frequency_hz, rtol=1e-9):
        raise ValueError(f"dynamics: the mesh-frequency grid of {source} ({grid.size} points to "
                         f"{grid[-1]:g} Hz) does not hold the lines' mesh frequencies; rerun the "
                         "dynamics with the current dynamics.frequency_max_hz, n_frequencies")
    row = np.array([orders.index(n) for n in lines.orders])
    return housing_loads(np.asarray(forces["bearing_forces"])[row, lines.mesh_index])


def nonlinear_line_forces(forces: dict[str, np.ndarray], lines: SpectrumLines, source: str) -> np.ndarray:
    """Bearing forces at each line from the nonlinear histories: the phasor of the line's mesh
    harmonic, (n_l, 4, 6) complex [N, N m] body axes; the lines must be at the run's mesh frequency."""
    f_mesh = float(forces["mesh_frequency_hz"])
    if not np.allclose(lines.mesh_frequency_hz, f_mesh, rtol=1e-6):
        raise ValueError(f"acoustics.spectrum: the nonlinear bearing forces of {source} are at the mesh "
                         f"frequency {f_mesh:g} Hz, the lines at {np.unique(lines.mesh_frequency_hz)} Hz; "
                         "expected at_operating_speed: true (lines at the operating point)")
    return harmonic_phasors(forces["time"], forces["bearing_forces"], f_mesh, lines.orders)
