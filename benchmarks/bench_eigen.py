"""Benchmark of the sparse eigen-solution: block shift-invert Lanczos (the workflow's solver with
PARDISO) against ARPACK's shift-invert Lanczos on the default housing, all modes below
``housing.response_cutoff_hz`` (the response basis of rule housing_modes). Same factorization,
same shift; reports wall times, vectors solved, and the largest frequency difference.
Writes benchmarks/results/bench_eigen.json and prints it.

Usage: .venv/bin/python benchmarks/bench_eigen.py
"""

import os
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from bench_record import write_result
from default_housing import default_housing_model

from axlewhine.fem.eigen import block_lanczos, count_modes_below, spd_solver


def main() -> dict:
    config, model = default_housing_model()
    cutoff = config["housing"]["response_cutoff_hz"]
    K, M = sp.csr_matrix(model.K), sp.csr_matrix(model.M)
    sigma = -(2.0 * np.pi * 0.1 * cutoff) ** 2  # the shift of modes_to_cutoff
    n_below = count_modes_below(K, M, cutoff)
    solve = spd_solver(K - sigma * M)
    calls = {"vectors": 0}

    def counted(b):
        calls["vectors"] += 1 if np.ndim(b) == 1 else np.shape(b)[1]
        return solve(b)

    t0 = time.perf_counter()
    lam_block, _ = block_lanczos(counted, M, sigma, n_below)
    t_block, v_block = time.perf_counter() - t0, calls["vectors"]
    calls["vectors"] = 0
    t0 = time.perf_counter()
    lam_arpack = spla.eigsh(K, k=n_below, M=M, sigma=sigma, which="LM",
                            OPinv=spla.LinearOperator(K.shape, matvec=counted, dtype=float))[0]
    t_arpack, v_arpack = time.perf_counter() - t0, calls["vectors"]
    f_block = np.sqrt(np.sort(lam_block)) / (2.0 * np.pi)
    f_arpack = np.sqrt(np.sort(lam_arpack)) / (2.0 * np.pi)
    result = {
        "n_dofs": int(K.shape[0]), "cutoff_hz": cutoff, "n_modes": int(n_below),
        "block_lanczos_s": t_block, "block_lanczos_vectors": v_block,
        "arpack_s": t_arpack, "arpack_vectors": v_arpack,
        "speed_up": t_arpack / t_block,
        "max_relative_frequency_difference": float(np.max(np.abs(f_block / f_arpack - 1.0))),
        "load_average": os.getloadavg()[0],
    }
    write_result("bench_eigen", result)
    return result


if __name__ == "__main__":
    main()
