"""Figures of the geared-rotor dynamics: modes, strain energy, DTE/DMF and support-force spectra.

Each function draws one figure for a study, the cases side by side, and saves PNG, PDF and CSV.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..dynamics.lumped import LABELS, SUPPORT_COMPONENTS
from ..dynamics.modal import ENERGY_GROUPS
from .style import figure, save

FORCE_NAMES = {"Fx": "horizontal", "Fy": "axial", "Fz": "vertical"}


def modal_frequencies(modes: dict[str, pd.DataFrame], path: str) -> None:
    """Natural frequencies of every case (undamped, and gyroscopic at the operating speed)."""
    fig, axes = figure(width=6.5, height=3.2)
    ax = axes[0, 0]
    rows = []
    for i, (case, m) in enumerate(modes.items()):
        f = m["frequency_hz"].to_numpy()
        ax.plot(m["mode"], f, "o", ms=4, label=f"{case}", color=f"C{i}")
        ax.plot(m["mode"], m["gyroscopic_frequency_hz"], "x", ms=4, color=f"C{i}")
        rows.append(pd.DataFrame({"case": case, "mode": m["mode"], "frequency_hz": f,
                                  "gyroscopic_frequency_hz": m["gyroscopic_frequency_hz"]}))
    ax.set_xlabel("mode number")
    ax.set_ylabel("natural frequency [Hz]")
    ax.set_title("Natural frequencies (o undamped, x gyroscopic at operating speed)")
    ax.legend(ncol=2)
    save(fig, path, pd.concat(rows))


def mode_shapes(modes: pd.DataFrame, case: str, path: str, n_modes: int = 12) -> None:
    """Mode-shape bars over the 14 DOFs for the first flexible modes of one case."""
    flexible = modes[modes["frequency_hz"] > 1e-3].head(n_modes)
    ncols = 4
    nrows = int(np.ceil(len(flexible) / ncols))
    fig, axes = figure(nrows, ncols, width=7.0, height=1.6 * nrows + 0.4, sharey=True)
    cols = [f"shape_{label}" for label in LABELS]
    for ax, (_, row) in zip(axes.flat, flexible.iterrows()):
        ax.bar(np.arange(len(LABELS)), row[cols].to_numpy(float), color="C0")
        ax.set_title(f"mode {int(row['mode'])}: {row['frequency_hz']:.0f} Hz", fontsize=8)
        ax.set_xticks(np.arange(len(LABELS)), LABELS, rotation=90, fontsize=6)
        ax.set_ylim(-1.05, 1.05)
    for ax in axes.flat[len(flexible):]:
        ax.set_visible(False)
    fig.suptitle(f"Mode shapes (max |component| = 1), case {case}", fontsize=9)
    save(fig, path, flexible[["mode", "frequency_hz", *cols]])


def strain_energy(modes: dict[str, pd.DataFrame], path: str, n_modes: int = 13) -> None:
    """Modal strain energy distribution in the seven groups, stacked bars per mode and case."""
    cases = list(modes)
    fig, axes = figure(len(cases), 1, width=6.5, height=1.9 * len(cases) + 0.6)
    rows = []
    for ax, case in zip(axes[:, 0], cases):
        m = modes[case][modes[case]["frequency_hz"] > 1e-3].head(n_modes)
        bottom = np.zeros(len(m))
        x = np.arange(len(m))
        for j, group in enumerate(ENERGY_GROUPS):
            share = m[f"energy_{group}"].to_numpy(float)
            ax.bar(x, share, bottom=bottom, color=f"C{j}", label=group.replace("_", " "))
            bottom += share
        ax.set_xticks(x, [f"{f:.0f}" for f in m["frequency_hz"]], fontsize=7)
        ax.set_ylabel("energy share")
        ax.set_title(case, fontsize=8)
        rows.append(m.assign(case=case)[["case", "mode", "frequency_hz",
                                         *[f"energy_{g}" for g in ENERGY_GROUPS]]])
    axes[-1, 0].set_xlabel("natural frequency [Hz]")
    axes[0, 0].legend(ncol=4, fontsize=6, loc="lower left", bbox_to_anchor=(0, 1.15))
    save(fig, path, pd.concat(rows))


def dte_dmf(lti: dict[str, pd.DataFrame], path: str) -> None:
    """DTE and DMF amplitude spectra (first TE harmonic) for every case."""
    fig, axes = figure(2, 1, width=6.5, height=4.5, sharex=True)
    rows = {}
    for case, d in lti.items():
        f = d["mesh_frequency_hz"]
        axes[0, 0].semilogy(f, d["dte_order1_m"] * 1e6, label=case)
        axes[1, 0].semilogy(f, d["dmf_order1_N"], label=case)
        rows[f"{case}_dte_m"] = d["dte_order1_m"]
        rows[f"{case}_dmf_N"] = d["dmf_order1_N"]
    axes[0, 0].set_ylabel("DTE [µm]")
    axes[1, 0].set_ylabel("DMF [N]")
    axes[1, 0].set_xlabel("mesh frequency [Hz]")
    axes[0, 0].legend(ncol=3)
    axes[0, 0].set_title("Dynamic transmission error and mesh force, first TE harmonic")
    save(fig, path, pd.DataFrame({"mesh_frequency_hz": f, **rows}))


def support_forces(lti: dict[str, pd.DataFrame], path: str) -> None:
    """Lumped support force spectra of pinion and gear (horizontal, axial, vertical)."""
    fig, axes = figure(2, 3, width=7.0, height=4.2, sharex=True)
    rows = {}
    for case, d in lti.items():
        f = d["mesh_frequency_hz"]
        for i, body in enumerate(("pinion", "gear")):
            for j, comp in enumerate(SUPPORT_COMPONENTS[:3]):
                col = f"{body}_{comp}_order1"
                axes[i, j].semilogy(f, d[col], label=case)
                axes[i, j].set_title(f"{body} {FORCE_NAMES[comp]}", fontsize=8)
                rows[f"{case}_{col}_N"] = d[col]
    for ax in axes[:, 0]:
        ax.set_ylabel("support force [N]")
    for ax in axes[1]:
        ax.set_xlabel("mesh frequency [Hz]")
    axes[0, 0].legend(fontsize=6)
    save(fig, path, pd.DataFrame({"mesh_frequency_hz": f, **rows}))


def nonlinear_response(histories: dict[str, dict], spectra: dict[str, pd.DataFrame],
                       path: str, window: float = 8e-3) -> None:
    """Nonlinear DMF: the last ``window`` seconds [s] of its history and its spectrum (as far as
    the spectrum file goes, ``dynamics.spectrum_max_hz``), every case."""
    fig, axes = figure(2, 1, width=6.5, height=4.5)
    rows = []
    for case, h in histories.items():
        last = h["time"] >= h["time"][-1] - window
        t = h["time"][last] - h["time"][last][0]
        axes[0, 0].plot(t * 1e3, h["dmf"][last], label=case)
        s = spectra[case]
        axes[1, 0].semilogy(s["frequency_hz"], s["dmf_N"], label=case)
        rows.append(s.assign(case=case)[["case", "frequency_hz", "dmf_N", "dte_m"]])
    axes[0, 0].set_xlabel("time [ms]")
    axes[0, 0].set_ylabel("mesh force [N]")
    axes[0, 0].set_title("Nonlinear time-varying mesh force (backlash, k_m(t), TE harmonics)")
    axes[1, 0].set_xlabel("frequency [Hz]")
    axes[1, 0].set_ylabel("DMF amplitude [N]")
    axes[1, 0].set_ylim(bottom=1e-2)
    axes[0, 0].legend(ncol=3, fontsize=6)
    save(fig, path, pd.concat(rows))


def bearing_forces(dbf: dict[str, pd.DataFrame], path: str) -> None:
    """Dynamic forces at bearings 1-4 (horizontal, axial, vertical), first TE harmonic, per case."""
    directions = ("horizontal", "axial", "vertical")
    fig, axes = figure(4, 3, width=7.0, height=7.0, sharex=True)
    rows = {}
    for case, d in dbf.items():
        f = d["mesh_frequency_hz"]
        for k in range(4):
            for j, name in enumerate(directions):
                col = f"bearing{k + 1}_{name}_N"
                axes[k, j].semilogy(f, d[col], label=case)
                axes[k, j].set_title(f"bearing {k + 1} ({'pinion' if k < 2 else 'gear'}) {name}",
                                     fontsize=7)
                rows[f"{case}_{col}"] = d[col]
    for ax in axes[:, 0]:
        ax.set_ylabel("DBF [N]")
    for ax in axes[-1]:
        ax.set_xlabel("mesh frequency [Hz]")
    axes[0, 0].legend(fontsize=5)
    save(fig, path, pd.DataFrame({"mesh_frequency_hz": f, **rows}))


def campbell(tables: dict[str, pd.DataFrame], path: str) -> None:
    """Campbell diagram of the propeller shaft on its joints: whirl frequencies vs spin speed."""
    fig, axes = figure(width=6.5, height=3.6)
    ax = axes[0, 0]
    rows = []
    for i, (case, t) in enumerate(tables.items()):
        for mode, g in t.groupby("mode"):
            ax.plot(g["speed_rpm"], g["frequency_hz"], "-", color=f"C{i}", lw=0.8,
                    label=case if mode == 1 else None)
            fwd = g[g["whirl"] == "forward"]
            ax.plot(fwd["speed_rpm"], fwd["frequency_hz"], "^", color=f"C{i}", ms=3)
            bwd = g[g["whirl"] == "backward"]
            ax.plot(bwd["speed_rpm"], bwd["frequency_hz"], "v", color=f"C{i}", ms=3)
        rows.append(t.assign(case=case))
    speeds = pd.concat(rows)["speed_rpm"]
    ax.plot(speeds, speeds / 60.0, "k--", lw=0.8, label="1x spin")
    ax.set_xlabel("pinion (shaft) speed [rpm]")
    ax.set_ylabel("whirl frequency [Hz]")
    ax.set_title("Propeller shaft Campbell diagram (^ forward, v backward whirl)")
    ax.legend(fontsize=6)
    save(fig, path, pd.concat(rows))


def housing_modes(modes: pd.DataFrame, summary: dict, path: str) -> None:
    """Natural frequencies of the housing FE model below its cut-off."""
    fig, axes = figure(width=6.5, height=3.0)
    ax = axes[0, 0]
    ax.stem(modes["mode"], modes["frequency_hz"], basefmt=" ")
    ax.set_xlabel("housing mode")
    ax.set_ylabel("natural frequency [Hz]")
    dof = summary["n_dofs"]
    ax.set_title(f"Housing modes (quadratic tets, {dof} DOF; fixed interface fixed)")
    save(fig, path, modes)
