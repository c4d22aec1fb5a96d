"""Operating-map figures: Campbell-style order maps, overall level and order cuts over speed,
drive vs coast, and the transfer-path, modal and panel contributions of the map's peaks."""

from __future__ import annotations

import numpy as np
import pandas as pd

from axlewhine.acoustics.sound_power import total_level_db

from .style import figure, save


def _label(m: dict, c: int) -> str:
    return f"{m['directions'][c]} {m['torques_nm'][c]:g} N m"


def _grid(n: int):
    cols = min(n, 3)
    rows = -(-n // cols)
    fig, axes = figure(rows, cols, width=2.4 * cols + 0.8, height=2.2 * rows + 0.4, sharex=True, sharey=True)
    axes = list(axes.flat)
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes[:n]


def campbell_maps(m: dict, values: np.ndarray, label: str, titles: list[str], natural: list[np.ndarray],
                  path: str, log_scale: bool = False) -> None:
    """Order-vs-speed colour maps, one panel per map (case or bearing): each line's value on its
    order ray f = n N_p rpm / 60, natural frequencies as horizontal lines (their crossings with the
    rays are the resonant speeds of each order).

    Parameters
    ----------
    m : dict
        map.npz contents (``orders``, ``speeds_rpm``, ``pinion_teeth``).
    values : numpy.ndarray
        (n_panels, n_orders, n_speeds) values to colour.
    label : str
        Colour-bar label (with unit).
    titles : list of str
        Panel titles.
    natural : list of numpy.ndarray
        Natural frequencies [Hz] drawn in each panel.
    path : str
        PNG path.
    log_scale : bool
        Colour by log10 of the value.
    """
    from matplotlib.colors import LogNorm

    speeds, orders, teeth = m["speeds_rpm"], m["orders"], float(m["pinion_teeth"])
    fig, axes = _grid(len(titles))
    finite = values[np.isfinite(values)]
    norm = LogNorm(max(finite.min(), finite.max() * 1e-6), finite.max()) if log_scale else None
    kw = {"norm": norm} if log_scale else {"vmin": finite.min(), "vmax": finite.max()}
    top = orders.max() * teeth * speeds.max() / 60.0 * 1.05
    rows = []
    for ax, title, v, nat in zip(axes, titles, values, natural):
        for i, n in enumerate(orders):
            f = n * teeth * speeds / 60.0
            ax.plot(speeds, f, color="0.7", lw=0.6, zorder=1)
            sc = ax.scatter(speeds, f, c=v[i], s=14, cmap="viridis", zorder=2, **kw)
            rows.append(pd.DataFrame({"panel": title, "order": n, "speed_rpm": speeds, "frequency_hz": f,
                                      "value": v[i]}))
        for fn in nat[np.isfinite(nat) & (nat <= top)]:
            ax.axhline(fn, color="C3", lw=0.5, ls="--", zorder=0)
        ax.set_title(title, fontsize=8)
        ax.set_ylim(0.0, top)
    for ax in axes:
        ax.set_xlabel("pinion speed (rpm)")
        ax.set_ylabel("frequency (Hz)")
    fig.colorbar(sc, ax=axes, label=label, shrink=0.8)
    save(fig, path, pd.concat(rows, ignore_index=True))


def overall_level(m: dict, path: str) -> None:
    """Overall L_WA (energy sum of the orders) against pinion speed, one curve per case."""
    fig, axes = figure(1, 1, width=6.5, height=3.5)
    ax = axes[0, 0]
    rows = []
    for c in range(len(m["cases"])):
        total = total_level_db(m["lwa_dba"][c], axis=0)
        ls = "--" if m["directions"][c] == "coast" else "-"
        ax.plot(m["speeds_rpm"], total, ls, marker="o", ms=3, label=_label(m, c))
        rows.append(pd.DataFrame({"case": m["cases"][c], "speed_rpm": m["speeds_rpm"], "overall_lwa_dba": total}))
    ax.set_xlabel("pinion speed (rpm)")
    ax.set_ylabel("overall $L_{WA}$ of the orders (dB(A))")
    ax.legend(fontsize=7)
    save(fig, path, pd.concat(rows, ignore_index=True))


def order_cuts(m: dict, path: str, cases: list[int] | None = None) -> None:
    """L_WA of each order against speed, one panel per order, one curve per case (or the given
    cases: drive vs coast)."""
    orders = m["orders"]
    fig, axes = figure(1, len(orders), width=2.4 * len(orders) + 0.6, height=2.8, sharey=True)
    rows = []
    for i, n in enumerate(orders):
        ax = axes[0, i]
        for c in cases if cases is not None else range(len(m["cases"])):
            ls = "--" if m["directions"][c] == "coast" else "-"
            ax.plot(m["speeds_rpm"], m["lwa_dba"][c, i], ls, marker="o", ms=2, label=_label(m, c))
            rows.append(pd.DataFrame({"case": m["cases"][c], "order": n, "speed_rpm": m["speeds_rpm"],
                                      "lwa_dba": m["lwa_dba"][c, i]}))
        ax.set_title(f"order {n}", fontsize=8)
        ax.set_xlabel("pinion speed (rpm)")
    axes[0, 0].set_ylabel("$L_{WA}$ (dB(A))")
    axes[0, -1].legend(fontsize=6)
    save(fig, path, pd.concat(rows, ignore_index=True))


def peak_contributions(peaks: pd.DataFrame, kind: str, path: str) -> None:
    """Ranked shares of the map's highest lines in their sound power (``kind``: path, mode or
    panel), one panel per peak; path shares also in the pinion-nose acceleration."""
    chosen = peaks[(peaks["kind"] == kind) & (peaks["peak"] <= 3)]
    ids = sorted(chosen["peak"].unique())
    fig, axes = figure(1, len(ids), width=2.6 * len(ids) + 0.6, height=3.0)
    for ax, k in zip(axes[0], ids):
        t = chosen[chosen["peak"] == k]
        y = np.arange(len(t))
        ax.barh(y + (0.2 if kind == "path" else 0.0), t["power_share"], height=0.4 if kind == "path" else 0.7,
                label="sound power")
        if kind == "path":
            ax.barh(y - 0.2, t["nose_share"], height=0.4, label="nose acceleration")
        ax.set_yticks(y, t["name"], fontsize=6)
        ax.invert_yaxis()
        h = t.iloc[0]
        ax.set_title(f"peak {k}: {h['case']}, order {h['order']}, {h['speed_rpm']:.0f} rpm\n"
                     f"{h['frequency_hz']:.0f} Hz, {h['lwa_dba']:.1f} dB(A)", fontsize=7)
        ax.set_xlabel("share of the line's total (-)")
    if kind == "path":
        fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncols=2, fontsize=7)
    save(fig, path, chosen.reset_index(drop=True))
