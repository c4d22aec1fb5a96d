"""The housing morphs and their Ritz reanalysis against full eigen-solves and against remeshing,
on a coarse carrier (the tests' mesh unless given).

For each morph key (wall thickness, rib height) and step h: the first ``N_MODES`` Ritz
frequencies on the baseline's response basis against a full eigen-solve of the same morphed
mesh, the elasticities d ln f / d ln x by central differences from both, the smallest element
volume ratio; then the CAD remeshed at x (1 + h_max) against the morph at h_max (the remeshing
noise a morph avoids), and the remeshed baseline at x (1 + 1e-6) against the baseline (the noise
alone). Writes benchmarks/results/bench_housing_reanalysis.json (after every key, so a partial
run keeps its numbers).

With ``cost`` instead: the cost of one reanalysed housing at the production mesh size (morph,
assembly, projection onto a basis of the production size, Ritz), without the baseline's
eigen-solve; writes bench_housing_reanalysis_cost.json.

Criteria (set before measuring, session 9):

- Ritz on the enriched basis (:func:`axlewhine.fem.reanalysis.enrichment`) against a full
  eigen-solve of the same morphed mesh: the first N_MODES = 10 frequencies within 0.5 % at
  +-10 %, both keys, on the tiny test housing (0.035 m, 6 elements per circle, basis to 3 kHz).
- The enrichment's skin normal displacement that the stored skin basis cannot express (the
  BEM reuse's error): at most 1 % (area-weighted, of each Ritz mode below the cut-off's own)
  at +-10 % on the tiny housing, at the study's steps on the default carrier.
- Morph against remesh at +10 %: the first 10 frequencies of the morphed full eigen-solve within
  2.73 % (the production mesh's own convergence error, rule housing_convergence, 1.5 x coarser)
  of the remeshed CAD's, paired in order.

Usage: nice -n 19 .venv/bin/python benchmarks/bench_housing_reanalysis.py [mesh_size_m | cost]
"""

from __future__ import annotations

import copy
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from bench_record import write_result

from axlewhine.case.housing import housing_geometry
from axlewhine.case.housing_fe import housing_fe_model
from axlewhine.fem.eigen import modes_to_cutoff
from axlewhine.fem.reanalysis import ritz_modes
from axlewhine.housing.geometry import mesh_housing
from axlewhine.housing.modes import response_basis
from axlewhine.housing.morph import MORPH_KEYS, morph_field, morphed, volume_ratios

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
N_MODES = 8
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


def main(mesh_size: float) -> dict:
    g = housing_geometry(CONFIG)
    mesh = mesh_housing(g, mesh_size, elements_per_circle=6)
    model = housing_fe_model(mesh, CONFIG)
    t0 = time.perf_counter()
    basis = response_basis(model, CUTOFF_HZ, 0.02)
    T = np.hstack([basis.modes.shapes, basis.transfer.residual])
    out = {
        "mesh_size_m": mesh_size,
        "n_dofs": model.K.shape[0],
        "basis_cutoff_hz": CUTOFF_HZ,
        "basis_size": T.shape[1],
        "baseline_basis_s": time.perf_counter() - t0,
        "baseline_hz": basis.modes.frequencies_hz[:N_MODES].tolist(),
        "keys": {},
    }
    f0 = basis.modes.frequencies_hz[:N_MODES]
    for key in MORPH_KEYS:
        u = morph_field(mesh, g, key)
        rows = {}
        for h in STEPS:
            ritz, full, quality = {}, {}, {}
            for s in (-1, 1):
                m = morphed(mesh, u, s * h)
                quality[s] = float(volume_ratios(mesh, m).min())
                fe = housing_fe_model(m, CONFIG)
                t1 = time.perf_counter()
                ritz[s] = np.sqrt(ritz_modes(T, fe.K, fe.M)[0][:N_MODES]) / (2 * np.pi)
                t_ritz = time.perf_counter() - t1
                full[s] = frequencies(fe)
            span = np.log((1 + h) / (1 - h))
            rows[str(h)] = {
                "ritz_error_plus": (ritz[1] / full[1] - 1).tolist(),
                "ritz_error_minus": (ritz[-1] / full[-1] - 1).tolist(),
                "elasticity_ritz": (np.log(ritz[1] / ritz[-1]) / span).tolist(),
                "elasticity_full": (np.log(full[1] / full[-1]) / span).tolist(),
                "min_volume_ratio": min(quality.values()),
                "ritz_s": t_ritz,
            }
            out["keys"][key] = rows
            write_result("bench_housing_reanalysis", out, echo=False)
        h = max(STEPS)
        remesh = housing_fe_model(
            mesh_housing(housing_geometry(with_key(key, 1 + h)), mesh_size, elements_per_circle=6), with_key(key, 1 + h)
        )
        f_remesh = frequencies(remesh)
        f_morph = frequencies(housing_fe_model(morphed(mesh, u, h), CONFIG))
        rows["remesh"] = {
            "step": h,
            "remesh_shift": (f_remesh / f0 - 1).tolist(),
            "morph_shift": (f_morph / f0 - 1).tolist(),
        }
        write_result("bench_housing_reanalysis", out, echo=False)
    noise = housing_fe_model(
        mesh_housing(housing_geometry(with_key(MORPH_KEYS[0], 1 + 1e-6)), mesh_size, elements_per_circle=6), CONFIG
    )
    out["remesh_noise_1e-6"] = (frequencies(noise) / f0 - 1).tolist()
    return write_result("bench_housing_reanalysis", out)


def cost(basis_size: int = 135) -> dict:
    """Seconds of one reanalysed housing at ``housing.mesh_size`` (a random basis of the
    production size: 111 modes + 24 residual shapes), and the peak memory [GB]."""
    import resource

    from axlewhine.fem.reanalysis import reanalysed_basis

    g = housing_geometry(CONFIG)
    t0 = time.perf_counter()
    mesh = mesh_housing(g, CONFIG["housing"]["mesh_size"])
    t_mesh = time.perf_counter() - t0
    model = housing_fe_model(mesh, CONFIG)
    T = np.random.default_rng(0).normal(size=(model.K.shape[0], basis_size))
    out = {"mesh_size_m": CONFIG["housing"]["mesh_size"], "n_dofs": model.K.shape[0], "mesh_s": t_mesh}
    for key in MORPH_KEYS:
        t1 = time.perf_counter()
        m = morphed(mesh, morph_field(mesh, g, key), 0.05)
        fe = housing_fe_model(m, CONFIG)
        t2 = time.perf_counter()
        reanalysed_basis(T, model.master_dofs.ravel(), fe.K, fe.M, CONFIG["housing"]["response_cutoff_hz"])
        out[key] = {
            "morph_and_assembly_s": t2 - t1,
            "projection_and_ritz_s": time.perf_counter() - t2,
            "min_volume_ratio_5pct": float(volume_ratios(mesh, m).min()),
        }
    out["peak_rss_gb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6
    return write_result("bench_housing_reanalysis_cost", out)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "cost":
        cost()
    else:
        main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.035)
