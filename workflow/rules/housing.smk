# Axle housing (parametric gmsh CAD, or the user's STEP or volume mesh): meshes, FE modes and response basis (ch 3, 7), and
# the Craig-Bampton model when a flexible-housing case asks for it, per housing geometry (a hash
# of its parameters), shared by every case that uses it; the forced response to each case's
# bearing forces, from the basis, per case.


rule housing_mesh:
    input:
        files=housing_file_inputs,
    output:
        mesh=res("housing/{housing}/mesh.npz"),
        summary=res("housing/{housing}/mesh.json"),
    log:
        res("housing/{housing}/logs/housing_mesh.log"),
    benchmark:
        res("housing/{housing}/benchmarks/housing_mesh.tsv")
    priority: 2
    container:
        CONTAINERS["fem"]
    resources:
        mem_mb=4000,
    params:
        config=housing_stage("housing_mesh"),
        code=code("housing_mesh"),
    script:
        "../../scripts/housing_mesh.py"


rule housing_modes:
    input:
        mesh=rules.housing_mesh.output.mesh,
    output:
        modes=res("housing/{housing}/modes.csv"),
        summary=res("housing/{housing}/modes.json"),
        vtu=res("housing/{housing}/modes.vtu"),
        skin_basis=res("housing/{housing}/skin_basis.npz"),
        modal_inputs=res("housing/{housing}/modal_inputs.npz"),
        # the basis in the FE's reduced coordinates (uncompressed, memory-mapped): the
        # housing reanalysis's only (rule design_housing_reanalysis)
        reduced_basis=res("housing/{housing}/reduced_basis.npy"),
    log:
        res("housing/{housing}/logs/housing_modes.log"),
    benchmark:
        res("housing/{housing}/benchmarks/housing_modes.tsv")
    priority: 2
    container:
        CONTAINERS["fem"]
    # one thread: the larger housing took 176 s of wall and 172 s of CPU on one (idle machine),
    # 141 s on two in session 11's full reproduction, which held 282 core-s
    threads: 1
    resources:
        mem_mb=lambda w, input: housing_fe_memory_mb(input.size_mb),
    params:
        config=housing_stage("housing_modes"),
        code=code("housing_modes"),
    script:
        "../../scripts/housing_modes.py"


rule housing_cb:
    input:
        mesh=rules.housing_mesh.output.mesh,
    output:
        cb=res("housing/{housing}/cb.npz"),
    log:
        res("housing/{housing}/logs/housing_cb.log"),
    benchmark:
        res("housing/{housing}/benchmarks/housing_cb.tsv")
    priority: 2
    container:
        CONTAINERS["fem"]
    # one thread: the larger housing's model took 104 s of wall and 103 s of CPU on one, 81 s
    # and 118 s on two (idle machine), so two held 162 core-s for it; peak 5.2 GB
    threads: 1
    resources:
        mem_mb=6000,
    params:
        config=housing_stage("housing_cb"),
        code=code("housing_cb"),
    script:
        "../../scripts/housing_cb.py"


rule housing_response:
    input:
        unpack(case_housing),
        forces=res("{study}/{case}/bearings/dynamic_bearing_forces.npz"),
    output:
        response=res("{study}/{case}/housing/response.npz"),
        summary=res("{study}/{case}/housing/response.json"),
        vtu=res("{study}/{case}/housing/ods.vtu"),
    log:
        res("{study}/{case}/logs/housing_response.log"),
    benchmark:
        res("{study}/{case}/benchmarks/housing_response.tsv")
    container:
        CONTAINERS["core"]
    resources:
        mem_mb=2000,
    params:
        case=stage("housing_response"),
        code=code("housing_response"),
    script:
        "../../scripts/housing_response.py"


# The same response from the nonlinear bearing forces (time-varying mesh, backlash) at the mesh
# harmonics of the operating point, beside the linear per-harmonic one (ch 3).
use rule housing_response as housing_response_nonlinear with:
    input:
        unpack(case_housing),
        forces=res("{study}/{case}/bearings/nonlinear_bearing_forces.npz"),
    output:
        response=res("{study}/{case}/housing/nonlinear/response.npz"),
        summary=res("{study}/{case}/housing/nonlinear/response.json"),
        vtu=res("{study}/{case}/housing/nonlinear/ods.vtu"),
    log:
        res("{study}/{case}/logs/housing_response_nonlinear.log"),
    benchmark:
        res("{study}/{case}/benchmarks/housing_response_nonlinear.tsv")


rule housing_frf:
    input:
        modal_inputs=rules.housing_modes.output.modal_inputs,
    output:
        frf=res("housing/{housing}/nose_frf.npz"),
    log:
        res("housing/{housing}/logs/housing_frf.log"),
    benchmark:
        res("housing/{housing}/benchmarks/housing_frf.tsv")
    container:
        CONTAINERS["core"]
    params:
        config=housing_stage("housing_frf"),
        code=code("housing_frf"),
    script:
        "../../scripts/housing_frf.py"


# The modal convergence check of the baseline housing (issue 19): its modes at housing.mesh_size
# (the production basis, reused) against a coarser mesh of the same geometry, in the report once.
rule housing_convergence:
    input:
        skin_basis=rules.housing_modes.output.skin_basis,
    output:
        pairs=res("housing/{housing}/convergence/pairs.csv"),
        summary=res("housing/{housing}/convergence/summary.json"),
        figure=report(
            res("housing/{housing}/figures/housing_convergence.png"),
            caption="../report/housing_convergence.rst",
            category="Housing FE model",
            subcategory="{housing}",
            labels={"figure": "housing convergence"},
        ),
        pdf=res("housing/{housing}/figures/housing_convergence.pdf"),
        csv=res("housing/{housing}/figures/housing_convergence.csv"),
    log:
        res("housing/{housing}/logs/housing_convergence.log"),
    benchmark:
        res("housing/{housing}/benchmarks/housing_convergence.tsv")
    container:
        CONTAINERS["fem"]
    # one thread: mean load 0.64 cores with two in the full reproduction
    threads: 1
    resources:
        mem_mb=6000,
    params:
        config=housing_stage("housing_convergence"),
        code=code("housing_convergence"),
    script:
        "../../scripts/housing_convergence.py"
