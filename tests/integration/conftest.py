"""Shared fixtures of the workflow tests: one complete run of the test configuration, and copies
of it for the tests that change it."""

import shutil

import pytest
from workflow_runs import ROOT, private_copy, run_test_config


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """The test configuration run once to completion in a private copy of the workflow and of
    the package (the jobs import the copy through PYTHONPATH), for every test that reads its
    results or dry-runs an edit on it; each such test undoes its edits."""
    wd = tmp_path_factory.mktemp("tiny_run")
    private_copy(wd)
    shutil.copytree(ROOT / "src", wd / "src", ignore=shutil.ignore_patterns("*.egg-info", "__pycache__"))
    run_test_config(wd, "--cores", "2")
    return wd


@pytest.fixture
def tiny_copy(tiny_run, tmp_path):
    """A copy of the session's finished run of the test configuration (its workflow, package,
    results and Snakemake's records, mtimes kept), for a test that breaks, edits or extends it
    instead of running the test configuration again."""
    wd = tmp_path / "wd"
    shutil.copytree(tiny_run, wd, symlinks=True)
    return wd
