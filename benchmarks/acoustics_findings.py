"""The spec's acoustics findings, measured on the workflow's results (studies.md, ch3, ch6, ch7).

Reads results/<study>/<case>/acoustics/sound_power.csv and the dynamics/bearing tables the
workflow wrote, and reports, without any tuning: ch6 the change of the ~660 Hz and ~1 kHz
sound power peaks of case 1 and case 2 against the baseline, and the correlation (Pearson r
over the lines, in dB) of L_W with the lateral bearing forces and with the dynamic mesh force;
ch7 the change between rigid and flexible housing per band; ch3 the lines ranked by L_WA next
to the housing modes in their neighbourhood. Writes benchmarks/results/acoustics_findings.json.
"""

from pathlib import Path

import numpy as np
import pandas as pd
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"


def spectrum(study: str, case: str) -> pd.DataFrame:
    """The case's sound power table."""
    return pd.read_csv(RESULTS / study / case / "acoustics" / "sound_power.csv")


def band_level(table: pd.DataFrame, low: float, high: float, col: str = "lwa_dba") -> float:
    """Energetic sum of the lines in [low, high] Hz, dB."""
    sel = table[(table["frequency_hz"] >= low) & (table["frequency_hz"] <= high)][col]
    return float(10.0 * np.log10(np.sum(10.0 ** (0.1 * sel))))


def peak(table: pd.DataFrame, low: float, high: float) -> tuple[float, float]:
    """Highest L_WA line in [low, high] Hz: (frequency, level)."""
    sel = table[(table["frequency_hz"] >= low) & (table["frequency_hz"] <= high)]
    i = sel["lwa_dba"].idxmax()
    return float(sel["frequency_hz"][i]), float(sel["lwa_dba"][i])


def force_levels(study: str, case: str, frequencies: np.ndarray) -> dict:
    """20 lg of the lateral (horizontal + vertical) force of bearings 1-4, of the axial forces,
    and of the order-1 DMF at each line's mesh frequency (order 1 lines)."""
    dbf = pd.read_csv(RESULTS / study / case / "bearings" / "dynamic_bearing_forces.csv").set_index("mesh_frequency_hz")
    lti = pd.read_csv(RESULTS / study / case / "dynamics" / "lti_response.csv").set_index("mesh_frequency_hz")
    b = dbf.loc[frequencies]
    lateral = np.sqrt(sum(b[f"bearing{k}_{d}_N"] ** 2 for k in range(1, 5) for d in ("horizontal", "vertical")))
    axial = np.sqrt(sum(b[f"bearing{k}_axial_N"] ** 2 for k in range(1, 5)))
    return {
        "lateral": 20 * np.log10(lateral.to_numpy()),
        "axial": 20 * np.log10(axial.to_numpy()),
        "mesh": 20 * np.log10(lti.loc[frequencies, "dmf_order1_N"].to_numpy()),
    }


def ch6() -> dict:
    """Design cases against the baseline, and the force correlations."""
    cases = {c: spectrum("ch6_design", c) for c in ("baseline", "case1", "case2")}
    out = {}
    for name, (low, high) in {"660_hz_peak": (600.0, 720.0), "1_khz_band": (880.0, 1100.0)}.items():
        f0, l0 = peak(cases["baseline"], low, high)
        row = {"baseline_peak_hz": f0, "baseline_peak_dba": l0}
        for c in ("case1", "case2"):
            fc, lc = peak(cases[c], low, high)
            row[f"{c}_peak_hz"] = fc
            row[f"{c}_peak_change_db"] = lc - l0
            row[f"{c}_band_change_db"] = band_level(cases[c], low, high) - band_level(cases["baseline"], low, high)
        out[name] = row
    pooled = {"lw": [], "lateral": [], "axial": [], "mesh": []}
    corr = {}
    for c, t in cases.items():
        levels = force_levels("ch6_design", c, t["frequency_hz"].to_numpy())
        corr[c] = {k: float(np.corrcoef(t["lw_db"], v)[0, 1]) for k, v in levels.items()}
        pooled["lw"] += list(t["lw_db"])
        for k, v in levels.items():
            pooled[k] += list(v)
    corr["pooled"] = {k: float(np.corrcoef(pooled["lw"], pooled[k])[0, 1]) for k in ("lateral", "axial", "mesh")}
    out["pearson_r_lw_vs_force_db"] = corr
    return out


def ch7() -> dict:
    """Flexible minus rigid housing per band, dB(A)."""
    rigid, flexible = spectrum("ch7_housing", "rigid_housing"), spectrum("ch7_housing", "flexible_housing")
    bands = {"low_20_300": (20.0, 300.0), "mid_300_1000": (300.0, 1000.0), "high_1000_2000": (1000.0, 2000.0)}
    diff = (flexible["lwa_dba"] - rigid["lwa_dba"]).abs()
    return {
        **{f"{k}_change_db": band_level(flexible, *v) - band_level(rigid, *v) for k, v in bands.items()},
        **{
            f"{k}_mean_abs_line_change_db": float(
                diff[(rigid["frequency_hz"] >= v[0]) & (rigid["frequency_hz"] <= v[1])].mean()
            )
            for k, v in bands.items()
        },
    }


def ch3() -> dict:
    """Per harmonic: L_WA, the bearing-force level at the operating mesh frequency, L_W per unit
    force (the housing's radiation transfer) and the housing modes within +-250 Hz of the line."""
    t = spectrum("ch3_integrated", "baseline")
    forces = np.load(RESULTS / "ch3_integrated" / "baseline" / "bearings" / "dynamic_bearing_forces.npz")
    resp = np.load(RESULTS / "ch3_integrated" / "baseline" / "housing" / "response.npz")
    f_mesh = float(np.atleast_1d(resp["mesh_frequency_hz"])[0])
    i = int(np.argmin(np.abs(forces["mesh_frequency_hz"] - f_mesh)))
    band = next(RESULTS.glob("housing/*/acoustics/ch3_integrated/band0.npz"))
    modes = np.load(band.parents[2] / "skin_basis.npz")["mode_frequencies_hz"]
    lines = []
    for r in t.itertuples():
        order = int(r.order)
        f_db = float(
            20 * np.log10(np.linalg.norm(forces["bearing_forces"][list(forces["orders"]).index(order), i, :, :3]))
        )
        lines.append(
            {
                "order": order,
                "frequency_hz": float(r.frequency_hz),
                "lwa_dba": float(r.lwa_dba),
                "bearing_force_db_re_1N": f_db,
                "lw_per_unit_force_db": float(r.lw_db) - f_db,
                "housing_modes_within_250_hz": int(np.sum(np.abs(modes - r.frequency_hz) <= 250.0)),
            }
        )
    return {"mesh_frequency_hz": f_mesh, "lines": lines}


def main() -> dict:
    """Compute what the results allow and write the JSON."""
    result = {}
    for name, fn in (("ch6_design", ch6), ("ch7_housing", ch7), ("ch3_integrated", ch3)):
        try:
            result[name] = fn()
        except FileNotFoundError as err:
            result[name] = {"missing": str(err)}
    write_result("acoustics_findings", result)
    return result


if __name__ == "__main__":
    main()
