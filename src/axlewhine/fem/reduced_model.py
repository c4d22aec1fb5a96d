"""The Craig-Bampton reduced model's matrices and coordinates (built by
:func:`axlewhine.fem.craig_bampton.craig_bampton`, or read back from a job's NPZ): a module of
its own, with numpy only, so that the jobs that assemble a rotor from stored reduced models do
not import the sparse solvers of the reduction."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CraigBamptonModel:
    """Craig-Bampton reduced model, coordinates ordered [boundary DOFs, modal DOFs].

    Attributes
    ----------
    M, K : numpy.ndarray
        Reduced mass [kg-based] and stiffness matrices, (n_boundary + n_modes) square, symmetric.
    G : numpy.ndarray or None
        Reduced gyroscopic (or any third) matrix, skew-symmetry preserved; None if not given.
    T : numpy.ndarray
        Transformation Φ, full DOF x reduced DOF: u_full = T q.
    boundary_dofs : numpy.ndarray
        Indices of the retained DOFs in the full model, in the order of the reduced coordinates.
    n_boundary : int
        Number of boundary DOFs (the first n_boundary reduced coordinates).
    modal_frequencies_hz : numpy.ndarray
        Natural frequencies [Hz] of the kept fixed-interface modes, ascending.
    """

    M: np.ndarray
    K: np.ndarray
    G: np.ndarray | None
    T: np.ndarray
    boundary_dofs: np.ndarray
    n_boundary: int
    modal_frequencies_hz: np.ndarray

    @property
    def n_modes(self) -> int:
        """Number of kept fixed-interface modes."""
        return int(self.modal_frequencies_hz.size)
