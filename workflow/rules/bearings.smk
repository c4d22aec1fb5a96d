# Tapered roller bearings and the statically indeterminate shaft-bearing systems (ch 4, 5).


rule shaft_bearing:
    input:
        mesh_summary=rules.mesh_model.output.summary,
    output:
        npz="results/{study}/{case}/bearings/shaft_bearing.npz",
        summary="results/{study}/{case}/bearings/shaft_bearing.json",
    log:
        "results/{study}/{case}/logs/shaft_bearing.log",
    benchmark:
        "results/{study}/{case}/benchmarks/shaft_bearing.tsv"
    container:
        CONTAINERS["core"]
    params:
        case=stage("shaft_bearing"),
        code=code("shaft_bearing"),
    script:
        "../../scripts/shaft_bearing.py"


rule bearing_stiffness:
    input:
        mesh_summary=rules.mesh_model.output.summary,
    output:
        steps="results/{study}/{case}/bearings/stiffness_steps.csv",
        summary="results/{study}/{case}/bearings/stiffness_summary.csv",
    log:
        "results/{study}/{case}/logs/bearing_stiffness.log",
    benchmark:
        "results/{study}/{case}/benchmarks/bearing_stiffness.tsv"
    container:
        CONTAINERS["core"]
    params:
        case=stage("bearing_stiffness"),
        code=code("bearing_stiffness"),
    script:
        "../../scripts/bearing_stiffness.py"


rule bearing_forces:
    input:
        lti="results/{study}/{case}/dynamics/lti_response.npz",
        shaft_bearing=rules.shaft_bearing.output.npz,
    output:
        npz="results/{study}/{case}/bearings/dynamic_bearing_forces.npz",
        csv="results/{study}/{case}/bearings/dynamic_bearing_forces.csv",
    log:
        "results/{study}/{case}/logs/bearing_forces.log",
    benchmark:
        "results/{study}/{case}/benchmarks/bearing_forces.tsv"
    container:
        CONTAINERS["core"]
    params:
        code=code("bearing_forces"),
    script:
        "../../scripts/bearing_forces.py"
