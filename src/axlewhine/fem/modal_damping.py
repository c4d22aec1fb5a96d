"""Viscous damping of a finite-element or reduced model with one ratio in every normal mode."""

from __future__ import annotations

import numpy as np

__all__ = ["modal_damping_matrix"]


def modal_damping_matrix(M: np.ndarray, K: np.ndarray, damping_ratio: float) -> np.ndarray:
    """Viscous damping with the same ratio in every mode of (K, M): C = M Psi diag(2 zeta w)
    Psi^T M, Psi mass-normalized.

    Parameters
    ----------
    M, K : ndarray, shape (n, n)
        Mass [kg, kg m^2] and stiffness [N/m, N m/rad] of a constrained (positive definite)
        model, e.g. a Craig-Bampton model.
    damping_ratio : float
        Modal damping ratio zeta [-], >= 0.

    Returns
    -------
    ndarray, shape (n, n)
        Damping matrix [N s/m, N m s/rad].
    """
    if not damping_ratio >= 0:
        raise ValueError(f"modal damping_ratio: expected >= 0, got {damping_ratio}")
    import scipy.linalg as sla  # here: most lumped-chain jobs never call this (0.3 s import)

    lam, psi = sla.eigh(K, M)
    if lam.min() <= 0:
        raise ValueError("K: expected positive definite (a constrained model)")
    mpsi = M @ psi
    return (mpsi * (2.0 * damping_ratio * np.sqrt(lam))) @ mpsi.T
