"""One way to attach a substructure (propeller shaft, housing, ...) to the geared rotor.

A substructure is its own matrices M_s, K_s, C_s, G_s (G per unit pinion speed) in its own
coordinates q, and links to the model built so far (coordinates x). A link is a spring of
stiffness k (and a damper c) on the port coordinates v = A x + B q:

    V = 1/2 v^T k v,   so   K += P^T k P,  C += P^T c P,  P = [A, B].

Attaching appends q after x:

    M = blockdiag(M_x, M_s),  K = blockdiag(K_x, K_s) + sum P^T k P,  likewise C,
    G = blockdiag(G_x, G_s).

A link's model map A may be narrower than the model: its columns are the model's first
coordinates (the 14 lumped DOFs, say) and the rest are zero, so one substructure attaches the
same way whatever was attached before it, and substructures attach in any order (the results
differ by a permutation of the appended coordinates).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from .lumped import GearedRotor, SupportLink

__all__ = ["Link", "Substructure", "attach", "two_port_link", "grounded_stiffness"]


@dataclass(frozen=True)
class Link:
    """A spring (and damper) between model coordinates x and substructure coordinates q.

    Attributes
    ----------
    stiffness : ndarray (d, d)
        Stiffness k on the ports v = ``model_map`` x + ``sub_map`` q, positive semi-definite
        [N/m, N, N m/rad]; its symmetric part acts (energy 1/2 v^T k v).
    model_map : ndarray (d, n_x)
        Ports per unit model coordinate, on the model's first n_x coordinates [-, m].
    sub_map : ndarray (d, n_q)
        Ports per unit substructure coordinate [-, m].
    damping : ndarray (d, d) or None
        Viscous damping c on the port velocities [N s/m, N m s/rad]; none if None.
    support : str or None
        Body ("pinion" or "gear") whose support this link is: attaching records it as the
        body's :class:`~axlewhine.dynamics.lumped.SupportLink` (bearing-force recovery).
    """

    stiffness: np.ndarray
    model_map: np.ndarray
    sub_map: np.ndarray
    damping: np.ndarray | None = None
    support: str | None = None

    def __post_init__(self):
        d = self.stiffness.shape[0]
        for name in ("stiffness", "damping"):
            a = getattr(self, name)
            if a is not None and a.shape != (d, d):
                raise ValueError(f"link {name}: expected shape ({d}, {d}), got {a.shape}")
        for name in ("model_map", "sub_map"):
            a = getattr(self, name)
            if a.ndim != 2 or a.shape[0] != d:
                raise ValueError(f"link {name}: expected {d} rows (the ports), got {a.shape}")
        lam = np.linalg.eigvalsh(0.5 * (self.stiffness + self.stiffness.T))
        if lam.min() < -1e-9 * max(lam.max(), 0.0):   # round-off of free (rigid) port motions
            raise ValueError(f"link stiffness: expected positive semi-definite, got "
                             f"eigenvalues {lam}")

    def ports(self, n_model: int) -> np.ndarray:
        """Ports per unit coordinate of [x; q], P = [A padded with zeros to n_model columns, B].

        Parameters
        ----------
        n_model : int
            Number of model coordinates x (at least the model map's columns).

        Returns
        -------
        ndarray (d, n_model + n_q)
            [-, m].
        """
        n_x = self.model_map.shape[1]
        if n_x > n_model:
            raise ValueError(f"link model_map acts on {n_x} coordinates, the model has {n_model}")
        return np.hstack([self.model_map, np.zeros((self.model_map.shape[0], n_model - n_x)),
                          self.sub_map])


def two_port_link(stiffness: np.ndarray, model_ports: np.ndarray, sub_ports: np.ndarray,
                  damping: np.ndarray | None = None, support: str | None = None) -> Link:
    """A multi-port spring on v = [model_ports x; sub_ports q] (energy 1/2 v^T k v) as a link.

    Unlike a spring on the difference of its two ends, a condensed shaft-bearing model couples
    a body's DOFs and several outer rings through one full matrix.

    Parameters
    ----------
    stiffness : ndarray (d_x + d_q, d_x + d_q)
        Port stiffness, model ports first [N/m, N, N m/rad].
    model_ports : ndarray (d_x, n_x)
        Model ports per unit model coordinate [-, m].
    sub_ports : ndarray (d_q, n_q)
        Substructure ports per unit substructure coordinate [-, m].
    damping : ndarray, shape like ``stiffness``, optional
        Port damping [N s/m, N m s/rad].
    support : str, optional
        As :attr:`Link.support`.
    """
    d_x, d_q = model_ports.shape[0], sub_ports.shape[0]
    return Link(stiffness, np.vstack([model_ports, np.zeros((d_q, model_ports.shape[1]))]),
                np.vstack([np.zeros((d_x, sub_ports.shape[1])), sub_ports]), damping, support)


@dataclass(frozen=True)
class Substructure:
    """A component in its own coordinates q and its links to the model.

    Attributes
    ----------
    M, K, C, G : ndarray (n_q, n_q)
        Mass [kg, kg m^2], stiffness [N/m, N m/rad], viscous damping [N s/m, N m s/rad] and
        gyroscopic matrix per unit pinion speed [kg m^2] (zero for a non-rotating part).
    links : tuple of Link
        Springs to the model's coordinates.
    labels : tuple of str
        Names of the coordinates q.
    whirl_pairs : tuple of (int, int)
        Coordinates (x, z) within q of points whirling about the pinion axis; empty if none.
    """

    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    links: tuple[Link, ...]
    labels: tuple[str, ...]
    whirl_pairs: tuple[tuple[int, int], ...] = ()

    def __post_init__(self):
        n = self.M.shape[0]
        for name in ("M", "K", "C", "G"):
            if getattr(self, name).shape != (n, n):
                raise ValueError(f"substructure {name}: expected shape ({n}, {n}), got "
                                 f"{getattr(self, name).shape}")
        if len(self.labels) != n:
            raise ValueError(f"substructure has {len(self.labels)} labels for {n} coordinates")
        for j, link in enumerate(self.links):
            if link.sub_map.shape[1] != n:
                raise ValueError(f"links[{j}].sub_map: expected {n} columns, got "
                                 f"{link.sub_map.shape[1]}")
        if any(not 0 <= i < n for pair in self.whirl_pairs for i in pair):
            raise ValueError(f"whirl_pairs {self.whirl_pairs}: expected indices in [0, {n - 1}]")


def attach(model: GearedRotor, sub: Substructure) -> GearedRotor:
    """The model with the substructure's coordinates appended and its links added.

    Parameters
    ----------
    model : GearedRotor
        The model built so far (14 lumped coordinates, perhaps with substructures).
    sub : Substructure

    Returns
    -------
    GearedRotor
        Matrices of size n_x + n_q; ``h`` padded with zeros; the links marked ``support``
        appended to ``support_links`` (earlier ones padded with zeros); labels and whirl pairs
        appended.
    """
    import scipy.linalg as sla  # here: cases without substructures never pay its 0.3 s import

    n_x, n_q = model.M.shape[0], sub.M.shape[0]
    if any(a.shape != (n_x, n_x) for a in (model.K_structure, model.C_structure, model.G)) or (
            model.h.shape != (n_x,) or len(model.labels) != n_x):
        raise ValueError(f"model: M, K_structure, C_structure, G must be {n_x} x {n_x}, h and "
                         f"labels of {n_x}")
    K = sla.block_diag(model.K_structure, sub.K)
    C = sla.block_diag(model.C_structure, sub.C)
    supports = [SupportLink(s.body, s.stiffness, s.damping,
                            np.hstack([s.ports, np.zeros((s.ports.shape[0], n_q))]))
                for s in model.support_links]
    for link in sub.links:
        P = link.ports(n_x)
        k = P.T @ link.stiffness @ P
        K += 0.5 * (k + k.T)
        if link.damping is not None:
            C += P.T @ link.damping @ P
        if link.support is not None:
            damping = np.zeros_like(link.stiffness) if link.damping is None else link.damping
            supports.append(SupportLink(link.support, link.stiffness, damping, P))
    return replace(model, M=sla.block_diag(model.M, sub.M), K_structure=K, C_structure=C,
                   G=sla.block_diag(model.G, sub.G), h=np.r_[model.h, np.zeros(n_q)],
                   support_links=tuple(supports), labels=model.labels + tuple(sub.labels),
                   whirl_pairs=model.whirl_pairs + tuple((n_x + i, n_x + j)
                                                         for i, j in sub.whirl_pairs))


def grounded_stiffness(links: Sequence[Link], n_model: int) -> np.ndarray:
    """Stiffness the links add to the model with the substructure held fixed (q = 0).

    Parameters
    ----------
    links : sequence of Link
    n_model : int
        Number of model coordinates.

    Returns
    -------
    ndarray (n_model, n_model)
        sum A^T k A [N/m, N, N m/rad] (a rigid housing's support stiffness).
    """
    K = np.zeros((n_model, n_model))
    for link in links:
        A = link.ports(n_model)[:, :n_model]
        K += A.T @ link.stiffness @ A
    return K
