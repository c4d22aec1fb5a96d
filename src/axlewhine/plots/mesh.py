"""Figures of the mesh formulations (ch2): DMF per mesh model, multi-harmonic DMF, k_m vs torque
and where the mesh compliance is stored, multi-point stiffness and per-pair DMF. One function per
figure, PNG + PDF + CSV.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..gears.ltca import SPLIT_SHARES
from ..gears.mesh_table import SINGLE_POINT, MeshTable
from .style import figure, save

#: Rows of the ch2 figures, one per load level.
LOADS = ("light", "heavy")


def dmf_mesh_models(lti: dict[str, pd.DataFrame], cases: dict[str, tuple[str, str]], path: str) -> None:
    """First-harmonic DMF spectra of every mesh model, light load on top, heavy below.

    Parameters
    ----------
    lti : dict of str to DataFrame
        LTI response CSV per case.
    cases : dict of str to (str, str)
        Case -> (mesh model label, load level in :data:`LOADS`).
    path : str
        PNG path.
    """
    fig, axes = figure(2, 1, width=6.5, height=4.8, sharex=True)
    rows = []
    for ax, load in zip(axes[:, 0], LOADS):
        for i, (case, (model, level)) in enumerate(c for c in cases.items() if c[1][1] == load):
            d = lti[case]
            ax.semilogy(d["mesh_frequency_hz"], d["dmf_order1_N"], color=f"C{i}", label=model)
            rows.append(pd.DataFrame({"case": case, "model": model, "load": level,
                                      "mesh_frequency_hz": d["mesh_frequency_hz"],
                                      "dmf_order1_N": d["dmf_order1_N"]}))
        ax.set_ylabel("DMF, 1st TE harmonic [N]")
        ax.set_title(f"{load} load", fontsize=8)
        ax.legend(fontsize=7)
    axes[1, 0].set_xlabel("mesh frequency [Hz]")
    save(fig, path, pd.concat(rows))


def multi_harmonic_dmf(lti: dict[str, pd.DataFrame], cases: dict[str, str], path: str,
                       speed_rpm: tuple[float, float] = (1000.0, 4000.0)) -> None:
    """DMF of TE orders 1-3 and their total vs pinion speed, one panel per case.

    The total is sqrt(sum_n A_n^2) over every order the LTI run holds (1-8 from a mesh table), the
    amplitude of a single harmonic with the same rms.

    Parameters
    ----------
    lti : dict of str to DataFrame
        LTI response CSV per case.
    cases : dict of str to str
        Case -> panel title.
    path : str
        PNG path.
    speed_rpm : tuple of float
        Pinion speed range [rpm].
    """
    fig, axes = figure(1, len(cases), width=6.5, height=3.0, sharey=True)
    rows = []
    for ax, (case, title) in zip(axes[0], cases.items()):
        d = lti[case]
        d = d[(d["pinion_speed_rpm"] >= speed_rpm[0]) & (d["pinion_speed_rpm"] <= speed_rpm[1])]
        for n in (1, 2, 3):
            ax.semilogy(d["pinion_speed_rpm"], d[f"dmf_order{n}_N"], label=f"order {n}")
        # total as a peak-equivalent amplitude sqrt(sum A_n^2) (= sqrt 2 x the rms of the sum)
        total = np.sqrt(2.0) * d["dmf_total_rms_N"]
        ax.semilogy(d["pinion_speed_rpm"], total, "k", lw=1.6, label="total")
        ax.set_xlabel("pinion speed [rpm]")
        ax.set_title(title, fontsize=8)
        rows.append(d[["pinion_speed_rpm", "dmf_order1_N", "dmf_order2_N", "dmf_order3_N"]]
                    .assign(dmf_total_N=total, case=case))
    axes[0, 0].set_ylabel("DMF amplitude [N]")
    axes[0, 0].legend(fontsize=7)
    save(fig, path, pd.concat(rows))


def stiffness_torque(sweep: pd.DataFrame, path: str) -> None:
    """Mean mesh stiffness and tooth pairs in contact vs pinion torque (loaded TCA sweep)."""
    fig, axes = figure(1, 2, width=6.5, height=3.0)
    t = sweep["torque_N_m"]
    axes[0, 0].plot(t, sweep["mean_mesh_stiffness_N_per_m"] / 1e8, "o-")
    axes[0, 0].set_xlabel("pinion torque [N m]")
    axes[0, 0].set_ylabel("mean mesh stiffness [1e8 N/m]")
    axes[0, 0].set_ylim(bottom=0)
    axes[0, 0].set_xlim(left=0)
    ax = axes[0, 1]
    ax.fill_between(t, sweep["pairs_min"], sweep["pairs_max"], alpha=0.25, label="min-max")
    ax.plot(t, sweep["pairs_mean"], "o-", label="mean over the mesh cycle")
    ax.set_xlabel("pinion torque [N m]")
    ax.set_ylabel("tooth pairs in contact")
    ax.set_xlim(left=0)
    ax.legend(fontsize=7)
    save(fig, path, sweep)


def compliance_split(sweep: pd.DataFrame, path: str) -> None:
    """Shares of the mesh compliance (contact, each body's teeth, rim and web/blank; the
    ``split_<share>`` columns of the loaded TCA sweep) vs pinion torque, stacked to 1; a share
    the compliance model does not separate (NaN: a virtual spur tooth's rim) is left out."""
    shares = [s for s in SPLIT_SHARES if sweep[f"split_{s}"].notna().all()]
    fig, axes = figure(1, 1, width=4.5, height=3.2)
    ax = axes[0, 0]
    t = sweep["torque_N_m"].to_numpy()
    bottom = np.zeros(len(t))
    ticks = np.arange(len(t))
    for i, share in enumerate(shares):
        v = sweep[f"split_{share}"].to_numpy()
        ax.bar(ticks, v, bottom=bottom, color=f"C{i}", width=0.8,
               label=share.replace("_", " ").replace("web", "web/blank"))
        bottom += v
    ax.set_xticks(ticks, [f"{x:g}" for x in t], rotation=45)
    ax.set_xlabel("pinion torque [N m]")
    ax.set_ylabel("share of the mesh compliance [-]")
    ax.set_ylim(0.0, 1.0)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    save(fig, path, sweep[["torque_N_m", *(f"split_{s}" for s in shares)]])


def _pair_curves(table: MeshTable, pinion_teeth: int) -> pd.DataFrame:
    """Per-pair k_m over the tooth coordinate psi = phi + 2 pi p / N_p, and the single point."""
    frames = []
    for p in np.unique(table.pair):
        t = table.rows(int(p))
        shift = 0.0 if p == SINGLE_POINT else 2 * np.pi * p / pinion_teeth
        frames.append(pd.DataFrame({"pair": int(p), "roll_angle_rad": t.roll_angle,
                                    "tooth_coordinate_rad": t.roll_angle + shift, "k_m_N_per_m": t.k_m}))
    return pd.concat(frames)


def _tooth_forces(time: np.ndarray, spring_forces: np.ndarray, mesh_hz: float) -> dict[int, np.ndarray]:
    """Spring forces regrouped per tooth: after each mesh cycle spring p + 1 carries the tooth
    spring p carried (:class:`~axlewhine.gears.excitation.MultiPointMesh`), so the tooth
    in spring p during mesh cycle c is p - c. NaN where the tooth is in no spring [N]."""
    cycle = np.floor(np.asarray(time) * mesh_hz + 1e-6).astype(int)
    out = {}
    for p in range(spring_forces.shape[1]):
        for c in np.unique(cycle):
            f = out.setdefault(int(p - c), np.full(len(time), np.nan))
            f[cycle == c] = spring_forces[cycle == c, p]
    return out


def multi_point(tables: dict[str, MeshTable], histories: dict[str, dict], pinion_teeth: int,
                path: str, cycles: int = 3) -> None:
    """Multi-point mesh: per-pair stiffness over the roll angle (top) and per-pair DMF (bottom).

    Parameters
    ----------
    tables : dict of str to MeshTable
        Load level -> loaded-TCA mesh table (single- and multi-point rows).
    histories : dict of str to dict
        Load level -> nonlinear multi-point response NPZ (``time``, ``pair_dmf``, ``dmf``,
        ``mesh_frequency_hz``).
    pinion_teeth : int
        N_p.
    path : str
        PNG path.
    cycles : int
        Mesh cycles of the force history shown.
    """
    fig, axes = figure(2, len(tables), width=6.5, height=5.0, sharey="row")
    rows = []
    for j, (load, table) in enumerate(tables.items()):
        curves = _pair_curves(table, pinion_teeth)
        ax = axes[0, j]
        for p, c in curves.groupby("pair"):
            if p == SINGLE_POINT:
                ax.plot(np.degrees(c["roll_angle_rad"]), c["k_m_N_per_m"] / 1e8, "k--", label="single point")
            elif (c["k_m_N_per_m"] > 0).any():
                ax.plot(np.degrees(c["roll_angle_rad"]), c["k_m_N_per_m"] / 1e8, "o-", ms=2.5,
                        label=f"pair {p}")
        ax.set_xlabel("pinion roll angle [deg]")
        ax.set_title(f"{load} load: mesh stiffness per tooth pair", fontsize=8)
        ax.legend(fontsize=6)
        rows.append(curves.assign(load=load, quantity="k_m"))
        h = histories[load]
        teeth = _tooth_forces(h["time"], h["pair_dmf"], float(h["mesh_frequency_hz"]))
        t = h["time"] - h["time"][0]
        keep = t <= cycles / float(h["mesh_frequency_hz"])
        ax = axes[1, j]
        loaded = sorted((k for k, f in teeth.items() if np.nansum(np.abs(f[keep])) > 0), reverse=True)
        shown = {i + 1: teeth[k][keep] for i, k in enumerate(loaded)}   # in order of engagement
        for k, f in shown.items():
            ax.plot(t[keep] * 1e3, f / 1e3, label=f"tooth {k}")
        ax.plot(t[keep] * 1e3, h["dmf"][keep] / 1e3, "k", lw=1.5, label="sum")
        ax.set_xlabel("time [ms]")
        ax.set_title(f"{load} load: nonlinear DMF per tooth pair", fontsize=8)
        ax.legend(fontsize=6, ncol=2)
        rows.append(pd.DataFrame({"load": load, "quantity": "dmf", "time_s": t[keep],
                                  "dmf_N": h["dmf"][keep],
                                  **{f"tooth{k}_dmf_N": f for k, f in shown.items()}}))
    axes[0, 0].set_ylabel("k_m [1e8 N/m]")
    axes[1, 0].set_ylabel("mesh force [kN]")
    save(fig, path, pd.concat(rows))
