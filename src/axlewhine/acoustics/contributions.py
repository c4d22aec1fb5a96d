"""Contributions to a quadratic total: transfer paths, housing modes and skin panels.

A response that is a sum of parts, y = sum_k y_k (complex, over outputs such as the 20 ISO 3745
microphones or the 3 nose acceleration components), has the quadratic total S = sum_o |y_o|^2.
The share of part k is its in-phase projection on the total,

    s_k = Re( sum_o y_k,o conj(y_o) ) / S,

so the shares sum to one exactly (they may be negative: a part in anti-phase cancels), and the
complex projections c_k = sum_o y_k,o conj(y_o) / sqrt(S) sum to the total's norm sqrt(S). The
ISO 3745 sound power is proportional to the microphones' mean square at each line (the
A-weighting and C1, C2 corrections are one factor per line), so the power of part k is s_k W.
A skin panel's share is its part of the surface-intensity power, 1/2 Re(p conj(v_n)) integrated
over its vertices' areas, which sums to the total intensity power over the skin.
"""

from __future__ import annotations

import numpy as np


def quadratic_shares(parts: np.ndarray, total: np.ndarray | None = None) -> np.ndarray:
    """Share of each part in the quadratic total, Re(sum_o y_k conj(y)) / sum_o |y|^2.

    Parameters
    ----------
    parts : numpy.ndarray
        Complex parts y_k, shape (n_parts, ..., n_out); they sum to the total.
    total : numpy.ndarray, optional
        The total y, shape (..., n_out) (default: the sum of the parts).

    Returns
    -------
    numpy.ndarray
        Shares [-], shape (n_parts, ...); they sum to one where the total is not zero (0 where it is).
    """
    parts = np.asarray(parts)
    total = parts.sum(axis=0) if total is None else np.asarray(total)
    norm = np.sum(np.abs(total) ** 2, axis=-1)
    cross = np.real(np.sum(parts * np.conj(total), axis=-1))
    return np.divide(cross, norm, out=np.zeros_like(cross), where=norm > 0)


def complex_projections(parts: np.ndarray, total: np.ndarray | None = None) -> np.ndarray:
    """Complex projections sum_o y_k conj(y) / |y| of each part on the total (they sum to |y|).

    Parameters
    ----------
    parts : numpy.ndarray
        Complex parts, shape (n_parts, ..., n_out).
    total : numpy.ndarray, optional
        The total, shape (..., n_out) (default: the sum of the parts).

    Returns
    -------
    numpy.ndarray
        Complex, shape (n_parts, ...), in the unit of the parts.
    """
    parts = np.asarray(parts)
    total = parts.sum(axis=0) if total is None else np.asarray(total)
    norm = np.sqrt(np.sum(np.abs(total) ** 2, axis=-1))
    cross = np.sum(parts * np.conj(total), axis=-1)
    return np.divide(cross, norm, out=np.zeros_like(cross), where=norm > 0)


def modal_parts(transfer: np.ndarray, modal_velocity: np.ndarray, groups: list[np.ndarray]) -> np.ndarray:
    """Microphone pressures of groups of basis coordinates, p_g = sum_{j in g} H_j (i w q_j).

    Parameters
    ----------
    transfer : numpy.ndarray
        Modal ATVs, complex (n_f, n_p, n_b) [Pa s].
    modal_velocity : numpy.ndarray
        Modal velocities i w q, complex (n_f, n_b) [1/s].
    groups : list of numpy.ndarray
        Indices of the basis coordinates of each group (e.g. each mode alone, the residual shapes
        together); together they should hold every coordinate once.

    Returns
    -------
    numpy.ndarray
        Complex (n_groups, n_f, n_p) [Pa].
    """
    h, v = np.asarray(transfer), np.asarray(modal_velocity)
    return np.stack([np.einsum("fpb,fb->fp", h[:, :, g], v[:, g]) for g in groups])


def vertex_areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Lumped area of each vertex: a third of each adjacent triangle's area [m^2], (n_v,)."""
    v = np.asarray(vertices, dtype=float)
    tri = np.asarray(triangles, dtype=np.int64)
    area = 0.5 * np.linalg.norm(np.cross(v[tri[:, 1]] - v[tri[:, 0]], v[tri[:, 2]] - v[tri[:, 0]]), axis=1)
    out = np.zeros(len(v))
    for k in range(3):
        np.add.at(out, tri[:, k], area / 3.0)
    return out


def panel_powers(pressure: np.ndarray, normal_velocity: np.ndarray, areas: np.ndarray,
                 labels: np.ndarray, n_panels: int) -> np.ndarray:
    """Surface-intensity power of each panel, sum over its vertices of 1/2 Re(p conj(v_n)) A [W].

    Parameters
    ----------
    pressure : numpy.ndarray
        Complex surface pressure at the vertices [Pa], (n_v,).
    normal_velocity : numpy.ndarray
        Complex outward normal velocity at the vertices [m/s], (n_v,).
    areas : numpy.ndarray
        Lumped vertex areas [m^2], (n_v,).
    labels : numpy.ndarray
        Panel index of each vertex, (n_v,), in 0 .. n_panels - 1.
    n_panels : int
        Number of panels.

    Returns
    -------
    numpy.ndarray
        Power of each panel [W], (n_panels,); they sum to the skin's total intensity power.
    """
    density = 0.5 * np.real(np.asarray(pressure) * np.conj(np.asarray(normal_velocity))) * areas
    return np.bincount(np.asarray(labels), weights=density, minlength=n_panels)
