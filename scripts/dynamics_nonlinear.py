"""Nonlinear time-varying response of one case at its operating speed (backlash, k_m(t), eps0(t))."""

import logging

import numpy as np

from axlewhine import io, runlog
from axlewhine.case import lines
from axlewhine.case import rotor as case_rotor
from axlewhine.case.case import substructure_files
from axlewhine.dynamics.lumped import SUPPORT_COMPONENTS
from axlewhine.dynamics.nonlinear import MeshLaw
from axlewhine.dynamics.periodic import steady_state
from axlewhine.dynamics.roller_pass import support_variation
from axlewhine.dynamics.spectra import amplitude_spectrum
from axlewhine.gears.mesh_table import multi_point_mesh, read_mesh_table

log = logging.getLogger("dynamics_nonlinear")


def main(params: dict, table_path: str, npz_path: str, csv_path: str,
         substructures: dict[str, str] | None = None) -> None:
    """Steady state (shooting or time integration past the transient), its cycles and spectra."""
    table = read_mesh_table(table_path)
    rotor, excitation = case_rotor.rotor(params, table, io.read_npz_inputs(substructures or {}))
    nl = params["dynamics"]["nonlinear"]
    # single: one spring at the mean mesh point; multi: one spring per tooth pair (eq 5.1-5.5)
    mesh = (excitation if nl["mesh_points"] == "single"
            else multi_point_mesh(table, excitation.pinion_teeth))
    backlash = 0.5 * case_rotor.gear_set(params)["backlash_mm"] * 1e-3   # b_c is half the backlash
    variation, pass_hz = None, np.zeros(0)
    if nl["bearing_stiffness"] == "time_varying":
        sb = io.read_npz(substructures["shaft_bearing"])
        # bearings 1, 2 turn with the pinion, 3, 4 with the gear
        speeds = rotor.spin_speed * np.array([1.0, 1.0, rotor.gear_spin_ratio, rotor.gear_spin_ratio])
        pass_hz = sb["rollers"] * sb["cage_ratio"] * np.abs(speeds) / (2 * np.pi)
        variation = support_variation(sb["bearing_static_modes"], sb["roller_pass_stiffness"],
                                      pass_hz, rotor.M.shape[0])
        log.info("bearing K(t): roller-pass frequencies of bearings 1-4 %s Hz", pass_hz)
    steady = steady_state(rotor, mesh, MeshLaw(backlash=backlash), nl["steady_state"],
                          nl["mesh_cycles"], nl["settle_cycles"], nl["steps_per_cycle"],
                          support_variation=variation)
    resp, t = steady.response, steady.response.time
    io.write_npz(npz_path, time=t, dte=resp.dte, dmf=resp.dmf, pair_dmf=resp.pair_dmf,
                 mesh_frequency_hz=lines.mesh_frequency(params),
                 pinion_support=resp.pinion_support, gear_support=resp.gear_support,
                 displacement=resp.displacement, wall_time=resp.wall_time,
                 roller_pass_frequency_hz=pass_hz, steady_state_method=steady.method,
                 steady_state_fallback_reason=steady.reason,
                 **{f"{b}_ports": p for b in ("pinion", "gear")
                    if (p := getattr(resp, f"{b}_ports")) is not None})
    dt = t[1] - t[0]
    freq, dmf = amplitude_spectrum(resp.dmf, dt)
    _, dte = amplitude_spectrum(resp.dte, dt)
    _, sp = amplitude_spectrum(resp.pinion_support, dt)
    _, sg = amplitude_spectrum(resp.gear_support, dt)
    cols = {"frequency_hz": freq, "dmf_N": dmf, "dte_m": dte}
    for j, comp in enumerate(SUPPORT_COMPONENTS):
        cols[f"pinion_{comp}"], cols[f"gear_{comp}"] = sp[:, j], sg[:, j]
    keep = freq <= params["dynamics"]["spectrum_max_hz"] + 1e-9
    io.write_csv(csv_path, {name: col[keep] for name, col in cols.items()})
    contact_loss = float(np.mean(np.abs(resp.dte - excitation.te(
        excitation.pinion_teeth * rotor.spin_speed * t)) < backlash))
    log.info("mean DMF %.1f N, fraction of time out of contact %.4f", resp.dmf.mean(), contact_loss)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.input.table, snakemake.output.npz,  # noqa: F821
         snakemake.output.csv, substructure_files(snakemake.input))  # noqa: F821
