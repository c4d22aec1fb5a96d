"""Housing stage 1: parametric gmsh housing (10-node tets with named groups) and the coarse BEM
skin of the outer surface for the analysis band.

Outputs: the FE mesh NPZ (``points``, ``tetra10``, ``group_<name>`` point indices), the BEM skin
NPZ (``points``, ``triangles`` outward, ``element_size``) and a JSON summary.
"""

import logging
import time

import numpy as np

from axlewhine import io, runlog
from axlewhine.housing.geometry import geometry_from_config, mesh_housing, tet_mesh_arrays
from axlewhine.housing.skin import mesh_skin, skin_element_size

log = logging.getLogger("housing_mesh")


def main(config: dict, mesh_path: str, skin_path: str, summary_path: str) -> None:
    """Mesh the housing and its BEM skin.

    Parameters
    ----------
    config : dict
        Merged case parameters: ``housing`` (sizes, ``mesh_size`` [m]), ``layout``, ``bearings``,
        ``gear_sets``/``gear_set`` (offset), ``acoustics`` (``sound_speed`` [m/s],
        ``elements_per_wavelength``) and ``dynamics.frequency_max_hz`` [Hz] (BEM band top).
    mesh_path, skin_path, summary_path : str
        Outputs (NPZ, NPZ, JSON).
    """
    g = geometry_from_config(config)
    t0 = time.perf_counter()
    mesh = mesh_housing(g, float(config["housing"]["mesh_size"]))
    t_mesh = time.perf_counter() - t0
    band = float(config["dynamics"]["frequency_max_hz"])
    size = skin_element_size(band, config["acoustics"]["sound_speed"],
                             config["acoustics"]["elements_per_wavelength"])
    skin = mesh_skin(g, size)
    log.info("housing: %d points, %d tets in %.1f s; BEM skin %d vertices at %.4f m",
             len(mesh.points), len(mesh.tetra10), t_mesh, len(skin.points), size)
    io.write_npz(mesh_path, **tet_mesh_arrays(mesh))
    io.write_npz(skin_path, points=skin.points, triangles=skin.triangles,
                 element_size=np.array(size))
    io.write_json(summary_path, {
        "n_points": len(mesh.points), "n_tetra10": len(mesh.tetra10),
        "n_dofs": 3 * len(mesh.points), "mesh_s": t_mesh,
        "sleeve_centres_m": g.sleeve_centres, "pinion_nose_m": mesh.points[
            mesh.groups["pinion_nose"][0]],
        "bem_vertices": len(skin.points), "bem_element_size_m": size,
        "bem_enclosed_volume_m3": skin.enclosed_volume})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config, sm.output.mesh, sm.output.skin, sm.output.summary)
