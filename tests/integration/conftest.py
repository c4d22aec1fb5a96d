"""Shared fixtures of the workflow tests: one complete run of the test configuration per session
(shared by the pytest-xdist workers), a worker's own copy of it for the tests that read it or
dry-run an edit on it, and fresh copies for the tests that change it."""

import fcntl
import shutil

import pytest
from workflow_runs import AUDIT, ROOT, private_copy, run_test_config, session_folder


@pytest.fixture(scope="session")
def tiny_finished(tmp_path_factory):
    """The test configuration run once to completion in a private copy of the workflow and of
    the package (the jobs import the copy through PYTHONPATH), by the first worker that asks;
    the others wait for it (a file lock). Each job's imports are recorded in its folder AUDIT
    (workflow_runs.audit_env). Never edited: tests copy it."""
    shared = session_folder(tmp_path_factory)
    wd, done, failed = (shared / f"tiny_finished{end}" for end in ("", ".done", ".failed"))
    with open(shared / "tiny_finished.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if failed.exists():
            pytest.fail(f"the session's run of the test configuration failed:\n{failed.read_text()}")
        if not done.exists():
            wd.mkdir()
            private_copy(wd)
            shutil.copytree(ROOT / "src", wd / "src", ignore=shutil.ignore_patterns("*.egg-info", "__pycache__"))
            try:
                run_test_config(wd, "--cores", "2", audit=wd / AUDIT)
            except AssertionError as err:
                failed.write_text(str(err))
                raise
            done.touch()
    return wd


@pytest.fixture(scope="session")
def tiny_run(tiny_finished, tmp_path_factory):
    """This worker's copy of the session's finished run (mtimes kept), for every test that reads
    its results or dry-runs an edit on it; each such test undoes its edits (tests/conftest.py
    keeps them on one worker)."""
    wd = tmp_path_factory.mktemp("tiny_run")
    shutil.copytree(tiny_finished, wd, symlinks=True, dirs_exist_ok=True)
    return wd


@pytest.fixture
def tiny_copy(tiny_finished, tmp_path):
    """A copy of the session's finished run of the test configuration (its workflow, package,
    results and Snakemake's records, mtimes kept), for a test that breaks, edits or extends it
    instead of running the test configuration again."""
    wd = tmp_path / "wd"
    shutil.copytree(tiny_finished, wd, symlinks=True)
    return wd
