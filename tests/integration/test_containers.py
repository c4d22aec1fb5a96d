"""The images built and run: containers/build.sh builds the family images and the all-in-one image
with podman from a debootstrapped Debian base (once per session, in the background from its start
under xdist: container_build.py), then each family runs its own tests inside its image with the
network off, and the all-in-one image runs the tiny chain to sound power, writing to a mounted
folder checked here. Skips, saying why, where podman, debootstrap or root is missing.
"""

import json
import subprocess
import tomllib

import numpy as np
import pandas as pd
import pytest
import yaml
from container_build import PODMAN, ROOT, finished, why_not
from test_chain_to_sound_power import STUDY, STUDY_ACOUSTICS, TINY
from workflow_runs import session_folder

FAMILIES = tomllib.loads((ROOT / "containers/families.toml").read_text())
PYTHON_BASE = "localhost/axlewhine-python:3.11"


REASON = why_not()
pytestmark = [pytest.mark.slow, pytest.mark.skipif(REASON is not None, reason=REASON or "")]


def image(family: str) -> str:
    return f"localhost/axlewhine-{family}"


def run(family: str, *command: str, mounts: tuple[str, ...] = (), image_name: str | None = None):
    """Run a command in a family's image (or ``image_name``) with the network off, in the project
    folder of the image where it has one (the project's podman configuration)."""
    cmd = [PODMAN, "run", "--rm", "--network", "none"] + ([] if image_name else ["-w", "/opt/axlewhine"])
    for mount in mounts:
        cmd += ["-v", mount]
    return subprocess.run([*cmd, image_name or image(family), *command], capture_output=True, text=True,
                          timeout=1800)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Every image built (layers already in the store are reused): the session's build, waited
    for; returns build.sh's report lines."""
    status, output = finished(session_folder(tmp_path_factory))
    assert status == 0, output[-4000:]
    return [line for line in output.splitlines() if line.startswith("built ")]


def test_build_reports_every_image(built):
    names = [line.split()[1] for line in built]
    assert names == ["localhost/axlewhine-debian:bookworm", PYTHON_BASE, *map(image, FAMILIES)]
    for line in built:
        _, _, seconds, _, size, _ = line.split()
        assert int(seconds) >= 0 and int(size) > 0


@pytest.mark.parametrize("family", [f for f in FAMILIES if "smoke" in FAMILIES[f]])
def test_family_runs_its_tests_offline_and_holds_no_other_family(built, family):
    tests = run(family, "python", "-m", "pytest", "-q", "-p", "no:cacheprovider", *FAMILIES[family]["smoke"],
                mounts=(f"{ROOT / 'tests'}:/opt/axlewhine/tests:ro", f"{ROOT / 'config'}:/opt/axlewhine/config:ro"))
    assert tests.returncode == 0, (tests.stdout + tests.stderr)[-4000:]
    assert " passed" in tests.stdout.splitlines()[-1] and "failed" not in tests.stdout.splitlines()[-1]
    modules = {f: {m.split(".")[0] for m in spec["imports"]} for f, spec in FAMILIES.items() if f != "all"}
    others = set().union(*modules.values()) - modules[family] - modules["core"]
    assert others, f"no other family's package to look for in the {family} image"
    probe = "import importlib.util as u, sys; print(sorted(m for m in sys.argv[1:] if u.find_spec(m)))"
    found = run(family, "python", "-c", probe, *sorted(others))
    assert found.returncode == 0, found.stderr
    assert found.stdout.strip() == "[]", f"the {family} image holds other families' packages: {found.stdout}"


def test_no_build_machine_certificate_or_pip_setting_is_left_in_an_image(built):
    """The CA bundle was mounted over the base's own during the family builds only."""
    script = "sha256sum /etc/ssl/certs/ca-certificates.crt && pip config list"
    base = run("", "sh", "-c", script, image_name=PYTHON_BASE)
    assert base.returncode == 0, base.stderr
    digest = base.stdout.split()[0]
    for family in FAMILIES:
        inside = run(family, "sh", "-c", script)
        assert inside.returncode == 0, inside.stderr
        assert inside.stdout.split("\n")[0].split()[0] == digest, f"the {family} image changed the CA bundle"
        assert inside.stdout.split("\n")[1:] == [""], f"pip settings left in the {family} image: {inside.stdout}"


def test_all_in_one_image_runs_the_tiny_chain_to_sound_power(built, tmp_path):
    """config/test/config.yaml's tiny run stops at the bearing forces (its study has no sound power),
    so the run adds the tiny sound-power study of test_chain_to_sound_power (ch6 design, a coarse
    housing, three spectrum lines), here its baseline case alone, mounted beside the image's config
    with its results folder. The target is the summary table, which needs every stage from the
    mesh model through the housing FE and the BEM to the sound power, not the figures, the
    nonlinear dynamics or the housing convergence study (test_chain_to_sound_power runs the whole
    default target locally)."""
    tiny = tmp_path / "tiny"
    (tiny / "studies").mkdir(parents=True)
    study = yaml.safe_load((ROOT / f"config/studies/{STUDY}.yaml").read_text().replace(*STUDY_ACOUSTICS))
    assert study["common"]["acoustics"]["spectrum"]["step_hz"] == 50.0
    study["cases"] = {"baseline": study["cases"]["baseline"]}
    (tiny / f"studies/{STUDY}.yaml").write_text(yaml.safe_dump(study))
    config = {**TINY, "run": {**TINY["run"], "study_dir": "/opt/axlewhine/tiny/studies"}}
    (tiny / "sound_power.yaml").write_text(yaml.safe_dump(config))
    out = tmp_path / "results_test"
    out.mkdir()
    chain = run("all", "snakemake", "results_test/summary.csv", "--cores", "2",
                "--configfile", "config/test/config.yaml", "tiny/sound_power.yaml",
                mounts=(f"{tiny}:/opt/axlewhine/tiny:ro", f"{out}:/opt/axlewhine/results_test"))
    assert chain.returncode == 0, (chain.stdout + chain.stderr)[-4000:]
    for case in study["cases"]:
        power = pd.read_csv(out / f"{STUDY}/{case}/acoustics/sound_power.csv")
        assert list(power["frequency_hz"]) == [600, 650, 700]
        assert np.all(np.isfinite(power[["lw_db", "lwa_dba"]].to_numpy()))
        overall = json.loads((out / f"{STUDY}/{case}/acoustics/sound_power.json").read_text())
        assert 0.0 < overall["overall_lwa_dba"] < 200.0
        (check,) = overall["maps"]  # ISO 3745 microphones against the surface-intensity power
        assert abs(check["lw_iso_db"] - check["lw_intensity_db"]) < 1.5
    summary = pd.read_csv(out / "summary.csv")
    assert summary["overall_lwa_dba"].notna().sum() == len(study["cases"])
