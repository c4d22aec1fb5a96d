"""Acoustic transfer vectors (ATVs): the field pressure as a linear functional of the normal velocity.

At one frequency and on one skin, the pressure at field point j is p_j = sum_i H_ji v_i; row j of
H is the ATV of point j (p = ATV^T v_n). By the adjoint (reciprocity) form,

    p(x_j) = d_j . p_s - s_j . g,   A p_s = B g   =>   T = (A^{-T} d_j)^T B - s_j,

one LU factorisation of the Burton-Miller matrix A and one back-substitution per field point
give all ATVs, however many velocity cases follow. d_j and s_j are the double- and single-layer
potentials of the basis functions at x_j, integrated with bempp-cl's regular Gauss rule. In the
project's e^{+i w t} convention (see `bem`), H = -i w rho conj(T).

ATVs are cached per geometry in an NPZ file keyed by a hash of the mesh, the points and the air,
so adding a study case costs dot products, not BEM solves.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.linalg
import scipy.sparse
from tqdm import tqdm

from axlewhine import io
from axlewhine.acoustics.bem import ExteriorProblem, check_field_points, assemble_exterior_problem

LOG = logging.getLogger(__name__)
FORMULATION = "burton-miller eta=i/k, P1 pressure, bempp-cl 0.4.2"


@dataclass(frozen=True)
class TransferVectors:
    """ATVs of one skin at several frequencies.

    Attributes
    ----------
    frequencies : numpy.ndarray
        Frequencies in Hz, shape (n_f,).
    points : numpy.ndarray
        Field points in m, shape (n_p, 3).
    matrices : numpy.ndarray
        Complex H in Pa/(m/s), shape (n_f, n_p, n_v): p = H[f] @ v_n.
    key : str
        Hash of the mesh, points, air and formulation the ATVs belong to.
    """

    frequencies: np.ndarray
    points: np.ndarray
    matrices: np.ndarray
    key: str


def potential_matrices(problem: ExteriorProblem, points: np.ndarray, chunk: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Double-layer (pressure space) and single-layer (velocity space) potential matrices.

    Parameters
    ----------
    problem : ExteriorProblem
        The assembled problem (mesh, spaces, wavenumber).
    points : numpy.ndarray
        Exterior points, shape (n_p, 3), in m, away from the skin (smooth integrands).
    chunk : int
        Points handled per vectorised block.

    Returns
    -------
    double : numpy.ndarray
        D[j, i] = int dG(x_j, y)/dn_y phi_i(y) dS, shape (n_p, n_vertices), bempp convention.
    single : numpy.ndarray
        S[j, i] = int G(x_j, y) psi_i(y) dS, shape (n_p, n_v).
    """
    import bempp_cl.api as bempp
    from bempp_cl.api.integration import triangle_gauss

    pts = check_field_points(points)
    ref, weights = triangle_gauss.rule(bempp.GLOBAL_PARAMETERS.quadrature.regular)
    s, t = ref
    v, tri = problem.vertices, problem.triangles
    a, b, c = (v[tri[:, i]] for i in range(3))
    jac = np.cross(b - a, c - a)
    two_area = np.linalg.norm(jac, axis=1)
    normals = jac / two_area[:, None]
    y = (a[:, None, :] + s[None, :, None] * (b - a)[:, None, :] + t[None, :, None] * (c - a)[:, None, :]).reshape(-1, 3)
    w = (two_area[:, None] * weights[None, :]).ravel()
    n_y = np.repeat(normals, len(weights), axis=0)
    k = problem.wavenumber
    basis_p1 = np.stack([1.0 - s - t, s, t], axis=1)
    to_pressure = _basis_to_dofs(problem.pressure_space, basis_p1)
    to_velocity = _basis_to_dofs(problem.velocity_space, np.ones((len(weights), 1)) if problem.velocity_on == "elements" else basis_p1)
    double = np.empty((len(pts), to_pressure.shape[1]), dtype=complex)
    single = np.empty((len(pts), to_velocity.shape[1]), dtype=complex)
    for start in range(0, len(pts), chunk):
        x = pts[start : start + chunk]
        diff = y[None, :, :] - x[:, None, :]
        r = np.linalg.norm(diff, axis=2)
        green = np.exp(1j * k * r) / (4.0 * np.pi * r) * w
        dgreen = green * (1j * k - 1.0 / r) * np.einsum("pqi,qi->pq", diff, n_y) / r
        double[start : start + chunk] = (to_pressure.T @ dgreen.T).T
        single[start : start + chunk] = (to_velocity.T @ green.T).T
    return double, single


def _basis_to_dofs(space, basis: np.ndarray) -> scipy.sparse.csr_matrix:
    """Sparse map from (element, quadrature point) values to global DOFs of a bempp space."""
    n_elem, n_local = space.local2global.shape
    n_q = basis.shape[0]
    rows = (np.arange(n_elem)[:, None, None] * n_q + np.arange(n_q)[None, :, None]) * np.ones((1, 1, n_local), dtype=int)
    cols = np.broadcast_to(space.local2global[:, None, :], (n_elem, n_q, n_local))
    vals = basis[None, :, :] * space.local_multipliers[:, None, :]
    return scipy.sparse.csr_matrix((vals.ravel(), (rows.ravel(), cols.ravel())), shape=(n_elem * n_q, space.global_dof_count))


def transfer_matrix(problem: ExteriorProblem, points: np.ndarray) -> np.ndarray:
    """ATVs of the field points at the problem's frequency, by the adjoint (reciprocal) solve.

    Parameters
    ----------
    problem : ExteriorProblem
        The assembled problem.
    points : numpy.ndarray
        Exterior field points, shape (n_p, 3), in m.

    Returns
    -------
    numpy.ndarray
        Complex H, shape (n_p, n_v), in Pa/(m/s), such that p = H @ v_n (e^{+i w t} amplitudes).
    """
    import bempp_cl.api as bempp

    double, single = potential_matrices(problem, points)
    lhs = np.asarray(bempp.as_matrix(problem.lhs.weak_form()))
    rhs = np.asarray(bempp.as_matrix(problem.rhs.weak_form()))
    adjoint = scipy.linalg.lu_solve(scipy.linalg.lu_factor(lhs, check_finite=False), double.T, trans=1, check_finite=False)
    bempp_transfer = adjoint.T @ rhs - single
    omega = 2.0 * np.pi * problem.frequency
    return -1j * omega * problem.density * np.conj(bempp_transfer)


def geometry_key(
    vertices: np.ndarray, triangles: np.ndarray, points: np.ndarray, density: float, sound_speed: float, velocity_on: str
) -> str:
    """SHA-256 of everything the ATVs depend on except the frequency.

    Parameters
    ----------
    vertices, triangles : numpy.ndarray
        Skin mesh, (n, 3) in m and (m, 3).
    points : numpy.ndarray
        Field points, (n_p, 3) in m.
    density : float
        Air density in kg/m^3.
    sound_speed : float
        Speed of sound in m/s.
    velocity_on : str
        "vertices" or "elements".

    Returns
    -------
    str
        Hex digest.
    """
    digest = hashlib.sha256()
    for array in (np.asarray(vertices, dtype=float), np.asarray(triangles, dtype=np.int64), np.asarray(points, dtype=float)):
        digest.update(np.ascontiguousarray(array).tobytes())
        digest.update(str(array.shape).encode())
    digest.update(f"{density!r} {sound_speed!r} {velocity_on} {FORMULATION}".encode())
    return digest.hexdigest()


def save_transfer_vectors(path: str | Path, atvs: TransferVectors) -> None:
    """Write ATVs to an NPZ file atomically (through `axlewhine.io`).

    Parameters
    ----------
    path : str or pathlib.Path
        Target file (.npz).
    atvs : TransferVectors
        The ATVs.
    """
    io.write_npz(path, frequencies=atvs.frequencies, points=atvs.points, matrices=atvs.matrices, key=np.array(atvs.key))


def load_transfer_vectors(path: str | Path) -> TransferVectors:
    """Read ATVs written by `save_transfer_vectors`.

    Parameters
    ----------
    path : str or pathlib.Path
        NPZ file.

    Returns
    -------
    TransferVectors
        The stored ATVs.
    """
    data = io.read_npz(path)
    return TransferVectors(data["frequencies"], data["points"], data["matrices"], str(data["key"]))


def cached_transfer_vectors(
    path: str | Path,
    vertices: np.ndarray,
    triangles: np.ndarray,
    frequencies: np.ndarray,
    points: np.ndarray,
    density: float,
    sound_speed: float,
    velocity_on: str = "vertices",
) -> TransferVectors:
    """ATVs of one skin at the requested frequencies, computing only those not cached yet.

    Parameters
    ----------
    path : str or pathlib.Path
        NPZ cache file; read if its key matches, (re)written when frequencies are added.
    vertices, triangles : numpy.ndarray
        Skin mesh, (n, 3) in m and (m, 3), closed with outward normals.
    frequencies : numpy.ndarray
        Frequencies in Hz.
    points : numpy.ndarray
        Field points, (n_p, 3) in m.
    density : float
        Air density in kg/m^3.
    sound_speed : float
        Speed of sound in m/s.
    velocity_on : str
        "vertices" or "elements".

    Returns
    -------
    TransferVectors
        ATVs at `frequencies`, in their order.
    """
    frequencies = np.atleast_1d(np.asarray(frequencies, dtype=float))
    key = geometry_key(vertices, triangles, points, density, sound_speed, velocity_on)
    known_f, known_h = np.empty(0), None
    if Path(path).exists():
        cached = load_transfer_vectors(path)
        if cached.key == key:
            known_f, known_h = cached.frequencies, cached.matrices
        else:
            LOG.info("ATV cache %s belongs to another geometry; recomputing", path)
    missing = [f for f in frequencies if not np.any(np.isclose(known_f, f, rtol=1e-12, atol=0.0))]
    if missing:
        new = np.stack(
            [
                transfer_matrix(assemble_exterior_problem(vertices, triangles, f, density, sound_speed, velocity_on), points)
                for f in tqdm(missing, desc="ATV solves", unit="freq")
            ]
        )
        known_f = np.concatenate([known_f, missing])
        known_h = new if known_h is None else np.concatenate([known_h, new])
        save_transfer_vectors(path, TransferVectors(known_f, np.asarray(points, dtype=float), known_h, key))
    index = [int(np.flatnonzero(np.isclose(known_f, f, rtol=1e-12, atol=0.0))[0]) for f in frequencies]
    return TransferVectors(frequencies, np.asarray(points, dtype=float), known_h[index], key)


def apply_transfer_vectors(atvs: TransferVectors, velocities: np.ndarray) -> np.ndarray:
    """Field pressures of one or many velocity cases: p = H v_n per frequency (dot products only).

    Parameters
    ----------
    atvs : TransferVectors
        ATVs, matrices of shape (n_f, n_p, n_v).
    velocities : numpy.ndarray
        Complex normal velocities in m/s, shape (..., n_f, n_v) (leading axes are cases).

    Returns
    -------
    numpy.ndarray
        Complex pressure amplitudes in Pa, shape (..., n_f, n_p).
    """
    v = np.asarray(velocities)
    n_f, _, n_v = atvs.matrices.shape
    if v.shape[-2:] != (n_f, n_v):
        raise ValueError(f"velocities: expected trailing shape ({n_f}, {n_v}) (frequencies, velocity DOFs), got {v.shape}")
    return np.einsum("fpv,...fv->...fp", atvs.matrices, v)
