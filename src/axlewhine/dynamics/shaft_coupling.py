"""Gear-shaft coupled system (eq 6.42): the 14-DOF model plus the Craig-Bampton shaft.

The assembled coordinates are [the 14 lumped DOFs, the shaft's CB coordinates (boundary DOFs,
then fixed-interface modes)], so the first 14 columns of a response are the 14-DOF response the
bearing-force recovery takes. M, C and G are block diagonal (G1 and G_s on the diagonal, both
per unit pinion speed: the shaft turns with the pinion); the universal joint adds its stiffness
between the shaft's joint-end x, z and the pinion's (x_p, z_p, th_px, th_pz).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.linalg as sla

from axlewhine.dynamics.lumped import LABELS, N_DOF
from axlewhine.fem.craig_bampton import CraigBamptonModel
from axlewhine.shafts.ujoint import ujoint_stiffness
from axlewhine.shafts.whirl import WhirlModes, whirl_modes

__all__ = ["CoupledSystem", "PINION_LATERAL", "couple_propeller_shaft", "harmonic_response",
           "coupled_modes"]

#: 14-DOF indices of (x_p, z_p, th_px, th_pz), the pinion DOFs the joint acts on.
PINION_LATERAL = np.array([LABELS.index(n) for n in ("x_p", "z_p", "th_px", "th_pz")])


@dataclass(frozen=True)
class CoupledSystem:
    """Assembled gear-shaft system M q'' + (C + Omega G) q' + K q = f.

    Attributes
    ----------
    M, K, C, G : numpy.ndarray
        Mass, stiffness, damping and gyroscopic (per unit pinion speed) matrices, n x n.
    labels : tuple of str
        Coordinate names: the 14 lumped labels, the shaft boundary labels, ``shaft_mode_{i}``.
    lateral_x, lateral_z : numpy.ndarray
        Indices of the physical lateral x and matching z DOFs (pinion, shaft boundary nodes),
        used to classify whirl.
    """

    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    labels: tuple[str, ...]
    lateral_x: np.ndarray
    lateral_z: np.ndarray

    def index(self, label: str) -> int:
        """Position of coordinate ``label``."""
        return self.labels.index(label)


def _lumped(name: str, A) -> np.ndarray:
    A = np.asarray(A, dtype=float)
    if A.shape != (N_DOF, N_DOF):
        raise ValueError(f"{name} must be the {N_DOF} x {N_DOF} lumped matrix, got {A.shape}")
    return A


def couple_propeller_shaft(M1, K1, C1, G1, shaft: CraigBamptonModel, coupling_stiffness: float,
                           lever: float, *, shaft_boundary_labels: Sequence[str] | None = None,
                           shaft_lateral: Sequence[tuple[int, int]] = ((0, 1), (2, 3)),
                           shaft_modal_damping_ratio: float = 0.0) -> CoupledSystem:
    """Assemble the 14-DOF model with the reduced propeller shaft through the universal joint.

    Parameters
    ----------
    M1, K1, C1, G1 : numpy.ndarray
        14 x 14 mass [kg, kg m²], stiffness [N/m, ...], damping [N s/m, ...] and gyroscopic
        (per unit pinion speed, [kg m²]) matrices of the lumped model.
    shaft : CraigBamptonModel
        Shaft model with G (per unit shaft speed, equal to the pinion speed), e.g. from
        :func:`axlewhine.shafts.propeller.reduce_shaft`.
    coupling_stiffness : float
        Universal-joint lateral stiffness K_coup [N/m]; 0 decouples the systems.
    lever : float
        Joint position along +y from the pinion mass centre, L [m].
    shaft_boundary_labels : sequence of str, optional
        Names of the shaft boundary coordinates (default ``shaft_b{i}``).
    shaft_lateral : sequence of (int, int)
        Reduced shaft coordinates (x, z) of each retained node, the joint end first; the
        default matches :func:`axlewhine.shafts.propeller.reduce_shaft`.
    shaft_modal_damping_ratio : float
        Viscous damping ratio [-] of the shaft's fixed-interface modes (modal mass 1, so
        2 zeta omega_i on the diagonal); the boundary DOFs stay undamped.

    Returns
    -------
    CoupledSystem
    """
    M1, K1, C1, G1 = (_lumped(n, A) for n, A in (("M1", M1), ("K1", K1), ("C1", C1), ("G1", G1)))
    if shaft.G is None:
        raise ValueError("shaft CraigBamptonModel has no G: reduce the shaft with its "
                         "gyroscopic matrix")
    if not 0.0 <= shaft_modal_damping_ratio < 1.0:
        raise ValueError(f"shaft_modal_damping_ratio must be in [0, 1), got "
                         f"{shaft_modal_damping_ratio}")
    nb, n_red = shaft.n_boundary, shaft.M.shape[0]
    pairs = np.asarray(shaft_lateral, dtype=int).reshape(-1, 2)
    if pairs.size == 0 or pairs.min() < 0 or pairs.max() >= nb:
        raise ValueError(f"shaft_lateral must index shaft boundary DOFs in [0, {nb - 1}], got "
                         f"{pairs.tolist()}")
    if shaft_boundary_labels is None:
        shaft_boundary_labels = [f"shaft_b{i}" for i in range(nb)]
    if len(shaft_boundary_labels) != nb:
        raise ValueError(f"shaft_boundary_labels has {len(shaft_boundary_labels)} names for "
                         f"{nb} boundary DOFs")

    C_s = np.zeros((n_red, n_red))
    omega = 2 * np.pi * shaft.modal_frequencies_hz
    C_s[nb:, nb:] = np.diag(2.0 * shaft_modal_damping_ratio * omega)
    M = sla.block_diag(M1, shaft.M)
    K = sla.block_diag(K1, shaft.K)
    C = sla.block_diag(C1, C_s)
    G = sla.block_diag(G1, shaft.G)
    joint = np.r_[N_DOF + pairs[0], PINION_LATERAL]
    K[np.ix_(joint, joint)] += ujoint_stiffness(coupling_stiffness, lever)

    labels = (LABELS + tuple(shaft_boundary_labels)
              + tuple(f"shaft_mode_{i + 1}" for i in range(n_red - nb)))
    return CoupledSystem(M=M, K=K, C=C, G=G, labels=labels,
                         lateral_x=np.r_[PINION_LATERAL[0], N_DOF + pairs[:, 0]],
                         lateral_z=np.r_[PINION_LATERAL[1], N_DOF + pairs[:, 1]])


def harmonic_response(system: CoupledSystem, spin_speed: float, frequencies_hz,
                      force, *, chunk: int = 500) -> np.ndarray:
    """Steady-state amplitudes of (K - w² M + i w (C + Omega G)) X = F, vectorised over w.

    Parameters
    ----------
    system : CoupledSystem
    spin_speed : float
        Pinion (and shaft) speed Omega [rad/s].
    frequencies_hz : array_like
        Excitation frequencies [Hz], shape (n_f,).
    force : array_like
        Complex force amplitudes [N, N m], shape (n,) for all frequencies or (n_f, n).
    chunk : int
        Frequencies per batched solve (bounds memory at chunk n² complex numbers).

    Returns
    -------
    numpy.ndarray
        Complex displacement amplitudes X, shape (n_f, n) [m, rad]; x(t) = Re(X e^{i w t}).
    """
    f_hz = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    n = system.M.shape[0]
    F = np.broadcast_to(np.asarray(force, dtype=complex), (f_hz.size, n))
    D = system.C + spin_speed * system.G
    out = np.empty((f_hz.size, n), dtype=complex)
    for start in range(0, f_hz.size, chunk):
        w = 2 * np.pi * f_hz[start:start + chunk, None, None]
        A = system.K - w**2 * system.M + 1j * w * D
        out[start:start + chunk] = np.linalg.solve(A, F[start:start + chunk, :, None])[..., 0]
    return out


def coupled_modes(system: CoupledSystem, spin_speed: float, n_modes: int | None = None
                  ) -> WhirlModes:
    """Damped complex modes of the coupled system at pinion speed ``spin_speed`` [rad/s].

    Whirl is classified from the pinion and shaft boundary lateral DOFs (all about the pinion
    axis); see :func:`axlewhine.shafts.whirl.whirl_modes`.
    """
    return whirl_modes(system.M, system.K, system.G, spin_speed, system.lateral_x,
                       system.lateral_z, C=system.C, n_modes=n_modes)
