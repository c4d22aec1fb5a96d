"""The whole chain on a tiny configuration: dynamics -> bearing forces -> housing FE response ->
BEM -> ISO 3745 sound power of the three ch6 design cases; then an edit of one case's pinion
inertia reruns that case's dynamics and everything downstream of them, and no BEM or housing FE job.

The housing is the user's own from a STEP file (``housing.source: step``): the baseline parametric
housing exported to STEP by the project's code, its seats and tube ends named by coordinates.
It is meshed coarsely (0.03 m) and the spectrum has three lines at 600-700 Hz, so the run takes a
few minutes; the physics of each stage is checked by its own tests.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import yaml
from test_container_families import foreign_job_imports
from workflow_runs import AUDIT, ROOT, audit_env, job_counts, private_copy, rule_threads

from axlewhine.case.evaluate import ChainInputs, evaluate
from axlewhine.case.housing import housing_geometry
from axlewhine.case.loading import load_yaml
from axlewhine.housing.geometry import write_step
from axlewhine.housing.imported import parametric_fixed_boxes, parametric_seats
from axlewhine.io import read_npz

STUDY = "ch6_design"
TINY = {
    "run": {"studies": [STUDY]},
    "dynamics": {"n_frequencies": 200, "nonlinear": {"mesh_cycles": 12, "settle_cycles": 8, "steps_per_cycle": 64}},
    "housing": {"mesh_size": 0.03, "cutoff_hz": 1000.0, "response_cutoff_hz": 1500.0, "frf_max_hz": 1000.0,
                "frf_step_hz": 10.0},
    "propeller_shaft": {"cutoff_hz": 2000.0},
}
STUDY_ACOUSTICS = (
    "    spectrum: {orders: [1], band_hz: [600.0, 1200.0], step_hz: 20.0, at_operating_speed: false}\n"
    "    maps: {frequencies_hz: [660.0, 1020.0], n_polar: 18, n_azimuth: 36}\n",
    "    spectrum: {orders: [1], band_hz: [600.0, 700.0], step_hz: 50.0, at_operating_speed: false}\n"
    "    maps: {frequencies_hz: [650.0], n_polar: 6, n_azimuth: 12}\n",
)


def step_housing(path):
    """The baseline housing written to a STEP file, as the ``housing`` keys of an imported one."""
    g = housing_geometry(load_yaml(ROOT / "config" / "config.yaml"))
    write_step(g, path)
    seats = [{"centre": [float(x) for x in s.centre], "axis": [float(x) for x in s.axis], "radius": float(s.radius),
              "width": float(s.width)} for s in parametric_seats(g)]
    boxes = [[[float(x) for x in corner] for corner in box] for box in parametric_fixed_boxes(g)]
    return {"source": "step", "import": {"file": path.name, "length_unit": 1.0, "seats": seats, "fixed_group": "",
                                         "fixed_boxes": boxes, "nose_point": [float(x) for x in g.nose_point]}}


def in_process_chain_matches(root, case):
    """The in-process chain (axlewhine.case.evaluate, the design studies' evaluator) on the run's
    cached shaft CB, modal inputs and band ATVs gives the DAG chain's L_WA per line (1e-6 dB)."""
    params = json.loads((root / f"results/{STUDY}/{case}/params.json").read_text())
    params.pop("warnings", None)
    (housing,) = root.glob("results/housing/*/modal_inputs.npz")
    bands = sorted(housing.parent.glob(f"acoustics/{STUDY}/band*.npz"),
                   key=lambda p: int(p.stem.removeprefix("band")))
    inputs = ChainInputs(modal_inputs=read_npz(housing), bands=[read_npz(b) for b in bands],
                         shaft_cb=read_npz(root / f"results/{STUDY}/{case}/shafts/shaft_cb.npz"))
    result = evaluate(params, inputs)
    power = pd.read_csv(root / f"results/{STUDY}/{case}/acoustics/sound_power.csv")
    np.testing.assert_allclose(result.frequency_hz, power["frequency_hz"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(result.lwa_dba, power["lwa_dba"], rtol=0, atol=1e-6)


def test_tiny_chain_to_sound_power_and_a_case_edit_reruns_no_bem(tmp_path):
    private_copy(tmp_path)
    tiny = {**TINY, "housing": {**TINY["housing"], **step_housing(tmp_path / "housing.step")}}
    study = tmp_path / f"config/studies/{STUDY}.yaml"
    assert STUDY_ACOUSTICS[0] in study.read_text()
    study.write_text(study.read_text().replace(*STUDY_ACOUSTICS))
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(tiny))
    base = [sys.executable, "-m", "snakemake", "-s", str(tmp_path / "Snakefile"), "-d", str(tmp_path),
            "--configfile", str(cfg)]
    run = subprocess.run([*base, "--cores", "2"], capture_output=True, text=True, cwd=tmp_path, timeout=1500,
                         env={**os.environ, **audit_env(tmp_path / AUDIT)})
    assert run.returncode == 0, (run.stdout + run.stderr)[-4000:]
    assert not foreign_job_imports(tmp_path, tmp_path / AUDIT)  # each job imported only its image's packages

    cases = ("baseline", "case1", "case2")
    for case in cases:
        power = pd.read_csv(tmp_path / f"results/{STUDY}/{case}/acoustics/sound_power.csv")
        assert list(power["frequency_hz"]) == [600, 650, 700]
        assert np.all(np.isfinite(power[["lw_db", "lwa_dba"]].to_numpy()))
        overall = json.loads((tmp_path / f"results/{STUDY}/{case}/acoustics/sound_power.json").read_text())
        assert 0.0 < overall["overall_lwa_dba"] < 200.0
        # ISO 3745 microphones against the surface-intensity power at the map frequency
        (check,) = overall["maps"]
        assert abs(check["lw_iso_db"] - check["lw_intensity_db"]) < 1.5
    for name in ("sound_power", "spl_maps"):
        assert (tmp_path / f"results/{STUDY}/figures/{name}.png").stat().st_size > 0
    summary = pd.read_csv(tmp_path / "results/summary.csv")
    assert summary["overall_lwa_dba"].notna().sum() == 3
    # every case has a rigid housing: the housing's Craig-Bampton model is never built
    assert not list(tmp_path.glob("results/housing/*/cb.npz"))
    in_process_chain_matches(tmp_path, "baseline")
    # each job's pools have its rule's threads: the housing modes' OpenBLAS, the BEM's and sound
    # power's OpenBLAS and numba (which sound power's BEM import starts later)
    threads = rule_threads()
    for rule, pools in (("housing_modes", ["openblas"]), ("acoustic_transfer", ["openblas", "numba"]),
                        ("sound_power", ["openblas", "numba"])):
        pools = [f"{pool} {threads[rule]}" for pool in pools]
        logs = list((tmp_path / "results").rglob(f"logs/{rule}*.log"))
        assert logs, rule
        for log in logs:
            line = next(x for x in log.read_text().splitlines() if "thread pools: " in x)
            assert set(pools) <= set(line.split("thread pools: ")[1].split(", ")), (log, line)

    study.write_text(study.read_text().replace("bending_inertia: 0.992", "bending_inertia: 1.1"))
    dry = subprocess.run([*base, "-n"], capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert dry.returncode == 0, dry.stderr[-2000:]
    jobs = job_counts(dry.stdout + dry.stderr)
    assert not {"acoustic_transfer", "housing_mesh", "housing_modes", "housing_frf", "shaft_cb"} & set(jobs), jobs
    for rule in ("dynamics_modes", "dynamics_lti", "bearing_forces", "housing_response", "sound_power"):
        assert jobs.get(rule) == 1, jobs
    outputs = [line for line in (dry.stdout + dry.stderr).splitlines() if line.strip().startswith("output:")]
    per_case = [line for line in outputs if f"results/{STUDY}/" in line and "/figures/" not in line
                and f"results/{STUDY}/summary.csv" not in line]
    assert per_case and all("/case1/" in line for line in per_case)

    # a flexible housing in one case asks for the Craig-Bampton model, once, and no other housing FE
    # (the case drops its support scaling, which acts on the lumped supports only)
    rigid = "system: {pinion: {bending_inertia: 1.1, support_scale: {bending: 10.0}}}"
    flexible = "system: {housing: flexible, support_model: shaft_bearing, pinion: {bending_inertia: 1.1}}"
    assert rigid in study.read_text()
    study.write_text(study.read_text().replace(rigid, flexible))
    dry = subprocess.run([*base, "-n"], capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert dry.returncode == 0, dry.stderr[-2000:]
    jobs = job_counts(dry.stdout + dry.stderr)
    assert jobs.get("housing_cb") == 1 and not {"housing_mesh", "housing_modes", "acoustic_transfer"} & set(jobs), jobs
