"""Benchmark of PARDISO's iterative refinement in the housing's SPD solves (fem.eigen.spd_solver),
on the default housing: one factorization of K, then the same right-hand sides solved with the
MKL default (two refinement steps on every solve) and without refinement (the project's
choice): the time of one right-hand side (median of 5) and of 135 at once (rule
design_housing_reanalysis' block), their relative residuals and the solutions' difference; then
rule housing_modes' whole response basis with refinement restored and as the code runs it.
Writes benchmarks/results/bench_spd_refinement.json and prints it.

Usage: .venv/bin/python benchmarks/bench_spd_refinement.py
"""

import os
import statistics

import numpy as np
import pypardiso
import scipy.sparse as sp
from bench_record import timed, write_result
from default_housing import default_housing_model

from axlewhine.housing.modes import response_basis

#: PARDISO's iterative refinement parameter (1-based iparm index)
REFINEMENT = 8


def _residual(K, x, b) -> float:
    """Largest column-wise ||b - K x|| / ||b||."""
    r = b - K @ x
    return float(np.max(np.linalg.norm(r.reshape(len(b), -1), axis=0)
                        / np.linalg.norm(b.reshape(len(b), -1), axis=0)))


def _columns(a: np.ndarray, b: np.ndarray) -> float:
    """Largest column-wise ||a - b|| / ||b||."""
    return float(np.max(np.linalg.norm(a - b, axis=0) / np.linalg.norm(b, axis=0)))


def solves(K, b: np.ndarray, refine: bool) -> dict:
    """Factorize K's upper triangle, then solve one column five times and ``b`` at once."""
    upper = sp.triu(sp.csr_matrix(K), format="csr")
    upper.sort_indices()
    solver = pypardiso.PyPardisoSolver(mtype=2)
    solver.factorize(upper)
    if not refine:
        solver.set_iparm(REFINEMENT, 0)
    times = [timed(lambda: solver.solve(upper, b[:, 0]))[1] for _ in range(5)]
    x, t_block = timed(lambda: solver.solve(upper, b))
    steps = int(solver.get_iparm(7))
    solver.free_memory(everything=True)
    return {"one_rhs_s": statistics.median(times), "block_s": t_block, "refinement_steps": steps,
            "relative_residual": _residual(K, x, b), "x": x}


def main() -> dict:
    config, model = default_housing_model()
    h = config["housing"]
    b = np.random.default_rng(0).standard_normal((model.K.shape[0], 135))
    default = solves(model.K, b, refine=True)
    chosen = solves(model.K, b, refine=False)
    x_a, x_b = default.pop("x"), chosen.pop("x")
    keep = pypardiso.PyPardisoSolver.set_iparm
    pypardiso.PyPardisoSolver.set_iparm = lambda self, i, v: None if i == REFINEMENT else keep(self, i, v)
    basis_a, t_a = timed(lambda: response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"]))
    pypardiso.PyPardisoSolver.set_iparm = keep
    basis_b, t_b = timed(lambda: response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"]))
    f_a, f_b = basis_a.modes.frequencies_hz, basis_b.modes.frequencies_hz
    r_a, r_b = basis_a.transfer.residual, basis_b.transfer.residual
    result = {
        "n_dofs": int(model.K.shape[0]),
        "threads": os.environ.get("MKL_NUM_THREADS", "MKL default"),
        "mkl_default": default,
        "no_refinement": chosen,
        "solution_max_relative_difference": _columns(x_b, x_a),
        "response_basis_with_refinement_s": t_a,
        "response_basis_without_s": t_b,
        "response_modes": [int(f_a.size), int(f_b.size)],
        "response_max_relative_frequency_difference": float(np.max(np.abs(f_b / f_a - 1.0))),
        "response_max_relative_residual_difference": _columns(r_b, r_a),
        "load_average": os.getloadavg()[0],
    }
    write_result("bench_spd_refinement", result)
    return result


if __name__ == "__main__":
    main()
