"""Sound power of one case by ISO 3745 from the modal ATVs of its housing (rule sound_power).

Per spectrum line: p_mic = ATV (i w q) with the case's basis coordinates q, L_W and L_WA
(IEC 61672 A-weighting, C1 and C2 of ISO 3745), and beside them the velocity bound
10 lg(1/2 rho c S <|v_n|^2> / 1 pW) of the skin's motion, which a housing exceeds by ~2 dB at
the most. The overall L_WA is that of the loudest operating speed (the lines sharing a
mesh frequency summed; one speed at the operating point, many in a run-up). At the map
frequencies: the surface-intensity power and the far-field sphere power beside the ISO level (a
cross-check), the sphere SPL and the surface pressure as VTU.
"""

import logging

import meshio
import numpy as np

from axlewhine import io, runlog
from axlewhine.acoustics.sound_power import power_level_db, pressure_level_db, speed_overall_db
from axlewhine.acoustics.sound_power_bound import velocity_power
from axlewhine.case.sound_power import sound_power
from axlewhine.housing.skin import surface_interpolation

log = logging.getLogger("sound_power")


def sphere_cells(n_polar: int, n_azimuth: int) -> np.ndarray:
    """Quadrilaterals joining the tensor-grid points of `sphere_grid` (azimuth wraps around)."""
    i, j = np.meshgrid(np.arange(n_polar - 1), np.arange(n_azimuth), indexing="ij")
    jn = (j + 1) % n_azimuth
    return np.stack(
        [i * n_azimuth + j, i * n_azimuth + jn, (i + 1) * n_azimuth + jn, (i + 1) * n_azimuth + j], axis=-1
    ).reshape(-1, 4)


def main(band_paths: list[str], response_path: str, skin_basis_path: str, out: dict, params: dict) -> None:
    """Write the sound power CSV/JSON, the map pressures (NPZ) and the sphere and surface VTUs.

    Parameters
    ----------
    band_paths : list of str
        Band NPZs of the case's housing and study (rule acoustic_transfer).
    response_path : str
        The case's ``housing/response.npz`` (frequencies_hz, orders, coordinates (n_l, n_b)).
    skin_basis_path : str
        The housing's ``skin_basis.npz``: its FE skin carries the surface pressure of every map
        frequency (interpolated from each band mesh) in one VTU.
    out : dict
        Paths: ``csv``, ``json``, ``maps`` (NPZ), ``sphere_vtu``, ``surface_vtu``.
    params : dict
        Case parameters: ``acoustics`` (sphere_radius [m], pressure [Pa], temperature_c [degC],
        density [kg/m^3], sound_speed [m/s]).
    """
    resp = io.read_npz(response_path)
    result = sound_power(params, [io.read_npz(p) for p in band_paths], resp["frequencies_hz"], resp["coordinates"])
    skin = io.read_npz(skin_basis_path)
    ac = params["acoustics"]
    bound = power_level_db(
        velocity_power(
            skin["points"],
            skin["triangles"],
            skin["shapes"],
            resp["frequencies_hz"],
            resp["coordinates"],
            ac["density"],
            ac["sound_speed"],
        )
    )
    table = {
        "frequency_hz": np.asarray(result["frequency_hz"], dtype=float),
        "order": resp["orders"],
        "lw_db": result["lw_db"],
        "lwa_dba": result["lwa_dba"],
        "lw_velocity_bound_db": bound,
    }
    for col in ("lw_intensity_db", "lw_far_field_db"):
        table[col] = np.full(len(table["frequency_hz"]), np.nan)
        for m in result["maps"]:
            table[col][np.isclose(table["frequency_hz"], m["frequency_hz"])] = m[col]
    io.write_csv(out["csv"], table)
    mesh_hz, overall = speed_overall_db(resp["mesh_frequency_hz"], result["lwa_dba"])
    loudest = int(np.argmax(overall))
    summary = {
        "overall_lwa_dba": float(overall[loudest]),
        "overall_at_mesh_hz": float(mesh_hz[loudest]),
        "overall_lw_db": float(np.max(speed_overall_db(resp["mesh_frequency_hz"], result["lw_db"])[1])),
        "largest_excess_over_velocity_bound_db": float(np.max(result["lw_db"] - bound)),
        "peak_lwa_dba": float(np.max(result["lwa_dba"])),
        "peak_at_hz": float(result["frequency_hz"][np.argmax(result["lwa_dba"])]),
        "maps": [
            {k: m[k] for k in ("frequency_hz", "lw_iso_db", "lw_intensity_db", "lw_far_field_db")}
            for m in result["maps"]
        ],
    }
    io.write_json(out["json"], summary)
    maps = result["maps"]
    first = maps[0]
    io.write_npz(
        out["maps"],
        frequencies_hz=np.array([m["frequency_hz"] for m in maps]),
        grid_points=first["grid_points"],
        grid_shape=first["grid_shape"],
        grid_pressure=np.array([m["grid_pressure"] for m in maps]),
    )
    fields = {f"spl_{m['frequency_hz']:.0f}Hz": pressure_level_db(m["grid_pressure"]) for m in maps}
    with io.atomic_path(out["sphere_vtu"], suffix=".vtu") as tmp:
        meshio.write(
            tmp, meshio.Mesh(first["grid_points"], [("quad", sphere_cells(*first["grid_shape"]))], point_data=fields)
        )
    surface = {}
    for m in maps:
        p = surface_interpolation(m["vertices"], m["triangles"], skin["points"]) @ m["surface_pressure"]
        tag = f"{m['frequency_hz']:.0f}Hz"
        surface.update({f"p_real_{tag}": p.real, f"p_imag_{tag}": p.imag, f"spl_{tag}": pressure_level_db(p)})
    with io.atomic_path(out["surface_vtu"], suffix=".vtu") as tmp:
        meshio.write(tmp, meshio.Mesh(skin["points"], [("triangle", skin["triangles"])], point_data=surface))
    log.info(
        "overall L_WA %.1f dB(A) at mesh frequency %g Hz (%d lines); L_W above the velocity bound by at most "
        "%.1f dB; map checks %s",
        summary["overall_lwa_dba"],
        summary["overall_at_mesh_hz"],
        len(table),
        summary["largest_excess_over_velocity_bound_db"],
        summary["maps"],
    )


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    out = {k: getattr(sm.output, k) for k in ("csv", "json", "maps", "sphere_vtu", "surface_vtu")}
    main(list(sm.input.bands), sm.input.response, sm.input.skin_basis, out, sm.params.case)
