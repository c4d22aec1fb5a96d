"""Propeller shaft stage: Timoshenko FE, Craig-Bampton model, Campbell diagram (eq 6.6-6.10).

Writes the CB model (NPZ) that the gear-shaft coupling (eq 6.42) reads, a Campbell diagram of
the stand-alone shaft on its two universal joints (CSV), and a JSON summary comparing the
reduced and full whirl frequencies.
"""

import logging

import numpy as np
import pandas as pd

from axlewhine import io, runlog
from axlewhine.case.propeller_shaft import tube_sections
from axlewhine.shafts.propeller import assemble_propeller_shaft, reduce_shaft
from axlewhine.shafts.whirl import campbell

log = logging.getLogger("shaft_cms")

N_CAMPBELL_MODES = 8


def main(shaft: dict, speeds_rpm, npz_path: str, campbell_path: str, summary_path: str) -> None:
    """Build and reduce the shaft; write the CB model, the Campbell diagram and a summary.

    Parameters
    ----------
    shaft : dict
        Config section ``propeller_shaft``: ``sections``, ``coupling_stiffness`` [N/m],
        ``cutoff_hz`` [Hz], ``far_end_stiffness`` [N/m] and ``element_length`` [m].
    speeds_rpm : sequence of float
        Spin speeds of the Campbell diagram [rpm].
    npz_path, campbell_path, summary_path : str
        Outputs. NPZ arrays: ``M``, ``K``, ``G`` (reduced, G per unit spin speed), ``T``,
        ``boundary_dofs``, ``boundary_labels``, ``n_boundary``, ``modal_frequencies_hz``,
        ``node_y``; they rebuild :class:`axlewhine.fem.craig_bampton.CraigBamptonModel`.
    """
    k_joint = float(shaft["coupling_stiffness"])
    k_far = float(shaft["far_end_stiffness"])
    h = float(shaft["element_length"])
    model = assemble_propeller_shaft(tube_sections(shaft["sections"]), max_element_length=h,
                           far_end_stiffness=k_far)
    cb = reduce_shaft(model, float(shaft["cutoff_hz"]))
    log.info("shaft: %d FE DOF, %d boundary DOF, %d fixed-interface modes to %.0f Hz",
             model.M.shape[0], cb.n_boundary, cb.n_modes, shaft["cutoff_hz"])
    labels = np.array([model.labels[i] for i in cb.boundary_dofs])
    io.write_npz(npz_path, M=cb.M, K=cb.K, G=cb.G, T=cb.T, boundary_dofs=cb.boundary_dofs,
                 boundary_labels=labels, n_boundary=np.array(cb.n_boundary),
                 modal_frequencies_hz=cb.modal_frequencies_hz, node_y=model.node_y)

    # stand-alone shaft: joint end on the U-joint spring to a rigid pinion
    K_full, K_red = model.K.copy(), cb.K.copy()
    for K in (K_full, K_red):  # joint x, z are DOFs 0, 1 in both
        K[[0, 1], [0, 1]] += k_joint
    nodes = np.arange(model.n_nodes)
    speeds = np.asarray(speeds_rpm, dtype=float)
    f_full, whirl = campbell(model.M, K_full, model.G, speeds, 4 * nodes, 4 * nodes + 1,
                             N_CAMPBELL_MODES)
    f_red, _ = campbell(cb.M, K_red, cb.G, speeds, [0, 2], [1, 3], N_CAMPBELL_MODES)
    rows = [{"speed_rpm": s, "mode": m + 1, "frequency_hz": f_full[i, m],
             "frequency_cb_hz": f_red[i, m],
             "whirl": {1: "forward", -1: "backward", 0: "none"}[int(whirl[i, m])]}
            for i, s in enumerate(speeds) for m in range(N_CAMPBELL_MODES)]
    io.write_csv(campbell_path, pd.DataFrame(rows))
    io.write_json(summary_path, {
        "fe_dof": int(model.M.shape[0]), "element_length_m": h,
        "far_end_stiffness_N_per_m": k_far, "n_boundary": cb.n_boundary,
        "n_modes": cb.n_modes, "modal_frequencies_hz": cb.modal_frequencies_hz,
        "cb_max_relative_error": float(np.abs(f_red / f_full - 1).max()),
        "campbell_max_frequency_hz": float(f_full.max()),
    })


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case["propeller_shaft"],
         snakemake.params.case["propeller_shaft"]["campbell_speeds_rpm"],  # noqa: F821
         snakemake.output.npz, snakemake.output.campbell, snakemake.output.summary)  # noqa: F821
