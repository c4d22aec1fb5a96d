# Hypoid tooth surfaces and unloaded tooth contact analysis (ch 2), per cutting method.


rule tooth_surfaces:
    output:
        pinion_vtu=res("{study}/{case}/contact/{method}/pinion_flank.vtu"),
        gear_vtu=res("{study}/{case}/contact/{method}/gear_flank.vtu"),
        grid=res("{study}/{case}/contact/{method}/flank_grid.csv"),
        figure=report(
            res("{study}/{case}/contact/{method}/flanks.png"),
            caption="../report/flanks.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": "flanks", "case": "{case}", "method": "{method}"},
        ),
    log:
        res("{study}/{case}/logs/tooth_surfaces_{method}.log"),
    benchmark:
        res("{study}/{case}/benchmarks/tooth_surfaces_{method}.tsv")
    container:
        CONTAINERS["fem"]
    params:
        case=stage("tooth_surfaces"),
        code=code("tooth_surfaces"),
    script:
        "../../scripts/tooth_surfaces.py"


rule unloaded_tca:
    output:
        table=res("{study}/{case}/contact/{method}/unloaded_mesh_table.csv"),
        path=res("{study}/{case}/contact/{method}/contact_path.csv"),
        pattern_vtu=res("{study}/{case}/contact/{method}/pattern.vtu"),
        pattern=report(
            res("{study}/{case}/contact/{method}/pattern.png"),
            caption="../report/pattern.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": "pattern", "case": "{case}", "method": "{method}"},
        ),
        te=report(
            res("{study}/{case}/contact/{method}/unloaded_te.png"),
            caption="../report/unloaded_te.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={"figure": "unloaded te", "case": "{case}", "method": "{method}"},
        ),
    log:
        res("{study}/{case}/logs/unloaded_tca_{method}.log"),
    benchmark:
        res("{study}/{case}/benchmarks/unloaded_tca_{method}.tsv")
    container:
        CONTAINERS["fem"]
    params:
        case=stage("unloaded_tca"),
        code=code("unloaded_tca"),
    script:
        "../../scripts/unloaded_tca.py"


rule loaded_tca:
    input:
        unpack(mounting_inputs),
    output:
        cells=res("{study}/{case}/contact/{method}/ltca_cells.npz"),
        mounting=res("{study}/{case}/contact/{method}/mounting.json"),
    log:
        res("{study}/{case}/logs/loaded_tca_{method}.log"),
    benchmark:
        res("{study}/{case}/benchmarks/loaded_tca_{method}.tsv")
    container:
        CONTAINERS["fem"]
    # one thread: the 31 jobs of the full reproduction kept 0.77 cores busy on average with two
    # (their benchmark records' mean load), so two threads only kept a core idle
    threads: 1
    resources:
        mem_mb=4000,
    params:
        case=stage("loaded_tca"),
        code=code("loaded_tca"),
        # influence matrices are cached across cases, keyed by a hash of the tooth geometry
        cache_dir="results/cache/tooth_compliance",
    script:
        "../../scripts/loaded_tca.py"


rule mesh_condensation:
    input:
        cells=rules.loaded_tca.output.cells,
    output:
        table=res("{study}/{case}/contact/{method}/ltca_mesh_table.csv"),
        summary=res("{study}/{case}/contact/{method}/ltca_summary.json"),
        pattern_vtu=res("{study}/{case}/contact/{method}/loaded_pattern.vtu"),
        pattern=report(
            res("{study}/{case}/contact/{method}/loaded_pattern.png"),
            caption="../report/loaded_pattern.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={
                "figure": "loaded pattern",
                "case": "{case}",
                "method": "{method}",
            },
        ),
    log:
        res("{study}/{case}/logs/mesh_condensation_{method}.log"),
    benchmark:
        res("{study}/{case}/benchmarks/mesh_condensation_{method}.tsv")
    container:
        CONTAINERS["fem"]
    params:
        case=stage("mesh_condensation"),
        code=code("mesh_condensation"),
    script:
        "../../scripts/mesh_condensation.py"


rule ltca_torque_sweep:
    output:
        csv=res("{study}/{case}/contact/{method}/ltca_torque_sweep.csv"),
        pattern_vtu=res("{study}/{case}/contact/{method}/ltca_sweep_patterns.vtu"),
        pattern=report(
            res("{study}/{case}/contact/{method}/ltca_sweep_patterns.png"),
            caption="../report/ltca_sweep_patterns.rst",
            category=report_chapter,
            subcategory="{study}",
            labels={
                "figure": "loaded patterns vs torque",
                "case": "{case}",
                "method": "{method}",
            },
        ),
    log:
        res("{study}/{case}/logs/ltca_torque_sweep_{method}.log"),
    benchmark:
        res("{study}/{case}/benchmarks/ltca_torque_sweep_{method}.tsv")
    container:
        CONTAINERS["fem"]
    # one thread, as loaded_tca (mean load 0.86 cores with two)
    threads: 1
    resources:
        mem_mb=4000,
    params:
        case=stage("ltca_torque_sweep"),
        code=code("ltca_torque_sweep"),
        cache_dir=rules.loaded_tca.params.cache_dir,
    script:
        "../../scripts/ltca_torque_sweep.py"
