# Inputs, parameters and targets of the design-study rules (workflow/rules/design_studies.smk).
import dataclasses

from axlewhine.case.design_outputs import OUTPUTS, TE_ORDERS, te_output
from axlewhine.case.design_study import morph_keys

#: Outputs of the robustness study's percentile figures (the loaded TE e_L's harmonics).
ROBUSTNESS_OUTPUTS = (
    "overall_lwa_dba",
    *(te_output("loaded", n) for n in range(1, TE_ORDERS + 1)),
)


def design_studies(kind):
    """Studies with a design entry of ``kind``."""
    return [s for s, study in PLAN.studies.items() if kind in study.design]


def design_entry(kind):
    """Params function: the study's design entry of ``kind`` as a dict."""
    return lambda w: dataclasses.asdict(PLAN.studies[w.study].design[kind])


def design_case(wildcards):
    """Params function: every parameter of the study's first case (the study perturbs it)."""
    return PLAN.first(wildcards.study).stage("design_sensitivity")


def band_study(study, housing):
    """The study whose band ATVs of ``housing`` the design study reads: the first acoustic study
    on that housing with the same bands and BEM inputs (its ATVs are the same), else its own.
    """
    case = PLAN.first(study)
    mine = (PLAN.acoustic_bands(study, housing), case.stage("acoustic_transfer"))
    for other in PLAN.acoustic_studies():
        if housing in PLAN.study_housings(other):
            theirs = PLAN.study_acoustics(other, housing).stage("acoustic_transfer")
            if (PLAN.acoustic_bands(other, housing), theirs) == mine:
                return other
    return study


def housing_inputs(wildcards):
    """The modal inputs and the band ATVs (:func:`band_study`) of the first case's housing."""
    housing = PLAN.first(wildcards.study).housing_key
    stem = res(f"housing/{housing}")
    source = band_study(wildcards.study, housing)
    n = len(PLAN.acoustic_bands(source, housing))
    return {
        "modal_inputs": f"{stem}/modal_inputs.npz",
        "bands": [f"{stem}/acoustics/{source}/band{b}.npz" for b in range(n)],
    }


def housing_morph_keys(study):
    """The housing parameters (mesh morphs) of the study's sensitivity entry."""
    design = PLAN.studies[study].design.get("sensitivity")
    return morph_keys(design.parameters) if design is not None else ()


def housing_design(wildcards):
    """Params function: the housing parameters of the study's sensitivity and its steps."""
    steps = PLAN.studies[wildcards.study].design["sensitivity"].steps
    return {
        "parameters": list(housing_morph_keys(wildcards.study)),
        "steps": list(steps),
    }


def reanalysis_inputs(wildcards):
    """The baseline mesh and the stored skin and reduced bases of the first case's housing."""
    stem = res(f"housing/{PLAN.first(wildcards.study).housing_key}")
    return {
        "mesh": f"{stem}/mesh.npz",
        "skin_basis": f"{stem}/skin_basis.npz",
        "reduced_basis": f"{stem}/reduced_basis.npy",
    }


def design_inputs(wildcards):
    """Cached results the in-process chain of the study's first case reads, by role."""
    case = PLAN.first(wildcards.study)
    names = {"study": wildcards.study, "case": case.name}
    out = {
        role: CONTACT_FILE.format(method=case.method, table=table, **names)
        for role, table in case.contact_tables.items()
    }
    out.update(housing_inputs(wildcards))
    out.update(
        {
            role: SUBSTRUCTURE_FILES[role].format(housing=case.housing_key, **names)
            for role in case.substructures
            if role != "shaft_bearing"
        }
    )
    if housing_morph_keys(wildcards.study):
        out["housing_reanalysis"] = res(
            f"{wildcards.study}/design/housing_reanalysis.npz"
        )
    return out


def design_figures(figure, names):
    """Report-registered PNGs ``<figure>_<name>`` (with PDFs and CSVs) of a design study, one
    per name; caption ``workflow/report/<figure>.rst``."""
    out = {
        name: report(
            res(f"{{study}}/design/{figure}_{name}.png"),
            caption=f"../report/{figure}.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": f"{figure} {name}", "family": "design"},
        )
        for name in names
    }
    out["pdf"] = [res(f"{{study}}/design/{figure}_{name}.pdf") for name in names]
    out["csv"] = [res(f"{{study}}/design/{figure}_{name}.csv") for name in names]
    return out


def design_targets():
    """The design studies' outputs for `rule all`."""
    return [
        res(f"{s}/design/sensitivity.csv") for s in design_studies("sensitivity")
    ] + [
        res(f"{s}/design/robustness_percentiles.csv")
        for s in design_studies("robustness")
    ]
