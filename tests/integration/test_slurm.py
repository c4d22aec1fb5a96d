"""The test configuration runs through the SLURM profile on a real single-node SLURM cluster
started on this machine (see slurm_cluster.py); skipped, with the cause, where SLURM cannot
start here. Its study keeps one case: what is checked is the executor (every job submitted,
accounted and finished). The plugin polls 40 s after a job ends, which would set the run's wall
by the depth of the DAG's cluster jobs; Snakemake runs here through snakemake_polling.py, which
caps the plugin's poll interval at ``--seconds-between-status-checks`` (2 s)."""

import re
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest
import yaml
from slurm_cluster import ClusterUnavailable, single_node_cluster

ROOT = Path(__file__).resolve().parents[2]
STUDY, CASE = "ch6_pinion_inertia", "inertia_0p5"
LOCAL_RULES = ("all", "study_summary", "summary", "findings")  # Snakefile's localrules
CLUSTER_RULES = ("case_params", "mesh_model", "shaft_cb", "shaft_bearing", "support_fit", "dynamics_modes",
                 "dynamics_lti", "dynamics_nonlinear", "bearing_forces", "dynamics_figures")
FIGURES = ("modal_frequencies", "mode_shapes", "strain_energy", "dte_dmf", "support_forces",
           "nonlinear_dmf")


@pytest.fixture
def cluster(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm",
                        reason="snakemake-executor-plugin-slurm is not installed")
    try:
        with single_node_cluster(tmp_path / "slurm") as running:
            yield running
    except ClusterUnavailable as err:
        pytest.skip(f"cannot start a single-node SLURM cluster here: {err}")


def one_case_config(folder: Path) -> Path:
    """A config file whose study folder holds the test configuration's study with CASE alone."""
    study = yaml.safe_load((ROOT / f"config/studies/{STUDY}.yaml").read_text())
    study["cases"] = {CASE: study["cases"][CASE]}
    (folder / "studies").mkdir(parents=True)
    (folder / f"studies/{STUDY}.yaml").write_text(yaml.safe_dump(study))
    (folder / "one_case.yaml").write_text(yaml.safe_dump({"run": {"study_dir": str(folder / "studies")}}))
    return folder / "one_case.yaml"


def job_stats(log: str) -> Counter:
    """Rule -> job count from the 'Job stats' table Snakemake prints before running."""
    table = log.split("Job stats:", 1)[1].split("total", 1)[0]
    return Counter({m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", table, re.M)})


@pytest.mark.slow
def test_test_config_runs_through_the_slurm_profile(cluster, tmp_path):
    wd = tmp_path / "wd"
    start = time.monotonic()
    proc = subprocess.run(
        [sys.executable, str(Path(__file__).with_name("snakemake_polling.py")), "-s", str(ROOT / "Snakefile"),
         "-d", str(wd),
         "--profile", str(ROOT / "workflow/profiles/slurm"),
         "--configfile", str(ROOT / "config/test/config.yaml"), str(one_case_config(tmp_path / "one_case")),
         # no account (the plugin finds none in sacct), the default partition; first status
         # check after 2 s instead of 40 s, then every 2 s (snakemake_polling.py)
         "--slurm-init-seconds-before-status-checks", "2", "--seconds-between-status-checks", "2",
         "--slurm-keep-successful-logs",
         "--slurm-logdir", str(tmp_path / "slurm_logs")],
        cwd=ROOT, env=cluster.env, capture_output=True, text=True, timeout=900)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-4000:] + "\nslurmctld:\n" + \
        cluster.log("slurmctld").read_text()[-2000:]
    print(f"workflow through SLURM: {time.monotonic() - start:.0f} s")

    results = wd / "results_test" / STUDY
    for name in FIGURES:
        for ext in ("png", "pdf", "csv"):
            assert (results / "figures" / f"{name}.{ext}").stat().st_size > 0
    assert (results / CASE / "dynamics" / "lti_response.csv").stat().st_size > 0
    assert sorted(p.name for p in results.iterdir() if (p / "params.json").exists()) == [CASE]

    # every job except the local rules (the target and the result tables) went through sbatch:
    # one plugin log per job ...
    expected = job_stats(log)
    for rule in LOCAL_RULES:
        assert expected.pop(rule) == 1 and f"localrule {rule}:" in log, rule
    assert expected == Counter(dict.fromkeys(CLUSTER_RULES, 1))
    logs = sorted((tmp_path / "slurm_logs").rglob("*.log"))
    per_rule = Counter(p.relative_to(tmp_path / "slurm_logs").parts[0] for p in logs)
    assert per_rule == Counter({f"rule_{rule}": n for rule, n in expected.items()})
    # ... and slurmdbd recorded each of those SLURM jobs as COMPLETED, under the rule's name
    acct = cluster.run("sacct", "-X", "-n", "--parsable2", "--starttime", "now-1hour",
                       "--format", "JobIDRaw,Comment%200,State")
    assert acct.returncode == 0, acct.stderr
    rows = [line.split("|") for line in acct.stdout.splitlines()]
    assert {job_id for job_id, _, _ in rows} == {p.stem for p in logs}
    assert {state for _, _, state in rows} == {"COMPLETED"}
    by_rule = Counter(re.match(r"rule_(\w+?)(_wildcards_.*)?$", c)[1] for _, c, _ in rows)
    assert by_rule == expected
