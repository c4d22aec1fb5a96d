"""Benchmark of the BEM stage: per-frequency Burton-Miller assembly + LU vs DOF count, JIT warm-up.

Targets (issue 8): one frequency on a ~3000-DOF skin under 60 s on 2 cores; cost growth with
the DOF count over three sizes (fitted exponent). Skins are spheres of radius 0.2 m at 1 kHz
(analytic pulsating-sphere error reported beside the times). The JIT warm-up is measured in
fresh processes: once with an empty numba cache (first run on a machine) and once with the cache
filled (every later process). The load average is recorded: the machine is shared.
Writes benchmarks/results/bench_bem.json and prints it.
"""

import json
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.linalg
from bench_record import write_result

from axlewhine.acoustics.assembly import helmholtz_matrices
from axlewhine.acoustics.atv import acoustic_transfer
from axlewhine.acoustics.bem import assemble_exterior_problem, solve_radiation
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import sphere_mesh
from axlewhine.acoustics.sphere_solutions import sphere_mode_pressure

RHO, C, RADIUS = 1.21, 343.0, 0.2
FREQUENCY = 1000.0  # Hz, ka = 3.7
ELEMENT_SIZES = [0.2 / 5.5, 0.2 / 8.5, 0.2 / 13.5]  # about 500, 1200, 3000 vertices
N_MODES = 40  # skin shapes of a modal ATV job (the housing has 24-60 modes)
WARMUP = (
    "from axlewhine.acoustics.bem import assemble_exterior_problem as a; "
    "from axlewhine.acoustics.meshes import sphere_mesh as s; a(*s(0.1, 0.05), 500.0, 1.21, 343.0)"
)


def warmup(cache_dir: str) -> float:
    """Wall time of a fresh process that assembles a tiny problem with the given numba cache."""
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", WARMUP],
        check=True,
        env={**os.environ, "NUMBA_CACHE_DIR": cache_dir},
        capture_output=True,
    )
    return time.perf_counter() - t0


def per_frequency(element_size: float) -> dict:
    """Assemble and factorise one sphere skin at one frequency; modal ATVs of 20 microphones."""
    vertices, triangles = sphere_mesh(RADIUS, element_size)
    mics = microphone_positions(1.0)
    k = 2.0 * np.pi * FREQUENCY / C
    t0 = time.perf_counter()
    ops = helmholtz_matrices(vertices, triangles, k)
    t_asm = time.perf_counter() - t0
    t0 = time.perf_counter()
    scipy.linalg.lu_factor(ops.hypersingular, overwrite_a=True, check_finite=False)
    t_lu = time.perf_counter() - t0
    del ops
    t1 = time.perf_counter()
    problem = assemble_exterior_problem(vertices, triangles, FREQUENCY, RHO, C)
    t2 = time.perf_counter()
    shapes = np.random.default_rng(0).normal(size=(len(vertices), N_MODES))
    acoustic_transfer(problem, shapes, [mics])
    t3 = time.perf_counter()
    solution = solve_radiation(problem, np.ones(len(vertices), dtype=complex), mics)
    exact = sphere_mode_pressure(0, RADIUS, 1.0, k, RHO, C, mics)
    return {
        "dofs": len(vertices),
        "elements": len(triangles),
        "elements_per_wavelength": C / FREQUENCY / element_size,
        "assembly_s": t_asm,
        "lu_s": t_lu,
        "assembly_and_lu_s": t2 - t1,
        f"modal_atv_{N_MODES}_modes_20_mics_s": t3 - t2,
        "total_s": t3 - t1,
        "pulsating_sphere_rel_error": float(np.max(np.abs(solution.field_pressure - exact)) / np.max(np.abs(exact))),
    }


def main() -> dict:
    """Run the benchmark and write its JSON."""
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        cold = warmup(tmp)
        warm = warmup(tmp)
    print(json.dumps({"jit_cold_s": cold, "jit_cached_s": warm}), flush=True)
    per_frequency(RADIUS / 2.5)  # this process's cache load
    sizes = []
    for h in ELEMENT_SIZES:
        sizes.append(per_frequency(h))
        print(json.dumps(sizes[-1]), flush=True)
    dofs = np.array([s["dofs"] for s in sizes], dtype=float)
    result = {
        "machine": {
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "load_average_before": load_before,
            "load_average_after": os.getloadavg(),
        },
        "numba_threads": int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count())),
        "jit_warmup_process_cold_cache_s": cold,
        "jit_warmup_process_cached_s": warm,
        "frequency_hz": FREQUENCY,
        "sizes": sizes,
        "assembly_exponent_vs_dofs": float(np.polyfit(np.log(dofs), np.log([s["assembly_s"] for s in sizes]), 1)[0]),
        "total_exponent_vs_dofs": float(np.polyfit(np.log(dofs), np.log([s["total_s"] for s in sizes]), 1)[0]),
        "largest_under_60_s": bool(sizes[-1]["total_s"] < 60.0),
    }
    write_result("bench_bem", result)
    return result


if __name__ == "__main__":
    main()
