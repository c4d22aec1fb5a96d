# Figures of every study, registered for `snakemake --report` with their captions.


rule dynamics_figures:
    input:
        modes=case_files("results/{study}/{case}/dynamics/modes.csv"),
        lti=case_files("results/{study}/{case}/dynamics/lti_response.csv"),
        nonlinear=case_files("results/{study}/{case}/dynamics/nonlinear_response.npz"),
        spectra=case_files("results/{study}/{case}/dynamics/nonlinear_spectrum.csv"),
        bearing_forces=case_files(
            "results/{study}/{case}/bearings/dynamic_bearing_forces.csv"
        ),
    output:
        **figure_outputs("dynamics"),
    log:
        "results/{study}/logs/dynamics_figures.log",
    benchmark:
        "results/{study}/benchmarks/dynamics_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("dynamics_figures"),
        cases=study_cases,
    script:
        "../../scripts/dynamics_figures.py"


rule bearing_figures:
    input:
        steps=case_files("results/{study}/{case}/bearings/stiffness_steps.csv"),
        summary=case_files("results/{study}/{case}/bearings/stiffness_summary.csv"),
    output:
        **figure_outputs("bearings"),
    log:
        "results/{study}/logs/bearing_figures.log",
    benchmark:
        "results/{study}/benchmarks/bearing_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("bearing_figures"),
        cases=study_cases,
        clearance_mm=lambda w: PLAN.clearances_mm(w.study),
    script:
        "../../scripts/bearing_figures.py"


rule shaft_figures:
    input:
        campbell=case_files("results/{study}/{case}/shafts/campbell.csv"),
    output:
        **figure_outputs("shaft"),
    log:
        "results/{study}/logs/shaft_figures.log",
    benchmark:
        "results/{study}/benchmarks/shaft_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("shaft_figures"),
        cases=study_cases,
    script:
        "../../scripts/shaft_figures.py"


rule summary:
    input:
        modes=all_cases("results/{study}/{case}/dynamics/modes.csv"),
        lti=all_cases("results/{study}/{case}/dynamics/lti_response.csv"),
        dbf=all_cases("results/{study}/{case}/bearings/dynamic_bearing_forces.csv"),
        sound_power=[
            f"results/{s}/{c}/acoustics/sound_power.json"
            for s in PLAN.acoustic_studies()
            for c in CASES[s]
        ],
    output:
        report(
            "results/summary.csv",
            caption="../report/summary.rst",
            category="summary",
        ),
    log:
        "results/logs/summary.log",
    benchmark:
        "results/benchmarks/summary.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("summary"),
        labels=[(s, c) for s, cases in CASES.items() for c in cases],
        sound_power_labels=[(s, c) for s in PLAN.acoustic_studies() for c in CASES[s]],
    script:
        "../../scripts/summary.py"


rule housing_figures:
    input:
        unpack(study_housing),
        responses=case_files("results/{study}/{case}/housing/response.npz"),
    output:
        **figure_outputs("housing"),
    log:
        "results/{study}/logs/housing_figures.log",
    benchmark:
        "results/{study}/benchmarks/housing_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("housing_figures"),
        cases=study_cases,
        mesh_frequency_hz=lambda w: PLAN.mesh_frequency_hz(w.study),
    script:
        "../../scripts/housing_figures.py"


rule mesh_figures:
    input:
        lti=case_files("results/{study}/{case}/dynamics/lti_response.csv"),
        tables=case_files("results/{study}/{case}/mesh/mesh_table.csv"),
        nonlinear=case_files("results/{study}/{case}/dynamics/nonlinear_response.npz"),
        sweep=torque_sweep_input,
    output:
        **figure_outputs("mesh"),
    log:
        "results/{study}/logs/mesh_figures.log",
    benchmark:
        "results/{study}/benchmarks/mesh_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("mesh_figures"),
        cases=lambda w: PLAN.mesh_cases(w.study),
        pinion_teeth=lambda w: PLAN.pinion_teeth(w.study),
    script:
        "../../scripts/mesh_figures.py"


rule mesh_cycle_figures:
    input:
        tables=case_files("results/{study}/{case}/mesh/mesh_table.csv"),
    output:
        **figure_outputs("mesh_cycle"),
    log:
        "results/{study}/logs/mesh_cycle_figures.log",
    benchmark:
        "results/{study}/benchmarks/mesh_cycle_figures.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("mesh_cycle_figures"),
        cases=study_cases,
        pinion_teeth=lambda w: PLAN.pinion_teeth(w.study),
    script:
        "../../scripts/mesh_cycle_figures.py"
