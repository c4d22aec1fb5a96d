# Parametric axle housing: gmsh geometry and meshes, FE modes and Craig-Bampton model (ch 3, 7).
# Results are per housing geometry (a hash of its parameters), shared by every case that uses it.


rule housing_mesh:
    output:
        mesh="results/housing/{housing}/mesh.npz",
        skin="results/housing/{housing}/skin.npz",
        summary="results/housing/{housing}/mesh.json",
    params:
        config=lambda w: HOUSINGS[w.housing],
    resources:
        mem_mb=4000,
    container:
        CONTAINERS["fem"]
    log:
        "results/housing/{housing}/logs/housing_mesh.log",
    benchmark:
        "results/housing/{housing}/benchmarks/housing_mesh.tsv"
    script:
        "../../scripts/housing_mesh.py"


rule housing_modes:
    input:
        mesh=rules.housing_mesh.output.mesh,
    output:
        cb="results/housing/{housing}/cb.npz",
        modes="results/housing/{housing}/modes.csv",
        summary="results/housing/{housing}/modes.json",
        vtu="results/housing/{housing}/modes.vtu",
    params:
        config=lambda w: HOUSINGS[w.housing],
    threads: 2
    resources:
        mem_mb=8000,
    container:
        CONTAINERS["fem"]
    log:
        "results/housing/{housing}/logs/housing_modes.log",
    benchmark:
        "results/housing/{housing}/benchmarks/housing_modes.tsv"
    script:
        "../../scripts/housing_modes.py"
