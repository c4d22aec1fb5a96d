"""CPU time of the tooth-contact kernels (unloaded TCA, loaded TCA) before and after the cuts of
issue 22, each timed in fresh processes, and the check that the cuts leave the results unchanged.

Two cases, production settings:

- ``robustness_sample``: the ch8_robustness study's first sample at its first torque, as the
  design_robustness job runs it (the final contact at the sample's mounting fixed point, the TCA
  started from the baseline's ray hits and the contact solves from its loaded cells);
- ``loaded_tca``: the ch2_mesh_models ``ltca_heavy`` case's loaded_tca job (rigid mounting).

The inputs (the sample's displaced parameters and starts) are prepared once with the ``before``
code and pickled; every timed run is a fresh process on ``--before`` or ``--after`` sources
(``PYTHONPATH``), alternating, and records the process CPU seconds of the unloaded TCA and of
the loaded TCA (the tooth compliance read from ``--cache`` is not timed) and its results, then
both again in the same process (``warm_*``: a robustness job's further samples, without the
first-use costs such as numba's import for the separation extension).

Criterion, stated before measuring (brief s14/tca): unloaded TE and contact points equal to
the before code's within 1e-12 (rad, m) absolute, the loaded TE within 1e-9 relative; the
robustness sample's unloaded TCA + LTCA CPU time at most 0.7 of before's (median of the runs).
Writes benchmarks/results/bench_contact_kernels.json.
"""

from __future__ import annotations

import argparse
import os
import pickle
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]
CASES = ("robustness_sample", "loaded_tca")


def _plan():
    import yaml

    from axlewhine.case.loading import load_yaml
    from axlewhine.case.plan import Plan

    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    return Plan.load(cfg, ROOT / "config/studies", load_yaml(ROOT / "workflow/schemas/config.schema.yaml"))


def prepare(cache_dir: str) -> dict:
    """Inputs of both cases' final contact: (params, method, tca_start, torque, loaded_start)."""
    import dataclasses

    from axlewhine.case import linear_mounting as lm
    from axlewhine.case import robustness as rb
    from axlewhine.case.design_study import Robustness, Tolerance
    from axlewhine.case.evaluate import ChainInputs
    from axlewhine.case.monte_carlo import draw_offsets, offset_params
    from axlewhine.case.sensitivity import with_leaf

    plan = _plan()
    case = plan.first("ch8_robustness")
    design = dataclasses.asdict(plan.studies["ch8_robustness"].design["robustness"])
    spec = Robustness(**{**design, "tolerances": tuple(Tolerance(**{**t, "limits": tuple(t["limits"])})
                                                         for t in design["tolerances"])})
    at = with_leaf(case.stage("design_robustness"), "operating.torque", spec.torques[0])
    if at["system"]["housing"] != "rigid":
        raise ValueError("bench_contact_kernels: expected the robustness study on a rigid housing")
    start = rb.baseline(at, case.method, cache_dir, ChainInputs(modal_inputs=None, bands=[]))
    fit = rb.mesh_load_fits([at], [start], case.method, cache_dir)[0]
    offsets = draw_offsets(spec.tolerances, spec.samples, np.random.default_rng(spec.seed))
    sample = offset_params(at, [t.key for t in spec.tolerances], offsets[0])
    captured = {}
    real = lm.ltca_case

    def capture(params, method, cache, tca_start=None):
        captured["params"], captured["tca_start"] = params, tca_start
        return real(params, method, cache, tca_start)

    lm.ltca_case = capture
    try:
        lm.sample_contact(sample, case.method, cache_dir, sample["operating"]["torque"], fit, None, *start)
    finally:
        lm.ltca_case = real
    heavy = plan.case("ch2_mesh_models", "ltca_heavy")
    p = heavy.stage("loaded_tca")
    return {
        "robustness_sample": (captured["params"], case.method, captured["tca_start"],
                              float(sample["operating"]["torque"]), start.loaded),
        "loaded_tca": (p, heavy.method, None, float(p["operating"]["torque"]), None),
    }


def child(inputs: str, name: str, cache_dir: str, out: str) -> None:
    """One timed run of case ``name`` in this (fresh) process: CPU seconds and results to ``out``."""
    from axlewhine.case import loaded_contact as lc

    params, method, tca_start, torque, loaded_start = pickle.loads(Path(inputs).read_bytes())[name]
    times = {}
    real = lc.unloaded_tca

    def timed(*args, **kwargs):
        t0 = time.process_time()
        res = real(*args, **kwargs)
        times["unloaded_tca_cpu_s"] = time.process_time() - t0
        return res

    lc.unloaded_tca = timed
    case = lc.ltca_case(params, method, cache_dir, tca_start)
    t0 = time.process_time()
    res = case.solve(torque, False, loaded_start)
    times["ltca_cpu_s"] = time.process_time() - t0
    tca = case.tca
    # the same again in this process (a robustness job's further samples: no first-use costs)
    first = dict(times)
    again = lc.ltca_case(params, method, cache_dir, tca_start)
    t0 = time.process_time()
    again.solve(torque, False, loaded_start)
    times = {**first, "warm_unloaded_tca_cpu_s": times["unloaded_tca_cpu_s"],
             "warm_ltca_cpu_s": time.process_time() - t0}
    np.savez(out, te=tca.transmission_error, point=tca.contact_point, normal=tca.contact_normal,
             loaded_te=np.array([r.solution.rotation for r in res]),
             load=np.array([np.sum(r.solution.forces) for r in res]),
             **{k: np.array(v) for k, v in times.items()})


def run(src: str, inputs: str, name: str, cache_dir: str, out: str) -> dict:
    env = {**os.environ, "PYTHONPATH": f"{src}{os.pathsep}{ROOT / 'benchmarks'}",
           "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    subprocess.run([sys.executable, __file__, "--child", name, "--inputs", inputs, "--cache", cache_dir,
                    "--out", out], env=env, check=True, cwd=ROOT)
    with np.load(out) as d:
        return {k: d[k].copy() for k in d.files}


def main(before: str, after: str, runs: int, cache_dir: str, inputs: str, work: str) -> dict:
    if not Path(inputs).exists():
        env = {**os.environ, "PYTHONPATH": f"{before}{os.pathsep}{ROOT / 'benchmarks'}"}
        subprocess.run([sys.executable, __file__, "--prepare", "--inputs", inputs, "--cache", cache_dir],
                       env=env, check=True, cwd=ROOT)
    out = {"load_average_1min_start": os.getloadavg()[0], "runs": runs}
    for name in CASES:
        got = {"before": [], "after": []}
        for i in range(runs):
            for label in (("before", "after") if i % 2 == 0 else ("after", "before")):
                src = before if label == "before" else after
                got[label].append(run(src, inputs, name, cache_dir, f"{work}/{name}_{label}_{i}.npz"))
        b, a = got["before"][0], got["after"][0]
        keys = ("unloaded_tca_cpu_s", "ltca_cpu_s", "warm_unloaded_tca_cpu_s", "warm_ltca_cpu_s")
        med = {lab: {k: float(np.median([r[k] for r in got[lab]])) for k in keys} for lab in got}
        total = {lab: med[lab]["unloaded_tca_cpu_s"] + med[lab]["ltca_cpu_s"] for lab in med}
        warm = {lab: med[lab]["warm_unloaded_tca_cpu_s"] + med[lab]["warm_ltca_cpu_s"] for lab in med}
        out[name] = {
            "median_cpu_s": med,
            "all_cpu_s": {lab: [[float(r["unloaded_tca_cpu_s"]), float(r["ltca_cpu_s"])] for r in got[lab]]
                          for lab in got},
            "total_cpu_s": total,
            "ratio_after_before": total["after"] / total["before"],
            "warm_total_cpu_s": warm,
            "warm_ratio_after_before": warm["after"] / warm["before"],
            "ratio_per_kernel": {k: med["after"][k] / med["before"][k] for k in keys},
            "max_abs_te_difference_rad": float(np.max(np.abs(a["te"] - b["te"]))),
            "max_abs_contact_point_difference_m": float(np.max(np.abs(a["point"] - b["point"]))),
            "max_rel_loaded_te_difference": float(np.max(np.abs(a["loaded_te"] - b["loaded_te"]))
                                                  / np.max(np.abs(b["loaded_te"]))),
        }
        r = out[name]
        r["agree"] = (r["max_abs_te_difference_rad"] <= 1e-12 and r["max_abs_contact_point_difference_m"] <= 1e-12
                      and r["max_rel_loaded_te_difference"] <= 1e-9)
    out["load_average_1min_end"] = os.getloadavg()[0]
    out["criterion"] = "robustness_sample ratio <= 0.7 (stretch 0.5), results agree"
    out["met"] = out["robustness_sample"]["ratio_after_before"] <= 0.7 and all(out[n]["agree"] for n in CASES)
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--before", help="sources of the reference code (e.g. an archive of main's src)")
    ap.add_argument("--after", default=str(ROOT / "src"), help="sources of the code under test")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--cache", default=str(ROOT / "results/cache/tooth_compliance"))
    ap.add_argument("--inputs", default="/tmp/bench_contact_kernels_inputs.pkl")
    ap.add_argument("--work", default="/tmp")
    ap.add_argument("--prepare", action="store_true")
    ap.add_argument("--child")
    ap.add_argument("--out")
    a = ap.parse_args()
    if a.prepare:
        Path(a.inputs).write_bytes(pickle.dumps(prepare(a.cache)))
    elif a.child:
        child(a.inputs, a.child, a.cache, a.out)
    elif a.before is None:
        ap.error("--before: expected the reference sources (e.g. `git archive d8539e5 src`)")
    else:
        write_result("bench_contact_kernels", main(a.before, a.after, a.runs, a.cache, a.inputs, a.work))
