"""Benchmark of the BEM frequency interpolation: one band of a housing (the ch6 design band,
600-1200 Hz in 20 Hz steps, on the 0.04 m skin) with the BEM solved at every line and with the
configured interpolation (acoustics.bem.interpolation). Reports wall times, lines solved, and the
largest relative difference of the microphone ATVs (Frobenius norm over microphones and basis
shapes per line) and of the per-shape microphone power in dB.
Writes benchmarks/results/bench_bem_interpolation.json and prints it.

Usage: .venv/bin/python benchmarks/bench_bem_interpolation.py results/housing/<id>/skin_basis.npz
(the skin basis of a workflow run)
"""

import logging
import os
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from bench_record import write_result

from axlewhine import io
from axlewhine.acoustics.iso3745 import microphone_positions
from axlewhine.acoustics.radiation import band_transfer, normal_shapes, vertex_normals
from axlewhine.acoustics.sphere_grid import sphere_grid
from axlewhine.case.housing import housing_geometry
from axlewhine.housing.skin import mesh_skin, surface_interpolation

ROOT = Path(__file__).resolve().parents[1]
LINES = np.arange(600.0, 1200.1, 20.0)
MAP = np.array([1020.0])


def main(basis_path: str) -> dict:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    ac = config["acoustics"]
    basis = io.read_npz(basis_path)
    skin = mesh_skin(housing_geometry(config), ac["bem"]["max_element_size"])
    shapes = normal_shapes(surface_interpolation(basis["points"], basis["triangles"], skin.points), basis["shapes"],
                           vertex_normals(skin.points, skin.triangles))
    grid = sphere_grid(ac["sphere_radius"], 6, 12)
    args = (skin.points, skin.triangles, shapes, LINES, MAP, microphone_positions(ac["sphere_radius"]), grid.points,
            ac["density"], ac["sound_speed"])
    t0 = time.perf_counter()
    full = band_transfer(*args)
    t_full = time.perf_counter() - t0
    t0 = time.perf_counter()
    fast = band_transfer(*args, **ac["bem"]["interpolation"])
    t_fast = time.perf_counter() - t0
    a, b = full["microphone_atv"], fast["microphone_atv"]
    error = np.linalg.norm((b - a).reshape(len(a), -1), axis=1) / np.linalg.norm(a.reshape(len(a), -1), axis=1)
    power_db = 10.0 * np.log10(np.sum(np.abs(b) ** 2, axis=1) / np.sum(np.abs(a) ** 2, axis=1))
    result = {
        "skin_vertices": int(len(skin.points)), "basis_shapes": int(shapes.shape[1]), "lines": int(LINES.size),
        "interpolation": ac["bem"]["interpolation"],
        "every_line_s": t_full, "interpolated_s": t_fast, "lines_solved": int(fast["solved"].sum()),
        "max_relative_atv_difference": float(error.max()),
        "max_shape_power_difference_db": float(np.abs(power_db).max()),
        "max_leave_one_out_error": float(np.nanmax(fast["leave_one_out_error"])),
        "load_average": os.getloadavg()[0],
    }
    write_result("bench_bem_interpolation", result)
    return result


if __name__ == "__main__":
    main(sys.argv[1])
