"""Helpers of the workflow tests: a private copy of the workflow, the job counts of a dry run."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def private_copy(dest: Path) -> Path:
    """Copy the workflow sources to ``dest`` so a test can edit its study files; the Snakefile path."""
    for item in ("Snakefile", "workflow", "profiles", "config", "scripts"):
        src = ROOT / item
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / item)
    return dest / "Snakefile"


def job_counts(out: str) -> dict[str, int]:
    """Rule name -> job count (and "total") from the output of ``snakemake -n``."""
    table = out[out.rindex("Job stats:"):]
    table = table[: table.index("Reasons:")] if "Reasons:" in table else table
    return {line.split()[0]: int(line.split()[1]) for line in table.splitlines()
            if len(line.split()) == 2 and line.split()[1].isdigit()}


def run_test_config(wd: Path, *args: str, configs=()) -> str:
    """Snakemake in the private copy ``wd`` (its Snakefile, its package copy wd/src) on the test
    configuration and the extra config files ``configs``; its output (asserting success)."""
    env = {**os.environ, "PYTHONPATH": str(wd / "src")}
    files = [str(ROOT / "config/test/config.yaml"), *map(str, configs)]
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(wd / "Snakefile"), "-d",
                           str(wd), "--configfile", *files, *args], capture_output=True,
                          text=True, cwd=wd, env=env, timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout + proc.stderr
