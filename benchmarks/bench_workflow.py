"""Cost of the whole workflow per stage, from the benchmark records of the last run.

Every rule writes a Snakemake benchmark TSV (wall time, peak memory); this script gathers them
under ``results/`` into per-rule totals and writes benchmarks/results/bench_workflow.json, plus a
Markdown table for the README. Run it after ``snakemake --cores 2``.
"""

from pathlib import Path

import pandas as pd
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]


def gather(results: Path) -> pd.DataFrame:
    """One row per job: rule name (the TSV's stem), wall time [s], peak RSS [MB]."""
    rows = []
    for tsv in results.rglob("benchmarks/*.tsv"):
        t = pd.read_csv(tsv, sep="\t")
        rows.append({"rule": tsv.stem.split("_face_")[0], "s": float(t["s"].iloc[-1]),
                     "max_rss_mb": float(pd.to_numeric(t["max_rss"], errors="coerce").iloc[-1])})
    if not rows:
        raise SystemExit(f"no benchmark records under {results}: run the workflow first")
    return pd.DataFrame(rows)


def main():
    jobs = gather(ROOT / "results")
    per_rule = (jobs.groupby("rule")
                .agg(jobs=("s", "size"), total_s=("s", "sum"), max_job_s=("s", "max"),
                     peak_rss_mb=("max_rss_mb", "max"))
                .sort_values("total_s", ascending=False))
    result = {"jobs": int(len(jobs)), "sum_of_job_wall_times_s": float(jobs["s"].sum()),
              "peak_rss_mb": float(jobs["max_rss_mb"].max()),
              "per_rule": per_rule.reset_index().to_dict(orient="records")}
    write_result("bench_workflow", result, echo=False)
    print(per_rule.round(1).to_markdown())
    print(f"\n{len(jobs)} jobs, {jobs['s'].sum():.0f} s of job wall time, peak RSS "
          f"{jobs['max_rss_mb'].max():.0f} MB")


if __name__ == "__main__":
    main()
