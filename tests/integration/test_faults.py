"""Faults and recovery of the workflow on the test configuration, in a private copy: a run killed
during a long job and during a many-output job resumes with README's command and redoes no
finished job; a corrupt intermediate (new or old mtime) is named with its rule and rebuilt by
the plain command; an unwritable folder is named; a second instance refuses to start."""

import os
import signal
import subprocess
import sys
import time
from base64 import urlsafe_b64decode
from pathlib import Path

import numpy as np
import pytest
from workflow_runs import ROOT

CONFIG = ["--configfile", str(ROOT / "config/test/config.yaml")]
CASE = Path("results_test/ch6_pinion_inertia/inertia_0p5")
LTI = CASE / "dynamics/lti_response.npz"
FIGURES = Path("results_test/ch6_pinion_inertia/figures")


def snakemake(wd: Path, *args: str) -> list[str]:
    return [sys.executable, "-m", "snakemake", "-s", str(wd / "Snakefile"), "-d", str(wd), *args]


def run(wd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(snakemake(wd, *args), cwd=wd, capture_output=True, text=True, timeout=600)


def resume(wd: Path, config: list[str]) -> subprocess.CompletedProcess:
    """README's resume command: ``snakemake --unlock`` then the same run (the workflow profile
    reruns the incomplete jobs)."""
    unlock = run(wd, "--unlock", *config)
    assert unlock.returncode == 0, unlock.stderr[-2000:]
    return run(wd, "--cores", "2", *config)


def results(wd: Path) -> dict[Path, int]:
    """Result file -> mtime [ns]; logs, benchmark records and temporary files left out."""
    return {p.relative_to(wd): p.stat().st_mtime_ns for p in (wd / "results_test").rglob("*")
            if p.is_file() and not p.name.startswith(".")
            and not {"logs", "benchmarks"} & set(p.relative_to(wd).parts)}


def to_make(wd: Path, config: list[str]) -> set[Path]:
    """The outputs a run would make now (those of the jobs ``snakemake -n`` lists)."""
    dry = run(wd, "-n", *config)
    assert dry.returncode == 0, dry.stderr[-2000:]
    return {Path(f.strip()) for line in dry.stdout.splitlines() if line.strip().startswith("output:")
            for f in line.split(":", 1)[1].split(",")}


def incomplete(wd: Path) -> set[Path]:
    """Outputs Snakemake marked incomplete (its jobs were running)."""
    root = wd / ".snakemake/incomplete"
    return {Path(urlsafe_b64decode(p.name).decode()) for p in root.rglob("*") if p.is_file()}


def written_since(log: Path, since_ns: int) -> bool:
    """Whether ``log`` was written at or after ``since_ns`` [ns since the epoch]."""
    return log.exists() and log.stat().st_mtime_ns >= since_ns


def kill_during(proc: subprocess.Popen, log: Path, after: float, since_ns: int) -> None:
    """SIGKILL the run's process group ``after`` seconds into the job that writes ``log`` (anew:
    at or after ``since_ns`` [ns since the epoch], when the run was started)."""
    deadline = time.monotonic() + 300
    while not written_since(log, since_ns) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(after)
    assert proc.poll() is None, f"the run ended before {log.name}'s job could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def truncate(path: Path, keep_mtime: bool) -> None:
    st = path.stat()
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    if keep_mtime:
        os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


@pytest.mark.slow
def test_killed_twice_then_resumed_redoes_no_finished_job(tiny_copy):
    """On the finished test run, made long in its dynamics_nonlinear jobs (which alone that edit
    reruns, with all made from them): kill during one; unlock and rerun, and kill that run during
    dynamics_figures (21 outputs written one after the other); resume: the run completes, every
    result finished before a kill (one the edit leaves up to date, or one rewritten since the
    edit) keeps its mtime, no temporary file is left."""
    wd = tiny_copy
    test_config = (ROOT / "config/test/config.yaml").read_text()
    # long only by time integration (shooting takes a few mesh periods whatever mesh_cycles is)
    (wd / "config/test/config.yaml").write_text(test_config.replace(
        "mesh_cycles: 12", "mesh_cycles: 300\n    steady_state: time_integration"))
    config = ["--configfile", str(wd / "config/test/config.yaml")]
    edited = results(wd)
    outdated = to_make(wd, config)
    assert outdated and outdated < set(edited), "the edit should rerun some of the finished jobs"
    finished = {p: t for p, t in edited.items() if p not in outdated}
    for log, after in ((CASE / "logs/dynamics_nonlinear.log", 1.0),
                       (FIGURES.parent / "logs/dynamics_figures.log", 3.0)):
        started_ns = time.time_ns()
        proc = subprocess.Popen(snakemake(wd, "--cores", "2", *config), cwd=wd,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        kill_during(proc, wd / log, after, started_ns)
        running = incomplete(wd)
        assert running, "no job was running at the kill"
        now = results(wd)
        assert {p: now.get(p) for p in finished} == finished
        finished.update({p: t for p, t in now.items() if p not in running and t != edited.get(p)})
        blind = run(wd, "--cores", "2", *config)
        assert blind.returncode != 0 and "--unlock" in blind.stdout + blind.stderr
        assert run(wd, "--unlock", *config).returncode == 0
    assert {p.suffix for p in running} >= {".png", ".pdf", ".csv"}
    again = resume(wd, config)
    assert again.returncode == 0, again.stderr[-3000:]
    now = results(wd)
    assert {p: now.get(p) for p in finished} == finished
    assert len(list((wd / FIGURES).glob("*.png"))) == 7
    assert not list((wd / "results_test").rglob(".*")), "a temporary file was left"
    assert "Nothing to be done" in run(wd, "-n", *config).stdout


@pytest.mark.slow
@pytest.mark.parametrize("keep_mtime", [False, True], ids=["new_mtime", "old_mtime"])
def test_corrupt_intermediate_is_named_and_rebuilt(tiny_copy, keep_mtime):
    """A truncated lti_response.npz: with a new mtime its reader fails naming the file and the
    rule, and the plain command then rebuilds it and all made from it. With its old mtime
    Snakemake cannot see it; forcing its rule file (README) rebuilds it the same way."""
    wd = tiny_copy
    before = results(wd)
    truncate(wd / LTI, keep_mtime)
    if keep_mtime:
        assert "Nothing to be done" in run(wd, "-n", *CONFIG).stdout
        failed = run(wd, "--cores", "2", "--forcerun", str(CASE / "bearings/dynamic_bearing_forces.npz"), *CONFIG)
    else:
        failed = run(wd, "--cores", "2", *CONFIG)
    assert failed.returncode != 0
    last = (wd / CASE / "logs/bearing_forces.log").read_text().strip().splitlines()[-1]
    assert f"FAILED: UnreadableFileError: {LTI} is unreadable (BadZipFile" in last
    assert "it is made by rule dynamics_lti" in last
    assert f"{LTI} is unreadable" in failed.stdout + failed.stderr  # show-failed-logs
    assert not (wd / "results_test/summary.csv").exists()  # nothing claims the removed results

    again = run(wd, "--cores", "2", *CONFIG)
    assert again.returncode == 0, again.stderr[-3000:]
    with np.load(wd / LTI) as data:
        assert np.isfinite(data["dmf"]).all()
    now = results(wd)
    assert set(now) == set(before)
    assert now[Path("results_test/summary.csv")] > now[LTI]
    other = Path("results_test/ch6_pinion_inertia/inertia_1p0/dynamics/lti_response.npz")
    assert now[other] == before[other]
    assert "Nothing to be done" in run(wd, "-n", *CONFIG).stdout


def unwritable(folder: Path, on: bool) -> None:
    """Make ``folder`` unwritable: read-only mode, or for root (who writes there regardless) the
    immutable attribute."""
    if os.geteuid() != 0:
        folder.chmod(0o555 if on else 0o755)
        return
    proc = subprocess.run(["chattr", "+i" if on else "-i", str(folder)], capture_output=True)
    if proc.returncode != 0:
        pytest.skip(f"running as root and chattr fails: {proc.stderr!r}")


@pytest.mark.slow
def test_unwritable_results_folder_is_named(tiny_copy):
    wd = tiny_copy
    folder = wd / LTI.parent
    for p in folder.glob("lti_response.*"):
        p.unlink()
    unwritable(folder, True)
    try:
        failed = run(wd, "--cores", "2", str(LTI), *CONFIG)
    finally:
        unwritable(folder, False)
    assert failed.returncode != 0
    last = (wd / CASE / "logs/dynamics_lti.log").read_text().strip().splitlines()[-1]
    assert f"cannot write lti_response.npz in the folder {LTI.parent}" in last
    assert last.startswith("FAILED: ") or " FAILED: " in last
    assert run(wd, "--cores", "2", *CONFIG).returncode == 0
    assert (wd / LTI).exists() and (wd / "results_test/summary.csv").exists()


@pytest.mark.slow
def test_second_instance_refuses_and_the_first_finishes(tiny_copy):
    """On the finished test run, the first instance reruns the dynamics_lti and
    dynamics_nonlinear jobs and all made from them (13 jobs, 4 deep: a few times the second's DAG
    build); a second one started once the first holds the lock refuses, and the first finishes.
    Snakemake takes its lock after building the DAG, so the second refuses at the lock or, when
    the first has meanwhile removed an output it is about to remake (a loaded machine), at the
    DAG build, naming a concurrent process (seen once in session 13's test run)."""
    wd = tiny_copy
    rerun = ("--forcerun", "dynamics_lti", "dynamics_nonlinear")
    first = subprocess.Popen(snakemake(wd, "--cores", "2", *rerun, *CONFIG),
                             cwd=wd, text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             start_new_session=True)
    deadline = time.monotonic() + 120
    while not list((wd / ".snakemake/locks").glob("*")) and time.monotonic() < deadline:
        time.sleep(0.05)
    second = run(wd, "--cores", "2", *CONFIG)
    out, _ = first.communicate(timeout=600)
    assert second.returncode != 0
    said = second.stdout + second.stderr
    assert "Directory cannot be locked" in said or "a concurrent process has deleted it" in said, said[-3000:]
    assert first.returncode == 0, out[-3000:]
    assert "Nothing to be done" in run(wd, "-n", *CONFIG).stdout
    for npz in (wd / "results_test").rglob("*.npz"):
        with np.load(npz) as data:
            assert all(data[k].size >= 0 for k in data.files)
