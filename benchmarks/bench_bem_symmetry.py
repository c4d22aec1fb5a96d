"""Benchmark of issue 22: the BEM assembly over unordered element pairs (all regular pairs and
the vertex-adjacent singular ones) against the assembly of ordered pairs it replaced
(src/axlewhine/acoustics/assembly.py at BASELINE).

Criteria (fixed before measuring, issue 22): V, K, W equal to the baseline's within 1e-12
relative (Frobenius) on a sphere and a housing skin at two wavenumbers; one node solve
(assemble + LU, `assemble_exterior_problem`) on one thread in at most 0.7 of the baseline's
time (best of the repetitions, A and B interleaved on the same machine state); the peak RSS
of a solve reported for both (the band jobs' memory assumes three dense matrices).

Each timed solve runs in a fresh process (so its peak RSS is its own), after a warm-up solve of a
tiny sphere that loads the numba cache. Skins: a sphere always, plus the band NPZs (``vertices``,
``triangles`` of a BEM band job's input) given as arguments, e.g. ch7_housing band 0 and
ch3_integrated band 4 of a full reproduction's results/housing/<hash>/acoustics/. The load
average is recorded: the machine may be shared.

Usage: python benchmarks/bench_bem_symmetry.py [--repeats N] [--equality-max-vertices N] [band.npz ...]
Writes benchmarks/results/bench_bem_symmetry.json and prints it.
"""

import argparse
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from unittest import mock

import numpy as np
from bench_record import write_result

from axlewhine import io
from axlewhine.acoustics import assembly, bem
from axlewhine.acoustics.meshes import sphere_mesh

#: The commit whose assembly integrated every ordered element pair (main before issue 22).
BASELINE = "8b9597e"
REPO = Path(__file__).resolve().parents[1]
FREQUENCY = 600.0  # Hz of the timed solve (the profile of issue 22)
EQUALITY_FREQUENCIES = (300.0, 1500.0)  # Hz
RHO, C = 1.2, 343.0
SPHERE = (0.2, 0.2 / 8.5)  # radius, element size [m]: about 1100 vertices
SPEEDUP_LIMIT = 0.7
EQUALITY_LIMIT = 1e-12


def baseline_assembly():
    """The assembly module at BASELINE, from git, at a fixed temporary path (numba caches it)."""
    path = Path(tempfile.gettempdir()) / f"axlewhine_baseline_{BASELINE}" / "assembly.py"
    if not path.exists():
        path.parent.mkdir(exist_ok=True)
        text = subprocess.run(
            ["git", "-C", str(REPO), "show", f"{BASELINE}:src/axlewhine/acoustics/assembly.py"],
            check=True, capture_output=True, text=True,
        ).stdout
        path.write_text(text)
    spec = importlib.util.spec_from_file_location(f"assembly_{BASELINE}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # numba's cache loader imports the module by name
    spec.loader.exec_module(module)
    return module


def load_skin(source: str) -> tuple[np.ndarray, np.ndarray]:
    """Vertices [m] and triangles of the sphere (``sphere``) or of a band NPZ."""
    if source == "sphere":
        return sphere_mesh(*SPHERE)
    data = io.read_npz(source)
    return np.asarray(data["vertices"], dtype=float), np.asarray(data["triangles"], dtype=np.int64)


def peak_rss_mb() -> float:
    """This process's peak resident memory [MB] (VmHWM: unlike ru_maxrss, not inherited over exec)."""
    with open("/proc/self/status") as status:
        return next(float(line.split()[1]) / 1024.0 for line in status if line.startswith("VmHWM:"))


def solve_once(variant: str, source: str) -> dict:
    """One node solve of a skin with the ``new`` or ``baseline`` assembly: time, peak RSS."""
    import numba

    numba.set_num_threads(1)
    matrices = baseline_assembly().helmholtz_matrices if variant == "baseline" else assembly.helmholtz_matrices
    vertices, triangles = load_skin(source)
    with mock.patch.object(bem, "helmholtz_matrices", matrices):
        bem.assemble_exterior_problem(*sphere_mesh(0.1, 0.05), FREQUENCY, RHO, C)  # numba cache load
        rss_before = peak_rss_mb()
        t0 = time.perf_counter()
        bem.assemble_exterior_problem(vertices, triangles, FREQUENCY, RHO, C)
        seconds = time.perf_counter() - t0
    return {
        "solve_s": seconds,
        "peak_rss_mb": peak_rss_mb(),
        "rss_before_solve_mb": rss_before,
    }


def timed(variant: str, source: str) -> dict:
    """`solve_once` in a fresh single-threaded process."""
    env = {**os.environ, **{v: "1" for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}}
    out = subprocess.run(
        [sys.executable, __file__, "--solve", variant, source], check=True, capture_output=True, text=True, env=env
    ).stdout
    return json.loads(out.strip().splitlines()[-1])


def equality(source: str) -> dict:
    """Relative Frobenius difference of V, K, W, new against baseline, at each equality frequency."""
    old = baseline_assembly()
    vertices, triangles = load_skin(source)
    out = {}
    for f in EQUALITY_FREQUENCIES:
        k = 2.0 * np.pi * f / C
        a, b = old.helmholtz_matrices(vertices, triangles, k), assembly.helmholtz_matrices(vertices, triangles, k)
        out[f"{f:g}_hz"] = {
            name: float(np.linalg.norm(getattr(a, name) - getattr(b, name)) / np.linalg.norm(getattr(a, name)))
            for name in ("single", "double", "hypersingular")
        }
        del a, b
    return out


def main(argv=None) -> dict:
    """Run the benchmark and write its JSON."""
    parser = argparse.ArgumentParser()
    parser.add_argument("skins", nargs="*", help="band NPZs (vertices, triangles)")
    parser.add_argument("--repeats", type=int, default=3, help="timed solves per variant and skin")
    parser.add_argument("--large-repeats", type=int, default=1, help="repeats on skins above --equality-max-vertices")
    parser.add_argument("--equality-max-vertices", type=int, default=2000, help="skip the equality check above this")
    args = parser.parse_args(argv)
    skins = []
    for source in ["sphere", *args.skins]:
        n = len(load_skin(source)[0])
        entry = {"skin": source, "vertices": n, "load_average_before": os.getloadavg()}
        if n <= args.equality_max_vertices:
            entry["equality_rel_frobenius"] = equality(source)
            errors = [v for e in entry["equality_rel_frobenius"].values() for v in e.values()]
            entry["equal"] = all(v < EQUALITY_LIMIT for v in errors)
        runs = {"baseline": [], "new": []}
        for _ in range(args.repeats if n <= args.equality_max_vertices else args.large_repeats):
            for variant in runs:  # interleaved: same machine state for both
                runs[variant].append(timed(variant, source))
        entry["runs"] = runs
        best = {v: min(r["solve_s"] for r in runs[v]) for v in runs}
        entry["best_solve_s"] = best
        entry["ratio_new_over_baseline"] = best["new"] / best["baseline"]
        entry["peak_rss_mb"] = {v: max(r["peak_rss_mb"] for r in runs[v]) for v in runs}
        entry["load_average_after"] = os.getloadavg()
        skins.append(entry)
        print(json.dumps(entry), flush=True)
    result = {
        "baseline_commit": BASELINE,
        "frequency_hz": FREQUENCY,
        "cpus": os.cpu_count(),
        "threads": 1,
        "criteria": {"equality_rel_frobenius_below": EQUALITY_LIMIT, "ratio_at_most": SPEEDUP_LIMIT},
        "skins": skins,
        "ratio_met": all(s["ratio_new_over_baseline"] <= SPEEDUP_LIMIT for s in skins),
    }
    write_result("bench_bem_symmetry", result)
    return result


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--solve":
        print(json.dumps(solve_once(sys.argv[2], sys.argv[3])))
    else:
        main()
