"""Figures of the nonlinear time-domain response: dynamic bearing forces (history, spectrum)."""

from __future__ import annotations

import pandas as pd

from .style import figure, save

DIRECTIONS = ("horizontal", "axial", "vertical")


def nonlinear_bearing_forces(histories: dict[str, dict], spectra: dict[str, pd.DataFrame],
                             path: str, window: float = 8e-3, harmonics: int = 8) -> None:
    """Dynamic force at bearings 1-4: the last ``window`` of its history (mean removed, top)
    and its amplitude spectrum with the mesh harmonics marked (bottom), first case of the study
    in full, the others' spectra dashed; the spectra as far as their files go
    (``dynamics.spectrum_max_hz``).

    Parameters
    ----------
    histories : dict of str to dict
        Case -> NPZ of the nonlinear bearing forces (``time``, ``bearing_forces``,
        ``mesh_frequency_hz``).
    spectra : dict of str to DataFrame
        Case -> spectrum CSV (frequency_hz, bearing<k>_<direction>_N).
    path : str
        PNG path.
    window : float
        History shown [s].
    harmonics : int
        Mesh harmonics marked.
    """
    fig, axes = figure(2, 4, width=7.5, height=4.4, sharey="row")
    first = next(iter(histories))
    h = histories[first]
    last = h["time"] >= h["time"][-1] - window
    t = (h["time"][last] - h["time"][last][0]) * 1e3
    f_mesh = float(h["mesh_frequency_hz"])
    f_top = float(spectra[first]["frequency_hz"].max())
    rows = []
    for k in range(4):
        ax = axes[0, k]
        for j, name in enumerate(DIRECTIONS):
            f = h["bearing_forces"][last, k, j]
            ax.plot(t, f - f.mean(), lw=0.9, label=name)
            rows.append(pd.DataFrame({"case": first, "quantity": "history", "bearing": k + 1,
                                      "direction": name, "x": t * 1e-3, "value_N": f - f.mean()}))
        ax.set_title(f"bearing {k + 1}", fontsize=8)
        ax.set_xlabel("time [ms]")
        ax = axes[1, k]
        for n in range(1, harmonics + 1):
            if n * f_mesh <= f_top:
                ax.axvline(n * f_mesh, color="0.8", lw=0.6, zorder=0)
        for i, (case, s) in enumerate(spectra.items()):
            for j, name in enumerate(DIRECTIONS):
                col = f"bearing{k + 1}_{name}_N"
                ax.semilogy(s["frequency_hz"], s[col], color=f"C{j}", lw=0.9,
                            ls="-" if i == 0 else "--", label=name if i == 0 else None)
                rows.append(pd.DataFrame({"case": case, "quantity": "spectrum", "bearing": k + 1,
                                          "direction": name, "x": s["frequency_hz"],
                                          "value_N": s[col]}))
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylim(bottom=1e-2)
    axes[0, 0].set_ylabel("dynamic force [N]")
    axes[1, 0].set_ylabel("amplitude [N]")
    axes[0, 0].legend(fontsize=6)
    fig.suptitle(f"Nonlinear dynamic bearing forces, {first} (mesh frequency {f_mesh:.0f} Hz, "
                 "harmonics in grey)", fontsize=9)
    save(fig, path, pd.concat(rows))
