"""Operating map of one study (rule operating_map): every case (torque, direction) x order x
speed, with the transfer-path, housing-mode and skin-panel contributions of every line.

Outputs: ``map.npz`` (arrays on the axes case x order x speed), ``map.csv`` (one row per line),
``contributions.csv`` (the path, mode and panel shares of every line) and ``peaks.csv`` (the
highest lines of the map, each with its contributions ranked).
"""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.acoustics.line_contributions import modal_contributions, panel_contributions, path_contributions
from axlewhine.acoustics.radiation import line_transfer
from axlewhine.housing.panels import PANELS, skin_panels
from axlewhine.housing.transfer_paths import DIRECTIONS, PATHS

log = logging.getLogger("operating_map")
#: Peaks of the map listed with their ranked contributions. chosen: 5 (the report names 3)
N_PEAKS = 5


def line_forces(forces: dict, orders: np.ndarray, mesh_hz: np.ndarray) -> np.ndarray:
    """Bearing forces (n_l, 4, 6) at each line's order and mesh frequency (nearest LTI point)."""
    row = [list(forces["orders"]).index(n) for n in orders]
    col = [int(np.argmin(np.abs(forces["mesh_frequency_hz"] - f))) for f in mesh_hz]
    return np.asarray(forces["bearing_forces"])[row, col]


def case_map(files: dict, settings: dict, modal: dict, bands: list[dict], labels: list[np.ndarray]) -> dict:
    """One case's arrays on the order x speed axes and its per-line contributions."""
    resp, lti, forces = (io.read_npz(files[k]) for k in ("response", "lti", "forces"))
    power = pd.read_csv(files["sound_power"])
    f, orders, mesh_hz = resp["frequencies_hz"], resp["orders"], resp["mesh_frequency_hz"]
    if not (np.allclose(power["frequency_hz"], f, atol=1e-6) and np.array_equal(power["order"], orders)):
        raise ValueError(f"{files['sound_power']}: its lines differ from {files['response']}")
    speeds = np.asarray(settings["speeds_rpm"])
    i_order = np.array([settings["orders"].index(n) for n in orders])
    i_speed = np.array([int(np.argmin(np.abs(speeds - m * 60.0 / settings["pinion_teeth"]))) for m in mesh_hz])
    atv = line_transfer(bands, f)
    fl = line_forces(forces, orders, mesh_hz)
    paths = path_contributions(fl, f, resp["coordinates"], modal, atv)
    n_modes = modal["mode_frequencies_hz"].size
    modal_share = modal_contributions(f, resp["coordinates"], n_modes, atv)
    panel_share = np.full((len(PANELS), f.size), np.nan)
    for band, lab in zip(bands, labels):
        for m, fm in enumerate(band["map_frequencies_hz"]):
            for line in np.flatnonzero(np.isclose(f, fm, rtol=0.0, atol=1e-6)):
                w = panel_contributions(band, m, resp["coordinates"][line], f[line], lab, len(PANELS))
                panel_share[:, line] = w / w.sum()
    lti_col = [int(np.argmin(np.abs(lti["mesh_frequency_hz"] - m))) for m in mesh_hz]
    lti_row = [list(lti["orders"]).index(n) for n in orders]
    return {"i_order": i_order, "i_speed": i_speed, "frequency_hz": f, "lwa_dba": power["lwa_dba"].to_numpy(),
            "lw_db": power["lw_db"].to_numpy(), "dte_m": np.abs(lti["dte"][lti_row, lti_col]),
            "dmf_n": np.abs(lti["dmf"][lti_row, lti_col]), "bearing_force_n": np.abs(fl[:, :, :3]),
            "nose_acceleration_m_s2": np.linalg.norm(resp["nose_acceleration"], axis=1),
            "path_power_share": paths["power_share"].T, "path_nose_share": paths["nose_share"].T,
            "modal_share": modal_share.T, "panel_share": panel_share.T}


def main(case_files: dict[str, dict], settings: dict, modal_path: str, band_paths: list[str],
         modes_paths: dict[str, str], out: dict) -> None:
    """Gather the map and write its NPZ and CSV tables.

    Parameters
    ----------
    case_files : dict
        Case -> paths ``response``, ``lti``, ``forces``, ``sound_power``.
    settings : dict
        :func:`axlewhine.case.operating_map.map_settings`.
    modal_path, band_paths : str, list of str
        The housing's modal inputs NPZ and the band ATV NPZs of the study.
    modes_paths : dict
        Case -> the system's modes CSV (natural frequencies [Hz] overlaid on the maps).
    out : dict
        Paths ``npz``, ``csv``, ``contributions``, ``peaks``.
    """
    modal = io.read_npz(modal_path)
    bands = [io.read_npz(p) for p in band_paths]
    labels = [skin_panels(b["vertices"], **settings["panels"]) for b in bands]
    for lab in labels:
        log.info("skin panels of a band mesh (vertices): %s",
                 {name: int(np.sum(lab == k)) for k, name in enumerate(PANELS)})
    cases, orders, speeds = settings["cases"], settings["orders"], np.asarray(settings["speeds_rpm"])
    n_modes = modal["mode_frequencies_hz"].size
    shape = (len(cases), len(orders), speeds.size)
    arrays = {}
    rows, contrib = [], []
    for c, case in enumerate(cases):
        data = case_map(case_files[case], settings, modal, bands, labels)
        io_, is_ = data.pop("i_order"), data.pop("i_speed")
        for key, value in data.items():
            if key not in arrays:
                arrays[key] = np.full(shape + value.shape[1:], np.nan)
            arrays[key][c, io_, is_] = value
        for line in range(io_.size):
            base = {"case": case, "torque_nm": settings["torques"][c], "direction": settings["directions"][c],
                    "order": orders[io_[line]], "speed_rpm": speeds[is_[line]],
                    "frequency_hz": data["frequency_hz"][line]}
            row = {**base, "lwa_dba": data["lwa_dba"][line], "lw_db": data["lw_db"][line],
                   "dte_m": data["dte_m"][line], "dmf_n": data["dmf_n"][line],
                   "nose_acceleration_m_s2": data["nose_acceleration_m_s2"][line]}
            row.update({f"bearing{k + 1}_{d}_n": data["bearing_force_n"][line, k, j]
                        for k in range(4) for j, d in enumerate(DIRECTIONS)})
            rows.append(row)
            share = {**base, **{f"power_{p}": data["path_power_share"][line, k] for k, p in enumerate(PATHS)},
                     **{f"nose_{p}": data["path_nose_share"][line, k] for k, p in enumerate(PATHS)},
                     **{f"mode{j + 1}": data["modal_share"][line, j] for j in range(n_modes)},
                     "residual": data["modal_share"][line, n_modes],
                     **{f"panel_{p}": data["panel_share"][line, k] for k, p in enumerate(PANELS)}}
            contrib.append(share)
    table, shares = pd.DataFrame(rows), pd.DataFrame(contrib)
    natural = {case: pd.read_csv(modes_paths[case])["frequency_hz"].to_numpy(dtype=float) for case in cases}
    width = max(v.size for v in natural.values())
    io.write_npz(out["npz"], cases=np.array(cases), torques_nm=np.array(settings["torques"]),
                 directions=np.array(settings["directions"]), orders=np.array(orders), speeds_rpm=speeds,
                 pinion_teeth=np.array(settings["pinion_teeth"]), paths=np.array(PATHS), panels=np.array(PANELS),
                 housing_mode_frequencies_hz=modal["mode_frequencies_hz"],
                 natural_frequencies_hz=np.array([np.pad(natural[c], (0, width - natural[c].size),
                                                         constant_values=np.nan) for c in cases]),
                 **arrays)
    io.write_csv(out["csv"], table)
    io.write_csv(out["contributions"], shares)
    io.write_csv(out["peaks"], ranked_peaks(table, shares, n_modes, modal["mode_frequencies_hz"]))
    top = table.nlargest(3, "lwa_dba")
    log.info("map: %d cases x %d orders x %d speeds (%d lines); highest lines:\n%s", len(cases), len(orders),
             speeds.size, len(table), top[["case", "order", "speed_rpm", "frequency_hz", "lwa_dba"]])


def ranked_peaks(table: pd.DataFrame, shares: pd.DataFrame, n_modes: int, mode_hz: np.ndarray) -> pd.DataFrame:
    """The :data:`N_PEAKS` highest lines of the map (by L_WA), each with its paths, modes and
    panels ranked by their share of the line's sound power (path shares also in the nose
    acceleration)."""
    rows = []
    for rank, i in enumerate(table["lwa_dba"].nlargest(N_PEAKS).index, start=1):
        line, share = table.loc[i], shares.loc[i]
        head = {"peak": rank, **{k: line[k] for k in ("case", "torque_nm", "direction", "order", "speed_rpm",
                                                         "frequency_hz", "lwa_dba")}}
        groups = {"path": {p: share[f"power_{p}"] for p in PATHS},
                  "mode": {**{f"mode{j + 1} ({mode_hz[j]:.0f} Hz)": share[f"mode{j + 1}"] for j in range(n_modes)},
                           "residual": share["residual"]},
                  "panel": {p: share[f"panel_{p}"] for p in PANELS}}
        for kind, values in groups.items():
            ranked = sorted(values.items(), key=lambda kv: -np.nan_to_num(kv[1], nan=-np.inf))
            for r, (name, value) in enumerate(ranked[:5], start=1):
                extra = {"nose_share": share[f"nose_{name}"]} if kind == "path" else {}
                rows.append({**head, "kind": kind, "rank": r, "name": name, "power_share": value, **extra})
    return pd.DataFrame(rows)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    cases = sm.params.settings["cases"]
    files = {c: {"response": sm.input.responses[i], "lti": sm.input.lti[i], "forces": sm.input.forces[i],
                 "sound_power": sm.input.sound_power[i]} for i, c in enumerate(cases)}
    main(files, sm.params.settings, sm.input.modal_inputs, list(sm.input.bands), dict(zip(cases, sm.input.modes)),
         {k: getattr(sm.output, k) for k in ("npz", "csv", "contributions", "peaks")})
