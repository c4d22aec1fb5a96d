"""Cost of the acoustics stage in the workflow, from the jobs' own benchmark records.

Reads the Snakemake benchmark TSVs of the acoustic_transfer jobs (per housing, study, band) and
of the sound_power jobs (per case) that a run of ch6_design, ch7_housing and ch3_integrated left
under results/, and reports per study: the BEM wall time, the cost of the sound power of one case
(all of the study's ATV jobs plus one case job) and of all its cases, and their ratio (the BEM
is computed once per housing and band, so the ratio stays near 1). Writes
benchmarks/results/bench_acoustics_workflow.json.
"""

import os
from pathlib import Path

import pandas as pd
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ("ch6_design", "ch7_housing", "ch3_integrated")


def seconds(path: Path) -> float:
    """Wall time in s of one Snakemake benchmark record."""
    return float(pd.read_csv(path, sep="\t")["s"].iloc[0])


def study_costs(study: str) -> dict:
    """BEM and per-case times of one study's acoustics jobs."""
    bands = sorted(ROOT.glob(f"results/housing/*/benchmarks/acoustic_transfer_{study}_band*.tsv"))
    cases = sorted(ROOT.glob(f"results/{study}/*/benchmarks/sound_power.tsv"))
    if not bands or not cases:
        return {"missing": True}
    bem = {p.stem: seconds(p) for p in bands}
    per_case = {p.parent.parent.name: seconds(p) for p in cases}
    atv = sum(bem.values())
    one = atv + sum(per_case.values()) / len(per_case)  # the mean case job
    every = atv + sum(per_case.values())
    return {
        "bem_jobs_s": bem,
        "bem_total_s": atv,
        "sound_power_jobs_s": per_case,
        "one_case_s": one,
        "all_cases_s": every,
        "n_cases": len(per_case),
        "ratio_all_to_one": every / one,
    }


def main() -> dict:
    """Collect the records and write the JSON."""
    result = {"load_average": os.getloadavg(), "studies": {s: study_costs(s) for s in STUDIES}}
    result["bem_total_s"] = sum(v.get("bem_total_s", 0.0) for v in result["studies"].values())
    write_result("bench_acoustics_workflow", result)
    return result


if __name__ == "__main__":
    main()
