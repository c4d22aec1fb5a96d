# The mesh model and the 14-DOF geared rotor dynamics of every case.

rule case_params:
    output:
        "results/{study}/{case}/params.json",
    params:
        case=stage("case_params"),
        code=code("case_params"),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/{case}/logs/case_params.log",
    benchmark:
        "results/{study}/{case}/benchmarks/case_params.tsv"
    script:
        "../../scripts/case_params.py"


rule mesh_model:
    input:
        unpack(contact_input),
    output:
        table="results/{study}/{case}/mesh/mesh_table.csv",
        summary="results/{study}/{case}/mesh/mesh_summary.json",
    params:
        case=stage("mesh_model"),
        code=code("mesh_model"),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/{case}/logs/mesh_model.log",
    benchmark:
        "results/{study}/{case}/benchmarks/mesh_model.tsv"
    script:
        "../../scripts/mesh_model.py"


rule dynamics_modes:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        "results/{study}/{case}/dynamics/modes.csv",
    params:
        case=stage("dynamics_modes"),
        code=code("dynamics_modes"),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/{case}/logs/dynamics_modes.log",
    benchmark:
        "results/{study}/{case}/benchmarks/dynamics_modes.tsv"
    script:
        "../../scripts/dynamics_modes.py"


rule dynamics_lti:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        npz="results/{study}/{case}/dynamics/lti_response.npz",
        csv="results/{study}/{case}/dynamics/lti_response.csv",
    params:
        case=stage("dynamics_lti"),
        code=code("dynamics_lti"),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/{case}/logs/dynamics_lti.log",
    benchmark:
        "results/{study}/{case}/benchmarks/dynamics_lti.tsv"
    script:
        "../../scripts/dynamics_lti.py"


rule dynamics_nonlinear:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        npz="results/{study}/{case}/dynamics/nonlinear_response.npz",
        csv="results/{study}/{case}/dynamics/nonlinear_spectrum.csv",
    params:
        case=stage("dynamics_nonlinear"),
        code=code("dynamics_nonlinear"),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/{case}/logs/dynamics_nonlinear.log",
    benchmark:
        "results/{study}/{case}/benchmarks/dynamics_nonlinear.tsv"
    script:
        "../../scripts/dynamics_nonlinear.py"
