"""Figures of the tooth surfaces and the unloaded TCA: flank grids, contact pattern, unloaded TE.

Each function draws one figure and saves PNG, PDF and the plotted data as CSV.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..gears.flank_grid import FlankGrid
from ..gears.tca import TcaResult
from .style import figure, save


def flank_grids(grids: dict[str, FlankGrid], path: str) -> None:
    """3-D wireframes of flank grids (e.g. pinion and gear) in the fixed frame at rest [mm]."""
    fig, _ = figure(width=5.5, height=4.5)
    fig.clf()
    ax = fig.add_subplot(projection="3d")
    rows = []
    for i, (name, g) in enumerate(grids.items()):
        p = 1e3 * g.points
        ax.plot_wireframe(p[..., 0], p[..., 1], p[..., 2], color=f"C{i}", lw=0.6, label=name)
        rows.append(pd.DataFrame({"flank": name, "x_mm": p[..., 0].ravel(),
                                  "y_mm": p[..., 1].ravel(), "z_mm": p[..., 2].ravel()}))
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.legend()
    save(fig, path, pd.concat(rows))


def contact_pattern(result: TcaResult, path: str, title: str = "") -> None:
    """Bearing pattern, contact path and instantaneous ellipses on the pinion flank."""
    fig, axes = figure(width=6.0, height=3.2)
    ax = axes[0, 0]
    g = result.pinion
    cd, h = 1e3 * g.cone_distance, 1e3 * g.height
    ax.plot(np.r_[cd[:, 0], cd[::-1, -1], cd[0, 0]], np.r_[h[:, 0], h[::-1, -1], h[0, 0]], "k-",
            lw=0.8)
    ax.plot(cd[result.pattern], h[result.pattern], "s", color="0.75", ms=3, label="pattern")
    path_mm = 1e3 * result.contact_blank
    for j, k in enumerate(np.unique(result.pair)):
        on = result.pair == k
        ax.plot(path_mm[on, 0], path_mm[on, 1], "o-", color="C3", ms=3,
                label="contact path" if j == 0 else None)
    t = np.linspace(0, 2 * np.pi, 60)
    for (c_l, c_h), (a, b), ang in zip(path_mm, 1e3 * result.ellipse_axes, result.ellipse_angle):
        x, y = a * np.cos(t), b * np.sin(t)
        ax.plot(c_l + x * np.cos(ang) - y * np.sin(ang), c_h + x * np.sin(ang) + y * np.cos(ang),
                color="C0", lw=0.5)
    ax.set_xlabel("cone distance L [mm]")
    ax.set_ylabel("height h [mm]")
    ax.set_title(title or "Unloaded contact on the pinion flank")
    ax.legend(loc="upper right")
    data = pd.DataFrame({"roll_angle": result.roll_angle, "L_mm": path_mm[:, 0],
                         "h_mm": path_mm[:, 1], "ellipse_major_mm": 1e3 * result.ellipse_axes[:, 0],
                         "ellipse_minor_mm": 1e3 * result.ellipse_axes[:, 1],
                         "ellipse_angle_rad": result.ellipse_angle})
    save(fig, path, data)


def unloaded_te(results: dict[str, TcaResult], pinion_teeth: int, path: str,
                cycles: int = 2) -> None:
    """Angular unloaded TE (eq 2.5) over ``cycles`` mesh cycles [urad], one curve per case.

    The roll angles of each result must span one mesh cycle (endpoint excluded): the curve is
    repeated with the mesh period 2 pi / N1.
    """
    fig, axes = figure(width=6.0, height=3.0)
    ax = axes[0, 0]
    period = 2 * np.pi / pinion_teeth
    rows = []
    for i, (name, r) in enumerate(results.items()):
        phi = np.concatenate([r.roll_angle + k * period for k in range(cycles)])
        te = np.tile(r.transmission_error, cycles)
        ax.plot(np.degrees(phi), 1e6 * te, ".-", color=f"C{i}", label=name)
        rows.append(pd.DataFrame({"case": name, "roll_angle": phi, "te_rad": te}))
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_ylabel("unloaded TE [urad]")
    ax.legend()
    save(fig, path, pd.concat(rows))


def loaded_pattern(cone_distance: np.ndarray, height: np.ndarray, pressure: np.ndarray,
                   torque: float, path: str) -> None:
    """Loaded contact pattern on the pinion flank: the largest contact pressure of each cell
    over the mesh cycle, in blank coordinates (cone distance, height) [m, Pa]."""
    peak = _peak_pressure(cone_distance, height, pressure)
    fig, axes = figure(width=6.0, height=3.2)
    ax = axes[0, 0]
    sc = ax.scatter(1e3 * peak.cone_distance_m, 1e3 * peak.height_m, c=peak.max_pressure_Pa / 1e6,
                    s=6, cmap="viridis", vmin=0.0)
    fig.colorbar(sc, ax=ax, label="largest contact pressure [MPa]")
    ax.set_xlabel("cone distance [mm]")
    ax.set_ylabel("height above the pitch cone [mm]")
    ax.set_title(f"loaded pattern at {torque:g} N m", fontsize=9)
    save(fig, path, peak)


def _peak_pressure(cone_distance, height, pressure) -> pd.DataFrame:
    """Largest pressure of each cell (blank coordinates to 1 nm) over the mesh cycle."""
    data = pd.DataFrame({"cone_distance_m": cone_distance, "height_m": height,
                         "pressure_Pa": pressure})
    key = [np.round(data.cone_distance_m, 9), np.round(data.height_m, 9)]
    peak = data.groupby(key).pressure_Pa.max().reset_index()
    peak.columns = ["cone_distance_m", "height_m", "max_pressure_Pa"]
    return peak.sort_values("max_pressure_Pa")


def sweep_patterns(cone_distance: np.ndarray, height: np.ndarray,
                   pressures: dict[float, np.ndarray], path: str) -> None:
    """Loaded patterns of a torque sweep, one panel per torque on a shared pressure scale.

    Parameters
    ----------
    cone_distance, height : numpy.ndarray
        (N,) blank coordinates of the contact cells of every roll angle [m] (the same cells at
        every torque).
    pressures : dict of float to numpy.ndarray
        Pinion torque [N m] -> (N,) cell pressures [Pa].
    path : str
        PNG path (PDF and CSV beside it).
    """
    peaks = {t: _peak_pressure(cone_distance, height, p) for t, p in pressures.items()}
    top = max(float(p.max_pressure_Pa.max()) for p in peaks.values()) / 1e6
    ncols = min(5, len(peaks))
    nrows = -(-len(peaks) // ncols)
    fig, axes = figure(nrows, ncols, width=2.0 * ncols + 0.8, height=1.7 * nrows + 0.4,
                       sharex=True, sharey=True)
    for ax in axes.flat[len(peaks):]:
        ax.set_visible(False)
    for ax, (torque, peak) in zip(axes.flat, peaks.items()):
        sc = ax.scatter(1e3 * peak.cone_distance_m, 1e3 * peak.height_m,
                        c=peak.max_pressure_Pa / 1e6, s=2, cmap="viridis", vmin=0.0, vmax=top)
        ax.set_title(f"{torque:g} N m", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("cone distance [mm]")
    for ax in axes[:, 0]:
        ax.set_ylabel("height [mm]")
    fig.colorbar(sc, ax=axes, label="largest contact pressure [MPa]")
    data = pd.concat([p.assign(torque_N_m=t) for t, p in peaks.items()], ignore_index=True)
    save(fig, path, data)
