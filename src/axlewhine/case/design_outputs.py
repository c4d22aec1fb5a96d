"""Names of the design studies' outputs: those of one in-process chain evaluation (the
sensitivity study's, :mod:`axlewhine.case.evaluate`) and the TE harmonics the robustness study
adds per sample (:mod:`axlewhine.case.robustness`).

A module of its own, without numerical imports, because the workflow names the design rules'
figures from them when it is parsed (workflow/rules/design_common.smk), and that start-up
should not load the chain's numerical stack.
"""

from __future__ import annotations

#: Outputs of one evaluation (``ChainResult.outputs``); ``level`` marks the ones in dB.
OUTPUTS = {"overall_lwa_dba": "level", "lwa_peak1_dba": "level", "lwa_peak2_dba": "level",
           "lwa_peak3_dba": "level", "peak_dte_m": "amplitude",
           **{f"bearing{k}_peak_force_N": "amplitude" for k in range(1, 5)}}

#: TE harmonics reported per robustness sample (orders 1..TE_ORDERS).
TE_ORDERS = 3
#: The two TE of a sample, by output-name prefix: the static loaded TE e_L (eq 2.10, which drives
#: the LTI model on ``dynamics.lti_excitation: loaded_te``) and the unloaded TE eps0.
TE_KINDS = ("loaded", "unloaded")


def te_output(kind: str, order: int) -> str:
    """Output name of |TE| of ``order`` [m] of the TE ``kind`` (of :data:`TE_KINDS`)."""
    return f"{kind}_te_order{order}_m"
