# Propeller shaft: rotating Timoshenko FE, Craig-Bampton reduction, Campbell diagram (ch 6).


rule shaft_cms:
    output:
        npz="results/{study}/{case}/shafts/shaft_cb.npz",
        campbell="results/{study}/{case}/shafts/campbell.csv",
        summary="results/{study}/{case}/shafts/shaft_summary.json",
    log:
        "results/{study}/{case}/logs/shaft_cms.log",
    benchmark:
        "results/{study}/{case}/benchmarks/shaft_cms.tsv"
    container:
        CONTAINERS["fem"]
    params:
        case=stage("shaft_cms"),
        code=code("shaft_cms"),
    script:
        "../../scripts/shaft_cms.py"
