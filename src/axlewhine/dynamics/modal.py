"""Modal analysis of the geared rotor: undamped and gyroscopic modes, modal strain energy."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eig, eigh

from ..shafts.whirl import WhirlModes, whirl_modes
from .lumped import GEAR, GEAR_SUPPORT, PINION, PINION_SUPPORT, SPIN, GearedRotor

#: The seven strain-energy groups of the ch6 study, and the substructures (propeller shaft,
#: housing, and their couplings) when they are attached.
ENERGY_GROUPS = ("pinion_translational", "gear_translational", "pinion_torsional",
                 "gear_torsional", "pinion_bending", "gear_bending", "mesh", "substructure")


@dataclass(frozen=True)
class RotorModes:
    """Natural frequencies and mode shapes.

    Attributes
    ----------
    frequencies_hz : ndarray (n,)
        Natural frequencies [Hz], ascending.
    shapes : ndarray (14, n)
        Mode shapes as columns (mass-normalised for undamped modes; complex for gyroscopic).
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray


def undamped_modes(rotor: GearedRotor) -> RotorModes:
    """Real modes of K phi = w^2 M phi (no damping, no gyroscopics), mass-normalised."""
    w2, phi = eigh(rotor.K, rotor.M)
    return RotorModes(np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi), phi)


def gyroscopic_modes(rotor: GearedRotor, speed: float | None = None) -> RotorModes:
    """Undamped gyroscopic modes at pinion speed ``speed`` [rad/s] (default the rotor's).

    State-space eigenproblem of M x'' + Omega G x' + K x = 0; returns one eigenvalue per mode
    (positive imaginary part; one of the double zero of each free rotation), frequencies
    |Im s| / 2 pi, and the displacement part of their eigenvectors.
    """
    omega = rotor.spin_speed if speed is None else speed
    n = rotor.M.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(rotor.M, rotor.K), -np.linalg.solve(rotor.M, omega * rotor.G)]])
    s, v = eig(a)
    tol = 1e-9 * max(1.0, np.abs(s).max())
    # oscillatory modes are conjugate pairs; a free rotation gives a double zero eigenvalue (in
    # round-off a tiny real or imaginary pair): the n modes are the pairs' upper halves and,
    # for the rest, the eigenvalues nearest zero
    oscillatory = np.flatnonzero((s.imag > tol) & (np.abs(s) > tol))
    others = np.setdiff1d(np.flatnonzero(s.imag >= -tol), oscillatory)
    rigid = others[np.argsort(np.abs(s[others]))][: max(n - oscillatory.size, 0)]
    keep = np.r_[rigid, oscillatory]
    order = keep[np.argsort(np.abs(s.imag[keep]))]
    return RotorModes(np.abs(s.imag[order]) / (2 * np.pi), v[:n, order])


def rotor_whirl_modes(rotor: GearedRotor, spin_speed: float | None = None,
                      n_modes: int | None = None) -> WhirlModes:
    """Damped complex modes (C, Omega G) at pinion speed ``spin_speed`` [rad/s] (default the
    rotor's), with the whirl direction of the rotor's ``whirl_pairs`` (the pinion and the
    propeller shaft's nodes, all about the pinion axis); see
    :func:`axlewhine.shafts.whirl.whirl_modes`.
    """
    pairs = np.asarray(rotor.whirl_pairs, dtype=int).reshape(-1, 2)
    omega = rotor.spin_speed if spin_speed is None else spin_speed
    return whirl_modes(rotor.M, rotor.K, rotor.G, omega, pairs[:, 0], pairs[:, 1], C=rotor.C,
                       n_modes=n_modes)


def strain_energy_split(rotor: GearedRotor, shape: np.ndarray) -> dict[str, float]:
    """Fractions of a mode's strain energy in the seven groups of the ch6 study.

    Each element's energy 1/2 phi^T K_e phi is split by rows, 1/2 sum_{i in group} phi_i (K_e phi)_i,
    so the groups add up exactly to the total; translational rows of a support go to the
    translational group, tilt rows to bending, torsional shaft springs to torsional. On a
    flexible housing a body's two-port energy is 1/2 (P v)^T K_SB (P v) + 1/2 x_o^T S x_o
    (:meth:`SupportLink.support_motion`): the first, the support strained by the body's motion
    relative to its outer rings, is split by rows as on a rigid housing; the second, the shaft
    and bearings strained by the seats moving against each other, is coupling energy. What the
    lumped elements do not hold (an attached shaft, the housing and its coupling) is the
    substructure group. A rigid-body mode gives NaN fractions.

    Parameters
    ----------
    rotor : GearedRotor
    shape : ndarray (n,)
        Real mode shape.
    """
    phi = np.real(shape)
    energy = dict.fromkeys(ENERGY_GROUPS, 0.0)
    k_s = rotor.K_structure
    for name, block, sup in (("pinion", PINION, PINION_SUPPORT), ("gear", GEAR, GEAR_SUPPORT)):
        link = rotor.support_link(name)
        if link is None:
            q, k_sup = phi[sup], k_s[np.ix_(sup, sup)]
        else:   # two-port: the support strained by the body's motion relative to its rings
            q, k_sup = link.support_motion(phi), link.stiffness[:5, :5]
        rows = 0.5 * q * (k_sup @ q)
        energy[f"{name}_translational"] += float(rows[:3].sum())
        energy[f"{name}_bending"] += float(rows[3:].sum())
        twin = 0 if name == "pinion" else 13
        k_t = -k_s[twin, block[SPIN]]
        energy[f"{name}_torsional"] += 0.5 * k_t * float(phi[twin] - phi[block[SPIN]]) ** 2
    energy["mesh"] = 0.5 * rotor.k_mesh * float(rotor.h @ phi) ** 2
    lumped = sum(energy.values())
    total = 0.5 * float(phi @ rotor.K @ phi)
    energy["substructure"] = total - lumped   # zero for the 14-DOF model alone
    scale = 0.5 * float(np.abs(phi) @ np.abs(rotor.K) @ np.abs(phi))
    if total <= 1e-9 * scale:   # a rigid-body mode stores no strain energy
        return dict.fromkeys(ENERGY_GROUPS, float("nan"))
    return {key: value / total for key, value in energy.items()}
