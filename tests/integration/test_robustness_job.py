"""The robustness job end to end on a tiny configuration: snakemake builds the coarse housing's
modal inputs and band ATVs, then the design_robustness job draws its seeded samples, solves each
one's loaded contact on the system mounting (its loop on the linearised mesh load) on two
workers (the rule's one thread set to two) and writes the percentile tables; the same draws in
one process give the same samples."""

import json

import numpy as np
import pandas as pd
import pytest
import yaml
from workflow_runs import private_copy, run_test_config

from axlewhine.case import robustness as rl
from axlewhine.case.evaluate import ChainInputs
from axlewhine.case.monte_carlo import offset_params
from axlewhine.io import read_npz

pytestmark = pytest.mark.slow

STUDY = "ch8_robustness"
SAMPLES = 10  # the least parse_robustness accepts
TINY = {
    "run": {"studies": [STUDY]},
    "housing": {
        "mesh_size": 0.03,
        "cutoff_hz": 1000.0,
        "response_cutoff_hz": 1500.0,
        "frf_max_hz": 1000.0,
        "frf_step_hz": 10.0,
    },
    # coarse contact: 18 roll angles (the dynamics' 8 TE harmonics need 18), a coarse LTCA grid,
    # and a coarse virtual-tooth FE (3 x 5 flank patches, 12/5 mm elements; the production 6 x 10
    # patches at 4/2 mm were most of the test's time, building the compliance cache, and at 8/3 mm
    # still more than half the job's)
    "tooth_contact": {"roll_angles": 18},
    "loaded_contact": {
        "grid": {"lengthwise": 21, "profile": 11},
        "fe": {"n_arc": 3, "n_face": 5, "mesh_size": 1.2e-2, "flank_mesh_size": 5.0e-3},
    },
}


def tiny_study(path):
    """The ch8 robustness study cut to one torque, 4 samples and one spectrum line (1000 Hz)."""
    study = yaml.safe_load(path.read_text())
    study["robustness"].update(samples=SAMPLES, torques=[320.0], bootstrap=50)
    study["common"]["acoustics"] = {
        "spectrum": {"orders": [2], "band_hz": [950.0, 1050.0], "step_hz": 50.0, "at_operating_speed": True},
        "maps": {"frequencies_hz": [1000.0], "n_polar": 6, "n_azimuth": 12},
    }
    path.write_text(yaml.safe_dump(study, sort_keys=False))


def test_the_robustness_job_runs_and_its_seeded_samples_reproduce(tmp_path):
    private_copy(tmp_path)
    tiny_study(tmp_path / f"config/studies/{STUDY}.yaml")
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(yaml.safe_dump(TINY))
    out = f"results_test/{STUDY}/design"
    run_test_config(
        tmp_path,
        "--cores",
        "2",
        f"{out}/robustness_percentiles.csv",
        f"results_test/{STUDY}/baseline/params.json",
        # the rule has one thread; two here run the samples on the job's pool of two workers
        "--set-threads",
        "design_robustness=2",
        configs=[cfg],
    )

    samples = pd.read_csv(tmp_path / out / "robustness_samples.csv")
    table = pd.read_csv(tmp_path / out / "robustness_percentiles.csv")
    summary = json.loads((tmp_path / out / "robustness.json").read_text())
    assert len(samples) == SAMPLES and summary["workers"] == 2
    te_names = [rl.te_output(k, n) for k in rl.TE_KINDS for n in range(1, rl.TE_ORDERS + 1)]
    assert te_names[0] == "loaded_te_order1_m" and "unloaded_te_order1_m" in te_names
    for name in ("overall_lwa_dba", *te_names):
        assert np.isfinite(samples[name]).all()
        p = table[table["output"] == name].sort_values("percentile")["value"].to_numpy()
        assert np.all(np.diff(p) >= 0) and samples[name].min() <= p[0] and p[-1] <= samples[name].max()
    # micrometre assembly errors move the contact a little: the unloaded TE of order 1 within
    # +-50 % of its median (the loaded e_L of order 1 is a small remainder, 0.08-0.36 um over
    # the 10 coarse samples, and is not bounded). The level is not bounded here: the study's
    # single 1000 Hz line sits on the gear's lateral mode (964 Hz at ch3), which the preload
    # scatter moves, so one line's level can spread by ~10 dB while the TE moves by ~5 %; the
    # samples' levels are checked by the repeat below instead.
    te1 = samples[rl.te_output("unloaded", 1)]
    assert te1.min() > 0.5 * te1.median() and te1.max() < 1.5 * te1.median()

    # the job's first drawn sample again in this process (no pool): the same outputs (one is
    # enough for the pool against one process: the baseline and fit it needs are most of the
    # repeat's cost, each further sample only adds)
    params = json.loads((tmp_path / f"results_test/{STUDY}/baseline/params.json").read_text())
    params.pop("warnings", None)
    keys = [
        t["key"]
        for t in yaml.safe_load((tmp_path / f"config/studies/{STUDY}.yaml").read_text())["robustness"]["tolerances"]
    ]
    (housing,) = tmp_path.glob("results_test/housing/*/modal_inputs.npz")
    bands = sorted(housing.parent.glob(f"acoustics/{STUDY}/band*.npz"), key=lambda p: int(p.stem.removeprefix("band")))
    cached = ChainInputs(modal_inputs=read_npz(housing), bands=[read_npz(b) for b in bands])
    method, cache = params["tooth_contact"]["method"], str(tmp_path / "results/cache/tooth_compliance")
    start = rl.baseline(params, method, cache, cached)
    (fit,) = rl.mesh_load_fits([params], [start], method, cache)
    for row in samples.head(1).to_dict("records"):
        again = rl.sample(
            offset_params(params, keys, np.array([row[k] for k in keys])),
            method,
            cache,
            cached,
            fit,
            start,
        )
        for key, value in again.items():
            assert row[key] == pytest.approx(value, rel=1e-9, abs=1e-15), key
