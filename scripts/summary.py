"""Headline numbers of every case in one table: modes, peak DMF and DTE, peak bearing forces."""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog

log = logging.getLogger("summary")
N_MODES = 6


def case_row(study: str, case: str, modes: str, lti: str, dbf: str) -> dict:
    """One row of headline numbers for a case."""
    m = pd.read_csv(modes)
    d = pd.read_csv(lti)
    b = pd.read_csv(dbf)
    flexible = m[m["frequency_hz"] > 1e-3]["frequency_hz"].to_numpy()[:N_MODES]
    row = {"study": study, "case": case}
    row.update({f"mode{i + 1}_hz": f for i, f in enumerate(flexible)})
    i = int(np.argmax(d["dmf_order1_N"]))
    row.update(peak_dmf_N=d["dmf_order1_N"].iloc[i], peak_dmf_at_hz=d["mesh_frequency_hz"].iloc[i],
               peak_dte_m=d["dte_order1_m"].max())
    for col in b.columns.drop("mesh_frequency_hz"):
        row[f"peak_{col}"] = b[col].max()
    return row


def main(labels: list[tuple[str, str]], modes: list[str], lti: list[str], dbf: list[str],
         output: str, sound_power: dict | None = None) -> None:
    """Write ``results/summary.csv`` with one row per (study, case); ``sound_power`` maps
    (study, case) to its ``acoustics/sound_power.json`` (overall L_WA in dB(A)) where it has one."""
    rows = [case_row(s, c, m, d, b) for (s, c), m, d, b in zip(labels, modes, lti, dbf)]
    for row in rows:
        path = (sound_power or {}).get((row["study"], row["case"]))
        if path:
            row["overall_lwa_dba"] = io.read_json(path)["overall_lwa_dba"]
    io.write_csv(output, pd.DataFrame(rows))
    log.info("summary of %d cases", len(rows))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.labels, sm.input.modes, sm.input.lti, sm.input.dbf, sm.output[0],
         {tuple(k): v for k, v in zip(sm.params.sound_power_labels, sm.input.sound_power)})
