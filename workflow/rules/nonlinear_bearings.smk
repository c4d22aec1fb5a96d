# Dynamic bearing forces of the nonlinear time response (ch3): history and spectrum per case.


rule nonlinear_bearing_forces:
    input:
        nonlinear=res("{study}/{case}/dynamics/nonlinear_response.npz"),
        shaft_bearing=res("{study}/{case}/bearings/shaft_bearing.npz"),
    output:
        npz=res("{study}/{case}/bearings/nonlinear_bearing_forces.npz"),
        csv=res("{study}/{case}/bearings/nonlinear_bearing_spectrum.csv"),
    log:
        res("{study}/{case}/logs/nonlinear_bearing_forces.log"),
    benchmark:
        res("{study}/{case}/benchmarks/nonlinear_bearing_forces.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("nonlinear_bearing_forces"),
        code=code("nonlinear_bearing_forces"),
    script:
        "../../scripts/nonlinear_bearing_forces.py"


rule nonlinear_bearing_figures:
    input:
        histories=case_files(
            res("{study}/{case}/bearings/nonlinear_bearing_forces.npz")
        ),
        spectra=case_files(
            res("{study}/{case}/bearings/nonlinear_bearing_spectrum.csv")
        ),
    output:
        **figure_outputs("nonlinear_bearings"),
    log:
        res("{study}/logs/nonlinear_bearing_figures.log"),
    benchmark:
        res("{study}/benchmarks/nonlinear_bearing_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("nonlinear_bearing_figures"),
        cases=study_cases,
    script:
        "../../scripts/nonlinear_bearing_figures.py"
