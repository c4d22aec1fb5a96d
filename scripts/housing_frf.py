"""Housing stage (per housing): the pinion-nose acceleration FRF, accelerance of the nose in the
fixed x, y, z directions per unit force at each of the 4 bearing seats in x, y, z, from the
response basis (modes plus residual flexibility), to ``housing.frf_max_hz``.

Output NPZ: ``frequencies_hz`` (n_f,), ``accelerance`` (n_f, 3, 12) complex [m/s^2/N] (input
columns bearing 1 x, y, z, ..., bearing 4 x, y, z), ``input_labels`` (12,),
``mode_frequencies_hz`` of the basis.
"""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.housing.forced_response import accelerance, basis_transfer

log = logging.getLogger("housing_frf")

#: Force (not moment) DOFs of the 24 sleeve DOFs: bearings 1-4 x (u_x, u_y, u_z).
FORCE_DOFS = (6 * np.arange(4)[:, None] + np.arange(3)).ravel()


def main(housing: dict, inputs_path: str, out_path: str) -> None:
    """Nose accelerance per unit seat force on a uniform grid.

    Parameters
    ----------
    housing : dict
        The ``housing`` section: ``frf_max_hz`` [Hz], ``frf_step_hz`` [Hz].
    inputs_path : str
        Modal inputs NPZ of the housing.
    out_path : str
        Output NPZ.
    """
    modal = io.read_npz(inputs_path)
    top = float(housing["frf_max_hz"])
    if top > float(modal["mode_frequencies_hz"].max()):
        raise ValueError(f"housing.frf_max_hz = {top:g} Hz: expected at most the highest basis "
                         f"mode {modal['mode_frequencies_hz'].max():.0f} Hz "
                         "(housing.response_cutoff_hz)")
    step = float(housing["frf_step_hz"])
    freqs = step * np.arange(1, int(np.floor(top / step + 1e-9)) + 1)
    transfer = basis_transfer(modal["master_shapes"], modal["mode_frequencies_hz"],
                              modal["damping_ratio"])
    acc = accelerance(transfer, freqs, modal["nose_shapes"], modal["nose_residual"])
    acc = acc[:, :, FORCE_DOFS]
    labels = np.array([str(modal["master_labels"][k]) for k in FORCE_DOFS])
    io.write_npz(out_path, frequencies_hz=freqs, accelerance=acc, input_labels=labels,
                 mode_frequencies_hz=modal["mode_frequencies_hz"])
    peak = np.unravel_index(np.argmax(np.abs(acc)), acc.shape)
    log.info("nose FRF: %d frequencies to %g Hz; largest %.3g m/s^2/N at %g Hz (nose %s, %s)",
             freqs.size, top, np.abs(acc[peak]), freqs[peak[0]], "xyz"[peak[1]],
             labels[peak[2]])


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.config["housing"], sm.input.modal_inputs, sm.output.frf)
