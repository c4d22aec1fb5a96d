"""The housing morphs and their Ritz reanalysis against full eigen-solves and against remeshing,
on a coarse carrier (the tests' mesh unless given).

For each morph key (wall thickness, rib height) and step h: the first ``N_MODES`` frequencies of
the reanalysis as the workflow runs it (:func:`axlewhine.case.reanalysed_housings.reanalyse`:
the baseline basis enriched with the step's own shapes) and of the plain Ritz on the baseline
basis, against a full eigen-solve of the same morphed mesh; the elasticities d ln f / d ln x by
central differences; the skin fit's error of the BEM reuse; the smallest element volume ratio.
Then the CAD remeshed at x (1 - h_max) against the morph at -h_max (the remeshing noise a morph
avoids; paired in order; -h_max, as the CAD thickens the bowl outwards, which at +10 % moves the
nose's start past the first pinion seat), and the remeshed baseline at x (1 + 1e-6) against the baseline (the
noise alone). Writes benchmarks/results/bench_housing_reanalysis.json (after every key, so a
partial run keeps its numbers; keys given on the command line, in that order, are merged into a
record of the same mesh size).

With ``job <results>/<study>`` instead: the workflow's design_housing_reanalysis job on the
default carrier (its benchmark TSV and summary JSON: wall time, memory, per step the time, the
number of enrichment vectors and the skin fit's error) with the load average now; writes
bench_housing_reanalysis_job.json.

Criteria (set before measuring, session 9):

- Ritz on the enriched basis (:func:`axlewhine.fem.reanalysis.enrichment`) against a full
  eigen-solve of the same morphed mesh: the first N_MODES = 10 frequencies within 0.5 % at
  +-10 %, both keys, on the tiny test housing (0.035 m, 6 elements per circle, basis to 3 kHz).
- The enrichment's skin normal displacement that the stored skin basis cannot express (the
  BEM reuse's error): at most 1 % (area-weighted, of each Ritz mode below the cut-off's own)
  at +-10 % on the tiny housing, at the study's steps on the default carrier.
- Morph against remesh at -10 % (first set at +10 %, which the CAD refuses for the wall, before
  any number was seen): the first 10 frequencies of the morphed full eigen-solve within
  2.73 % (the production mesh's own convergence error, rule housing_convergence, 1.5 x coarser)
  of the remeshed CAD's, paired in order.

Usage: nice -n 19 .venv/bin/python benchmarks/bench_housing_reanalysis.py [mesh_size_m [key ...]]
       nice -n 19 .venv/bin/python benchmarks/bench_housing_reanalysis.py job results/ch8_sensitivity
"""

from __future__ import annotations

import copy
import json
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from bench_record import RESULTS, write_result

from axlewhine.case.housing import housing_geometry
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.case.reanalysed_housings import reanalyse
from axlewhine.fem.eigen import modes_to_cutoff
from axlewhine.fem.reanalysis import ritz_modes
from axlewhine.housing.geometry import mesh_housing
from axlewhine.housing.modes import response_basis
from axlewhine.housing.morph import MORPH_KEYS, morph_field, morphed

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
N_MODES = 10
STEPS = (0.02, 0.05, 0.1)
CUTOFF_HZ = 3000.0


def frequencies(model) -> np.ndarray:
    """The first N_MODES frequencies of a full eigen-solve [Hz]."""
    return modes_to_cutoff(model.K, model.M, n_modes=N_MODES).frequencies_hz


def with_key(key: str, factor: float) -> dict:
    config = copy.deepcopy(CONFIG)
    *parents, leaf = key.split(".")
    node = config
    for p in parents:
        node = node[p]
    node[leaf] *= factor
    return config


def main(mesh_size: float, keys=MORPH_KEYS) -> dict:
    g = housing_geometry(CONFIG)
    mesh = mesh_housing(g, mesh_size, elements_per_circle=6)
    model = housing_fe_model(mesh, CONFIG)
    basis = response_basis(model, CUTOFF_HZ, 0.02)
    T = basis.vectors
    f0 = basis.modes.frequencies_hz[:N_MODES]
    out = {
        "mesh_size_m": mesh_size,
        "n_dofs": model.K.shape[0],
        "basis_cutoff_hz": CUTOFF_HZ,
        "basis_size": T.shape[1],
        "baseline_hz": f0.tolist(),
        "load_average_start": os.getloadavg(),
        "keys": {},
    }
    record = RESULTS / "bench_housing_reanalysis.json"
    if record.exists() and json.loads(record.read_text()).get("mesh_size_m") == mesh_size:
        out["keys"] = json.loads(record.read_text())["keys"]
    params = {**CONFIG, "housing": {**CONFIG["housing"], "response_cutoff_hz": CUTOFF_HZ}}
    for key in keys:
        u = morph_field(mesh, g, key)
        arrays, summary = reanalyse(params, model, T, basis.modes.omega_squared, (key,), STEPS)
        found = {}
        for e, row in enumerate(summary):
            fe = housing_fe_model(morphed(mesh, u, row["factor"] - 1.0), CONFIG)
            found[round(row["factor"] - 1.0, 12)] = (
                arrays[f"frequencies_hz_{e}"][:N_MODES],
                np.sqrt(ritz_modes(T, fe.K, fe.M)[0][:N_MODES]) / (2 * np.pi),
                frequencies(fe),
                row,
            )
        rows = {}
        for h in STEPS:
            (ep, pp, fp, rp), (em, pm, fm, rm) = found[round(h, 12)], found[round(-h, 12)]
            span = np.log((1 + h) / (1 - h))
            rows[str(h)] = {
                "enriched_error_plus": (ep / fp - 1).tolist(),
                "enriched_error_minus": (em / fm - 1).tolist(),
                "plain_error_plus": (pp / fp - 1).tolist(),
                "plain_error_minus": (pm / fm - 1).tolist(),
                "elasticity_enriched": (np.log(ep / em) / span).tolist(),
                "elasticity_full": (np.log(fp / fm) / span).tolist(),
                "n_enrichment": [rm["n_enrichment"], rp["n_enrichment"]],
                "skin_fit_error_max": [rm["skin_fit_error_max"], rp["skin_fit_error_max"]],
                "skin_fit_error_median": [rm["skin_fit_error_median"], rp["skin_fit_error_median"]],
                "min_volume_ratio": min(rm["min_volume_ratio"], rp["min_volume_ratio"]),
                "reanalysis_s": [rm["seconds"], rp["seconds"]],
            }
            out["keys"][key] = rows
            write_result("bench_housing_reanalysis", out, echo=False)
        h = -max(STEPS)
        changed = with_key(key, 1 + h)
        f_remesh = frequencies(
            housing_fe_model(mesh_housing(housing_geometry(changed), mesh_size, elements_per_circle=6), changed)
        )
        enriched, _, f_morph, _ = found[round(h, 12)]
        rows["remesh"] = {
            "step": h,
            "remesh_shift": (f_remesh / f0 - 1).tolist(),
            "morph_shift": (f_morph / f0 - 1).tolist(),
            "morph_vs_remesh": (f_morph / f_remesh - 1).tolist(),
            "enriched_vs_remesh": (enriched / f_remesh - 1).tolist(),
        }
        write_result("bench_housing_reanalysis", out, echo=False)
    noise = housing_fe_model(
        mesh_housing(housing_geometry(with_key(MORPH_KEYS[0], 1 + 1e-6)), mesh_size, elements_per_circle=6), CONFIG
    )
    out["remesh_noise_1e-6"] = (frequencies(noise) / f0 - 1).tolist()
    out["load_average_end"] = os.getloadavg()
    return write_result("bench_housing_reanalysis", out)


def job(study_dir: str) -> dict:
    """The workflow's design_housing_reanalysis job of ``study_dir`` (results/<study>): its
    benchmark record (wall s, max RSS MB) and summary, with the load average now."""
    study = Path(study_dir)
    bench = pd.read_csv(study / "benchmarks" / "design_housing_reanalysis.tsv", sep="\t").iloc[-1]
    summary = json.loads((study / "design" / "housing_reanalysis.json").read_text())
    out = {
        "wall_s": float(bench["s"]),
        "max_rss_mb": float(bench["max_rss"]),
        "load_average_now": os.getloadavg(),
        "baseline_basis_s": summary["baseline_basis_s"],
        "reanalysis_s": summary["reanalysis_s"],
        "n_dofs": summary["n_dofs"],
        "entries": [{k: v for k, v in row.items() if k != "first_ten_hz"} for row in summary["entries"]],
    }
    return write_result("bench_housing_reanalysis_job", out)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "job":
        job(sys.argv[2])
    else:
        main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.035, tuple(sys.argv[2:]) or MORPH_KEYS)
