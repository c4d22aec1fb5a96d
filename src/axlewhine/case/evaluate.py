"""The per-case chain in-process: merged case parameters -> mesh model -> shaft-bearing K_SB ->
geared rotor -> LTI response -> bearing forces -> housing response -> ISO 3745 sound power.

The expensive stages come in as :class:`ChainInputs` (the contact table of the loaded TCA, the
housing's modal inputs and its band ATVs, the Craig-Bampton substructures), computed once by
their DAG jobs; every other stage is the library call its rule's script makes, so an evaluation
here gives what the DAG chain writes for the same case. The design studies (sensitivities,
Monte-Carlo) call :func:`evaluate` many times in one job.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from axlewhine.acoustics.sound_power import total_level_db
from axlewhine.bearings.bearing_forces import lti_bearing_forces
from axlewhine.gears.mesh_table import MeshTable
from axlewhine.housing.forced_response import basis_coordinates, basis_transfer

from . import rotor as case_rotor
from .case import substructure_roles
from .line_loads import line_loads
from .lines import case_lines
from .lti import lti_arrays, lti_sweep
from .shaft_bearing import shaft_bearing_arrays
from .sound_power import sound_power


@dataclass(frozen=True)
class ChainInputs:
    """The cached results of a case's expensive stages.

    Attributes
    ----------
    modal_inputs : dict
        The housing's modal inputs NPZ (``master_shapes``, ``mode_frequencies_hz``,
        ``damping_ratio``).
    bands : list of dict
        Band ATV NPZs of the housing in the study (rule acoustic_transfer).
    contact, ltca : MeshTable or None
        The contact tables of the mesh model (:func:`axlewhine.case.case.contact_roles`).
    shaft_cb, housing_cb : dict or None
        Craig-Bampton arrays of the propeller shaft and the housing, when the case needs them.
    """

    modal_inputs: dict
    bands: list
    contact: MeshTable | None = None
    ltca: MeshTable | None = None
    shaft_cb: dict | None = None
    housing_cb: dict | None = None


@dataclass(frozen=True)
class ChainResult:
    """One evaluation of the chain.

    Attributes
    ----------
    frequency_hz : numpy.ndarray
        Spectrum lines [Hz], (n_l,).
    lwa_dba : numpy.ndarray
        A-weighted sound power level per line [dB(A)], (n_l,).
    dte : numpy.ndarray
        Dynamic transmission error per TE order and mesh frequency [m], complex.
    bearing_forces : numpy.ndarray
        Forces (orders, frequencies, 4, 6) at bearings 1-4 [N, N m], complex.
    """

    frequency_hz: np.ndarray
    lwa_dba: np.ndarray
    dte: np.ndarray
    bearing_forces: np.ndarray

    def peak_lines(self, n: int = 3) -> np.ndarray:
        """Indices of the ``n`` lines of largest L_WA, largest first."""
        return np.argsort(self.lwa_dba)[::-1][:n]

    def outputs(self, peak_lines: np.ndarray) -> dict[str, float]:
        """The design outputs (:data:`~axlewhine.case.design_outputs.OUTPUTS`): overall L_WA
        [dB(A)], L_WA at the given three peak lines (fixed lines, those of the baseline)
        [dB(A)], peak |DTE| over orders and mesh frequencies [m] and each bearing's peak |force|
        (x, y, z) [N]."""
        force = np.linalg.norm(np.abs(self.bearing_forces[..., :3]), axis=-1)   # (o, f, 4)
        out = {"overall_lwa_dba": float(total_level_db(self.lwa_dba)),
               **{f"lwa_peak{i + 1}_dba": float(self.lwa_dba[j])
                  for i, j in enumerate(peak_lines)},
               "peak_dte_m": float(np.abs(self.dte).max())}
        out.update({f"bearing{k + 1}_peak_force_N": float(force[..., k].max()) for k in range(4)})
        return out


def evaluate(params: dict, inputs: ChainInputs) -> ChainResult:
    """Run the per-case chain from the cached expensive stages.

    Parameters
    ----------
    params : dict
        Merged, validated case parameters with ``system.support_model`` ``shaft_bearing`` or
        ``simply_supported`` (the bearing forces need the shaft-bearing maps).
    inputs : ChainInputs
        Cached stage results of the case (or of its baseline, for parameters they do not read).
    """
    roles = substructure_roles(params)
    if "shaft_bearing" not in roles:
        raise ValueError(f"system.support_model = {params['system']['support_model']!r}: the "
                         "chain's bearing forces need 'shaft_bearing' or 'simply_supported'")
    table = case_rotor.case_mesh_table(params, inputs.contact, inputs.ltca)
    mesh, _ = case_rotor.pitch_cone(params)
    sb, _ = shaft_bearing_arrays(params, mesh.point, mesh.line_of_action)
    given = {"shaft_bearing": sb, "shaft_cb": inputs.shaft_cb, "housing_cb": inputs.housing_cb}
    rotor, excitation = case_rotor.rotor(params, table, {r: given[r] for r in roles})
    f_mesh, orders, results = lti_sweep(params, rotor, excitation)
    lti = lti_arrays(results, orders)
    forces = lti_bearing_forces(lti, sb)
    lines = case_lines(params)
    loads = line_loads({"orders": orders, "mesh_frequency_hz": f_mesh, "bearing_forces": forces},
                       lines, "the in-process chain")
    modal = inputs.modal_inputs
    transfer = basis_transfer(modal["master_shapes"], modal["mode_frequencies_hz"],
                              modal["damping_ratio"])
    coords = basis_coordinates(transfer, lines.frequency_hz, loads)
    power = sound_power(params, inputs.bands, lines.frequency_hz, coords)
    return ChainResult(np.asarray(power["frequency_hz"]), np.asarray(power["lwa_dba"]),
                       lti["dte"], forces)
