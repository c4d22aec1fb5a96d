"""Cost of the design studies (targets: the 15-parameter sensitivity <= 10 min without new
housing FE, the 100-sample robustness <= 10 min, on 2 cores; session 11's cuts of the three
design jobs, :data:`SESSION11_WALL_S`).

Reads the records the workflow's design jobs wrote (results/<study>/benchmarks/design_*.tsv:
wall and CPU seconds; results/<study>/design/*.json: evaluations, samples and seconds per
evaluation) and writes benchmarks/results/design_studies.json. Run the jobs first, e.g.
``snakemake --cores 2 results/ch8_sensitivity/design/sensitivity.csv``.
"""

import json
import sys
from pathlib import Path

import pandas as pd
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 600.0
JOBS = {"sensitivity": ("design_sensitivity", "sensitivity.json"),
        "robustness": ("design_robustness", "robustness.json"),
        "housing_reanalysis": ("design_housing_reanalysis", "housing_reanalysis.json")}
#: Session 11 (issue 22, item 4), stated before measuring: robustness <= 150 s wall, the
#: sensitivity and the housing reanalysis each >= 30 % below their fresh10 job records
#: (main 4ce3465, /work/fresh10_table.md: 238.8 s and 420.5 s), none above 5.6 GB.
SESSION11_WALL_S = {"robustness": 150.0, "sensitivity": 0.7 * 238.8,
                    "housing_reanalysis": 0.7 * 420.5}
SESSION11_RSS_MB = 5600.0


def record(results: Path, study: str, kind: str) -> dict:
    """Wall and CPU time of the study's design job, and its own counts and timing."""
    rule, summary = JOBS[kind]
    bench = pd.read_csv(results / study / "benchmarks" / f"{rule}.tsv", sep="\t").iloc[-1]
    info = json.loads((results / study / "design" / summary).read_text())
    keep = ("evaluations", "seconds_per_evaluation", "samples", "torques", "seconds_per_sample",
            "elapsed_s", "baseline_basis_s", "reanalysis_s", "n_dofs")
    out = {"study": study, "wall_s": float(bench["s"]), "cpu_s": float(bench["cpu_time"]),
           "max_rss_mb": float(bench["max_rss"]), "mean_load": float(bench["mean_load"]),
           "target_s": TARGET_S, **{k: info[k] for k in keep if k in info}}
    out["session11_target_wall_s"] = SESSION11_WALL_S[kind]
    out["within_session11_target"] = bool(out["wall_s"] <= SESSION11_WALL_S[kind]
                                          and out["max_rss_mb"] <= SESSION11_RSS_MB)
    if kind == "robustness":
        # the target is for 100 samples: a reduced run is scaled by its samples (+1 baseline
        # contact per torque) to 100 samples at each of its torques
        scale = len(info["torques"]) * 101 / (len(info["torques"]) * (info["samples"] + 1))
        out["projected_100_samples_wall_s"] = out["wall_s"] * scale
        out["projected_100_samples_cpu_s"] = out["cpu_s"] * scale
        out["within_target"] = bool(out["projected_100_samples_wall_s"] <= TARGET_S)
    else:
        out["within_target"] = bool(out["wall_s"] <= TARGET_S)
    return out


def main(results: Path = ROOT / "results", studies: dict | None = None) -> dict:
    """The records of the given design studies (kind -> study)."""
    studies = studies or {"sensitivity": "ch8_sensitivity", "robustness": "ch8_robustness",
                          "housing_reanalysis": "ch8_sensitivity"}
    out = {kind: record(results, study, kind) for kind, study in studies.items()
           if (results / study / "design" / JOBS[kind][1]).is_file()}
    write_result("design_studies", out)
    return out


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "results")
