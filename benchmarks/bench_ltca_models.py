"""Mesh stiffness, loaded TE and pairs in contact of gear sets A and B with both tooth-compliance
models (issue 16's comparison: ``loaded_contact.compliance: solid | virtual_spur``), the solid
sectors also with their teeth's other flanks mirrored (``loaded_contact.solid.opposite_flank:
mirrored``, the sector before the generated opposite flank).

Per set and model, the baseline loaded-contact settings at 100, 350, 700 and 2000 N m of pinion
torque, 21 roll angles over one mesh cycle: mean k_m [N/m], loaded TE peak-to-peak [m], pairs in
contact (mean, max), and the solid / virtual-spur and generated / mirrored ratios of k_m.
Influence matrices come from results/cache/tooth_compliance when present (else they are built
first and the setup time shows it). Writes benchmarks/results/bench_ltca_models.json.
"""

import copy
import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case.loaded_contact import ltca_case
from axlewhine.case.loading import load_yaml

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "results/cache/tooth_compliance"
TORQUES = (100.0, 350.0, 700.0, 2000.0)
#: model name -> (loaded_contact.compliance, loaded_contact.solid.opposite_flank)
MODELS = {"solid": ("solid", "generated"), "solid_mirrored": ("solid", "mirrored"),
          "virtual_spur": ("virtual_spur", "generated")}


def sweep(params: dict) -> dict:
    """The loaded contact of ``params`` at every torque of TORQUES."""
    start = time.perf_counter()
    case = ltca_case(params, params["tooth_contact"]["method"], str(CACHE))
    out = {"setup_s": time.perf_counter() - start}
    for torque in TORQUES:
        start = time.perf_counter()
        res = case.solve(torque, progress=False)
        e_l = np.array([r.single.e_L for r in res])
        pairs = np.array([r.loaded_pairs for r in res])
        out[f"{torque:g}"] = {
            "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
            "loaded_te_peak_to_peak_m": float(np.ptp(e_l)),
            "pairs_mean": float(pairs.mean()),
            "pairs_max": int(pairs.max()),
            "ltca_s": time.perf_counter() - start,
        }
    return out


def main():
    base = load_yaml(ROOT / "config/config.yaml")
    result = {"torques_N_m": list(TORQUES), "sets": {}}
    for gear_set in ("A", "B"):
        per_model = {}
        for model, (compliance, opposite) in MODELS.items():
            params = copy.deepcopy(base)
            params["gear_set"] = gear_set
            params["loaded_contact"]["compliance"] = compliance
            params["loaded_contact"]["solid"]["opposite_flank"] = opposite
            per_model[model] = sweep(params)
            print(gear_set, model, "done", flush=True)
        for name, (a, b) in {"solid_over_virtual_spur": ("solid", "virtual_spur"),
                             "generated_over_mirrored": ("solid", "solid_mirrored")}.items():
            per_model[f"k_m_ratio_{name}"] = {
                f"{t:g}": per_model[a][f"{t:g}"]["mean_mesh_stiffness_N_per_m"]
                / per_model[b][f"{t:g}"]["mean_mesh_stiffness_N_per_m"]
                for t in TORQUES
            }
        result["sets"][gear_set] = per_model
    write_result("bench_ltca_models", result)


if __name__ == "__main__":
    main()
