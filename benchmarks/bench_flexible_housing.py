"""Benchmark of the geared rotor on the flexible housing (eq 7.14) against the rigid housing.

Times, for the two ch7 cases: building the model, undamped + gyroscopic modes, the LTI sweep of
4000 frequencies and 100 nonlinear mesh cycles. Needs the ch7 shaft-bearing results and the
housing's Craig-Bampton model (``snakemake --nolock results/ch7_housing/flexible_housing/
dynamics/modes.csv``). Writes benchmarks/results/bench_flexible_housing.json.
"""

import sys
import time
from pathlib import Path

import numpy as np
from bench_record import write_result

from axlewhine import io
from axlewhine.case import rotor as case_rotor
from axlewhine.case.loading import case_params, load_studies, load_yaml
from axlewhine.dynamics.forced import te_response
from axlewhine.dynamics.modal import gyroscopic_modes, undamped_modes
from axlewhine.dynamics.nonlinear import MeshLaw, integrate
from axlewhine.gears.mesh_table import read_mesh_table

ROOT = Path(__file__).resolve().parents[1]
STUDY = "ch7_housing"


def best_of(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, min(times), float(np.median(times))


def main(housing_cb: str):
    config = load_yaml(ROOT / "config/config.yaml")
    schema = load_yaml(ROOT / "workflow/schemas/config.schema.yaml")
    study = load_studies(config, ROOT / "config/studies")[STUDY]
    result = {"housing_cb": housing_cb}
    for case in ("rigid_housing", "flexible_housing"):
        params = case_params(config, study, case, schema)
        stem = ROOT / "results" / STUDY / case
        table = read_mesh_table(stem / "mesh/mesh_table.csv")
        sub = {"shaft_bearing": io.read_npz(stem / "bearings/shaft_bearing.npz")}
        if params["system"]["housing"] == "flexible":
            sub["housing_cb"] = io.read_npz(housing_cb)
        (rotor, exc), build, _ = best_of(lambda: case_rotor.rotor(params, table, sub), 5)
        _, modes, _ = best_of(lambda: (undamped_modes(rotor), gyroscopic_modes(rotor)), 3)
        freqs = np.linspace(0.5, 4000.0, 4000)
        _, sweep, sweep_med = best_of(lambda: te_response(rotor, freqs, 1e-6), 3)
        law = MeshLaw(backlash=0.05e-3)
        _, nl, _ = best_of(lambda: integrate(rotor, exc, law, 100, 256), 1)
        result[case] = {"n_dof": rotor.M.shape[0], "build_s": build, "modes_s": modes,
                        "lti_sweep_4000_frequencies_s": {"best": sweep, "median": sweep_med},
                        "nonlinear_100_mesh_cycles_s": nl}
    write_result("bench_flexible_housing", result)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: bench_flexible_housing.py results/housing/<id>/cb.npz")
    main(sys.argv[1])
