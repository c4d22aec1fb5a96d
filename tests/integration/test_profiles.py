"""The workflow profile (profiles/default) is loaded by the README's plain commands, from the
repository and from elsewhere with -s, and leaves the SLURM profile's settings as they were."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SETTINGS = ("cores", "jobs", "executor", "rerun_incomplete", "show_failed_logs", "latency_wait")


def parsed(argv, cwd):
    """The settings Snakemake's command line parser gives ``argv`` (profiles applied) in ``cwd``."""
    code = ("import json, sys\nfrom snakemake.cli import parse_args\n"
            f"_, a = parse_args({argv!r})\n"
            f"print(json.dumps({{k: getattr(a, k) for k in {SETTINGS!r}}}))")
    proc = subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True,
                          check=True, timeout=60)
    return json.loads(proc.stdout.splitlines()[-1]), proc.stderr


@pytest.mark.parametrize("where", ["repository", "elsewhere"])
def test_plain_command_loads_the_default_profile(tmp_path, where):
    cwd, argv = (ROOT, []) if where == "repository" else (tmp_path, ["-s", str(ROOT / "Snakefile")])
    args, err = parsed([*argv, "--cores", "2", "--configfile", "config/test/config.yaml"], cwd)
    assert "workflow specific profile" in err and "profiles/default" in err
    assert args["rerun_incomplete"] and args["show_failed_logs"] and args["cores"] == 2


def test_slurm_profile_keeps_its_settings_beside_the_workflow_profile():
    pytest.importorskip("snakemake_executor_plugin_slurm")
    args, err = parsed(["--profile", str(ROOT / "workflow/profiles/slurm")], ROOT)
    assert "workflow/profiles/slurm" in err
    # no cores from the workflow profile: they would cap the cluster jobs' threads
    assert args == {"cores": None, "jobs": 50, "executor": "slurm", "rerun_incomplete": True,
                    "show_failed_logs": True, "latency_wait": 60}


def dry_run_memory(*args):
    """The mem_mb a dry run of the test configuration gives a shaft_cb job declaring 20 GB."""
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "-F", "--cores", "2",
                           "--configfile", "config/test/config.yaml",
                           "--set-resources", "shaft_cb:mem_mb=20000", *args],
                          cwd=ROOT, capture_output=True, text=True, check=True, timeout=120)
    job = proc.stdout[proc.stdout.index("rule shaft_cb:"):]
    return int(job.split("mem_mb=")[1].split(",")[0])


def test_local_jobs_hold_at_most_the_configured_memory_together():
    """run.local_memory_mb (8000) is the run's mem_mb on this machine: a job declaring more is
    scaled down to it (and so runs alone); Snakemake's --resources mem_mb overrides it."""
    assert dry_run_memory() == 8000
    assert dry_run_memory("--resources", "mem_mb=30000") == 20000
