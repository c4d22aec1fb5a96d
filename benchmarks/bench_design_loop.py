"""The design loop: edit one ch6 case's pinion bending inertia, time snakemake to its updated
sound power (issue 22 target: 5 s).

In a scratch copy of the workflow (``--workdir``; the package comes from the interpreter's
path), a first run makes the case's sound power (untimed, reused by later calls); each timed step
then sets the case's ``system.pinion.bending_inertia`` to a new value in
config/studies/<study>.yaml and runs snakemake to that case's acoustics/sound_power.json,
recording the wall time, the jobs that ran and their benchmark wall times.

``--tiny`` (what this machine affords while others share it) runs ch6_design, the ch6 study with
acoustics (ch6_pinion_inertia has none), on a coarse housing (0.03 m, modes to 1 kHz) with
the study's band cut to 600-700 Hz in 50 Hz steps, as tests/integration/test_chain_to_sound_power
does; without it, the baseline configuration (the full reproduction's case). Writes
benchmarks/results/bench_design_loop.json.
"""

import argparse
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [str(Path(sys.executable).parent / "snakemake")]


def scratch_copy(dest: Path) -> None:
    """The workflow sources (not results) copied to ``dest``, once."""
    for item in ("Snakefile", "workflow", "profiles", "config", "scripts"):
        if not (dest / item).exists():
            (shutil.copytree if (ROOT / item).is_dir() else shutil.copy)(ROOT / item, dest / item)


#: The tiny configuration of ``--tiny`` (overrides of config/config.yaml).
TINY_CONFIG = """run: {studies: [ch6_design], results: results_loop}
dynamics: {n_frequencies: 200, nonlinear: {mesh_cycles: 12, settle_cycles: 8, steps_per_cycle: 64}}
housing: {mesh_size: 0.03, cutoff_hz: 1000.0, response_cutoff_hz: 1500.0, frf_max_hz: 1000.0, frf_step_hz: 10.0}
propeller_shaft: {cutoff_hz: 2000.0}
"""
#: The tiny band of ``--tiny``: (line of the study file, its replacement).
TINY_BAND = ("spectrum: {orders: [1], band_hz: [600.0, 1200.0], step_hz: 20.0",
             "spectrum: {orders: [1], band_hz: [600.0, 700.0], step_hz: 50.0")
TINY_MAPS = ("maps: {frequencies_hz: [660.0, 1020.0], n_polar: 18, n_azimuth: 36}",
             "maps: {frequencies_hz: [650.0], n_polar: 6, n_azimuth: 12}")


def make_tiny(workdir: Path, study: str) -> str:
    """Write the tiny configuration and cut the study's band; the configfile path."""
    path = workdir / "config" / "design_loop.yaml"
    path.write_text(TINY_CONFIG)
    study_file = workdir / "config" / "studies" / f"{study}.yaml"
    text = study_file.read_text()
    for old, new in (TINY_BAND, TINY_MAPS):
        text = text.replace(old, new)
    study_file.write_text(text)
    return str(path.relative_to(workdir))


def set_inertia(study_file: Path, case: str, value: float) -> None:
    """Set the case's pinion bending inertia [kg m^2] in the study file (one line edited)."""
    text = study_file.read_text()
    pattern = re.compile(rf"(^  {re.escape(case)}:\n(?:    .*\n)*?.*bending_inertia: )([0-9.e+-]+)", re.M)
    if not pattern.search(text):
        raise SystemExit(f"{study_file}: no bending_inertia under case {case}")
    study_file.write_text(pattern.sub(lambda m: f"{m.group(1)}{value!r}", text, count=1))


def run(workdir: Path, configfile: str, *targets: str) -> tuple[float, str]:
    t = time.perf_counter()
    proc = subprocess.run([*SNAKEMAKE, "--cores", "2", "--configfile", configfile, "--", *targets],
                          cwd=workdir, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if proc.returncode:
        raise SystemExit(proc.stderr[-3000:])
    return wall, proc.stdout + proc.stderr


def jobs_run(log: str, results: Path, since: float) -> list[dict]:
    """Rules of the jobs that ran, with the wall and CPU time [s] of their benchmark records."""
    rules = re.findall(r"\(Rule: (\w+)\)", log)
    rows = []
    for tsv in results.rglob("benchmarks/*.tsv"):
        if tsv.stat().st_mtime >= since:
            t = pd.read_csv(tsv, sep="\t").iloc[-1]
            rows.append({"rule": tsv.stem, "s": float(t["s"]), "cpu_s": float(t["cpu_time"]),
                         "mean_load": float(t["mean_load"])})
    assert len(rows) == len(rules), (rows, rules)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/axlewhine_design_loop"))
    parser.add_argument("--tiny", action="store_true", help="the tiny ch6_design configuration")
    parser.add_argument("--configfile", default="config/config.yaml")
    parser.add_argument("--study", default="ch6_design")
    parser.add_argument("--case", default="case1")
    parser.add_argument("--values", type=float, nargs="+", default=[1.1, 1.2, 0.992])
    args = parser.parse_args()
    args.workdir.mkdir(parents=True, exist_ok=True)
    scratch_copy(args.workdir)
    if args.tiny:
        args.configfile = make_tiny(args.workdir, args.study)
    config = yaml.safe_load((args.workdir / args.configfile).read_text())
    results = args.workdir / config.get("run", {}).get("results", "results")
    target = f"{results.name}/{args.study}/{args.case}/acoustics/sound_power.json"
    first, _ = run(args.workdir, args.configfile, target)
    steps = []
    for value in args.values:
        set_inertia(args.workdir / "config/studies" / f"{args.study}.yaml", args.case, value)
        since = time.time()
        wall, log = run(args.workdir, args.configfile, target)
        jobs = jobs_run(log, results, since)
        steps.append({"bending_inertia": value, "wall_s": wall, "jobs": len(jobs),
                      "sum_of_job_wall_times_s": sum(j["s"] for j in jobs),
                      "sum_of_job_cpu_times_s": sum(j["cpu_s"] for j in jobs), "job_times": jobs})
        print(f"bending_inertia {value}: {wall:.1f} s to sound power over {len(jobs)} jobs")
    write_result("bench_design_loop", {
        "configfile": args.configfile, "tiny": args.tiny, "study": args.study, "case": args.case, "target": target,
        "target_s": 5.0, "initial_run_s": first, "steps": steps,
        "best_wall_s": min(s["wall_s"] for s in steps)}, echo=False)


if __name__ == "__main__":
    main()
