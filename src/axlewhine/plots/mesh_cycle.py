"""Transmission error and mesh stiffness over one mesh cycle, the cases of a study side by side."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..gears.mesh_table import MeshTable
from .style import figure, save


def mesh_cycle(tables: dict[str, MeshTable], pinion_teeth: int, path: str) -> None:
    """Loaded TE e_L and unloaded TE eps0 (top) and mesh stiffness k_m (bottom) of the
    single-point mesh over one mesh cycle, one line per case.

    Parameters
    ----------
    tables : dict of str to MeshTable
        Mesh table per case.
    pinion_teeth : int
        N_p: one mesh cycle is 2 pi / N_p of pinion roll [-].
    path : str
        PNG path (PDF and CSV beside it).
    """
    fig, axes = figure(2, 1, width=6.5, height=4.8, sharex=True)
    rows = []
    for i, (case, table) in enumerate(tables.items()):
        t = table.rows()
        cycle = (t.roll_angle - t.roll_angle[0]) * pinion_teeth / (2 * np.pi)
        style = {"color": f"C{i}", "linestyle": ("-", "--", ":", "-.")[i % 4]}
        axes[0, 0].plot(cycle, 1e6 * t.e_L, label=f"{case}: loaded", **style)
        axes[0, 0].plot(cycle, 1e6 * t.eps0, alpha=0.5, label=f"{case}: unloaded", **style)
        axes[1, 0].plot(cycle, 1e-6 * t.k_m, label=case, **style)
        rows.append(pd.DataFrame({"case": case, "mesh_cycle": cycle, "roll_angle_rad": t.roll_angle,
                                  "loaded_te_m": t.e_L, "unloaded_te_m": t.eps0,
                                  "mesh_stiffness_N_per_m": t.k_m}))
    axes[0, 0].set_ylabel("TE along the line of action [um]")
    axes[1, 0].set_ylabel("mesh stiffness [N/um]")
    axes[1, 0].set_xlabel("mesh cycle [-]")
    for ax in axes[:, 0]:
        ax.legend(fontsize=7)
    save(fig, path, pd.concat(rows, ignore_index=True))
