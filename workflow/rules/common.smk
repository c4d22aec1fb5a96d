# Paths, wildcard constraints and the report registry. Everything that depends on the config
# (the cases, what each stage reads, the housings, the BEM bands) comes from the case layer,
# axlewhine.case, built here once when the DAG is built: any config error stops before a job.
import os

from axlewhine.case.figures import CASE_FIGURES, STUDY_FIGURES
from axlewhine.case.housing import housing_files
from axlewhine.case.plan import Plan, housing_fe_memory_mb
from axlewhine.sources import code_digest

#: The workflow's own folder (a module's, when deployed as a Snakemake module).
WORKFLOW_DIR = os.path.normpath(os.path.join(workflow.current_basedir, "..", ".."))
#: Apptainer images per stage family (build them as containers/README.md says; used with
#: `--sdm apptainer`, ignored otherwise).
CONTAINERS = {
    "core": os.path.join(WORKFLOW_DIR, "containers", "core.sif"),
    "fem": os.path.join(WORKFLOW_DIR, "containers", "fem.sif"),
    "bem": os.path.join(WORKFLOW_DIR, "containers", "bem.sif"),
}
STUDY_DIR = config["run"].get("study_dir") or os.path.join(
    WORKFLOW_DIR, "config", "studies"
)

PLAN = Plan.load(config, STUDY_DIR, SCHEMA)
CASES = PLAN.cases
#: Folder of every output, log and benchmark (key run.results, relative to the working
#: directory); the tooth-compliance cache stays in results/cache, shared by every folder.
RESULTS = config["run"].get("results", "results")
# On this machine (not on a cluster, where each job has its own node's memory) the jobs running
# at once hold at most run.local_memory_mb together, by their declared mem_mb; Snakemake's
# --resources mem_mb on the command line overrides it. A job declaring more runs alone.
if workflow.local_exec and "mem_mb" not in workflow.global_resources:
    workflow.register_resource("mem_mb", config["run"].get("local_memory_mb", 8000))


def res(path):
    """``path`` under the results folder (``run.results``)."""
    return f"{RESULTS}/{path}"


wildcard_constraints:
    study="|".join(PLAN.studies),
    housing="[0-9a-f]{12}",
    band="[0-9]+",
    case="[a-z0-9_]+",
    method="face_milled|face_hobbed",


def case_of(wildcards):
    """The case named by the wildcards."""
    return PLAN.case(wildcards.study, wildcards.case)


def stage(name):
    """Params function: exactly the case parameters stage ``name`` reads."""
    return lambda w: case_of(w).stage(name, w.get("method"))


def housing_stage(name):
    """Params function of a per-housing stage: the parameters it reads of the housing."""
    return lambda w: PLAN.housings[w.housing].stage(name)


def code(name):
    """Digest of the package modules the script of rule ``name`` imports (code edits rerun)."""
    return code_digest(os.path.join(WORKFLOW_DIR, "scripts", f"{name}.py"))


def study_cases(wildcards):
    """Names of the study's cases, in order."""
    return list(CASES[wildcards.study])


#: Files of the dynamics' optional inputs, by role (axlewhine.case.case.SUBSTRUCTURE_ROLES).
SUBSTRUCTURE_FILES = {
    "shaft_bearing": res("{study}/{case}/bearings/shaft_bearing.npz"),
    "shaft_cb": res("{study}/{case}/shafts/shaft_cb.npz"),
    "housing_cb": res("housing/{housing}/cb.npz"),
}
#: File of a contact table of the mesh model (its role's table, axlewhine.case.case.contact_roles).
CONTACT_FILE = res("{study}/{case}/contact/{method}/{table}_mesh_table.csv")


def substructure_input(wildcards):
    """The dynamics' optional inputs of the case, by role."""
    case = case_of(wildcards)
    return {
        role: SUBSTRUCTURE_FILES[role].format(housing=case.housing_key, **wildcards)
        for role in case.substructures
    }


def contact_input(wildcards):
    """The mesh model's contact tables of the case, by role."""
    case = case_of(wildcards)
    return {
        role: CONTACT_FILE.format(method=case.method, table=table, **wildcards)
        for role, table in case.contact_tables.items()
    }


def torque_sweep_input(wildcards):
    """The k_m(T) sweep of the study's first loaded-TCA case."""
    case = PLAN.torque_sweep_case(wildcards.study)
    return f"{RESULTS}/{case.study}/{case.name}/contact/{case.method}/ltca_torque_sweep.csv"


def study_housing(wildcards):
    """Housing results of the study's first case (the housing figures show that housing)."""
    stem = f"{RESULTS}/housing/{PLAN.first(wildcards.study).housing_key}"
    return {
        "modes": f"{stem}/modes.csv",
        "summary": f"{stem}/modes.json",
        "frf": f"{stem}/nose_frf.npz",
    }


def housing_file_inputs(wildcards):
    """The user's housing file of an imported housing (none for the parametric one)."""
    return housing_files(PLAN.housings[wildcards.housing].params)


def case_housing(wildcards):
    """The response basis of the case's housing."""
    stem = f"{RESULTS}/housing/{case_of(wildcards).housing_key}"
    return {
        "skin_basis": f"{stem}/skin_basis.npz",
        "modal_inputs": f"{stem}/modal_inputs.npz",
    }


def case_files(pattern):
    """Input function: ``pattern`` (with {study} and {case}) for every case of the study."""
    return lambda w: [pattern.format(study=w.study, case=c) for c in CASES[w.study]]


def all_cases(pattern):
    """``pattern`` (with {study} and {case}) for every case of every study."""
    return [
        pattern.format(study=s, case=c) for s, cases in CASES.items() for c in cases
    ]


def band_files(wildcards):
    """The band ATV files of the case's housing in its study."""
    housing = case_of(wildcards).housing_key
    n = len(PLAN.acoustic_bands(wildcards.study, housing))
    return [
        f"{RESULTS}/housing/{housing}/acoustics/{wildcards.study}/band{b}.npz"
        for b in range(n)
    ]


#: Report sections: a chapter of the source each, its studies as subcategories; a study whose
#: name does not start with a known chapter gets a section of its own.
CHAPTERS = {
    "ch2": "Chapter 2: tooth contact and mesh models",
    "ch3": "Chapter 3: integrated end-to-end analysis",
    "ch4": "Chapter 4: tapered roller bearing preload",
    "ch5": "Chapter 5: component flexibility",
    "ch6": "Chapter 6: gear-shaft coupling and gyroscopic moments",
    "ch7": "Chapter 7: housing flexibility",
    "ch8": "Chapter 8: design sensitivities and robustness",
}


def report_chapter(wildcards):
    """Report category of a study's result: the chapter its name starts with (``ch6_...``)."""
    return CHAPTERS.get(wildcards.study.split("_")[0], wildcards.study)


def figure_outputs(family):
    """Output dict of a figure rule: one report-registered PNG per figure, PDFs and CSVs."""
    names = STUDY_FIGURES[family]
    out = {
        name: report(
            f"{RESULTS}/{{study}}/figures/{name}.png",
            caption=f"../report/{name}.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": name.replace("_", " "), "family": family},
        )
        for name in names
    }
    out["pdf"] = [f"{RESULTS}/{{study}}/figures/{name}.pdf" for name in names]
    out["csv"] = [f"{RESULTS}/{{study}}/figures/{name}.csv" for name in names]
    return out


def study_figures(study):
    """PNG paths of a study's figures (PDF and CSV are written beside them)."""
    paths = []
    for family in PLAN.studies[study].figures:
        if family in CASE_FIGURES:
            paths += [
                f"{RESULTS}/{study}/{name}/contact/{case.method}/{figure}.png"
                for name, case in CASES[study].items()
                for figure in CASE_FIGURES[family]
            ]
        else:
            paths += [
                f"{RESULTS}/{study}/figures/{name}.png"
                for name in STUDY_FIGURES[family]
            ]
    return paths


def all_targets():
    """Every study's figures, every case's parameter record, the summary table and the
    findings scorecard."""
    targets = [res("summary.csv"), res("findings.csv")]
    for study, cases in CASES.items():
        targets += [f"{RESULTS}/{study}/{c}/params.json" for c in cases]
        targets += study_figures(study)
        if "housing" in PLAN.studies[study].figures:
            targets += [f"{RESULTS}/{study}/{c}/housing/response.npz" for c in cases]
        first = PLAN.first(study)
        if (
            study.startswith("ch6")
            and first.params["system"]["support_model"] == "shaft_bearing"
        ):
            # the layout identified from the diagonal supports of Table 6.1 (the ch6 baseline)
            targets.append(f"{RESULTS}/{study}/{first.name}/bearings/support_fit.json")
        if {"nonlinear_bearings", "acoustics"} <= set(PLAN.studies[study].figures):
            targets += [
                f"{RESULTS}/{study}/{c}/acoustics/nonlinear/sound_power.csv"
                for c in cases
            ]
    return targets


def mounting_inputs(wildcards):
    """The housing's modal inputs when the contact runs on a system mounting with a flexible
    housing (its static flexibility at the seats); nothing otherwise."""
    p = case_of(wildcards).params
    if (
        p["tooth_contact"]["mounting"] == "system"
        and p["system"]["housing"] == "flexible"
    ):
        return {"modal_inputs": case_housing(wildcards)["modal_inputs"]}
    return {}


def case_method_files(name):
    """Input function: contact file ``name`` of every case of the study, at its cutting method."""
    return lambda w: [
        res(f"{w.study}/{c}/contact/{case.method}/{name}")
        for c, case in CASES[w.study].items()
    ]


def map_housing(wildcards):
    """The modal inputs and the study's band ATVs of the map's housing."""
    housing = PLAN.first(wildcards.study).housing_key
    n = len(PLAN.acoustic_bands(wildcards.study, housing))
    return {
        "modal_inputs": res(f"housing/{housing}/modal_inputs.npz"),
        "bands": [
            res(f"housing/{housing}/acoustics/{wildcards.study}/band{b}.npz")
            for b in range(n)
        ],
    }


def convergence_targets():
    """The baseline housing's modal convergence figure (rule housing_convergence), when a
    study builds its FE modes."""
    housing = PLAN.convergence_housing(config)
    return (
        []
        if housing is None
        else [res(f"housing/{housing}/figures/housing_convergence.png")]
    )
