"""LTI forced response of one case: DTE, DMF and support forces per TE harmonic vs mesh frequency."""

import logging
import time

import numpy as np

from axlewhine import io, runlog
from axlewhine.case import rotor as case_rotor
from axlewhine.case.case import substructure_files
from axlewhine.case.lti import lti_arrays, lti_sweep, stacked
from axlewhine.dynamics.lumped import SUPPORT_COMPONENTS
from axlewhine.dynamics.spectra import rms_of_harmonics
from axlewhine.gears.mesh_table import read_mesh_table

log = logging.getLogger("dynamics_lti")


def main(params: dict, table_path: str, npz_path: str, csv_path: str,
         substructures: dict[str, str] | None = None) -> None:
    """Sweep the mesh frequency; harmonic n of the TE excites at n times the mesh frequency.

    NPZ: ``mesh_frequency_hz``, ``orders``, per order and frequency ``dte`` [m], ``dmf`` [N],
    ``displacement`` (all model coordinates), ``pinion_support`` / ``gear_support`` (5 forces
    and moments the body puts on its support [N, N m]) and, on a flexible housing,
    ``pinion_ports`` / ``gear_ports`` (15 two-port coordinates [m, rad]).
    """
    rotor, excitation = case_rotor.rotor(params, read_mesh_table(table_path),
                                     io.read_npz_inputs(substructures or {}))
    t0 = time.perf_counter()
    f_mesh, orders, results = lti_sweep(params, rotor, excitation)
    teeth = excitation.pinion_teeth
    log.info("LTI sweep: %d orders x %d frequencies in %.3f s", len(orders), f_mesh.size,
             time.perf_counter() - t0)
    # on a flexible housing also the shaft-bearing two-port coordinates [body centre; outer rings]
    io.write_npz(npz_path, mesh_frequency_hz=f_mesh, orders=orders, **lti_arrays(results, orders))
    cols = {"mesh_frequency_hz": f_mesh, "pinion_speed_rpm": f_mesh / teeth * 60}
    for n in orders:
        r = results[n]
        cols[f"dte_order{n}_m"] = np.abs(r.dte)
        cols[f"dmf_order{n}_N"] = np.abs(r.dmf)
        for body, forces in (("pinion", r.pinion_support), ("gear", r.gear_support)):
            for j, comp in enumerate(SUPPORT_COMPONENTS):
                cols[f"{body}_{comp}_order{n}"] = np.abs(forces[:, j])
    cols["dmf_total_rms_N"] = rms_of_harmonics(stacked(results, orders, "dmf"))
    io.write_csv(csv_path, cols)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.input.table, snakemake.output.npz,  # noqa: F821
         snakemake.output.csv, substructure_files(snakemake.input))  # noqa: F821
