"""Housing stage 3 (per case): forced response of the housing to the case's dynamic bearing
forces at the lines of its spectrum, in the coordinates of the housing's response basis (no FE
solve here: the basis and its modal inputs come from ``housing_modes``).

Inputs: the bearing forces NPZ, either the linear per-harmonic ones (``mesh_frequency_hz``
(n_m,), ``orders`` (n_o,), ``bearing_forces`` (n_o, n_m, 4, 6) body axes; rule bearing_forces)
or the nonlinear time histories at the operating point (``time``, ``bearing_forces`` (n_t, 4, 6),
``mesh_frequency_hz``; rule nonlinear_bearing_forces), whose mesh harmonics drive the lines
(the source's integrated analysis, ch 3); the housing's skin basis and modal inputs NPZ.
Outputs: ``response.npz`` with ``frequencies_hz``, ``orders``, ``mesh_frequency_hz`` (n_l,),
``coordinates`` (n_l, n_modes + 24) complex [q, F] (e^{+i w t}) and ``nose_acceleration``
(n_l, 3) complex [m/s^2]; a JSON summary (peak nose acceleration and its line); the operating
deflection shape on the skin at that line (VTU, real and imaginary displacement [m]).
"""

import logging

import meshio
import numpy as np

from axlewhine import io, runlog
from axlewhine.case.line_loads import line_loads
from axlewhine.case.lines import case_lines
from axlewhine.housing.forced_response import basis_coordinates, basis_output, basis_transfer

log = logging.getLogger("housing_response")


def main(params: dict, forces_path: str, basis_path: str, inputs_path: str, out_path: str,
         summary_path: str, vtu_path: str) -> None:
    """Basis coordinates and pinion-nose acceleration at every spectrum line of one case.

    Parameters
    ----------
    params : dict
        Case sections ``acoustics`` (``spectrum``), ``dynamics`` (mesh-frequency grid),
        ``operating`` (speed), ``gear_set``, ``gear_sets`` (pinion teeth).
    forces_path, basis_path, inputs_path : str
        Dynamic bearing forces NPZ, skin basis NPZ, modal inputs NPZ.
    out_path, summary_path, vtu_path : str
        Outputs (NPZ, JSON, VTU).
    """
    lines = case_lines(params)
    modal = io.read_npz(inputs_path)
    freqs = lines.frequency_hz
    top = float(modal["mode_frequencies_hz"].max())
    if freqs.max() > top:
        raise ValueError(f"housing.response_cutoff_hz: the basis holds modes to {top:.0f} Hz, "
                         f"below the highest spectrum line {freqs.max():g} Hz; raise the cut-off")
    loads = line_loads(io.read_npz(forces_path), lines, forces_path)
    transfer = basis_transfer(modal["master_shapes"], modal["mode_frequencies_hz"],
                              modal["damping_ratio"])
    coords = basis_coordinates(transfer, freqs, loads)
    omega = 2.0 * np.pi * freqs
    acc = -omega[:, None] ** 2 * basis_output(coords, modal["nose_shapes"], modal["nose_residual"])
    io.write_npz(out_path, frequencies_hz=freqs, orders=lines.orders,
                 mesh_frequency_hz=lines.mesh_frequency_hz, coordinates=coords,
                 nose_acceleration=acc)
    level = np.linalg.norm(acc, axis=1)
    peak = int(np.argmax(level))
    basis = io.read_npz(basis_path)
    shapes = basis["shapes"]
    u = np.tensordot(coords[peak], shapes, axes=(0, 0))           # (n_s, 3) complex [m]
    with io.atomic_path(vtu_path) as tmp:
        meshio.write(tmp, meshio.Mesh(basis["points"], [("triangle", basis["triangles"])],
                                      point_data={"ods_real": u.real, "ods_imag": u.imag,
                                                  "ods_amplitude": np.abs(u)}))
    log.info("housing response: %d lines (%g-%g Hz), %d modes + 24 residual shapes; peak nose "
             "acceleration %.3g m/s^2 at %g Hz (order %d)", freqs.size, freqs.min(), freqs.max(),
             transfer.frequencies_hz.size, level[peak], freqs[peak], lines.orders[peak])
    io.write_json(summary_path, {
        "n_lines": int(freqs.size), "n_modes": int(transfer.frequencies_hz.size),
        "peak_nose_acceleration_m_s2": float(level[peak]),
        "peak_frequency_hz": float(freqs[peak]), "peak_order": int(lines.orders[peak]),
        "peak_mesh_frequency_hz": float(lines.mesh_frequency_hz[peak]),
        "max_skin_displacement_at_peak_m": float(np.abs(u).max())})


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.case, sm.input.forces, sm.input.skin_basis, sm.input.modal_inputs,
         sm.output.response, sm.output.summary, sm.output.vtu)
