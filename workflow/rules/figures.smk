# Figures of every study, registered for `snakemake --report` with their captions.


rule dynamics_figures:
    input:
        modes=case_files(res("{study}/{case}/dynamics/modes.csv")),
        lti=case_files(res("{study}/{case}/dynamics/lti_response.csv")),
        nonlinear=case_files(res("{study}/{case}/dynamics/nonlinear_response.npz")),
        spectra=case_files(res("{study}/{case}/dynamics/nonlinear_spectrum.csv")),
        bearing_forces=case_files(
            res("{study}/{case}/bearings/dynamic_bearing_forces.csv")
        ),
    output:
        **figure_outputs("dynamics"),
    log:
        res("{study}/logs/dynamics_figures.log"),
    benchmark:
        res("{study}/benchmarks/dynamics_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("dynamics_figures"),
        cases=study_cases,
    script:
        "../../scripts/dynamics_figures.py"


rule bearing_figures:
    input:
        steps=case_files(res("{study}/{case}/bearings/stiffness_steps.csv")),
        summary=case_files(res("{study}/{case}/bearings/stiffness_summary.csv")),
    output:
        **figure_outputs("bearings"),
    log:
        res("{study}/logs/bearing_figures.log"),
    benchmark:
        res("{study}/benchmarks/bearing_figures.tsv")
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
        campbell=case_files(res("{study}/{case}/shafts/campbell.csv")),
    output:
        **figure_outputs("shaft"),
    log:
        res("{study}/logs/shaft_figures.log"),
    benchmark:
        res("{study}/benchmarks/shaft_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("shaft_figures"),
        cases=study_cases,
    script:
        "../../scripts/shaft_figures.py"


rule study_summary:
    input:
        modes=case_files(res("{study}/{case}/dynamics/modes.csv")),
        lti=case_files(res("{study}/{case}/dynamics/lti_response.csv")),
        dbf=case_files(res("{study}/{case}/bearings/dynamic_bearing_forces.csv")),
        sound_power=lambda w: (
            case_files(res("{study}/{case}/acoustics/sound_power.json"))(w)
            if w.study in PLAN.acoustic_studies()
            else []
        ),
    output:
        res("{study}/summary.csv"),
    log:
        res("{study}/logs/summary.log"),
    benchmark:
        res("{study}/benchmarks/summary.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("study_summary"),
        cases=study_cases,
        warnings=lambda w: [list(c.warnings) for c in CASES[w.study].values()],
    script:
        "../../scripts/study_summary.py"


# The whole table: this run's study summaries, and those of other studies already in the
# results folder (an earlier run's), so that a run of some studies keeps the others' rows.
rule summary:
    input:
        [res(f"{s}/summary.csv") for s in PLAN.studies],
    output:
        report(
            res("summary.csv"),
            caption="../report/summary.rst",
            category="summary",
        ),
    log:
        res("logs/summary.log"),
    benchmark:
        res("benchmarks/summary.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("summary"),
        studies=list(PLAN.studies),
    script:
        "../../scripts/summary.py"


rule findings:
    input:
        lambda w: [t for t in all_targets() if t != res("findings.csv")],
    output:
        report(
            res("findings.csv"),
            caption="../report/findings.rst",
            category="findings",
        ),
    log:
        res("logs/findings.log"),
    benchmark:
        res("benchmarks/findings.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("findings"),
        root=lambda w, output: os.path.dirname(output[0]),
    script:
        "../../scripts/findings.py"


rule housing_figures:
    input:
        unpack(study_housing),
        responses=case_files(res("{study}/{case}/housing/response.npz")),
    output:
        **figure_outputs("housing"),
    log:
        res("{study}/logs/housing_figures.log"),
    benchmark:
        res("{study}/benchmarks/housing_figures.tsv")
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
        lti=case_files(res("{study}/{case}/dynamics/lti_response.csv")),
        tables=case_files(res("{study}/{case}/mesh/mesh_table.csv")),
        nonlinear=case_files(res("{study}/{case}/dynamics/nonlinear_response.npz")),
    output:
        **figure_outputs("mesh"),
    log:
        res("{study}/logs/mesh_figures.log"),
    benchmark:
        res("{study}/benchmarks/mesh_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("mesh_figures"),
        cases=lambda w: PLAN.mesh_cases(w.study),
        pinion_teeth=lambda w: PLAN.pinion_teeth(w.study),
    script:
        "../../scripts/mesh_figures.py"


rule torque_sweep_figures:
    input:
        sweep=torque_sweep_input,
    output:
        **figure_outputs("torque_sweep"),
    log:
        res("{study}/logs/torque_sweep_figures.log"),
    benchmark:
        res("{study}/benchmarks/torque_sweep_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("torque_sweep_figures"),
    script:
        "../../scripts/torque_sweep_figures.py"


rule mesh_cycle_figures:
    input:
        tables=case_files(res("{study}/{case}/mesh/mesh_table.csv")),
    output:
        **figure_outputs("mesh_cycle"),
    log:
        res("{study}/logs/mesh_cycle_figures.log"),
    benchmark:
        res("{study}/benchmarks/mesh_cycle_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("mesh_cycle_figures"),
        cases=study_cases,
        pinion_teeth=lambda w: PLAN.pinion_teeth(w.study),
    script:
        "../../scripts/mesh_cycle_figures.py"


rule system_te_figures:
    input:
        summary=case_method_files("ltca_summary.json"),
        mounting=case_method_files("mounting.json"),
        cells=case_method_files("ltca_cells.npz"),
        table=case_method_files("ltca_mesh_table.csv"),
    output:
        **figure_outputs("system_te"),
    log:
        res("{study}/logs/system_te_figures.log"),
    benchmark:
        res("{study}/benchmarks/system_te_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("system_te_figures"),
        cases=study_cases,
        labels=study_cases,
        clearance_mm=lambda w: PLAN.clearances_mm(w.study),
    script:
        "../../scripts/system_te_figures.py"


rule roller_stress_figures:
    input:
        fields=case_files(res("{study}/{case}/bearings/roller_stress_field.csv")),
    output:
        **figure_outputs("roller_stress"),
    log:
        res("{study}/logs/roller_stress_figures.log"),
    benchmark:
        res("{study}/benchmarks/roller_stress_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("roller_stress_figures"),
        cases=study_cases,
    script:
        "../../scripts/roller_stress_figures.py"
