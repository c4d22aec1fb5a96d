"""The Snakemake workflow: every study resolves, lint is clean, bad config stops early, and the
test configuration runs end to end."""

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from workflow_runs import job_counts, rule_threads, run_test_config

from axlewhine.case.loading import load_study

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile")]
ALL_STUDIES = sorted(p.stem for p in (ROOT / "config/studies").glob("*.yaml"))


def run(args, workdir, check=True):
    proc = subprocess.run([*SNAKEMAKE, "-d", str(workdir), *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=1200)
    if check and proc.returncode != 0:
        raise AssertionError(proc.stdout[-3000:] + proc.stderr[-3000:])
    return proc


def config_file(tmp_path, overrides):
    path = tmp_path / "override.yaml"
    path.write_text(yaml.safe_dump(overrides))
    return str(path)


def test_dry_run_resolves_every_study(tmp_path):
    cfg = config_file(tmp_path, {"run": {"studies": ALL_STUDIES}})
    out = run(["-n", "--configfile", cfg], tmp_path / "wd").stdout
    for study in ALL_STUDIES:
        assert f"results/{study}/summary.csv" in out
        if "dynamics" in load_study(ROOT / "config/studies" / f"{study}.yaml").figures:
            assert f"results/{study}/figures/dte_dmf.png" in out


def test_lint_is_clean(tmp_path):
    proc = run(["--lint"], tmp_path / "wd")
    assert "Congratulations, your workflow is in a good condition" in proc.stdout + proc.stderr
    assert "Lints for" not in proc.stdout + proc.stderr


@pytest.mark.parametrize("overrides,message", [
    ({"system": {"pinion": {"mass": -1.0}}}, "system.pinion.mass"),
    ({"run": {"studies": ["no_such_study"]}}, "unknown study 'no_such_study'"),
    ({"dynamics": {"n_frequencies": "many"}}, "dynamics.n_frequencies"),
])
def test_bad_config_stops_before_any_job_naming_the_key(tmp_path, overrides, message):
    proc = run(["-n", "--configfile", config_file(tmp_path, overrides)], tmp_path / "wd",
               check=False)
    assert proc.returncode != 0
    assert message in proc.stdout + proc.stderr
    assert not (tmp_path / "wd" / "results").exists()


def test_test_config_runs_end_to_end(tiny_run):
    wd = tiny_run
    # only under its own folder (run.results), never over a full reproduction's results/
    assert (wd / "results_test").is_dir() and not (wd / "results").exists()
    results = wd / "results_test" / "ch6_pinion_inertia"
    for name in ("modal_frequencies", "mode_shapes", "strain_energy", "dte_dmf",
                 "support_forces", "nonlinear_dmf"):
        for ext in ("png", "pdf", "csv"):
            assert (results / "figures" / f"{name}.{ext}").stat().st_size > 0
    modes = pd.read_csv(results / "inertia_0p5" / "dynamics" / "modes.csv")
    assert modes["frequency_hz"].iloc[0] < 1e-3 and modes["frequency_hz"].iloc[1] > 1.0
    lti = pd.read_csv(results / "inertia_0p5" / "dynamics" / "lti_response.csv")
    assert np.isfinite(lti["dmf_order1_N"]).all() and (lti["dmf_order1_N"] > 0).all()
    params = yaml.safe_load((results / "inertia_0p25" / "params.json").read_text())
    assert params["system"]["pinion"]["bending_inertia"] == 0.25
    # the scorecard: every criterion with a verdict (this study's evidence only; others none)
    from axlewhine.findings import CRITERIA, VERDICTS
    scorecard = pd.read_csv(wd / "results_test" / "findings.csv")
    assert len(scorecard) == len(CRITERIA) and scorecard["verdict"].isin(VERDICTS).all()
    assert (scorecard[scorecard["study"] == "ch2"]["verdict"] == "no evidence").all()
    # nothing is left to do: a second run is a no-op
    assert "Nothing to be done" in run_test_config(wd, "-n")


def test_every_job_s_blas_pool_has_its_rule_s_threads(tiny_run):
    # Snakemake's OMP/OPENBLAS/MKL_NUM_THREADS reach the job; runlog logs the pools it got: numba's
    # (sized from OMP_NUM_THREADS) always, OpenBLAS where the job has loaded it (a job that imports
    # no numpy, such as the case record, has no BLAS pool)
    threads = rule_threads()
    logs = sorted((tiny_run / "results_test").rglob("logs/*.log"))
    with_blas = 0
    for log in logs:
        pools = re.search(r"thread pools: (.*)$", log.read_text(), re.M)
        assert pools, f"{log} logs no thread pools"
        rule = max((r for r in threads if log.stem.startswith(r)), key=len)  # band{b} etc. after
        sizes = dict(pool.rsplit(" ", 1) for pool in pools[1].split(", "))
        assert sizes["numba"] == str(threads[rule]), (log, pools[1])
        if "openblas" in sizes:
            assert sizes["openblas"] == str(threads[rule]), (log, pools[1])
            with_blas += 1
    assert with_blas > 10


def test_editing_one_case_reruns_only_that_case(tiny_run):
    wd = tiny_run
    study = wd / "config/studies/ch6_pinion_inertia.yaml"
    text = study.read_text()
    study.write_text(text.replace("bending_inertia: 1.0}", "bending_inertia: 1.2}"))
    try:
        out = run_test_config(wd, "-n")
    finally:
        study.write_text(text)
    jobs = job_counts(out)
    # the edited case's record, dynamics and bearing forces, the study's figures and summaries,
    # the findings scorecard; not its mesh model, shaft-bearing model or any other case
    assert jobs == {"all": 1, "case_params": 1, "dynamics_modes": 1, "dynamics_lti": 1,
                    "dynamics_nonlinear": 1, "bearing_forces": 1, "dynamics_figures": 1,
                    "study_summary": 1, "summary": 1, "findings": 1, "total": 10}, out[-2000:]
    outputs = [line for line in out.splitlines() if line.strip().startswith("output:")]
    assert outputs and all("inertia_1p0" in line or "/figures/" in line or "summary.csv" in line
                           or "findings.csv" in line for line in outputs)


def test_a_killed_job_leaves_nothing_a_rerun_trusts(tmp_path):
    """SIGKILL the whole run in the middle of a long nonlinear job: its output must not exist (the
    scripts write to a temporary file and rename), the left lock must stop a blind rerun, and
    `--unlock` then `--rerun-incomplete` must complete the job."""
    import os
    import signal
    import time

    wd = tmp_path / "wd"
    cfg = config_file(tmp_path, {"run": {"studies": ["ch6_pinion_inertia"]}, "dynamics": {
        "n_frequencies": 50, "nonlinear": {"mesh_cycles": 3000, "settle_cycles": 100, "steps_per_cycle": 256,
                                    "steady_state": "time_integration"}}})
    target = "results/ch6_pinion_inertia/inertia_0p5/dynamics/nonlinear_response.npz"
    job_log = wd / "results/ch6_pinion_inertia/inertia_0p5/logs/dynamics_nonlinear.log"
    proc = subprocess.Popen([*SNAKEMAKE, target, "-d", str(wd), "--cores", "1", "--configfile", cfg],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 300
    while not job_log.exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
    time.sleep(3.0)
    assert proc.poll() is None, "the nonlinear job ended before it could be killed; lengthen it"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (wd / target).exists()
    assert not list((wd / target).parent.glob("nonlinear_response*")), "a partial output file survived"
    locked = run([target, "--cores", "2", "--configfile", cfg], wd, check=False)
    assert locked.returncode != 0 and "--unlock" in locked.stdout + locked.stderr
    run(["--unlock", "--configfile", cfg], wd)
    # the rerun may be short: what matters is that the killed job is redone, not its length
    short = config_file(tmp_path, {"run": {"studies": ["ch6_pinion_inertia"], "results": "results"},
                                   "dynamics": {"n_frequencies": 50}})
    rerun = run([target, "--cores", "2", "--rerun-incomplete", "--configfile",
                 str(ROOT / "config/test/config.yaml"), short], wd)
    assert "dynamics_nonlinear" in rerun.stdout + rerun.stderr
    data = np.load(wd / target)
    assert all(np.isfinite(data[k]).all() for k in data.files if np.issubdtype(data[k].dtype, np.number))
