# Operating maps (beyond the source, its proposed next step): a study with a `map` block is
# expanded by the case layer (axlewhine.case.operating_map) into one case per torque and
# direction, whose spectrum lines are every order at every speed of the map; this rule gathers
# them into order x speed arrays with the transfer-path, housing-mode and skin-panel
# contributions of every line, and the figure rule draws them.
from axlewhine.case.operating_map import map_settings


rule operating_map:
    input:
        unpack(map_housing),
        responses=case_files(res("{study}/{case}/housing/response.npz")),
        lti=case_files(res("{study}/{case}/dynamics/lti_response.npz")),
        forces=case_files(res("{study}/{case}/bearings/dynamic_bearing_forces.npz")),
        sound_power=case_files(res("{study}/{case}/acoustics/sound_power.csv")),
        modes=case_files(res("{study}/{case}/dynamics/modes.csv")),
    output:
        npz=res("{study}/operating_map/map.npz"),
        csv=res("{study}/operating_map/map.csv"),
        contributions=res("{study}/operating_map/contributions.csv"),
        peaks=res("{study}/operating_map/peaks.csv"),
    log:
        res("{study}/logs/operating_map.log"),
    benchmark:
        res("{study}/benchmarks/operating_map.tsv")
    container:
        CONTAINERS["bem"]
    resources:
        mem_mb=3000,
    params:
        settings=lambda w: map_settings(CASES[w.study], PLAN.studies[w.study].map),
        code=code("operating_map"),
    script:
        "../../scripts/operating_map.py"


rule operating_map_figures:
    input:
        map=rules.operating_map.output.npz,
        peaks=rules.operating_map.output.peaks,
    output:
        **figure_outputs("operating_map"),
    log:
        res("{study}/logs/operating_map_figures.log"),
    benchmark:
        res("{study}/benchmarks/operating_map_figures.tsv")
    container:
        CONTAINERS["core"]
    params:
        code=code("operating_map_figures"),
    script:
        "../../scripts/operating_map_figures.py"
