"""Where a case's noise comes from, line by line: transfer paths, housing modes, skin panels.

At every spectrum line the housing response is split three ways into parts that add up to it
(:mod:`axlewhine.acoustics.contributions` gives their shares of the quadratic totals):

- transfer paths (:mod:`axlewhine.housing.transfer_paths`): the response to each bearing's force
  component alone, in the pinion-nose acceleration and in the ISO 3745 microphone pressures;
- housing modes: the microphone pressure of each mode's basis coordinate, and of the 24 residual
  shapes together;
- skin panels (:mod:`axlewhine.housing.panels`): the surface-intensity power of each panel at the
  lines whose skin pressures the BEM stored (the map frequencies of the band jobs).
"""

from __future__ import annotations

import numpy as np

from axlewhine.acoustics.contributions import modal_parts, panel_powers, quadratic_shares, vertex_areas
from axlewhine.acoustics.modal_response import modal_pressure
from axlewhine.housing.forced_response import basis_coordinates, basis_output, basis_transfer, housing_loads
from axlewhine.housing.transfer_paths import path_forces

#: Largest relative misfit of the summed paths against the case's own response, checked.
SUM_TOLERANCE = 1e-9


def path_contributions(line_forces: np.ndarray, frequencies_hz: np.ndarray, coordinates: np.ndarray,
                       modal_inputs: dict, atv: np.ndarray) -> dict[str, np.ndarray]:
    """Shares of the transfer paths in the nose acceleration and the sound power of each line.

    Parameters
    ----------
    line_forces : numpy.ndarray
        Complex bearing forces at the lines, (n_l, 4, 6), body axes [N, N m].
    frequencies_hz : numpy.ndarray
        Line frequencies [Hz], (n_l,).
    coordinates : numpy.ndarray
        The case's basis coordinates at the lines (rule housing_response), (n_l, n_b).
    modal_inputs : dict
        The housing's modal inputs NPZ (``master_shapes``, ``mode_frequencies_hz``,
        ``damping_ratio``, ``nose_shapes``, ``nose_residual``).
    atv : numpy.ndarray
        Microphone ATVs at the lines, (n_l, 20, n_b) [Pa s].

    Returns
    -------
    dict
        ``nose_share`` and ``power_share`` (n_paths, n_l) [-], each summing to one per line;
        ``nose_parts`` (n_paths, n_l, 3) complex [m/s^2].

    Raises
    ------
    ValueError
        If the paths do not add up to the case's response (the response is then stale).
    """
    f = np.asarray(frequencies_hz, dtype=float)
    transfer = basis_transfer(modal_inputs["master_shapes"], modal_inputs["mode_frequencies_hz"],
                              modal_inputs["damping_ratio"])
    parts = np.stack([basis_coordinates(transfer, f, housing_loads(p)) for p in path_forces(line_forces)])
    misfit = np.abs(parts.sum(axis=0) - coordinates).max() / max(np.abs(coordinates).max(), 1e-300)
    if misfit > SUM_TOLERANCE:
        raise ValueError(f"transfer paths: the paths' coordinates differ from the housing response by "
                         f"{misfit:.2e} (relative); the response is not of these bearing forces")
    omega = 2.0 * np.pi * f
    nose = np.stack([-omega[:, None] ** 2 * basis_output(c, modal_inputs["nose_shapes"],
                                                          modal_inputs["nose_residual"]) for c in parts])
    pressure = modal_pressure(atv, 1j * omega[None, :, None] * parts)
    return {"nose_share": quadratic_shares(nose), "power_share": quadratic_shares(pressure), "nose_parts": nose}


def modal_contributions(frequencies_hz: np.ndarray, coordinates: np.ndarray, n_modes: int,
                        atv: np.ndarray) -> np.ndarray:
    """Shares of each housing mode (and, last, the 24 residual shapes) in each line's sound power.

    Parameters
    ----------
    frequencies_hz : numpy.ndarray
        Line frequencies [Hz], (n_l,).
    coordinates : numpy.ndarray
        Basis coordinates [q, F], (n_l, n_modes + n_residual).
    n_modes : int
        Modes in the basis (the rest are residual shapes).
    atv : numpy.ndarray
        Microphone ATVs, (n_l, 20, n_b) [Pa s].

    Returns
    -------
    numpy.ndarray
        (n_modes + 1, n_l) [-], summing to one per line.
    """
    q = np.asarray(coordinates)
    groups = [np.array([j]) for j in range(n_modes)]
    if q.shape[1] > n_modes:
        groups.append(np.arange(n_modes, q.shape[1]))
    v = 1j * 2.0 * np.pi * np.asarray(frequencies_hz)[:, None] * q
    return quadratic_shares(modal_parts(atv, v, groups))


def panel_contributions(band: dict, map_index: int, coordinates: np.ndarray, frequency_hz: float,
                        labels: np.ndarray, n_panels: int) -> np.ndarray:
    """Surface-intensity power of each skin panel at one map frequency of a band [W].

    Parameters
    ----------
    band : dict
        Band NPZ (``vertices``, ``triangles``, ``normal_shapes`` (n_v, n_b), ``surface_atv``).
    map_index : int
        Index of the map frequency in the band.
    coordinates : numpy.ndarray
        The line's basis coordinates, (n_b,).
    frequency_hz : float
        The line's frequency [Hz].
    labels : numpy.ndarray
        Panel index of each band vertex, (n_v,).
    n_panels : int
        Number of panels.

    Returns
    -------
    numpy.ndarray
        (n_panels,) [W]; they sum to the skin's intensity power 1/2 Re(p^H v_n A).
    """
    qdot = 1j * 2.0 * np.pi * frequency_hz * np.asarray(coordinates)
    pressure = band["surface_atv"][map_index] @ qdot
    velocity = band["normal_shapes"] @ qdot
    return panel_powers(pressure, velocity, vertex_areas(band["vertices"], band["triangles"]), labels, n_panels)
