"""The workflow used as a Snakemake module by a project of its own, as snakedeploy lays it out:
``workflow/Snakefile`` with a ``module`` directive, the project's own ``config/`` and studies.
The module finds its schema, scripts, report captions and default studies through its own
folder, never through the working directory."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from axlewhine.case.loading import load_yaml, merge

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow

PROJECT_SNAKEFILE = f"""configfile: "config/config.yaml"


module axlewhine:
    snakefile:
        "{ROOT / 'Snakefile'}"
    config:
        config


use rule * from axlewhine
"""


def project(tmp_path, case_overrides):
    """A project with its own config (the baseline and the test settings) and one study."""
    (tmp_path / "workflow").mkdir()
    (tmp_path / "workflow/Snakefile").write_text(PROJECT_SNAKEFILE)
    config = merge(load_yaml(ROOT / "config/config.yaml"), load_yaml(ROOT / "config/test/config.yaml"))
    config["run"] = {"studies": ["my_axle"], "study_dir": "config/studies"}
    (tmp_path / "config/studies").mkdir(parents=True)
    (tmp_path / "config/config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    (tmp_path / "config/studies/my_axle.yaml").write_text(yaml.safe_dump(
        {"description": "a user's own study", "cases": case_overrides}))
    return tmp_path


def snakemake(wd, *args):
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=wd, capture_output=True,
                          text=True, timeout=900)


def test_a_project_runs_its_own_study_through_the_module(tmp_path):
    wd = project(tmp_path, {"light": {"system": {"pinion": {"mass": 20.0}}},
                            "heavy": {"system": {"pinion": {"mass": 30.0}}}})
    proc = snakemake(wd, "--cores", "2")
    assert proc.returncode == 0, proc.stderr[-3000:]
    results = wd / "results/my_axle"
    for name in ("modal_frequencies", "dte_dmf", "bearing_forces"):
        assert (results / "figures" / f"{name}.png").stat().st_size > 0
    params = yaml.safe_load((results / "heavy/params.json").read_text())
    assert params["system"]["pinion"]["mass"] == 30.0
    assert (results / "light/logs/dynamics_lti.log").is_file()
    # nothing of the run lands in the module's own folder
    assert not (ROOT / "results/my_axle").exists()
    again = snakemake(wd, "-n")
    assert "Nothing to be done" in again.stdout + again.stderr


def test_a_bad_key_in_the_projects_study_stops_before_any_job(tmp_path):
    wd = project(tmp_path, {"c": {"system": {"pinion": {"masss": 20.0}}}})
    proc = snakemake(wd, "-n")
    assert proc.returncode != 0
    assert "system.pinion.masss" in proc.stdout + proc.stderr
    assert not (wd / "results").exists()
