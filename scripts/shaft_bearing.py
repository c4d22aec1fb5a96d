"""Shaft-bearing model of one case: lumped K_SB per body, bearing-force maps, static loads."""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.case.shaft_bearing import shaft_bearing_arrays

log = logging.getLogger("shaft_bearing")


def main(params: dict, mesh_summary_path: str, npz_path: str, summary_path: str) -> None:
    """Solve both shaft-bearing systems; write the arrays of
    :func:`~axlewhine.case.shaft_bearing.shaft_bearing_arrays` (NPZ) and its summary (JSON)."""
    mesh = io.read_json(mesh_summary_path)
    arrays, summary = shaft_bearing_arrays(params, np.array(mesh["mesh_point_fixed_m"]),
                                           np.array(mesh["line_of_action_fixed"]))
    io.write_npz(npz_path, **arrays)
    io.write_json(summary_path, summary)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.input.mesh_summary,  # noqa: F821
         snakemake.output.npz, snakemake.output.summary)  # noqa: F821
