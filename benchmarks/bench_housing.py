"""Benchmark of the housing stage: mesh + assembly + eigen-solution to the cut-off of the default
housing, the response basis (modes to ``housing.response_cutoff_hz`` plus 24 residual shapes,
once per housing), then the per-case forced response at 100 frequencies from the stored basis
(``scripts/housing_response.py`` end to end in a fresh process, with its own peak memory, and the
skin normal velocity of all 100 lines, as the BEM stage forms it). Writes
benchmarks/results/bench_housing.json, PNG pictures of the mesh and two mode shapes, and a VTU of
the first modes.

Usage: .venv/bin/python benchmarks/bench_housing.py [mesh_size_m]
(a mesh size given on the command line suffixes the output names with _h<size>)
       .venv/bin/python benchmarks/bench_housing.py --response results/housing/<id>
(the per-case response only, from a housing's skin_basis.npz and modal_inputs.npz; writes
bench_housing_response.json)
"""

from __future__ import annotations

import logging
import multiprocessing
import resource
import sys
import tempfile
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from bench_record import write_result  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from axlewhine import io  # noqa: E402
from axlewhine.case.housing import housing_geometry  # noqa: E402
from axlewhine.housing.geometry import mesh_housing  # noqa: E402
from axlewhine.housing.modes import (  # noqa: E402
    housing_model,
    housing_modes,
    modal_input_arrays,
    response_basis,
    skin_basis_arrays,
    write_vtu,
)
from axlewhine.housing.skin import SkinMesh, boundary_triangles, orient_outward  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results"
sys.path.insert(0, str(ROOT / "scripts"))
N_LINES = 100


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
    g = housing_geometry(config)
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

    # response basis, once per housing
    t0 = time.perf_counter()
    basis = response_basis(model, h["response_cutoff_hz"], h["modal_damping_ratio"])
    result["response_basis_s"] = time.perf_counter() - t0
    result["response_cutoff_hz"] = h["response_cutoff_hz"]
    result["response_modes"] = basis.n_modes
    result["peak_memory_after_basis_mb"] = peak_mb()
    with tempfile.TemporaryDirectory() as tmp:
        paths = (Path(tmp) / "skin_basis.npz", Path(tmp) / "modal_inputs.npz")
        io.write_npz(paths[0], **skin_basis_arrays(model, basis))
        io.write_npz(paths[1], **modal_input_arrays(model, basis))
        result.update(bench_response(*paths))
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
    write_result(f"bench_housing{tag}", result)
    return result


def _response_job(basis_path: str, inputs_path: str, workdir: str, queue) -> None:
    """The per-case job on N_LINES synthetic lines, in a fresh process: its timings."""
    import housing_response

    rng = np.random.default_rng(0)
    top = 4000.0
    mesh_hz = np.linspace(top / N_LINES, top, N_LINES)
    forces = 1e3 * (rng.standard_normal((1, N_LINES, 4, 6)) + 1j * rng.standard_normal(
        (1, N_LINES, 4, 6)))
    forces[..., 3:] *= 0.05          # moments [N m]
    work = Path(workdir)
    io.write_npz(work / "forces.npz", mesh_frequency_hz=mesh_hz, orders=np.array([1]),
                 bearing_forces=forces)
    params = {"acoustics": {"spectrum": {"orders": [1], "band_hz": [mesh_hz[0], top],
                                         "step_hz": top / N_LINES, "at_operating_speed": False}},
              "dynamics": {"frequency_max_hz": top, "n_frequencies": N_LINES},
              "operating": {"speed_rpm": 3000.0}, "gear_set": "A",
              "gear_sets": {"A": {"pinion": {"teeth": 10}}}}
    t0 = time.perf_counter()
    housing_response.main(params, str(work / "forces.npz"), basis_path, inputs_path,
                          str(work / "response.npz"), str(work / "response.json"),
                          str(work / "ods.vtu"))
    t_case = time.perf_counter() - t0
    # what the BEM stage forms from it: outward normal velocity at the skin vertices, all lines
    t0 = time.perf_counter()
    basis, response = io.read_npz(basis_path), io.read_npz(str(work / "response.npz"))
    skin = SkinMesh(basis["points"], basis["triangles"])
    normal_shapes = np.einsum("bsc,sc->bs", basis["shapes"], skin.vertex_normals)
    v_n = 2j * np.pi * response["frequencies_hz"][:, None] * (response["coordinates"]
                                                              @ normal_shapes)
    t_skin = time.perf_counter() - t0
    # the high-water mark of this process's own memory map (ru_maxrss would include the parent's
    # pages at fork time)
    hwm = next(int(line.split()[1]) for line in Path("/proc/self/status").read_text().splitlines()
               if line.startswith("VmHWM:"))
    queue.put({"forced_response_100_s": t_case, "skin_velocity_100_s": t_skin,
               "forced_response_peak_memory_mb": hwm / 1024.0,
               "n_lines": int(response["frequencies_hz"].size),
               "n_skin_vertices": int(len(basis["points"])),
               "n_basis_vectors": int(basis["shapes"].shape[0]),
               "max_normal_velocity_m_s": float(np.abs(v_n).max()),
               "max_nose_acceleration_m_s2": float(np.abs(response["nose_acceleration"]).max())})


def bench_response(basis_path: str | Path, inputs_path: str | Path) -> dict:
    """Time the per-case forced response of N_LINES lines in a child process (its peak memory is
    the job's, not this benchmark's FE model)."""
    ctx = multiprocessing.get_context("spawn")
    queue = ctx.Queue()
    with tempfile.TemporaryDirectory() as work:
        job = ctx.Process(target=_response_job, args=(str(basis_path), str(inputs_path), work,
                                                      queue))
        job.start()
        out = queue.get()
        job.join()
    return out


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--response":
        stem = Path(sys.argv[2])
        res = {"housing": stem.name, **bench_response(stem / "skin_basis.npz",
                                                      stem / "modal_inputs.npz")}
        write_result("bench_housing_response", res)
    else:
        main(float(sys.argv[1]) if len(sys.argv) > 1 else None)
