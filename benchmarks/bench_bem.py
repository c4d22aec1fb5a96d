"""Benchmark of the BEM stage: per-frequency Burton-Miller solve vs DOF count, and ATV reuse.

Targets (issue 8): one frequency on a ~3000-DOF skin under 60 s on 2 cores; cost growth with
the DOF count over three sizes (fitted exponent); the sound power of three study cases costs
no more than 1.2x one case, because the ATVs are computed once per geometry and frequency.
Skins are spheres of radius 0.2 m (analytic pulsating-sphere error reported beside the times).
Writes benchmarks/results/bench_bem.json and prints it.
"""

import json
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

from axlewhine.acoustics.atv import apply_transfer_vectors, cached_transfer_vectors, transfer_matrix
from axlewhine.acoustics.bem import assemble_exterior_problem, solve_radiation
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import sphere_mesh
from axlewhine.acoustics.sound_power import iso3745_sound_power_level
from axlewhine.acoustics.sphere_solutions import sphere_mode_pressure

ROOT = Path(__file__).resolve().parents[1]
RHO, C, RADIUS = 1.21, 343.0, 0.2
FREQUENCY = 1000.0  # Hz, ka = 3.7
ELEMENT_SIZES = [0.2 / 5.5, 0.2 / 8.5, 0.2 / 13.5]  # about 500, 1200, 3000 vertices
CASE_FREQUENCIES = np.array([660.0, 840.0, 1020.0])  # Hz, ch6 band


def per_frequency(element_size: float) -> dict:
    """Assemble, solve and build the 20 microphone ATVs on one sphere skin at one frequency."""
    vertices, triangles = sphere_mesh(RADIUS, element_size)
    mics = microphone_positions(1.0)
    t0 = time.perf_counter()
    problem = assemble_exterior_problem(vertices, triangles, FREQUENCY, RHO, C)
    problem.lhs.weak_form()
    problem.rhs.weak_form()
    t1 = time.perf_counter()
    solution = solve_radiation(problem, np.ones(len(vertices), dtype=complex), mics)
    t2 = time.perf_counter()
    transfer_matrix(problem, mics)
    t3 = time.perf_counter()
    exact = sphere_mode_pressure(0, RADIUS, 1.0, problem.wavenumber, RHO, C, mics)
    return {
        "dofs": len(vertices),
        "elements": len(triangles),
        "elements_per_wavelength": C / FREQUENCY / element_size,
        "assembly_s": t1 - t0,
        "gmres_and_field_s": t2 - t1,
        "gmres_iterations": solution.iterations,
        "atv_20_mics_s": t3 - t2,
        "total_s": t3 - t0,
        "pulsating_sphere_rel_error": float(np.max(np.abs(solution.field_pressure - exact)) / np.max(np.abs(exact))),
    }


def study_costs(element_size: float) -> dict:
    """Wall times of the ISO 3745 sound power of one and of three cases over the ch6 frequencies.

    The ATVs are computed on the first call of the cache; every case then reads the cache and
    applies dot products, so the three-case cost is the ATV cost once plus three cheap cases.
    """
    vertices, triangles = sphere_mesh(RADIUS, element_size)
    mics = microphone_positions(1.0)
    rng = np.random.default_rng(1)
    velocities = rng.normal(size=(3, CASE_FREQUENCIES.size, len(vertices))) * (1.0 + 0.0j)
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "atv.npz"

        def case(index: int) -> float:
            t0 = time.perf_counter()
            atvs = cached_transfer_vectors(cache, vertices, triangles, CASE_FREQUENCIES, mics, RHO, C)
            pressures = apply_transfer_vectors(atvs, velocities[index])
            iso3745_sound_power_level(CASE_FREQUENCIES, pressures, 1.0, 101325.0, 20.0)
            return time.perf_counter() - t0

        first, second, third = case(0), case(1), case(2)
    one, three = first, first + second + third
    return {"one_case_s": one, "three_cases_s": three, "added_case_s": second, "ratio": three / one, "ratio_at_most_1_2": bool(three <= 1.2 * one)}


def main() -> dict:
    """Run the benchmark and write its JSON."""
    t0 = time.perf_counter()
    per_frequency(RADIUS / 2.5)  # JIT compilation of the numba kernels (not cached by bempp-cl)
    warmup = time.perf_counter() - t0
    print(json.dumps({"jit_warmup_s": warmup}), flush=True)
    sizes = []
    for h in ELEMENT_SIZES:
        sizes.append(per_frequency(h))
        print(json.dumps(sizes[-1]), flush=True)
    dofs = np.array([s["dofs"] for s in sizes], dtype=float)
    totals = np.array([s["total_s"] for s in sizes])
    result = {
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load_average": os.getloadavg()},
        "jit_warmup_s": warmup,
        "frequency_hz": FREQUENCY,
        "sizes": sizes,
        "cost_exponent_vs_dofs": float(np.polyfit(np.log(dofs), np.log(totals), 1)[0]),
        "largest_under_60_s": bool(sizes[-1]["total_s"] < 60.0),
        "ch6_three_frequencies": study_costs(ELEMENT_SIZES[0]),
    }
    out = ROOT / "benchmarks" / "results" / "bench_bem.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    return result


if __name__ == "__main__":
    main()
