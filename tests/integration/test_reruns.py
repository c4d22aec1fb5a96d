"""Exact reruns: an edit reruns exactly the jobs whose stage reads it, in config and in code.

The test configuration runs once (the session's ``tiny_run``) in a private copy of the workflow
and of the package (the jobs import the copy through PYTHONPATH); then each edit is made, the dry
run's jobs counted, and the edit undone.
"""

import pytest
import yaml
from workflow_runs import job_counts, run_test_config

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def workdir(tiny_run):
    return tiny_run


def snakemake(wd, *args, configs=()):
    return run_test_config(wd, *args, configs=configs)


def dry_run(wd, configs=()):
    out = snakemake(wd, "-n", configs=configs)
    return {} if "Nothing to be done" in out else job_counts(out)


def jobs_after_editing(wd, module):
    """The dry run's jobs with a comment appended to a package module of the copy (undone
    after)."""
    path = wd / "src" / "axlewhine" / module
    text = path.read_text()
    path.write_text(text + "\n# an edit\n")
    try:
        return dry_run(wd)
    finally:
        path.write_text(text)


def override(wd, name, data):
    path = wd / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return [path]


def test_the_run_is_complete(workdir):
    assert dry_run(workdir) == {}


def test_editing_the_bearing_model_reruns_the_bearing_jobs_and_their_dependants(workdir):
    # the shaft-bearing models and the layout fit, the dynamics on their K_SB (this study's
    # supports) and the bearing forces read from them, the figure, the summaries (the study's
    # and the whole) and the scorecard; not the mesh model
    assert jobs_after_editing(workdir, "bearings/tapered_roller.py") == {
        "shaft_bearing": 3, "support_fit": 1, "dynamics_modes": 3, "dynamics_lti": 3,
        "dynamics_nonlinear": 3, "bearing_forces": 3, "dynamics_figures": 1, "study_summary": 1,
        "summary": 1, "findings": 1, "all": 1, "total": 21}
    assert dry_run(workdir) == {}


def test_editing_a_module_no_stage_of_the_run_imports_reruns_nothing(workdir):
    assert jobs_after_editing(workdir, "gears/tca.py") == {}


def test_editing_the_nonlinear_integrator_reruns_only_the_nonlinear_chain(workdir):
    assert jobs_after_editing(workdir, "dynamics/nonlinear.py") == {
        "dynamics_nonlinear": 3, "dynamics_figures": 1, "findings": 1, "all": 1, "total": 6}


def test_editing_gear_set_b_reruns_no_gear_set_a_job(workdir):
    configs = override(workdir, "set_b", {"gear_sets": {"B": {"offset": 0.01, "pinion": {"teeth": 13}}}})
    assert dry_run(workdir, configs) == {}


def test_editing_the_nonlinear_settings_reruns_only_the_nonlinear_chain(workdir):
    # and each case's parameter record, which holds every key the case uses
    configs = override(workdir, "nonlinear", {"dynamics": {"nonlinear": {"mesh_cycles": 14}}})
    assert dry_run(workdir, configs) == {"case_params": 3, "dynamics_nonlinear": 3,
                                         "dynamics_figures": 1, "findings": 1, "all": 1,
                                         "total": 9}


def test_editing_the_sweep_reruns_the_linear_chain_not_the_modes(workdir):
    configs = override(workdir, "sweep", {"dynamics": {"n_frequencies": 250}})
    assert dry_run(workdir, configs) == {"case_params": 3, "dynamics_lti": 3,
                                         "bearing_forces": 3, "dynamics_figures": 1,
                                         "study_summary": 1, "summary": 1, "findings": 1,
                                         "all": 1, "total": 14}
