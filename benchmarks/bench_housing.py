"""Benchmark of the housing stage: mesh + assembly + eigen-solution to the cut-off of the default
housing, then the forced response at 100 frequencies (skin normal velocity on the BEM mesh and
the pinion-nose accelerance). Writes benchmarks/results/bench_housing.json, PNG pictures of the
mesh and two mode shapes, and a VTU of the first modes.

Usage: .venv/bin/python benchmarks/bench_housing.py [mesh_size_m]
(a mesh size given on the command line suffixes the output names with _h<size>)
"""

from __future__ import annotations

import json
import logging
import resource
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from axlewhine.fem.eigen import spd_solver  # noqa: E402
from axlewhine.housing.forced_response import modal_response, modal_transfer  # noqa: E402
from axlewhine.housing.geometry import geometry_from_config, mesh_housing  # noqa: E402
from axlewhine.housing.modes import (  # noqa: E402
    housing_model,
    housing_modes,
    skin_normal_operator,
    write_vtu,
)
from axlewhine.housing.skin import (  # noqa: E402
    SkinMesh,
    boundary_triangles,
    mesh_skin,
    orient_outward,
    skin_element_size,
)

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results"


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def draw_skin(ax, skin: SkinMesh, values=None, title=""):
    """Shade the skin triangles (light from +z), optionally coloured by a vertex field."""
    tri = skin.points[skin.triangles]
    if values is None:
        shade = 0.35 + 0.6 * np.abs(skin.normals @ np.array([0.3, -0.4, 0.87]))
        colors = plt.cm.Greys(shade * 0.8)
    else:
        v = values[skin.triangles].mean(axis=1)
        colors = plt.cm.viridis(v / v.max())
    ax.add_collection3d(Poly3DCollection(tri, facecolors=colors, edgecolor="k", linewidth=0.05))
    lo, hi = skin.points.min(axis=0), skin.points.max(axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo).max()
    ax.set(xlim=(centre[0] - half, centre[0] + half), ylim=(centre[1] - half, centre[1] + half),
           zlim=(centre[2] - half, centre[2] + half), xlabel="x (m)", ylabel="y (m)",
           zlabel="z (m)", title=title)
    ax.view_init(elev=25, azim=-60)


def main(mesh_size: float | None = None) -> dict:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    for noisy in ("skfem", "gmsh"):
        logging.getLogger(noisy).setLevel(logging.WARNING)
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    h = config["housing"]
    tag = "" if mesh_size is None else f"_h{mesh_size:g}"  # non-default mesh: own file names
    mesh_size = h["mesh_size"] if mesh_size is None else mesh_size
    g = geometry_from_config(config)
    OUT.mkdir(parents=True, exist_ok=True)
    result = {"mesh_size_m": mesh_size, "cutoff_hz": h["cutoff_hz"]}

    t0 = time.perf_counter()
    mesh = mesh_housing(g, mesh_size)
    result["mesh_s"] = time.perf_counter() - t0
    result["n_points"] = int(len(mesh.points))
    result["n_tetra10"] = int(len(mesh.tetra10))

    t0 = time.perf_counter()
    model = housing_model(mesh, h["youngs_modulus"], h["poisson_ratio"], h["density"],
                          g.sleeve_centres)
    result["assembly_s"] = time.perf_counter() - t0
    result["n_dofs_reduced"] = int(model.K.shape[0])
    result["peak_memory_after_assembly_mb"] = peak_mb()

    t0 = time.perf_counter()
    modes = housing_modes(model, h["cutoff_hz"])
    result["eigen_s"] = time.perf_counter() - t0
    result["mesh_assembly_eigen_s"] = result["mesh_s"] + result["assembly_s"] + result["eigen_s"]
    result["n_modes_below_cutoff"] = int(modes.frequencies_hz.size)
    result["first_ten_hz"] = modes.frequencies_hz[:10].round(2).tolist()
    result["peak_memory_after_eigen_mb"] = peak_mb()

    # forced response: unit loads at the 4 x 6 sleeve DOFs, 100 frequencies to the cut-off
    t0 = time.perf_counter()
    freqs = np.linspace(20.0, h["cutoff_hz"], 100)
    inputs = model.master_dofs.ravel()
    transfer = modal_transfer(modes, inputs, h["modal_damping_ratio"], K=model.K,
                              solve=spd_solver(model.K))
    ac = config["acoustics"]
    bem = mesh_skin(g, skin_element_size(h["cutoff_hz"], ac["sound_speed"],
                                         ac["elements_per_wavelength"]))
    N = skin_normal_operator(model, bem.points, bem.vertex_normals)
    nose = model.point_operator(mesh.groups["pinion_nose"])
    forces = np.tile(np.where(np.arange(inputs.size) % 6 < 3, 1000.0, 0.0), (freqs.size, 1))
    vn = 2j * np.pi * freqs[:, None] * modal_response(transfer, freqs, forces, N @ modes.shapes,
                                                      N @ transfer.residual)
    acc = -(2 * np.pi * freqs[:, None]) ** 2 * modal_response(
        transfer, freqs, forces, nose @ modes.shapes, nose @ transfer.residual)
    result["forced_response_100_s"] = time.perf_counter() - t0
    result["n_bem_vertices"] = int(len(bem.points))
    result["max_normal_velocity_m_s"] = float(np.abs(vn).max())
    result["max_nose_acceleration_m_s2"] = float(np.abs(acc).max())
    result["peak_memory_mb"] = peak_mb()

    # pictures and VTU
    fe_skin = SkinMesh(mesh.points, orient_outward(
        mesh.points, boundary_triangles(mesh.tetra10, mesh.groups["skin"])))
    fig = plt.figure(figsize=(8, 7))
    draw_skin(fig.add_subplot(projection="3d"), fe_skin,
              title=f"housing FE skin, mesh size {mesh_size} m, {len(mesh.tetra10)} tets")
    fig.savefig(OUT / f"housing_mesh{tag}.png", dpi=150)
    plt.close(fig)
    fields = {}
    for k in (0, 1):
        u = model.point_displacements(modes.shapes[:, k])
        fields[f"mode_{k + 1}"] = u
        fig = plt.figure(figsize=(8, 7))
        scale = 0.03 / np.abs(u).max()
        deformed = SkinMesh(mesh.points + scale * u, fe_skin.triangles)
        draw_skin(fig.add_subplot(projection="3d"), deformed, np.linalg.norm(u, axis=1),
                  title=f"mode {k + 1}: {modes.frequencies_hz[k]:.1f} Hz (|u| colour)")
        fig.savefig(OUT / f"housing_mode_{k + 1}{tag}.png", dpi=150)
        plt.close(fig)
    write_vtu(OUT / f"housing_modes{tag}.vtu", mesh, fields)
    (OUT / f"bench_housing{tag}.json").write_text(json.dumps(result, indent=2))
    print(json.dumps(result, indent=2))
    return result


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else None)
