"""Cost of an operating-map study, from the benchmark records of the run that built it.

Targets (issue 20, 2 cores): the whole map with the housing FE and BEM cached <= 5 min; one more
torque <= 60 s; one more speed line <= 1 s; memory <= 4 GB. A torque is one case (its loaded
contact, K_SB, modes, LTI sweep, bearing forces, housing response and sound power jobs); a
speed line adds one line per order to every case's housing response and sound power and to the
gathering job, and one BEM line per order to the housing's band jobs (reported apart: the BEM
is shared by the map's cases, but it is not cached for a new line). Sums are of job wall times
(serial; the run used 2 cores), taken under the machine's load at the time (recorded).

Usage: ``python benchmarks/bench_operating_map.py <results folder> <study>``; writes
benchmarks/results/bench_operating_map.json.
"""

import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from bench_record import write_result

TARGETS = {"whole_map_cached_s": 300.0, "one_more_torque_s": 60.0, "one_more_speed_line_s": 1.0,
           "peak_rss_mb": 4096.0}
PER_LINE_RULES = ("housing_response", "sound_power")


def record(tsv: Path) -> dict:
    """Wall time [s], CPU time [s] and peak RSS [MB] of one job's benchmark TSV."""
    t = pd.read_csv(tsv, sep="\t")
    return {"s": float(t["s"].iloc[-1]), "cpu_s": float(pd.to_numeric(t["cpu_time"], errors="coerce").iloc[-1]),
            "max_rss_mb": float(pd.to_numeric(t["max_rss"], errors="coerce").iloc[-1])}


def main(results: Path, study: str) -> dict:
    m = np.load(results / study / "operating_map" / "map.npz")
    cases, n_speeds, n_orders = [str(c) for c in m["cases"]], m["speeds_rpm"].size, m["orders"].size
    jobs = {c: {p.stem.split("_face_")[0]: record(p) for p in (results / study / c / "benchmarks").glob("*.tsv")}
            for c in cases}
    per_case = {c: sum(j["s"] for j in v.values()) for c, v in jobs.items()}
    study_jobs = {p.stem: record(p) for p in (results / study / "benchmarks").glob("*.tsv")}
    bem = [record(p) for p in results.glob(f"housing/*/benchmarks/acoustic_transfer_{study}_band*.tsv")]
    housing = [record(p) for p in results.glob("housing/*/benchmarks/housing_*.tsv")]
    per_line = sum(v[r]["s"] for v in jobs.values() for r in PER_LINE_RULES if r in v)
    gather = study_jobs.get("operating_map", {"s": 0.0})["s"]
    n_lines = n_speeds * n_orders
    all_rss = [j["max_rss_mb"] for v in jobs.values() for j in v.values()] + [
        j["max_rss_mb"] for j in study_jobs.values()] + [j["max_rss_mb"] for j in bem + housing]
    result = {
        "study": study, "cases": len(cases), "orders": int(n_orders), "speeds": int(n_speeds),
        "load_average_at_report": os.getloadavg()[0],
        "whole_map_cached_s": float(sum(per_case.values()) + sum(j["s"] for j in study_jobs.values())),
        "whole_map_cached_cpu_s": float(sum(j["cpu_s"] for v in jobs.values() for j in v.values())
                                        + sum(j["cpu_s"] for j in study_jobs.values())),
        "one_more_torque_s": float(np.mean(list(per_case.values()))),
        "one_more_torque_cpu_s": float(np.mean([sum(j["cpu_s"] for j in v.values()) for v in jobs.values()])),
        "one_more_speed_line_s": float((per_line + gather) / n_speeds),
        "bem_s_per_line": float(sum(j["s"] for j in bem) / n_lines) if bem else None,
        "housing_fe_s": float(sum(j["s"] for j in housing)),
        "peak_rss_mb": float(np.nanmax(all_rss)),
        "per_case_s": per_case, "per_rule_s": {r: float(np.mean([v[r]["s"] for v in jobs.values() if r in v]))
                                               for r in sorted({r for v in jobs.values() for r in v})},
        "targets": TARGETS,
    }
    result["within_targets"] = {k: bool(result[k] is not None and result[k] <= t) for k, t in TARGETS.items()}
    write_result("bench_operating_map", result)
    return result


if __name__ == "__main__":
    main(Path(sys.argv[1]), sys.argv[2])
