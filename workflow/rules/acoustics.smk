# Sound radiation (ch 3, 6, 7): modal ATVs of each housing per study and frequency band (one BEM
# skin per band, Burton-Miller, one LU per BEM node, the lines between nodes splined in
# frequency), then per case the ISO 3745 sound power from its housing-response coordinates (dot
# products only), and the study's acoustics figures.
# The BEM jobs depend on the housing and the study's lines, never on a case.
# The bands are planned by the case layer (axlewhine.case.plan.Plan.acoustic_bands).


rule acoustic_transfer:
    input:
        skin_basis=res("housing/{housing}/skin_basis.npz"),
        files=housing_file_inputs,
    output:
        atv=res("housing/{housing}/acoustics/{study}/band{band}.npz"),
    log:
        res("housing/{housing}/logs/acoustic_transfer_{study}_band{band}.log"),
    benchmark:
        res("housing/{housing}/benchmarks/acoustic_transfer_{study}_band{band}.tsv")
    priority: 2
    container:
        CONTAINERS["bem"]
    # one thread: the largest band (ch7_housing band0) alone on a core took 163 s of wall and
    # CPU, on two 107 s of wall and 176 s of CPU (1.65 cores), so two would hold 214 core-s
    # for 163 s of work. (Session 11's full reproduction had one-thread bands 2.2 times slower
    # than two-thread ones: that run's Snakemake process took 40 % of a core, see
    # axlewhine.scheduler_wakeups, and its benchmark records miss a job's last CPU sample.)
    threads: 1
    resources:
        mem_mb=lambda w: PLAN.band_memory_mb(w.study, w.housing, int(w.band)),
    params:
        config=lambda w: PLAN.study_acoustics(w.study, w.housing).stage(
            "acoustic_transfer"
        ),
        band=lambda w: PLAN.acoustic_bands(w.study, w.housing)[int(w.band)],
        code=code("acoustic_transfer"),
    script:
        "../../scripts/acoustic_transfer.py"


rule sound_power:
    input:
        bands=band_files,
        response=res("{study}/{case}/housing/response.npz"),
        skin_basis=lambda w: case_housing(w)["skin_basis"],
    output:
        csv=res("{study}/{case}/acoustics/sound_power.csv"),
        json=res("{study}/{case}/acoustics/sound_power.json"),
        maps=res("{study}/{case}/acoustics/maps.npz"),
        sphere_vtu=res("{study}/{case}/acoustics/sphere_spl.vtu"),
        surface_vtu=res("{study}/{case}/acoustics/surface_pressure.vtu"),
    log:
        res("{study}/{case}/logs/sound_power.log"),
    benchmark:
        res("{study}/{case}/benchmarks/sound_power.tsv")
    container:
        CONTAINERS["bem"]
    resources:
        mem_mb=2000,
    params:
        case=stage("sound_power"),
        code=code("sound_power"),
    script:
        "../../scripts/sound_power.py"


# Sound power from the housing response to the nonlinear bearing forces (ch 3).
use rule sound_power as sound_power_nonlinear with:
    input:
        bands=band_files,
        response=res("{study}/{case}/housing/nonlinear/response.npz"),
        skin_basis=lambda w: case_housing(w)["skin_basis"],
    output:
        csv=res("{study}/{case}/acoustics/nonlinear/sound_power.csv"),
        json=res("{study}/{case}/acoustics/nonlinear/sound_power.json"),
        maps=res("{study}/{case}/acoustics/nonlinear/maps.npz"),
        sphere_vtu=res("{study}/{case}/acoustics/nonlinear/sphere_spl.vtu"),
        surface_vtu=res("{study}/{case}/acoustics/nonlinear/surface_pressure.vtu"),
    log:
        res("{study}/{case}/logs/sound_power_nonlinear.log"),
    benchmark:
        res("{study}/{case}/benchmarks/sound_power_nonlinear.tsv")


rule acoustics_figures:
    input:
        spectra=case_files(res("{study}/{case}/acoustics/sound_power.csv")),
        maps=case_files(res("{study}/{case}/acoustics/maps.npz")),
    output:
        **figure_outputs("acoustics"),
    log:
        res("{study}/logs/acoustics_figures.log"),
    benchmark:
        res("{study}/benchmarks/acoustics_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        cases=study_cases,
        code=code("acoustics_figures"),
    script:
        "../../scripts/acoustics_figures.py"
