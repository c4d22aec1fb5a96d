"""Mesh stiffness, loaded TE and pairs in contact of gear sets A and B with both tooth-compliance
models (issue 16's comparison: ``loaded_contact.compliance: solid | virtual_spur``), the solid
sectors also with their teeth's other flanks mirrored (``loaded_contact.solid.opposite_flank:
mirrored``, the sector before the generated opposite flank) and the sector before its web
(``solid_rim_clamp``: clamped at the rim's bottom, free cut faces).

Per set and model, the baseline loaded-contact settings at 100, 350, 700 and 2000 N m of pinion
torque, 21 roll angles over one mesh cycle: mean k_m [N/m], loaded TE peak-to-peak [m], pairs in
contact (mean, max), the compliance split over the cycle (contact, each body's teeth, rim and
web/blank), and (with both models run) the solid / virtual-spur, generated / mirrored and web /
rim-clamp ratios of k_m. The influence matrices are built into a fresh cache per set and model:
their build time (the setup less a second setup from the cache) and the peak RSS so far are
recorded. Gear sets and models from the command line (default all; e.g. ``A B solid`` for the
solid sectors alone, to compare two versions of the code); writes
benchmarks/results/bench_ltca_models[_<set>..][_<model>..].json (no suffix for all).

Expected of the gmsh sector (curved mid-side nodes, the mounting's mid-side nodes clamped too,
the Kuhn split in its best frame) against the structured one it replaced (straight mid-edge
nodes, only the mounting's vertices clamped), stated before the first run: mean k_m within 3 %
at every torque (the curved edges change the cells by their sagitta, ~1 % of a lengthwise
edge, ~0.1 % of the volume; the clamped mid-side nodes stiffen only the rim/blank near the
mounting; the changed split is of the order of the discretisation error), loaded TE
peak-to-peak within 5 % (a difference of two roll angles' approaches), the most pairs in
contact the same.
"""

import copy
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine.case.loaded_contact import ltca_case
from axlewhine.case.loading import load_yaml
from axlewhine.gears.ltca import SPLIT_SHARES, cycle_split

ROOT = Path(__file__).resolve().parents[1]
TORQUES = (100.0, 350.0, 700.0, 2000.0)
#: model name -> (loaded_contact.compliance, changed loaded_contact.solid keys)
MODELS = {"solid": ("solid", {}), "solid_mirrored": ("solid", {"opposite_flank": "mirrored"}),
          "virtual_spur": ("virtual_spur", {}),
          # the sector before the web (session 11): clamped at the rim's bottom, free cuts
          "solid_rim_clamp": ("solid", {"gear_web_depth": 0.0, "pinion_web_depth": 0.0,
                                        "cuts": "free"})}
RATIOS = {"solid_over_virtual_spur": ("solid", "virtual_spur"),
          "generated_over_mirrored": ("solid", "solid_mirrored"),
          "web_over_rim_clamp": ("solid", "solid_rim_clamp")}


def sweep(params: dict, cache: str) -> dict:
    """The loaded contact of ``params`` at every torque of TORQUES (influence matrices built
    into ``cache``, then timed again from it)."""
    start = time.perf_counter()
    case = ltca_case(params, params["tooth_contact"]["method"], cache)
    setup = time.perf_counter() - start
    start = time.perf_counter()
    case = ltca_case(params, params["tooth_contact"]["method"], cache)
    out = {"setup_s": setup, "influence_matrices_s": setup - (time.perf_counter() - start),
           "peak_rss_GB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6}
    for torque in TORQUES:
        start = time.perf_counter()
        res = case.solve(torque, progress=False)
        elapsed = time.perf_counter() - start
        e_l = np.array([r.single.e_L for r in res])
        pairs = np.array([r.loaded_pairs for r in res])
        split = cycle_split(res, case.pinion, case.gear, case.modulus, case.compliance_at)
        out[f"{torque:g}"] = {
            "compliance_split": {k: split[k] for k in SPLIT_SHARES},
            "mean_mesh_stiffness_N_per_m": float(np.mean([r.single.k_m for r in res])),
            "loaded_te_peak_to_peak_m": float(np.ptp(e_l)),
            "pairs_mean": float(pairs.mean()),
            "pairs_max": int(pairs.max()),
            "ltca_s": elapsed,
        }
    return out


def main(sets: list[str], models: list[str]):
    """Run the gear ``sets`` with the compliance ``models``; JSON named after them."""
    base = load_yaml(ROOT / "config/config.yaml")
    tags = () if (sets, models) == (["A", "B"], list(MODELS)) else (*sets, *models)
    result = {"torques_N_m": list(TORQUES), "sets": {}}
    for gear_set in sets:
        per_model = {}
        for model in models:
            compliance, solid = MODELS[model]
            params = copy.deepcopy(base)
            params["gear_set"] = gear_set
            params["loaded_contact"]["compliance"] = compliance
            params["loaded_contact"]["solid"].update(solid)
            with tempfile.TemporaryDirectory() as cache:
                per_model[model] = sweep(params, cache)
            print(gear_set, model, "done", flush=True)
        for name, (a, b) in RATIOS.items():
            if a in per_model and b in per_model:
                per_model[f"k_m_ratio_{name}"] = {
                    f"{t:g}": per_model[a][f"{t:g}"]["mean_mesh_stiffness_N_per_m"]
                    / per_model[b][f"{t:g}"]["mean_mesh_stiffness_N_per_m"]
                    for t in TORQUES
                }
        result["sets"][gear_set] = per_model
        write_result("bench_ltca_models" + "".join(f"_{x}" for x in tags), result)


if __name__ == "__main__":
    # arguments: gear sets and models to run (default A B and every model)
    args = sys.argv[1:]
    main([a for a in args if a in ("A", "B")] or ["A", "B"],
         [a for a in args if a in MODELS] or list(MODELS))
