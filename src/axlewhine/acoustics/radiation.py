"""Radiation of the housing's response basis: modal ATVs per band mesh, sound power per case.

A band job (one skin mesh per frequency band) turns the housing's response basis, shapes of the
FE skin per unit basis coordinate, into outward normal displacements at the band mesh's
vertices, then into modal ATVs at every line frequency of the band (ISO 3745 microphones) and,
at the map frequencies, also on the far-field sphere grid and on the skin, with the intensity
power matrix. A case then needs only its basis coordinates: the modal velocity i w q gives every
pressure by a dot product, so the BEM cost does not depend on the number of cases.
"""

from __future__ import annotations

import logging
import time

import numpy as np

from axlewhine.acoustics.frequency_interpolation import interpolate_adaptively, propagation_delay

LOG = logging.getLogger(__name__)


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted unit outward normals at the vertices of a closed mesh.

    Parameters
    ----------
    vertices : numpy.ndarray
        Shape (n, 3), in m.
    triangles : numpy.ndarray
        Shape (m, 3), outward oriented.

    Returns
    -------
    numpy.ndarray
        Shape (n, 3), unit vectors.
    """
    v = np.asarray(vertices, dtype=float)
    tri = np.asarray(triangles, dtype=np.int64)
    cross = np.cross(v[tri[:, 1]] - v[tri[:, 0]], v[tri[:, 2]] - v[tri[:, 0]])
    acc = np.zeros_like(v)
    for k in range(3):
        np.add.at(acc, tri[:, k], cross)
    return acc / np.linalg.norm(acc, axis=1, keepdims=True)


def normal_shapes(interpolation, shapes: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Outward normal displacement of each basis shape at the band mesh's vertices.

    Parameters
    ----------
    interpolation : scipy.sparse matrix
        (n_v, n_s) map from FE skin points to band vertices (rows sum to one).
    shapes : numpy.ndarray
        Basis shapes on the FE skin, (n_b, n_s, 3), in m per unit coordinate.
    normals : numpy.ndarray
        Unit outward normals at the band vertices, (n_v, 3).

    Returns
    -------
    numpy.ndarray
        Real (n_v, n_b) normal displacement in m per unit coordinate.
    """
    s = np.asarray(shapes, dtype=float)
    if s.ndim != 3 or s.shape[2] != 3 or s.shape[1] != interpolation.shape[1]:
        raise ValueError(f"shapes: expected shape (n_b, {interpolation.shape[1]}, 3), got {s.shape}")
    return np.stack([np.einsum("vc,vc->v", interpolation @ s[b], normals) for b in range(s.shape[0])], axis=1)


def band_transfer(
    vertices: np.ndarray,
    triangles: np.ndarray,
    shapes: np.ndarray,
    frequencies: np.ndarray,
    map_frequencies: np.ndarray,
    microphones: np.ndarray,
    grid_points: np.ndarray,
    density: float,
    sound_speed: float,
    node_spacing_hz: float = 1.0,
    tolerance: float = 0.0,
) -> dict[str, np.ndarray]:
    """Modal ATVs of one band mesh at its line frequencies (and map data at its map frequencies).

    The BEM is solved at the map frequencies and at nodes chosen by
    :func:`~axlewhine.acoustics.frequency_interpolation.interpolate_adaptively`; the microphone
    ATVs of the other lines are splined from the nodes once the propagation delay from the skin's
    centroid is removed.

    Parameters
    ----------
    vertices, triangles : numpy.ndarray
        Band skin mesh, (n_v, 3) in m and (m, 3), closed and outward.
    shapes : numpy.ndarray
        Normal displacement per unit basis coordinate at the vertices, (n_v, n_b), in m.
    frequencies : numpy.ndarray
        Line frequencies of the band [Hz], (n_f,).
    map_frequencies : numpy.ndarray
        Map frequencies of the band in Hz (a subset of `frequencies`), (n_m,).
    microphones : numpy.ndarray
        ISO 3745 positions, (20, 3), in m.
    grid_points : numpy.ndarray
        Far-field sphere grid, (n_g, 3), in m.
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].
    node_spacing_hz : float
        Initial spacing of the BEM nodes [Hz].
    tolerance : float
        Leave-one-out relative error of the nodes' microphone ATVs [-]; 0 (the default) solves
        every line.

    Returns
    -------
    dict of numpy.ndarray
        ``frequencies_hz`` (n_f,), ``microphone_atv`` (n_f, 20, n_b) in Pa s, ``map_frequencies_hz``
        (n_m,), ``grid_atv`` (n_m, n_g, n_b) in Pa s, ``surface_atv`` (n_m, n_v, n_b) in Pa s,
        ``power_matrix`` (n_m, n_b, n_b) [W s^2], ``seconds`` (n_f,) wall time per line
        (0 at interpolated and repeated lines), ``solved`` (n_f,) True where the BEM was solved,
        ``leave_one_out_error`` (n_f,) the nodes' leave-one-out relative error (NaN elsewhere).
    """
    # here, not at module level: the BEM pulls in numba (some 0.3-0.8 s of start-up), which the
    # sound-power jobs, using only case_sound_power, do not need
    from axlewhine.acoustics.atv import acoustic_transfer
    from axlewhine.acoustics.bem import assemble_exterior_problem

    frequencies = np.asarray(frequencies, dtype=float)
    maps = np.asarray(map_frequencies, dtype=float)
    # lines of two orders may share a frequency: solve each frequency once
    unique_f, first, line_of = np.unique(frequencies, return_index=True, return_inverse=True)
    unique_map = np.array([np.any(np.isclose(maps, f, rtol=0.0, atol=1e-6)) for f in unique_f])
    if unique_map.sum() != maps.size:
        raise ValueError(f"map_frequencies: {maps} Hz must be line frequencies of the band ({frequencies} Hz)")
    n_b = shapes.shape[1]
    delay = propagation_delay(unique_f, microphones, np.mean(vertices, axis=0), sound_speed)
    maps_data: dict[int, tuple] = {}
    seconds = np.zeros(unique_f.size)

    def solve(i: int) -> np.ndarray:
        t0 = time.perf_counter()
        problem = assemble_exterior_problem(vertices, triangles, unique_f[i], density, sound_speed)
        modal = acoustic_transfer(problem, shapes, [microphones, grid_points] if unique_map[i] else [microphones])
        if unique_map[i]:
            maps_data[i] = (modal.field[1], modal.surface, modal.power)
        seconds[i] = time.perf_counter() - t0
        LOG.info(
            "BEM at %.0f Hz (frequency %d of %d, solve %d): %d vertices, %d modes, %.1f s%s",
            unique_f[i],
            i + 1,
            unique_f.size,
            np.count_nonzero(seconds),
            len(vertices),
            n_b,
            seconds[i],
            " (map)" if unique_map[i] else "",
        )
        return modal.field[0] / delay[i][:, None]

    slow, solved, loo = interpolate_adaptively(
        unique_f, solve, required=unique_map, spacing=node_spacing_hz, tolerance=tolerance
    )
    LOG.info(
        "BEM solved at %d of %d frequencies; largest leave-one-out error of a node %.2e (tolerance %g)",
        solved.sum(),
        unique_f.size,
        np.nanmax(np.append(loo, 0.0)),
        tolerance,
    )
    n_g, n_v = len(grid_points), len(vertices)
    on_maps = [maps_data[i] for i in np.flatnonzero(unique_map)]
    line_seconds = np.zeros(frequencies.size)
    line_seconds[first] = seconds
    return {
        "frequencies_hz": frequencies,
        "microphone_atv": (slow * delay[:, :, None])[line_of],
        "map_frequencies_hz": unique_f[unique_map],
        "grid_atv": np.array([m[0] for m in on_maps]).reshape(-1, n_g, n_b),
        "surface_atv": np.array([m[1] for m in on_maps]).reshape(-1, n_v, n_b),
        "power_matrix": np.array([m[2] for m in on_maps]).reshape(-1, n_b, n_b),
        "seconds": line_seconds,
        "solved": solved[line_of],
        "leave_one_out_error": loo[line_of],
    }


def line_transfer(bands: list[dict], frequencies_hz: np.ndarray) -> np.ndarray:
    """Microphone ATVs of the bands at a case's lines, in the case's line order.

    Parameters
    ----------
    bands : list of dict
        Band NPZ contents (`band_transfer` output).
    frequencies_hz : numpy.ndarray
        The case's line frequencies [Hz], (n_l,); must equal the bands' frequencies.

    Returns
    -------
    numpy.ndarray
        Complex (n_l, 20, n_b) [Pa s].
    """
    f_bands = np.concatenate([b["frequencies_hz"] for b in bands])
    f = np.asarray(frequencies_hz, dtype=float)
    if f.shape != f_bands.shape or not np.allclose(np.sort(f_bands), np.sort(f), rtol=0.0, atol=1e-6):
        raise ValueError(
            f"frequencies_hz: the case's {f.size} lines ({f.min():g}-{f.max():g} Hz) differ from the "
            f"{f_bands.size} BEM lines ({f_bands.min():g}-{f_bands.max():g} Hz); rerun the acoustic_transfer jobs"
        )
    atv = np.concatenate([b["microphone_atv"] for b in bands])[np.argsort(f_bands)]
    out = np.empty_like(atv)
    out[np.argsort(f)] = atv
    return out


def case_sound_power(
    bands: list[dict],
    frequencies_hz: np.ndarray,
    coordinates: np.ndarray,
    *,
    pressure: float,
    temperature_c: float,
    density: float,
    sound_speed: float,
) -> dict:
    """Sound power of one case at its lines from the band ATVs and its basis coordinates.

    Parameters
    ----------
    bands : list of dict
        Band NPZ contents (`band_transfer` output plus mesh and grid arrays and the
        ``sphere_radius`` [m] of their microphones, the same in every band).
    frequencies_hz : numpy.ndarray
        The case's line frequencies [Hz], (n_l,); must equal the bands' frequencies.
    coordinates : numpy.ndarray
        Complex basis coordinates (displacement, e^{+i w t}) per line, (n_l, n_b).
    pressure : float
        Barometric pressure [Pa].
    temperature_c : float
        Air temperature [degC].
    density : float
        Air density [kg/m^3].
    sound_speed : float
        Speed of sound [m/s].

    Returns
    -------
    dict
        ``sphere_radius`` [m], ``frequency_hz``, ``lw_db``, ``lwa_dba`` (n_l,); ``microphone_pressure`` (n_l, 20) [Pa];
        and per map frequency (list, ascending) ``maps``: dicts with ``frequency_hz``,
        ``grid_pressure`` (n_g,), ``surface_pressure`` (n_v,), ``vertices``, ``triangles``,
        ``lw_intensity_db``, ``lw_far_field_db``, ``lw_iso_db``.
    """
    from axlewhine.acoustics.modal_response import modal_power, modal_pressure
    from axlewhine.acoustics.sound_power import iso3745_sound_power_level, power_level_db
    from axlewhine.acoustics.sphere_grid import far_field_power

    f = np.asarray(frequencies_hz, dtype=float)
    atv = line_transfer(bands, f)
    q = np.asarray(coordinates)
    n_b = atv.shape[2]
    if q.shape != (f.size, n_b):
        raise ValueError(f"coordinates: expected shape ({f.size}, {n_b}) (lines, basis), got {q.shape}")
    qdot = (1j * 2.0 * np.pi * f)[:, None] * q
    p = modal_pressure(atv, qdot)
    radii = np.array([float(b["sphere_radius"]) for b in bands])
    if not np.allclose(radii, radii[0], rtol=1e-12, atol=0.0):
        raise ValueError(f"bands: their microphone spheres differ (radii {radii} m); rerun the acoustic_transfer jobs")
    args = (float(radii[0]), pressure, temperature_c)
    lw = iso3745_sound_power_level(f, p, *args, a_weighted=False)
    lwa = iso3745_sound_power_level(f, p, *args, a_weighted=True)
    maps = []
    for b in bands:
        for m, fm in enumerate(b["map_frequencies_hz"]):
            line = int(np.argmin(np.abs(f - fm)))
            v = qdot[line][None, :]
            grid_p = modal_pressure(b["grid_atv"][m][None], v)[0]
            maps.append(
                {
                    "frequency_hz": float(fm),
                    "grid_pressure": grid_p,
                    "surface_pressure": b["surface_atv"][m] @ qdot[line],
                    "vertices": b["vertices"],
                    "triangles": b["triangles"],
                    "grid_points": b["grid_points"],
                    "grid_shape": b["grid_shape"],
                    "lw_iso_db": float(lw[line]),
                    "lw_intensity_db": float(power_level_db(max(modal_power(b["power_matrix"][m][None], v)[0], 0.0))),
                    "lw_far_field_db": float(
                        power_level_db(far_field_power(grid_p, b["grid_weights"], density, sound_speed))
                    ),
                }
            )
    maps.sort(key=lambda x: x["frequency_hz"])
    return {
        "sphere_radius": float(radii[0]),
        "frequency_hz": f,
        "lw_db": lw,
        "lwa_dba": lwa,
        "microphone_pressure": p,
        "maps": maps,
    }
