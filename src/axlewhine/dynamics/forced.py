"""Linear time-invariant forced response of the geared rotor to a TE harmonic (eq 5.13)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lumped import GearedRotor


@dataclass(frozen=True)
class ForcedResponse:
    """Complex amplitudes per excitation frequency (convention x(t) = Re(X e^{i w t})).

    Attributes
    ----------
    frequency_hz : ndarray (nf,)
        Excitation frequency [Hz].
    displacement : ndarray (nf, 14)
        Generalised displacements [m, rad].
    dte : ndarray (nf,)
        Dynamic transmission error h . x [m].
    dmf : ndarray (nf,)
        Dynamic mesh force k_m (delta - eps0) + c_m (delta' - eps0') [N].
    pinion_support, gear_support : ndarray (nf, 5)
        Lumped support forces (x, y, z) [N] and moments (th_x, th_z) [N m] on the ground (on
        the shaft-bearing two-port with a flexible housing).
    pinion_ports, gear_ports : ndarray (nf, d) or None
        Two-port coordinates [body centre; outer rings] on a flexible housing [m, rad].
    """

    frequency_hz: np.ndarray
    displacement: np.ndarray
    dte: np.ndarray
    dmf: np.ndarray
    pinion_support: np.ndarray
    gear_support: np.ndarray
    pinion_ports: np.ndarray | None = None
    gear_ports: np.ndarray | None = None


def dynamic_stiffness(rotor: GearedRotor, omega: np.ndarray, spin: np.ndarray) -> np.ndarray:
    """K - w^2 M + i w (C + Omega G) per frequency, shape (nf, n, n).

    Parameters
    ----------
    omega : ndarray (nf,)
        Excitation circular frequency [rad/s].
    spin : ndarray (nf,)
        Pinion speed Omega at each frequency [rad/s].
    """
    w = omega[:, None, None]
    return (rotor.K[None] - w ** 2 * rotor.M[None]
            + 1j * w * (rotor.C[None] + spin[:, None, None] * rotor.G[None]))


def te_response(rotor: GearedRotor, frequency_hz: np.ndarray, te_amplitude: complex | np.ndarray,
                spin: np.ndarray | None = None) -> ForcedResponse:
    """Steady-state response to eps0(t) = Re(E e^{i w t}) at each frequency, vectorised.

    Parameters
    ----------
    rotor : GearedRotor
    frequency_hz : ndarray (nf,)
        Excitation frequencies [Hz].
    te_amplitude : complex or ndarray (nf,)
        Complex TE amplitude E along the line of action [m].
    spin : ndarray (nf,), optional
        Pinion speed for the gyroscopic term at each frequency [rad/s]; default the rotor's
        operating speed at every frequency.
    """
    f = np.asarray(frequency_hz, float)
    omega = 2 * np.pi * f
    spin = np.full_like(omega, rotor.spin_speed) if spin is None else np.asarray(spin, float)
    e = np.broadcast_to(np.asarray(te_amplitude, complex), f.shape)
    k_dyn = rotor.k_mesh + 1j * omega * rotor.c_mesh
    rhs = (k_dyn * e)[:, None] * rotor.h[None, :]
    x = np.linalg.solve(dynamic_stiffness(rotor, omega, spin), rhs[..., None])[..., 0]
    dte = x @ rotor.h
    forces = {b: rotor.support_force(b, x, 1j * omega[:, None] * x) for b in ("pinion", "gear")}
    ports = {b: None if (link := rotor.support_link(b)) is None else x @ link.ports.T
             for b in ("pinion", "gear")}
    return ForcedResponse(f, x, dte, k_dyn * (dte - e), forces["pinion"], forces["gear"],
                          ports["pinion"], ports["gear"])


def harmonic_response(rotor: GearedRotor, spin_speed: float, frequencies_hz,
                      force, *, chunk: int = 500) -> np.ndarray:
    """Steady-state amplitudes of (K - w^2 M + i w (C + Omega G)) X = F, vectorised over w.

    Parameters
    ----------
    rotor : GearedRotor
        Model, substructures attached or not; K and C with the mean mesh spring and damper.
    spin_speed : float
        Pinion (and propeller shaft) speed Omega [rad/s].
    frequencies_hz : array_like
        Excitation frequencies [Hz], shape (n_f,).
    force : array_like
        Complex force amplitudes [N, N m], shape (n,) for all frequencies or (n_f, n).
    chunk : int
        Frequencies per batched solve (bounds memory at chunk n^2 complex numbers).

    Returns
    -------
    numpy.ndarray
        Complex displacement amplitudes X, shape (n_f, n) [m, rad]; x(t) = Re(X e^{i w t}).
    """
    f_hz = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    n = rotor.M.shape[0]
    F = np.broadcast_to(np.asarray(force, dtype=complex), (f_hz.size, n))
    out = np.empty((f_hz.size, n), dtype=complex)
    for start in range(0, f_hz.size, chunk):
        omega = 2 * np.pi * f_hz[start:start + chunk]
        A = dynamic_stiffness(rotor, omega, np.full_like(omega, spin_speed))
        out[start:start + chunk] = np.linalg.solve(A, F[start:start + chunk, :, None])[..., 0]
    return out
