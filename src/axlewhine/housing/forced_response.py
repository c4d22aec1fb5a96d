"""Harmonic forced response of the housing FE model: modal superposition and a direct check.

With mass-normalized modes phi_k (omega_k) of the constrained model and modal damping ratios
zeta_k, the displacement under loads F(omega) e^{i omega t} is

    u(omega) = sum_k phi_k phi_k^T F / (omega_k^2 - omega^2 + 2 i zeta_k omega_k omega)
               + R F,

where R = K^-1 - sum_k phi_k phi_k^T / omega_k^2 is the residual (static) flexibility of the
modes left out (mode-acceleration correction), evaluated only for the loaded DOFs. Keeping modes
well above the band plus R makes the truncation error small; :func:`direct_response` solves
(K - omega^2 M + i omega C) u = F for the check. Velocity is i omega u, acceleration -omega^2 u.

A case's response is stored in the coordinates of a fixed basis, [q (n_modes), F (n_inputs)]:
the modal amplitudes and the loads themselves as coefficients of the residual shapes R, so any
output is a linear map of those coordinates (:func:`basis_coordinates`, :func:`basis_output`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from tqdm import tqdm

if TYPE_CHECKING:
    import scipy.sparse as sp

from axlewhine.frames import GEAR_AXES

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ModalTransfer:
    """Modal model restricted to the loaded (input) DOFs, ready for many frequencies.

    Attributes
    ----------
    frequencies_hz : ndarray, shape (n_modes,)
        Natural frequencies [Hz].
    damping_ratio : ndarray, shape (n_modes,)
        Modal damping ratios (-).
    input_shapes : ndarray, shape (n_inputs, n_modes)
        Mass-normalized mode shapes at the input DOFs (1/sqrt(kg)).
    residual : ndarray or None, shape (n_dofs, n_inputs)
        Residual flexibility of the omitted modes for unit loads at the inputs (m/N), or None.
    """

    frequencies_hz: np.ndarray
    damping_ratio: np.ndarray
    input_shapes: np.ndarray
    residual: np.ndarray | None


def modal_transfer(
    modes,
    input_dofs: np.ndarray,
    damping_ratio: float | np.ndarray,
    *,
    K: sp.spmatrix | None = None,
    solve=None,
) -> ModalTransfer:
    """Set up modal superposition for loads at ``input_dofs``.

    Parameters
    ----------
    modes : axlewhine.fem.eigen.Modes
        Mass-normalized modes of the constrained model (K, M).
    input_dofs : ndarray of int, shape (n_inputs,)
        DOFs where loads act (e.g. the master DOFs of the bearing couplings).
    damping_ratio : float or ndarray, shape (n_modes,)
        Modal damping ratio(s) (-), >= 0.
    K : sparse matrix, optional
        Stiffness [N/m]; given, the residual flexibility of the omitted modes is included.
    solve : callable, optional
        ``solve(b)`` applying K^-1, e.g. :func:`axlewhine.fem.eigen.spd_solver` (PARDISO) for
        large models; a SuperLU factorization of K when omitted. (This module imports no FE
        package, so the per-case response runs in the core container.)

    Returns
    -------
    ModalTransfer
    """
    zeta = np.broadcast_to(np.asarray(damping_ratio, dtype=float),
                           modes.frequencies_hz.shape).copy()
    if np.any(zeta < 0):
        raise ValueError(f"damping_ratio: expected >= 0, got min {zeta.min()}")
    inputs = np.asarray(input_dofs, dtype=np.int64)
    phi_in = modes.shapes[inputs]
    residual = None
    if K is not None:
        if np.any(modes.frequencies_hz <= 0):
            raise ValueError("modes: the residual flexibility needs a constrained model "
                             "(no rigid-body modes)")
        if solve is None:
            import scipy.sparse as sp  # here: the per-case response jobs never factorize
            import scipy.sparse.linalg as spla

            solve = spla.splu(sp.csc_matrix(K), permc_spec="MMD_AT_PLUS_A",
                              options={"SymmetricMode": True}).solve
        unit = np.zeros((K.shape[0], inputs.size))
        unit[inputs, np.arange(inputs.size)] = 1.0
        static = solve(unit).reshape(unit.shape)
        residual = static - modes.shapes @ (phi_in.T / modes.omega_squared[:, None])
    return ModalTransfer(frequencies_hz=modes.frequencies_hz, damping_ratio=zeta,
                         input_shapes=phi_in, residual=residual)


def modal_coordinates(transfer: ModalTransfer, frequencies_hz: np.ndarray,
                      forces: np.ndarray) -> np.ndarray:
    """Complex modal amplitudes eta_k(omega) for input loads.

    Parameters
    ----------
    transfer : ModalTransfer
    frequencies_hz : ndarray, shape (n_freq,)
        Excitation frequencies [Hz].
    forces : ndarray, shape (n_freq, n_inputs)
        Complex load amplitudes at the input DOFs (N, or N m for moments).

    Returns
    -------
    ndarray, shape (n_freq, n_modes)
    """
    omega = 2.0 * np.pi * np.asarray(frequencies_hz, dtype=float)[:, None]
    wk = 2.0 * np.pi * transfer.frequencies_hz[None, :]
    forces = np.asarray(forces)
    if forces.shape != (omega.shape[0], transfer.input_shapes.shape[0]):
        raise ValueError(f"forces: expected shape ({omega.shape[0]}, "
                         f"{transfer.input_shapes.shape[0]}), got {forces.shape}")
    modal_force = forces @ transfer.input_shapes
    return modal_force / (wk**2 - omega**2 + 2j * transfer.damping_ratio * wk * omega)


def modal_response(
    transfer: ModalTransfer,
    frequencies_hz: np.ndarray,
    forces: np.ndarray,
    output_shapes: np.ndarray,
    output_residual: np.ndarray | None = None,
) -> np.ndarray:
    """Displacements at chosen outputs by modal superposition (plus residual flexibility).

    Parameters
    ----------
    transfer : ModalTransfer
    frequencies_hz : ndarray, shape (n_freq,)
        Excitation frequencies [Hz].
    forces : ndarray, shape (n_freq, n_inputs)
        Complex load amplitudes [N].
    output_shapes : ndarray, shape (n_out, n_modes)
        Any linear output of the mode shapes, e.g. ``shapes[dofs]`` or an interpolation to the
        BEM skin dotted with its normals.
    output_residual : ndarray, shape (n_out, n_inputs), optional
        The same linear output of ``transfer.residual``; omitted, no residual correction.

    Returns
    -------
    ndarray, shape (n_freq, n_out)
        Complex displacement amplitudes [m].
    """
    eta = modal_coordinates(transfer, frequencies_hz, forces)
    u = eta @ np.asarray(output_shapes).T
    if output_residual is not None:
        u = u + np.asarray(forces) @ np.asarray(output_residual).T
    return u


def direct_response(
    K: sp.spmatrix,
    M: sp.spmatrix,
    frequencies_hz: np.ndarray,
    forces: np.ndarray,
    C: sp.spmatrix | None = None,
    *,
    rtol: float = 1e-10,
) -> np.ndarray:
    """Full-model harmonic solution (K - omega^2 M + i omega C) u = F at each frequency.

    The real matrix K - omega^2 M is factorized (SuperLU); without damping that is the direct
    solution, with damping it preconditions GMRES on the complex system to ``rtol`` (a few
    iterations for light damping; SuperLU's complex factorization is an order of magnitude
    slower than the real one). Meant for checks on moderate models.

    Parameters
    ----------
    K, M : sparse matrices, (n, n)
        Stiffness [N/m] and mass [kg], constraints applied.
    frequencies_hz : ndarray, shape (n_freq,)
        Frequencies [Hz], away from undamped resonances.
    forces : ndarray, shape (n_freq, n)
        Complex nodal loads [N].
    C : sparse matrix, optional
        Viscous damping [N s/m].
    rtol : float, optional
        Relative residual tolerance of GMRES.

    Returns
    -------
    ndarray, shape (n_freq, n)
        Complex displacements [m].
    """
    import scipy.sparse as sp  # here: a check on moderate models, not the per-case jobs
    import scipy.sparse.linalg as spla

    K, M = sp.csr_matrix(K), sp.csr_matrix(M)
    C = None if C is None else sp.csr_matrix(C)
    out = np.empty((len(frequencies_hz), K.shape[0]), dtype=complex)
    for i, f in enumerate(tqdm(frequencies_hz, desc="direct harmonic solve", leave=False)):
        w = 2.0 * np.pi * f
        A = K - w**2 * M
        lu = spla.splu(A.tocsc(), permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})

        def real_solve(b, lu=lu):
            b = np.asarray(b, dtype=complex)
            return lu.solve(b.real) + 1j * lu.solve(b.imag)

        rhs = np.asarray(forces[i], dtype=complex)
        if C is None:
            out[i] = real_solve(rhs)
            continue
        n = K.shape[0]
        op = spla.LinearOperator((n, n), matvec=lambda x, A=A, w=w: A @ x + 1j * w * (C @ x),
                                 dtype=complex)
        prec = spla.LinearOperator((n, n), matvec=real_solve, dtype=complex)
        x, info = spla.gmres(op, rhs, M=prec, rtol=rtol, atol=0.0, restart=60, maxiter=20)
        if info != 0:
            raise RuntimeError(f"direct_response: GMRES did not reach rtol={rtol} at {f} Hz "
                               f"(info={info}); a frequency too close to a resonance?")
        out[i] = x
    return out


def rayleigh_damping_ratios(frequencies_hz: np.ndarray, alpha: float, beta: float) -> np.ndarray:
    """Modal damping ratios of C = alpha M + beta K: zeta = alpha / (2 w) + beta w / 2.

    Parameters
    ----------
    frequencies_hz : ndarray
        Natural frequencies [Hz].
    alpha : float
        Mass-proportional coefficient (1/s).
    beta : float
        Stiffness-proportional coefficient [s].

    Returns
    -------
    ndarray
    """
    w = 2.0 * np.pi * np.asarray(frequencies_hz, dtype=float)
    return alpha / (2.0 * w) + beta * w / 2.0


def housing_loads(bearing_forces: np.ndarray) -> np.ndarray:
    """Loads on the housing at the 4 sleeve centres, fixed frame, from the dynamic bearing forces.

    ``bearing_forces`` are (Fx, Fy, Fz, Mx, My, Mz) at the bearing load centres (the sleeve
    centres) in each body's axes (:mod:`axlewhine.bearings.bearing_forces`): the force the shaft
    puts on the bearing, which the bearing passes to its seat, so it is the load ON the housing.
    The pinion frame has the fixed axes; the gear frame X_g = -Y_f, Y_g = X_f, Z_g = Z_f
    (:data:`axlewhine.frames.GEAR_AXES`, a proper rotation, so moments turn like forces).

    Parameters
    ----------
    bearing_forces : ndarray, shape (..., 4, 6)
        Bearings 1, 2 (pinion) and 3, 4 (gear), body axes [N, N m].

    Returns
    -------
    ndarray, shape (..., 24)
        (u_x, u_y, u_z, theta_x, theta_y, theta_z)-conjugate loads of bearings 1-4, fixed frame
        [N, N m].
    """
    f = np.asarray(bearing_forces)
    if f.shape[-2:] != (4, 6):
        raise ValueError(f"bearing_forces: expected shape (..., 4, 6), got {f.shape}")
    fixed = f.copy()
    # row vectors: v_fixed = GEAR_AXES^T v_body  <=>  v_fixed^T = v_body^T GEAR_AXES
    fixed[..., 2:, :3] = f[..., 2:, :3] @ GEAR_AXES
    fixed[..., 2:, 3:] = f[..., 2:, 3:] @ GEAR_AXES
    return fixed.reshape(*f.shape[:-2], 24)


def harmonic_phasors(time: np.ndarray, signal: np.ndarray, fundamental_hz: float,
                     orders: np.ndarray) -> np.ndarray:
    """Complex amplitudes X_n of the harmonics n f0 of a periodic record, x(t) ~ Re sum X_n e^{i n w0 t}.

    The record must span whole periods of f0 at uniform steps (as the nonlinear time response
    after settling does), so each harmonic is one exact DFT bin.

    Parameters
    ----------
    time : numpy.ndarray
        Uniform sample times [s], (n_t,).
    signal : numpy.ndarray
        Samples, (n_t, ...) in any unit.
    fundamental_hz : float
        f0 [Hz] (the mesh frequency).
    orders : numpy.ndarray
        Harmonic orders n >= 1, (n_o,).

    Returns
    -------
    numpy.ndarray
        X_n, (n_o, ...) complex, in the signal's unit (peak amplitude, e^{+i w t}).
    """
    t = np.asarray(time, dtype=float)
    x = np.asarray(signal, dtype=float)
    dt = t[1] - t[0]
    periods = t.size * dt * fundamental_hz
    if abs(periods - round(periods)) > 1e-6 * max(periods, 1.0) or round(periods) < 1:
        raise ValueError(f"time: the record spans {periods:.6f} periods of {fundamental_hz:g} Hz, "
                         "expected a whole number")
    n = np.asarray(orders, dtype=int)
    if np.any(n < 1) or np.any(n * round(periods) >= t.size / 2):
        raise ValueError(f"orders: expected 1 <= n below the Nyquist order {t.size / (2 * round(periods)):g}, "
                         f"got {n.tolist()}")
    phase = np.exp(-2j * np.pi * fundamental_hz * np.outer(n, t))  # (n_o, n_t)
    return 2.0 / t.size * np.tensordot(phase, x, axes=(1, 0))


def basis_transfer(master_shapes: np.ndarray, mode_frequencies_hz: np.ndarray,
                   damping_ratio: float | np.ndarray) -> ModalTransfer:
    """A :class:`ModalTransfer` from stored modal inputs (no residual: it is in the basis).

    Parameters
    ----------
    master_shapes : ndarray, shape (n_modes, n_inputs)
        Mass-normalized modes at the loaded DOFs (kg^-1/2).
    mode_frequencies_hz : ndarray, shape (n_modes,)
        Natural frequencies [Hz].
    damping_ratio : float or ndarray, shape (n_modes,)
        Modal damping ratio(s) (-), >= 0.
    """
    freqs = np.asarray(mode_frequencies_hz, dtype=float)
    zeta = np.broadcast_to(np.asarray(damping_ratio, dtype=float), freqs.shape).copy()
    if np.any(zeta < 0):
        raise ValueError(f"damping_ratio: expected >= 0, got min {zeta.min()}")
    shapes = np.asarray(master_shapes, dtype=float)
    if shapes.shape[0] != freqs.size:
        raise ValueError(f"master_shapes: expected {freqs.size} rows (one per mode), got "
                         f"{shapes.shape}")
    return ModalTransfer(frequencies_hz=freqs, damping_ratio=zeta, input_shapes=shapes.T,
                         residual=None)


def basis_coordinates(transfer: ModalTransfer, frequencies_hz: np.ndarray,
                      loads: np.ndarray) -> np.ndarray:
    """Response coordinates [q, F] in the basis [modes, residual shapes].

    q_k = phi_k^T F / (w_k^2 - w^2 + 2 i zeta_k w_k w) (e^{+i w t}); the loads F are the
    coordinates of the residual shapes.

    Parameters
    ----------
    transfer : ModalTransfer
        Modes at the loaded DOFs (e.g. :func:`basis_transfer`).
    frequencies_hz : ndarray, shape (n_f,)
        Excitation frequencies [Hz].
    loads : ndarray, shape (n_f, n_inputs)
        Complex loads (N, N m).

    Returns
    -------
    ndarray, shape (n_f, n_modes + n_inputs), complex
    """
    loads = np.asarray(loads, dtype=complex)
    return np.hstack([modal_coordinates(transfer, frequencies_hz, loads), loads])


def basis_output(coordinates: np.ndarray, mode_outputs: np.ndarray,
                 residual_outputs: np.ndarray) -> np.ndarray:
    """Displacement outputs from basis coordinates: q Phi_out^T + F R_out^T.

    Parameters
    ----------
    coordinates : ndarray, shape (n_f, n_modes + n_inputs)
        From :func:`basis_coordinates`.
    mode_outputs : ndarray, shape (n_modes, n_out)
        The outputs of each mode (e.g. the nose displacement per modal coordinate).
    residual_outputs : ndarray, shape (n_out, n_inputs)
        The outputs of the residual flexibility (m/N, m/[N m]).

    Returns
    -------
    ndarray, shape (n_f, n_out)
        Complex displacements [m].
    """
    n_modes = np.shape(mode_outputs)[0]
    return (coordinates[:, :n_modes] @ np.asarray(mode_outputs)
            + coordinates[:, n_modes:] @ np.asarray(residual_outputs).T)


def accelerance(transfer: ModalTransfer, frequencies_hz: np.ndarray, mode_outputs: np.ndarray,
                residual_outputs: np.ndarray) -> np.ndarray:
    """Acceleration per unit load, -w^2 [sum_k out_k phi_k^T / (w_k^2 - w^2 + 2 i zeta_k w_k w)
    + R_out], at every input DOF.

    Parameters
    ----------
    transfer : ModalTransfer
        Modes at the loaded DOFs.
    frequencies_hz : ndarray, shape (n_f,)
        Frequencies [Hz].
    mode_outputs : ndarray, shape (n_modes, n_out)
        Output displacement of each mode.
    residual_outputs : ndarray, shape (n_out, n_inputs)
        Output of the residual flexibility.

    Returns
    -------
    ndarray, shape (n_f, n_out, n_inputs), complex
        Accelerance (m/s^2 per N, per N m).
    """
    f = np.asarray(frequencies_hz, dtype=float)
    omega = 2.0 * np.pi * f
    wk = 2.0 * np.pi * transfer.frequencies_hz
    h = 1.0 / (wk[None] ** 2 - omega[:, None] ** 2
               + 2j * transfer.damping_ratio[None] * wk[None] * omega[:, None])
    disp = np.einsum("fm,mo,im->foi", h, np.asarray(mode_outputs), transfer.input_shapes)
    return -omega[:, None, None] ** 2 * (disp + np.asarray(residual_outputs)[None])


def static_flexibility(master_shapes: np.ndarray, mode_frequencies_hz: np.ndarray,
                       master_residual: np.ndarray) -> np.ndarray:
    """Static flexibility K^-1 at the loaded DOFs from the stored modal inputs: the kept modes'
    sum phi_k phi_k^T / w_k^2 plus the residual flexibility of the rest (the w = 0 limit of the
    modal superposition with its mode-acceleration correction).

    Parameters
    ----------
    master_shapes : ndarray, shape (n_modes, n_inputs)
        Mass-normalized modes at the loaded DOFs (kg^-1/2).
    mode_frequencies_hz : ndarray, shape (n_modes,)
        Natural frequencies of the constrained model [Hz], > 0.
    master_residual : ndarray, shape (n_inputs, n_inputs)
        Residual flexibility at the loaded DOFs [m/N, rad/(N m)].

    Returns
    -------
    ndarray, shape (n_inputs, n_inputs)
        Symmetric static flexibility [m/N, rad/(N m)].
    """
    w = 2.0 * np.pi * np.asarray(mode_frequencies_hz, dtype=float)
    if np.any(w <= 0.0):
        raise ValueError(f"mode_frequencies_hz: expected > 0 (a constrained housing), got min "
                         f"{w.min() / (2 * np.pi):g} Hz")
    phi = np.asarray(master_shapes, dtype=float)
    c = phi.T @ (phi / w[:, None] ** 2) + np.asarray(master_residual, dtype=float)
    return 0.5 * (c + c.T)
