"""BEM radiation of every study case that shares one housing skin (rule bem_radiation).

The ATVs of the 20 ISO 3745 microphones (all frequencies) and of the far-field sphere grid (map
frequencies) are computed once for the skin and cached under a hash of the geometry, so each
case costs dot products. Per case, a direct Burton-Miller solve at the few map frequencies adds
the surface pressure (VTU) and the surface-intensity power that cross-checks the ISO level.
"""

import logging
from pathlib import Path

import meshio
import numpy as np

from axlewhine import io, runlog
from axlewhine.acoustics.atv import apply_transfer_vectors, cached_transfer_vectors, geometry_key
from axlewhine.acoustics.bem import assemble_exterior_problem, solve_radiation
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.meshes import check_closed_surface
from axlewhine.acoustics.sound_power import pressure_level_db
from axlewhine.acoustics.sphere_grid import far_field_power, sphere_grid

log = logging.getLogger("bem_radiation")


def _check_resolution(vertices: np.ndarray, triangles: np.ndarray, f_max: float, acoustics: dict) -> None:
    """Stop if the skin has fewer than elements_per_wavelength elements per wavelength at f_max.

    The element size is the mean edge length (the target size a mesher is given).
    """
    edges = np.concatenate([vertices[triangles[:, i]] - vertices[triangles[:, (i + 1) % 3]] for i in range(3)])
    h = float(np.mean(np.linalg.norm(edges, axis=1)))
    per_wavelength = acoustics["sound_speed"] / f_max / h
    if per_wavelength < acoustics["elements_per_wavelength"]:
        raise ValueError(
            f"acoustics.elements_per_wavelength: the skin's mean edge {h:.4f} m gives {per_wavelength:.2f} "
            f"elements per wavelength at {f_max:.0f} Hz, expected >= {acoustics['elements_per_wavelength']}"
        )


def _sphere_cells(n_polar: int, n_azimuth: int) -> np.ndarray:
    """Quadrilaterals joining the tensor-grid points of `sphere_grid` (azimuth wraps around)."""
    i, j = np.meshgrid(np.arange(n_polar - 1), np.arange(n_azimuth), indexing="ij")
    jn = (j + 1) % n_azimuth
    return np.stack([i * n_azimuth + j, i * n_azimuth + jn, (i + 1) * n_azimuth + jn, (i + 1) * n_azimuth + j], axis=-1).reshape(-1, 4)


def main(
    skin_path: str,
    velocity_paths: list[str],
    radiation_paths: list[str],
    surface_vtu_paths: list[str],
    sphere_vtu_paths: list[str],
    cache_dir: str,
    acoustics: dict,
    map_frequencies_hz: list[float],
    grid_shape: tuple[int, int],
) -> None:
    """Write per case the microphone and sphere-grid pressures (NPZ) and the VTU fields.

    Parameters
    ----------
    skin_path : str
        NPZ with ``vertices`` (n, 3) in m and ``triangles`` (m, 3) of the outer skin.
    velocity_paths : list of str
        One NPZ per case with ``frequencies`` (n_f,) in Hz and ``normal_velocity`` (n_f, n_v)
        complex in m/s (e^{+i w t}), per skin vertex (or per triangle if n_v = m).
    radiation_paths, surface_vtu_paths, sphere_vtu_paths : list of str
        Outputs, one per case, in the order of `velocity_paths`.
    cache_dir : str
        Folder of the ATV caches (file name = geometry hash).
    acoustics : dict
        Config section ``acoustics`` (density, sound_speed, sphere_radius, elements_per_wavelength).
    map_frequencies_hz : list of float
        Frequencies of the SPL maps and surface fields; the nearest analysis frequencies are used.
    grid_shape : tuple of int
        (n_polar, n_azimuth) of the far-field sphere grid.
    """
    skin = io.read_npz(skin_path)
    vertices, triangles = skin["vertices"], skin["triangles"].astype(np.int64)
    check_closed_surface(vertices, triangles)
    cases = [io.read_npz(p) for p in velocity_paths]
    frequencies = cases[0]["frequencies"]
    for path, case in zip(velocity_paths, cases):
        if not np.array_equal(case["frequencies"], frequencies):
            raise ValueError(f"{path}: frequencies differ from those of {velocity_paths[0]}")
    n_v = cases[0]["normal_velocity"].shape[1]
    if n_v not in (len(vertices), len(triangles)):
        raise ValueError(f"{velocity_paths[0]}: normal_velocity has {n_v} columns, expected {len(vertices)} (vertices) or {len(triangles)} (triangles)")
    velocity_on = "vertices" if n_v == len(vertices) else "elements"
    _check_resolution(vertices, triangles, float(frequencies.max()), acoustics)
    rho, c, radius = acoustics["density"], acoustics["sound_speed"], acoustics["sphere_radius"]
    mics = microphone_positions(radius)
    grid = sphere_grid(radius, *grid_shape)
    map_index = np.unique([int(np.argmin(np.abs(frequencies - f))) for f in map_frequencies_hz])

    def atvs_at(points, index):
        key = geometry_key(vertices, triangles, points, rho, c, velocity_on)
        return cached_transfer_vectors(Path(cache_dir) / f"{key[:20]}.npz", vertices, triangles, frequencies[index], points, rho, c, velocity_on)

    mic_atvs = atvs_at(mics, np.arange(frequencies.size))
    grid_atvs = atvs_at(grid.points, map_index)
    log.info("ATVs ready: %d frequencies x %d microphones, %d map frequencies x %d grid points", frequencies.size, len(mics), map_index.size, len(grid.points))
    for case, out, surface_vtu, sphere_vtu in zip(cases, radiation_paths, surface_vtu_paths, sphere_vtu_paths):
        velocity = case["normal_velocity"]
        mic_p = apply_transfer_vectors(mic_atvs, velocity)
        grid_p = apply_transfer_vectors(grid_atvs, velocity[map_index])
        surface_fields, intensity = {}, []
        for i in map_index:
            problem = assemble_exterior_problem(vertices, triangles, frequencies[i], rho, c, velocity_on)
            solution = solve_radiation(problem, velocity[i], mics)
            intensity.append(solution.power)
            tag = f"{frequencies[i]:.0f}Hz"
            surface_fields.update({f"p_real_{tag}": solution.surface_pressure.real, f"p_imag_{tag}": solution.surface_pressure.imag, f"spl_{tag}": pressure_level_db(solution.surface_pressure)})
        io.write_npz(
            out,
            frequencies=frequencies,
            microphone_points=mics,
            microphone_pressure=mic_p,
            map_frequencies=frequencies[map_index],
            grid_points=grid.points,
            grid_weights=grid.weights,
            grid_shape=np.array(grid_shape),
            grid_pressure=grid_p,
            intensity_power=np.array(intensity),
            far_field_power=far_field_power(grid_p, grid.weights, rho, c),
        )
        with io.atomic_path(surface_vtu, suffix=".vtu") as tmp:
            meshio.write(tmp, meshio.Mesh(vertices, [("triangle", triangles)], point_data=surface_fields))
        sphere_fields = {f"spl_{f:.0f}Hz": pressure_level_db(p) for f, p in zip(frequencies[map_index], grid_p)}
        with io.atomic_path(sphere_vtu, suffix=".vtu") as tmp:
            meshio.write(tmp, meshio.Mesh(grid.points, [("quad", _sphere_cells(*grid_shape))], point_data=sphere_fields))
        log.info("%s: intensity power %s W at %s Hz", out, np.array(intensity), frequencies[map_index])


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(
        snakemake.input.skin,  # noqa: F821
        list(snakemake.input.velocity),  # noqa: F821
        list(snakemake.output.radiation),  # noqa: F821
        list(snakemake.output.surface_vtu),  # noqa: F821
        list(snakemake.output.sphere_vtu),  # noqa: F821
        snakemake.params.cache_dir,  # noqa: F821
        snakemake.params.acoustics,  # noqa: F821
        snakemake.params.map_frequencies_hz,  # noqa: F821
        tuple(snakemake.params.grid_shape),  # noqa: F821
    )
