"""The figures a study can ask for: figure families and the figures each one draws.

A study names families in its ``figures`` list; each family of :data:`STUDY_FIGURES` is one
figure rule drawing the study's cases side by side, and the ``contact`` family is drawn per case
by the tooth-contact rules (:data:`CASE_FIGURES`). The report registers every figure by name,
with the caption ``workflow/report/<name>.rst``.
"""

from __future__ import annotations

#: Family -> figures of the family's rule, drawn per study.
STUDY_FIGURES: dict[str, tuple[str, ...]] = {
    "dynamics": ("modal_frequencies", "mode_shapes", "strain_energy", "dte_dmf",
                 "support_forces", "bearing_forces", "nonlinear_dmf"),
    "shaft": ("campbell",),
    "mesh": ("dmf_mesh_models", "multi_harmonic_dmf", "multi_point"),
    "torque_sweep": ("stiffness_torque", "compliance_split"),
    "nonlinear_bearings": ("nonlinear_bearing_forces",),
    "housing": ("housing_modes", "nose_frf", "nose_acceleration", "housing_modal_density"),
    "mesh_cycle": ("mesh_cycle",),
    "acoustics": ("sound_power", "spl_maps"),
    "bearings": ("bearing_stiffness_preload", "bearing_stiffness_time", "contact_stress_preload"),
    "system_te": ("te_cycle", "te_harmonics", "pattern_shift"),
    "roller_stress": ("roller_stress_field",),
    "operating_map": ("order_map_lwa", "order_map_dte", "order_map_dmf", "order_map_bearings",
                      "overall_lwa", "order_cuts", "drive_coast", "transfer_paths",
                      "modal_contributions", "panel_contributions"),
}
#: Family -> figures drawn per case (not per study) by the tooth-contact rules.
CASE_FIGURES: dict[str, tuple[str, ...]] = {"contact": ("flanks", "pattern", "unloaded_te")}
#: Every family a study can name.
FIGURE_FAMILIES: tuple[str, ...] = (*STUDY_FIGURES, *CASE_FIGURES)
