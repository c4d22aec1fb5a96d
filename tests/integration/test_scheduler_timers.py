"""Snakemake's scheduler with and without :func:`axlewhine.scheduler_wakeups.coalesce`, on a DAG
that keeps jobs waiting for cores (60 jobs of 0.1 s on 2 cores): without it the main process
piles up one wake-up timer chain per finished job (a thread each), with it a handful of
threads, and the same jobs all run, also under a tight job-rate limit (the limiter still holds jobs back)."""

import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from workflow_runs import PEAK_THREADS, peak_threads

ROOT = Path(__file__).resolve().parents[2]
SNAKEFILE = """
if config["coalesce"]:
    from axlewhine.scheduler_wakeups import coalesce
    assert coalesce()

rule all:
    input: expand("out/{i}.txt", i=range(config["count"]))

rule one:
    output: "out/{i}.txt"
    shell: "sleep 0.1; touch {output}"
"""


def run(wd: Path, coalesced: bool, count: int, *args: str) -> tuple[int, str]:
    """Run the DAG of ``count`` jobs in ``wd``: the main process's largest thread count, and
    Snakemake's output."""
    (wd / "Snakefile").write_text(SNAKEFILE)
    proc = subprocess.Popen(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--scheduler", "greedy", *args,
         "--config", f"coalesce={int(coalesced)}", f"count={count}"],
        cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with ThreadPoolExecutor(1) as pool:
        peak = pool.submit(peak_threads, proc.pid)
        out = proc.communicate(timeout=120)[0]
    peak = peak.result()
    assert proc.returncode == 0, out[-3000:]
    assert len(list((wd / "out").glob("*.txt"))) == count
    return peak, out


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads /proc")
def test_one_pending_wakeup_instead_of_a_timer_chain_per_job(tmp_path):
    plain, coalesced = tmp_path / "plain", tmp_path / "coalesced"
    plain.mkdir(), coalesced.mkdir()
    without, _ = run(plain, False, 60)
    with_, _ = run(coalesced, True, 60)
    assert with_ <= 10, f"{with_} threads with one pending wake-up"
    assert without >= 25, (f"Snakemake's scheduler no longer piles up timers ({without} threads): "
                           "axlewhine.scheduler_wakeups may be removed")


def test_the_workflow_keeps_one_pending_wakeup(tiny_run):
    """The workflow's Snakefile coalesces the wake-ups: its run of the test configuration (30 jobs)
    peaked at 10 threads, and at 27 with the call taken out (measured once, session 12)."""
    assert int((tiny_run / PEAK_THREADS).read_text()) <= 16


def test_the_rate_limiter_still_limits(tmp_path):
    _, out = run(tmp_path, True, 4, "--max-jobs-per-timespan", "2/1s")
    assert "Job rate limit reached" in out
