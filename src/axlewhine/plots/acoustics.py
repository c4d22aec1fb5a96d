"""Figures of the sound radiation stage: sound power spectra of a study's cases, SPL maps.

Each function draws one figure and saves PNG, PDF and CSV (the plotted data).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from axlewhine.acoustics.sound_power import pressure_level_db, total_level_db

from .style import figure, save


def sound_power_spectra(spectra: dict[str, pd.DataFrame], path: str) -> None:
    """A-weighted sound power level per spectrum line, every case of a study on one axes.

    Parameters
    ----------
    spectra : dict of str to pandas.DataFrame
        Case name -> sound_power.csv table (frequency_hz, order, lwa_dba, ...).
    path : str
        PNG path.
    """
    fig, axes = figure(1, 1, width=6.5, height=3.5)
    ax = axes[0, 0]
    rows = []
    for i, (case, table) in enumerate(spectra.items()):
        t = table.sort_values("frequency_hz")
        overall = float(total_level_db(t["lwa_dba"].to_numpy()))
        marker = "o-" if len(t) < 12 else "-"
        ax.plot(
            t["frequency_hz"], t["lwa_dba"], marker, color=f"C{i}", ms=3, label=f"{case} ({overall:.1f} dB(A) overall)"
        )
        rows.append(
            pd.DataFrame(
                {"case": case, "frequency_hz": t["frequency_hz"], "order": t["order"], "lwa_dba": t["lwa_dba"]}
            )
        )
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("sound power level $L_{WA}$ (dB(A) re 1 pW)")
    ax.legend(fontsize=7)
    save(fig, path, pd.concat(rows, ignore_index=True))


def spl_maps(maps: dict[str, dict], path: str) -> None:
    """SPL contour maps on the measurement sphere (polar x azimuth), cases in rows, map frequencies in columns.

    Parameters
    ----------
    maps : dict of str to dict
        Case name -> maps.npz content (frequencies_hz (n_m,), grid_points, grid_shape
        (n_polar, n_azimuth), grid_pressure (n_m, n_g) complex [Pa]).
    path : str
        PNG path.
    """
    cases = list(maps)
    n_m = len(maps[cases[0]]["frequencies_hz"])
    fig, axes = figure(len(cases), n_m, width=3.2 * n_m + 0.8, height=2.4 * len(cases) + 0.4, sharex=True, sharey=True)
    rows = []
    for r, case in enumerate(cases):
        m = maps[case]
        n_polar, n_azimuth = (int(v) for v in m["grid_shape"])
        # the grid of `sphere_grid`: polar index slowest, azimuths 360 j / n_azimuth from +x
        pts = (m["grid_points"] - m["grid_points"].mean(axis=0)).reshape(n_polar, n_azimuth, 3)
        polar_1d = np.degrees(np.arccos(np.clip(pts[:, 0, 2] / np.linalg.norm(pts[:, 0], axis=1), -1, 1)))
        azimuth, polar = np.meshgrid(360.0 * np.arange(n_azimuth) / n_azimuth, polar_1d)
        for c, f in enumerate(m["frequencies_hz"]):
            spl = pressure_level_db(m["grid_pressure"][c]).reshape(n_polar, n_azimuth)
            ax = axes[r, c]
            levels = np.linspace(spl.min(), spl.max() + 1e-9, 17)  # every point inside a level band
            cs = ax.contourf(azimuth, polar, spl, levels=levels, cmap="viridis")
            fig.colorbar(cs, ax=ax, label="SPL (dB)", format="%.0f")
            ax.set_title(f"{case}, {f:.0f} Hz", fontsize=8)
            if r == len(cases) - 1:
                ax.set_xlabel("azimuth (deg)")
            if c == 0:
                ax.set_ylabel("polar angle (deg)")
            rows.append(
                pd.DataFrame(
                    {
                        "case": case,
                        "frequency_hz": f,
                        "polar_deg": polar.ravel(),
                        "azimuth_deg": azimuth.ravel(),
                        "spl_db": spl.ravel(),
                    }
                )
            )
    axes[0, 0].invert_yaxis()
    save(fig, path, pd.concat(rows, ignore_index=True))
