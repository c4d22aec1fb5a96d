# The mesh model and the 14-DOF geared rotor dynamics of every case.


rule case_params:
    output:
        res("{study}/{case}/params.json"),
    log:
        res("{study}/{case}/logs/case_params.log"),
    benchmark:
        res("{study}/{case}/benchmarks/case_params.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("case_params"),
        code=code("case_params"),
        warnings=lambda w: list(case_of(w).warnings),
    script:
        "../../scripts/case_params.py"


rule mesh_model:
    input:
        unpack(contact_input),
    output:
        table=res("{study}/{case}/mesh/mesh_table.csv"),
        summary=res("{study}/{case}/mesh/mesh_summary.json"),
    log:
        res("{study}/{case}/logs/mesh_model.log"),
    benchmark:
        res("{study}/{case}/benchmarks/mesh_model.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("mesh_model"),
        code=code("mesh_model"),
    script:
        "../../scripts/mesh_model.py"


rule dynamics_modes:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        res("{study}/{case}/dynamics/modes.csv"),
    log:
        res("{study}/{case}/logs/dynamics_modes.log"),
    benchmark:
        res("{study}/{case}/benchmarks/dynamics_modes.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("dynamics_modes"),
        code=code("dynamics_modes"),
    script:
        "../../scripts/dynamics_modes.py"


rule dynamics_lti:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        npz=res("{study}/{case}/dynamics/lti_response.npz"),
        csv=res("{study}/{case}/dynamics/lti_response.csv"),
    log:
        res("{study}/{case}/logs/dynamics_lti.log"),
    benchmark:
        res("{study}/{case}/benchmarks/dynamics_lti.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("dynamics_lti"),
        code=code("dynamics_lti"),
    script:
        "../../scripts/dynamics_lti.py"


rule dynamics_nonlinear:
    input:
        unpack(substructure_input),
        table=rules.mesh_model.output.table,
    output:
        npz=res("{study}/{case}/dynamics/nonlinear_response.npz"),
        csv=res("{study}/{case}/dynamics/nonlinear_spectrum.csv"),
    log:
        res("{study}/{case}/logs/dynamics_nonlinear.log"),
    benchmark:
        res("{study}/{case}/benchmarks/dynamics_nonlinear.tsv")
    container:
        CONTAINERS["core"]
    params:
        case=stage("dynamics_nonlinear"),
        code=code("dynamics_nonlinear"),
    script:
        "../../scripts/dynamics_nonlinear.py"
