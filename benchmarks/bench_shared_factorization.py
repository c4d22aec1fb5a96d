"""Benchmark of one factorization shared between a housing's static solves and its modes, on
the default housing (rule housing_modes' response basis, rule housing_cb's Craig-Bampton model).

The housing is held at its mounting, so K (and, the sleeves fixed, K_II) is positive definite:
the Lanczos can run at shift 0 on the factorization the residual shapes (the constraint modes)
need anyway. Each variant runs in its own order A (separate factorizations: K - sigma M at the
default negative shift, then K), B (shared, shift 0); reports the wall times and the largest
differences of the frequencies and of the residual shapes / constraint modes.
Writes benchmarks/results/bench_shared_factorization.json and prints it.

Usage: .venv/bin/python benchmarks/bench_shared_factorization.py
"""

import os

import numpy as np
import scipy.sparse as sp
from bench_record import timed, write_result
from default_housing import default_housing_model

from axlewhine.fem.craig_bampton import craig_bampton
from axlewhine.fem.eigen import modes_to_cutoff, spd_solver
from axlewhine.housing.modes import response_basis


def _relative(a: np.ndarray, b: np.ndarray) -> float:
    """Largest column-wise relative difference of two matrices (columns up to sign)."""
    sign = np.sign(np.sum(a * b, axis=0))
    return float(np.max(np.linalg.norm(a - sign * b, axis=0) / np.linalg.norm(b, axis=0)))


def response_separate(model, cutoff: float):
    """Main's response basis before the change: modes on K - sigma M, residual on K."""
    modes = modes_to_cutoff(model.K, model.M, cutoff_hz=cutoff)
    solve = spd_solver(model.K)
    masters = model.master_dofs.ravel()
    unit = np.zeros((model.K.shape[0], masters.size))
    unit[masters, np.arange(masters.size)] = 1.0
    residual = solve(unit) - modes.shapes @ (modes.shapes[masters].T / modes.omega_squared[:, None])
    return modes.frequencies_hz, residual


def cb_separate(model, cutoff: float):
    """Craig-Bampton's interior before the change: K_II for the constraint modes, K_II - sigma
    M_II for the fixed-interface modes."""
    b = model.master_dofs.ravel()
    interior = np.setdiff1d(np.arange(model.K.shape[0]), b)
    K, M = sp.csr_array(model.K), sp.csr_array(model.M)
    K_II, M_II = K[interior][:, interior], M[interior][:, interior]
    phi_c = -spd_solver(K_II)(K[interior][:, b].toarray())
    return modes_to_cutoff(K_II, M_II, cutoff_hz=cutoff).frequencies_hz, phi_c


def main() -> dict:
    config, model = default_housing_model()
    h = config["housing"]
    (f_a, res_a), t_resp_a = timed(lambda: response_separate(model, h["response_cutoff_hz"]))
    basis, t_resp_b = timed(lambda: response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"]))
    (f_ca, phi_ca), t_cb_a = timed(lambda: cb_separate(model, h["cutoff_hz"]))
    cb, t_cb_b = timed(lambda: craig_bampton(model.M, model.K, model.master_dofs.ravel(), cutoff_hz=h["cutoff_hz"]))
    interior = np.setdiff1d(np.arange(model.K.shape[0]), model.master_dofs.ravel())
    n_b = cb.n_boundary
    result = {
        "n_dofs": int(model.K.shape[0]),
        "response_cutoff_hz": h["response_cutoff_hz"],
        "response_modes": int(f_a.size),
        "response_separate_s": t_resp_a,
        "response_shared_s": t_resp_b,
        "response_max_relative_frequency_difference": float(np.max(np.abs(basis.modes.frequencies_hz / f_a - 1.0))),
        "response_max_relative_residual_difference": _relative(basis.transfer.residual, res_a),
        "cb_cutoff_hz": h["cutoff_hz"],
        "cb_modes": int(f_ca.size),
        "cb_separate_s": t_cb_a,
        "cb_shared_s": t_cb_b,
        "cb_max_relative_frequency_difference": float(np.max(np.abs(cb.modal_frequencies_hz / f_ca - 1.0))),
        "cb_max_relative_constraint_mode_difference": _relative(cb.T[interior][:, :n_b], phi_ca),
        "load_average": os.getloadavg()[0],
    }
    write_result("bench_shared_factorization", result)
    return result


if __name__ == "__main__":
    main()
