"""Operating-map figures of one study (rule operating_map_figures): order maps of L_WA, DTE, DMF
and the bearing forces, overall level and order cuts, drive vs coast, and the contributions of
the map's three highest lines."""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.plots import operating_map as plots
from axlewhine.plots.style import figure_paths

log = logging.getLogger("operating_map_figures")


def drive_coast_cases(m: dict) -> list[int]:
    """Each coast case and the drive case nearest to its torque (every case if no coast)."""
    torques, directions = np.asarray(m["torques_nm"]), list(m["directions"])
    drive = [c for c, d in enumerate(directions) if d == "drive"]
    out = []
    for c, d in enumerate(directions):
        if d == "coast":
            if drive:
                out.append(min(drive, key=lambda k: abs(torques[k] - torques[c])))
            out.append(c)
    return out or list(range(len(directions)))


def main(map_path: str, peaks_path: str, out: dict[str, str]) -> None:
    """Draw the operating-map figures.

    Parameters
    ----------
    map_path, peaks_path : str
        ``map.npz`` and ``peaks.csv`` of rule operating_map.
    out : dict of str to str
        Figure name -> PNG path.
    """
    m = io.read_npz(map_path)
    titles = [f"{d} {t:g} N m" for d, t in zip(m["directions"], m["torques_nm"])]
    natural = list(m["natural_frequencies_hz"])
    plots.campbell_maps(m, m["lwa_dba"], "$L_{WA}$ (dB(A))", titles, natural, out["order_map_lwa"])
    plots.campbell_maps(m, m["dte_m"] * 1e6, "DTE ($\\mu$m)", titles, natural, out["order_map_dte"], log_scale=True)
    plots.campbell_maps(m, m["dmf_n"], "DMF (N)", titles, natural, out["order_map_dmf"], log_scale=True)
    # the bearings at the highest drive torque (the first case if there is none)
    drive = [c for c, d in enumerate(m["directions"]) if d == "drive"]
    c = max(drive, key=lambda k: m["torques_nm"][k]) if drive else 0
    force = np.linalg.norm(m["bearing_force_n"][c], axis=-1)          # (orders, speeds, 4)
    plots.campbell_maps(m, np.moveaxis(force, -1, 0), f"bearing force (N), {titles[c]}",
                        [f"bearing {k + 1}" for k in range(4)], [natural[c]] * 4, out["order_map_bearings"],
                        log_scale=True)
    plots.overall_level(m, out["overall_lwa"])
    plots.order_cuts(m, out["order_cuts"])
    plots.order_cuts(m, out["drive_coast"], drive_coast_cases(m))
    peaks = pd.read_csv(peaks_path)
    for kind, name in (("path", "transfer_paths"), ("mode", "modal_contributions"), ("panel", "panel_contributions")):
        plots.peak_contributions(peaks, kind, out[name])
    log.info("operating-map figures of %d cases", len(m["cases"]))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.input.map, sm.input.peaks, figure_paths(sm.output))
