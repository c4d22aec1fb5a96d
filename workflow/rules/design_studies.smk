# Design studies (config/studies/<study>.yaml with a `sensitivity:` or `robustness:` entry):
# one job per study perturbs the study's first case in-process (axlewhine.case.evaluate) on
# the cached results of its expensive stages (contact table, housing modal inputs, band ATVs).
import dataclasses

from axlewhine.case.evaluate import OUTPUTS


def design_studies(kind):
    """Studies with a design entry of ``kind``."""
    return [s for s, study in PLAN.studies.items() if kind in study.design]


def design_entry(kind):
    """Params function: the study's design entry of ``kind`` as a dict."""
    return lambda w: dataclasses.asdict(PLAN.studies[w.study].design[kind])


def design_case(wildcards):
    """Params function: every parameter of the study's first case (the study perturbs it)."""
    return PLAN.first(wildcards.study).stage("design_sensitivity")


def design_inputs(wildcards):
    """Cached results the in-process chain of the study's first case reads, by role."""
    case = PLAN.first(wildcards.study)
    names = {"study": wildcards.study, "case": case.name}
    out = {
        role: CONTACT_FILE.format(method=case.method, table=table, **names)
        for role, table in case.contact_tables.items()
    }
    out.update(
        {
            role: SUBSTRUCTURE_FILES[role].format(housing=case.housing_key, **names)
            for role in case.substructures
            if role != "shaft_bearing"
        }
    )
    stem = res(f"housing/{case.housing_key}")
    out["modal_inputs"] = f"{stem}/modal_inputs.npz"
    n = len(PLAN.acoustic_bands(wildcards.study, case.housing_key))
    out["bands"] = [f"{stem}/acoustics/{wildcards.study}/band{b}.npz" for b in range(n)]
    return out


def design_figures(names):
    """Report-registered PNGs (with PDFs and CSVs) of a design study, one per name."""
    out = {
        name: report(
            res(f"{{study}}/design/tornado_{name}.png"),
            caption="../report/tornado.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": f"tornado {name}", "family": "sensitivity"},
        )
        for name in names
    }
    out["pdf"] = [res(f"{{study}}/design/tornado_{name}.pdf") for name in names]
    out["csv"] = [res(f"{{study}}/design/tornado_{name}.csv") for name in names]
    return out


rule design_sensitivity:
    input:
        unpack(design_inputs),
    output:
        **design_figures(OUTPUTS),
        table=res("{study}/design/sensitivity.csv"),
        summary=res("{study}/design/sensitivity.json"),
    log:
        res("{study}/logs/design_sensitivity.log"),
    benchmark:
        res("{study}/benchmarks/design_sensitivity.tsv")
    container:
        CONTAINERS["core"]
    resources:
        mem_mb=3000,
    params:
        case=design_case,
        design=design_entry("sensitivity"),
        code=code("design_sensitivity"),
    script:
        "../../scripts/design_sensitivity.py"


def design_targets():
    """The design studies' outputs for `rule all`."""
    return [res(f"{s}/design/sensitivity.csv") for s in design_studies("sensitivity")]
