"""Housing stage 3: forced response of the full FE housing to the dynamic bearing forces (modal
superposition with modes to twice the band plus residual flexibility): surface normal velocity
on the BEM skin, pinion-nose acceleration and accelerance FRF, operating deflection shape VTU.

Input forces NPZ: ``frequencies_hz`` (n_f,), ``forces`` (n_f, 4, 3) complex [N] acting ON the
housing at bearings 1-4 in the fixed frame, optional ``moments`` (n_f, 4, 3) [N m].
Output NPZ: ``frequencies_hz``, ``normal_velocity`` (n_f, n_bem_vertices) [m/s] at the BEM skin
vertices (outward), ``nose_acceleration`` (n_f, 3) [m/s^2], ``nose_accelerance`` (n_f, 3, 24)
[m/s^2/N or /N m] per unit load at the 24 sleeve DOFs.
"""

import logging
import time

import numpy as np

from axlewhine import io, runlog
from axlewhine.fem.eigen import modes_to_cutoff, spd_solver
from axlewhine.housing.forced_response import modal_response, modal_transfer
from axlewhine.housing.geometry import geometry_from_config, tet_mesh_from_arrays
from axlewhine.housing.modes import housing_model, skin_normal_operator, write_vtu
from axlewhine.housing.skin import SkinMesh

log = logging.getLogger("housing_response")

#: Modes are kept to this multiple of the highest excitation frequency (plus residual flexibility).
MODE_FACTOR = 2.0


def main(config: dict, mesh_path: str, skin_path: str, forces_path: str, out_path: str,
         summary_path: str, vtu_path: str) -> None:
    """Forced response of the housing.

    Parameters
    ----------
    config : dict
        Merged case parameters (``housing`` material and ``modal_damping_ratio``, geometry keys).
    mesh_path, skin_path, forces_path : str
        FE mesh NPZ, BEM skin NPZ, bearing forces NPZ.
    out_path, summary_path, vtu_path : str
        Outputs (NPZ, JSON, VTU of the operating deflection shape at the peak nose response).
    """
    h = config["housing"]
    g = geometry_from_config(config)
    mesh = tet_mesh_from_arrays(io.read_npz(mesh_path))
    skin_data = io.read_npz(skin_path)
    skin = SkinMesh(skin_data["points"], skin_data["triangles"])
    loads = io.read_npz(forces_path)
    freqs = np.asarray(loads["frequencies_hz"], dtype=float)
    wrench = np.concatenate([loads["forces"], loads.get("moments", np.zeros_like(
        loads["forces"]))], axis=2).reshape(freqs.size, 24)

    t0 = time.perf_counter()
    model = housing_model(mesh, h["youngs_modulus"], h["poisson_ratio"], h["density"],
                          g.sleeve_centres)
    modes = modes_to_cutoff(model.K, model.M, cutoff_hz=MODE_FACTOR * freqs.max())
    inputs = model.master_dofs.ravel()
    transfer = modal_transfer(modes, inputs, h["modal_damping_ratio"], K=model.K,
                              solve=spd_solver(model.K))
    t_setup = time.perf_counter() - t0
    N = skin_normal_operator(model, skin.points, skin.vertex_normals)
    nose = model.point_operator(mesh.groups["pinion_nose"])
    omega = 2.0 * np.pi * freqs
    vn = 1j * omega[:, None] * modal_response(transfer, freqs, wrench, N @ modes.shapes,
                                              N @ transfer.residual)
    nose_shapes, nose_res = nose @ modes.shapes, nose @ transfer.residual
    acc = -omega[:, None] ** 2 * modal_response(transfer, freqs, wrench, nose_shapes, nose_res)
    frf = np.stack([-omega[:, None] ** 2 * modal_response(
        transfer, freqs, np.tile(np.eye(24)[k], (freqs.size, 1)), nose_shapes, nose_res)
        for k in range(24)], axis=2)
    log.info("housing response: %d modes to %.0f Hz, %d frequencies, setup %.1f s, total %.1f s",
             modes.frequencies_hz.size, MODE_FACTOR * freqs.max(), freqs.size, t_setup,
             time.perf_counter() - t0)
    io.write_npz(out_path, frequencies_hz=freqs, normal_velocity=vn, nose_acceleration=acc,
                 nose_accelerance=frf)
    peak = int(np.argmax(np.linalg.norm(acc, axis=1)))
    q = modal_response(transfer, freqs[peak:peak + 1], wrench[peak:peak + 1],
                       modes.shapes, transfer.residual)[0]
    u = model.point_displacements(q)
    write_vtu(vtu_path, mesh, {"ods_real": u.real, "ods_imag": u.imag})
    io.write_json(summary_path, {
        "n_modes": modes.frequencies_hz.size, "mode_cutoff_hz": MODE_FACTOR * freqs.max(),
        "n_frequencies": freqs.size, "peak_nose_frequency_hz": freqs[peak],
        "peak_nose_acceleration_m_s2": float(np.linalg.norm(acc[peak])),
        "max_normal_velocity_m_s": float(np.abs(vn).max())})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config, sm.input.mesh, sm.input.skin, sm.input.forces, sm.output.response,
         sm.output.summary, sm.output.vtu)
