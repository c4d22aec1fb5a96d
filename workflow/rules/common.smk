# Shared helpers: the table of studies and cases, wildcard constraints, case parameters.
import functools
import hashlib
import json
import os

import numpy as np

from axlewhine.case.lines import case_lines
from axlewhine.acoustics.meshes import frequency_bands

from axlewhine.case.loading import ConfigError, case_params, load_studies

#: Apptainer images per stage family (build them as containers/README.md says; used with
#: `--sdm apptainer`, ignored otherwise).
CONTAINERS = {
    "core": "containers/core.sif",
    "fem": "containers/fem.sif",
    "bem": "containers/bem.sif",
}

STUDIES = load_studies(config, os.path.join(workflow.basedir, "config/studies"))
# Every case is merged and validated here, before any job starts.
CASES = {
    name: {c: case_params(config, study, c, SCHEMA) for c in study.cases}
    for name, study in STUDIES.items()
}


def housing_params(case):
    """The parameters the housing geometry, mesh and modes depend on, and no others, so that an
    edit elsewhere (a bearing preload, a gear's teeth, the dynamics band) keeps the housing's FE."""
    seats = ("pinion_head", "pinion_tail", "gear")
    return {
        "housing": case["housing"],
        "layout": {k: case["layout"][k] for k in ("pinion_bearing_y", "gear_bearing_x")},
        "bearings": {
            b: {k: case["bearings"][b][k] for k in ("outer_raceway_diameter", "width")}
            for b in seats
        },
        "gear_set": case["gear_set"],
        "gear_sets": {case["gear_set"]: {"offset": case["gear_sets"][case["gear_set"]]["offset"]}},
    }


def housing_id(case):
    """Short hash naming a housing geometry: cases with the same housing share its FE results."""
    text = json.dumps(housing_params(case), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


HOUSINGS = {
    housing_id(c): housing_params(c) for cases in CASES.values() for c in cases.values()
}


wildcard_constraints:
    study="|".join(STUDIES),
    housing="[0-9a-f]{12}",
    band="[0-9]+",
    case="[a-z0-9_]+",
    method="face_milled|face_hobbed",


def case_of(wildcards):
    """Merged parameters of the case named by the wildcards; an unknown case is an error."""
    cases = CASES[wildcards.study]
    if wildcards.case not in cases:
        raise ConfigError(
            f"study '{wildcards.study}': unknown case '{wildcards.case}' "
            f"(expected one of {sorted(cases)})"
        )
    return cases[wildcards.case]


def sections(*keys):
    """Params function: only these top-level sections of the case, so that an edit elsewhere
    does not rerun the job."""

    def select(wildcards):
        case = case_of(wildcards)
        return {k: case[k] for k in keys}

    return select


def dynamics_params(wildcards):
    """Params of the dynamics jobs: DYNAMICS_KEYS (dynamics.smk), and the housing section on a flexible housing
    (its modal damping), so a housing edit reruns only the flexible-housing cases."""
    flexible = case_of(wildcards)["system"]["housing"] == "flexible"
    return sections(*DYNAMICS_KEYS, *(("housing",) if flexible else ()))(wildcards)


def substructure_input(wildcards):
    """Optional inputs of the dynamics: the shaft-bearing supports, the propeller shaft and the
    flexible housing's Craig-Bampton model."""
    case = case_of(wildcards)
    out = {}
    if case["system"]["support_model"] == "shaft_bearing":
        out["shaft_bearing"] = "results/{study}/{case}/bearings/shaft_bearing.npz"
    if case["propeller_shaft"]["coupled"]:
        out["shaft_cb"] = "results/{study}/{case}/shafts/shaft_cb.npz"
    if case["system"]["housing"] == "flexible":
        out["housing_cb"] = f"results/housing/{housing_id(case)}/cb.npz"
    return {k: v.format(**wildcards) for k, v in out.items()}


def contact_input(wildcards):
    """The contact stage's mesh tables: of the TCA-based mesh models, and the loaded TCA's
    for ``mesh.excitation: ltca``."""
    case = case_of(wildcards)
    method = case["tooth_contact"]["method"]
    stem = f"results/{wildcards.study}/{wildcards.case}/contact/{method}"
    model = case["mesh"]["model"]
    table = {
        "unloaded_tca": f"{stem}/unloaded_mesh_table.csv",
        "ltca": f"{stem}/ltca_mesh_table.csv",
    }.get(model)
    out = {"contact": table} if table else {}
    if case["mesh"]["excitation"] == "ltca" and model != "ltca":
        out["ltca"] = f"{stem}/ltca_mesh_table.csv"  # k_m (and TE) from the loaded TCA
    return out


def ltca_params(wildcards):
    """The loaded TCA's sections without the torque sweep's torques (an edit of those reruns
    only the sweep)."""
    case = sections(*CONTACT_KEYS, "loaded_contact")(wildcards)
    lc = {k: v for k, v in case["loaded_contact"].items() if k != "sweep_torques"}
    return {**case, "loaded_contact": lc}


def mesh_cases(wildcards):
    """Mesh model, mesh points and torque of every case of the study (ch2 figures)."""
    return {
        c: {
            "model": p["mesh"]["model"],
            "points": p["dynamics"]["nonlinear"]["mesh_points"],
            "torque": p["operating"]["torque"],
        }
        for c, p in CASES[wildcards.study].items()
    }


def torque_sweep_input(wildcards):
    """The k_m(T) sweep of the study's first loaded-TCA case."""
    for c, p in CASES[wildcards.study].items():
        if p["mesh"]["model"] == "ltca":
            method = p["tooth_contact"]["method"]
            return f"results/{wildcards.study}/{c}/contact/{method}/ltca_torque_sweep.csv"
    raise ConfigError(f"study '{wildcards.study}': the mesh figures need an ltca case")


def study_housing(wildcards):
    """Housing results of the study's first case (the housing figures show that housing)."""
    first = next(iter(CASES[wildcards.study].values()))
    stem = f"results/housing/{housing_id(first)}"
    return {
        "modes": f"{stem}/modes.csv",
        "summary": f"{stem}/modes.json",
        "frf": f"{stem}/nose_frf.npz",
    }


def case_housing(wildcards):
    """The response basis of the case's housing."""
    stem = f"results/housing/{housing_id(case_of(wildcards))}"
    return {
        "skin_basis": f"{stem}/skin_basis.npz",
        "modal_inputs": f"{stem}/modal_inputs.npz",
    }


def case_files(pattern):
    """Input function: ``pattern`` (with {study} and {case}) for every case of the study."""

    def expand_cases(wildcards):
        return [
            pattern.format(study=wildcards.study, case=c) for c in CASES[wildcards.study]
        ]

    return expand_cases


FIGURES = {
    "dynamics": (
        "modal_frequencies",
        "mode_shapes",
        "strain_energy",
        "dte_dmf",
        "support_forces",
        "bearing_forces",
        "nonlinear_dmf",
    ),
    "shaft": ("campbell",),
    "mesh": ("dmf_mesh_models", "multi_harmonic_dmf", "stiffness_torque", "multi_point"),
    "nonlinear_bearings": ("nonlinear_bearing_forces",),
    "housing": ("housing_modes", "nose_frf", "nose_acceleration"),
    "mesh_cycle": ("mesh_cycle",),
    "acoustics": ("sound_power", "spl_maps"),
    "bearings": (
        "bearing_stiffness_preload",
        "bearing_stiffness_time",
        "contact_stress_preload",
    ),
}
#: Figures drawn per case (not per study) by the tooth-contact rules.
CASE_FIGURES = {"contact": ("flanks", "pattern", "unloaded_te")}


#: Report sections: a chapter of the source each, its studies as subcategories; a study whose
#: name does not start with a known chapter gets a section of its own.
CHAPTERS = {
    "ch2": "Chapter 2: tooth contact and mesh models",
    "ch3": "Chapter 3: integrated end-to-end analysis",
    "ch4": "Chapter 4: tapered roller bearing preload",
    "ch5": "Chapter 5: component flexibility",
    "ch6": "Chapter 6: gear-shaft coupling and gyroscopic moments",
    "ch7": "Chapter 7: housing flexibility",
}


def report_chapter(wildcards):
    """Report category of a study's result: the chapter its name starts with (``ch6_...``)."""
    return CHAPTERS.get(wildcards.study.split("_")[0], wildcards.study)


def figure_outputs(family):
    """Output dict of a figure rule: one report-registered PNG per figure, PDFs and CSVs."""
    names = FIGURES[family]
    out = {
        name: report(
            f"results/{{study}}/figures/{name}.png",
            caption=f"../report/{name}.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": name.replace("_", " "), "family": family},
        )
        for name in names
    }
    out["pdf"] = [f"results/{{study}}/figures/{name}.pdf" for name in names]
    out["csv"] = [f"results/{{study}}/figures/{name}.csv" for name in names]
    return out


def study_figures(study):
    """PNG paths of a study's figures (PDF and CSV are written beside them)."""
    paths = []
    for family in STUDIES[study].figures:
        if family in CASE_FIGURES:
            paths += [
                f"results/{study}/{case}/contact/{params['tooth_contact']['method']}/{name}.png"
                for case, params in CASES[study].items()
                for name in CASE_FIGURES[family]
            ]
        else:
            paths += [f"results/{study}/figures/{name}.png" for name in FIGURES[family]]
    return paths


def all_cases(pattern):
    """``pattern`` (with {study} and {case}) for every case of every study."""
    return [pattern.format(study=s, case=c) for s, cases in CASES.items() for c in cases]


def all_targets():
    """Every study's figures, every case's parameter record, and the summary table."""
    targets = ["results/summary.csv"]
    for study, cases in CASES.items():
        targets += [f"results/{study}/{c}/params.json" for c in cases]
        targets += study_figures(study)
        if "housing" in STUDIES[study].figures:
            targets += [f"results/{study}/{c}/housing/response.npz" for c in cases]
    return targets


# Acoustics (acoustics.smk): BEM bands per housing and study, shared by the cases.


def acoustic_studies():
    """Studies whose figures include the acoustics family."""
    return [s for s in STUDIES if "acoustics" in STUDIES[s].figures]


@functools.lru_cache(maxsize=None)
def acoustic_bands(study, housing):
    """BEM bands of a housing in a study: element size, line and map frequencies of each.

    Every case of the study on this housing must have the same spectrum lines and maps (the ATVs
    are shared); the map frequencies must be lines.
    """
    cases = {c: p for c, p in CASES[study].items() if housing_id(p) == housing}
    if not cases:
        raise ConfigError(f"study '{study}': no case uses housing {housing}")
    lines = {c: case_lines(p).frequency_hz for c, p in cases.items()}
    first = next(iter(cases))
    f = lines[first]
    ac = cases[first]["acoustics"]
    for c, p in cases.items():
        if lines[c].shape != f.shape or not np.allclose(lines[c], f, rtol=0.0, atol=1e-6):
            raise ConfigError(
                f"study '{study}': cases '{first}' and '{c}' share housing {housing} but their "
                f"acoustics.spectrum lines differ ({f.size} vs {lines[c].size} lines); "
                "the cases of one housing must have the same lines"
            )
        if p["acoustics"]["maps"] != ac["maps"] or p["acoustics"]["bem"] != ac["bem"]:
            raise ConfigError(
                f"study '{study}': cases '{first}' and '{c}' share housing {housing} but their "
                "acoustics.maps or acoustics.bem differ; expected the same values"
            )
    maps = []
    for fm in ac["maps"]["frequencies_hz"]:
        hit = np.flatnonzero(np.isclose(f, fm, rtol=0.0, atol=1e-6))
        if hit.size == 0:
            raise ConfigError(
                f"study '{study}': acoustics.maps.frequencies_hz = {fm}: expected a line of the "
                f"spectrum ({f.min():g}-{f.max():g} Hz, {f.size} lines)"
            )
        maps.append(float(f[hit[0]]))
    bands = frequency_bands(
        f,
        ac["sound_speed"],
        ac["elements_per_wavelength"],
        ac["bem"]["max_element_size"],
        ac["bem"]["band_ratio"],
    )
    return tuple(
        {
            "element_size": float(size),
            "frequencies_hz": [float(x) for x in f[index]],
            "map_frequencies_hz": [m for m in maps if np.any(np.isclose(f[index], m, rtol=0.0, atol=1e-6))],
        }
        for size, index in bands
    )


def study_acoustics(study, housing):
    """Acoustics section of the study's first case on the housing (shared, checked)."""
    return next(p for p in CASES[study].values() if housing_id(p) == housing)["acoustics"]


def band_files(wildcards):
    """The band ATV files of the case's housing in its study."""
    housing = housing_id(case_of(wildcards))
    n = len(acoustic_bands(wildcards.study, housing))
    return [
        f"results/housing/{housing}/acoustics/{wildcards.study}/band{b}.npz" for b in range(n)
    ]


def band_memory_mb(wildcards):
    """Memory of a band job: four dense complex matrices of the band's vertex count."""
    size = acoustic_bands(wildcards.study, wildcards.housing)[int(wildcards.band)]["element_size"]
    n_vertices = 1300.0 * (0.04 / size) ** 2  # the housing skin: 1305 vertices at 0.04 m
    return int(1000 + 4 * 16 * n_vertices**2 / 1e6)
