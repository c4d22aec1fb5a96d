"""Acoustic transfer vectors (ATVs): field pressure as a linear functional of the normal velocity.

At one frequency and on one skin, the pressure at field point j is p_j = sum_i H_ji v_i; row j of
H is the ATV of point j (p = ATV^T v_n). Two ways to compute them from one LU factorisation of the
Burton-Miller matrix A (see `bem`, A p_s = B g, p(x_j) = d_j . p_s - s_j . g):

- reciprocity (adjoint): T = (A^{-T} d_j)^T B - s_j, one back-substitution per field point, for
  any velocity on the skin (`transfer_matrix`);
- modal: on a basis of n_b skin shapes N (normal displacement per unit modal coordinate, equal to
  the normal velocity per unit modal velocity), X = A^{-1} B N and F = D X - S N, one
  back-substitution per mode, however many field points (`acoustic_transfer`). The velocity of a
  case is v_n = N (i w q), so p = H_modal (i w q) costs dot products per case.

In the project's e^{+i w t} convention, H = -i w rho conj(T) (the data are conjugated on the way
in and out, and N is real).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from axlewhine.acoustics.bem import ExteriorProblem, check_field_points, potential_matrices


@dataclass(frozen=True)
class AcousticTransfer:
    """Modal ATVs of one skin at one frequency (e^{+i w t} amplitudes per unit modal velocity).

    Attributes
    ----------
    frequency : float
        Frequency [Hz].
    field : list of numpy.ndarray
        Per point set, complex (n_p, n_b) in Pa s: p = field @ (i w q), q the modal coordinates.
    surface : numpy.ndarray
        Complex (n_vertices, n_b) in Pa s: surface pressure per unit modal velocity.
    power : numpy.ndarray
        Complex (n_b, n_b) [W s^2], N^T M surface: the intensity power of a case is
        1/2 Re(qdot^H power qdot) with qdot = i w q in 1/s.
    """

    frequency: float
    field: list
    surface: np.ndarray
    power: np.ndarray


def transfer_matrix(problem: ExteriorProblem, points: np.ndarray) -> np.ndarray:
    """ATVs of the field points at the problem's frequency, by the adjoint (reciprocal) solve.

    Parameters
    ----------
    problem : ExteriorProblem
        The factorised problem.
    points : numpy.ndarray
        Exterior field points, shape (n_p, 3), in m.

    Returns
    -------
    numpy.ndarray
        Complex H, shape (n_p, n_vertices), [Pa/(m/s)], such that p = H @ v_n (e^{+i w t}).
    """
    double, single = potential_matrices(problem, check_field_points(points))
    adjoint = scipy.linalg.lu_solve(problem.lu, double.T, trans=1, check_finite=False)
    bempp_transfer = adjoint.T @ problem.rhs - single
    omega = 2.0 * np.pi * problem.frequency
    return -1j * omega * problem.density * np.conj(bempp_transfer)


def acoustic_transfer(problem: ExteriorProblem, shapes: np.ndarray, point_sets: list[np.ndarray]) -> AcousticTransfer:
    """Modal ATVs, surface pressure and intensity-power matrix on a basis of skin shapes.

    Parameters
    ----------
    problem : ExteriorProblem
        The factorised problem.
    shapes : numpy.ndarray
        Real outward normal displacement of each basis shape at the vertices per unit modal
        coordinate, shape (n_vertices, n_b), in m.
    point_sets : list of numpy.ndarray
        Exterior point sets, each (n_p, 3) [m].

    Returns
    -------
    AcousticTransfer
        Field ATVs per point set, surface pressure and power matrix per unit modal velocity.
    """
    n = np.asarray(shapes, dtype=float)
    if n.ndim != 2 or n.shape[0] != problem.n_vertices:
        raise ValueError(f"shapes: expected shape ({problem.n_vertices}, n_b) at the vertices, got {n.shape}")
    x = scipy.linalg.lu_solve(problem.lu, problem.rhs @ n, check_finite=False)
    factor = -1j * 2.0 * np.pi * problem.frequency * problem.density
    fields = []
    for points in point_sets:
        double, single = potential_matrices(problem, check_field_points(points))
        fields.append(factor * np.conj(double @ x - single @ n))
    surface = factor * np.conj(x)
    return AcousticTransfer(problem.frequency, fields, surface, n.T @ (problem.mass @ surface))
