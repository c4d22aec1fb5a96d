# Propeller shaft: rotating Timoshenko FE, Craig-Bampton reduction, Campbell diagram (ch 6).


rule shaft_cb:
    output:
        npz=res("{study}/{case}/shafts/shaft_cb.npz"),
        campbell=res("{study}/{case}/shafts/campbell.csv"),
        summary=res("{study}/{case}/shafts/shaft_summary.json"),
    log:
        res("{study}/{case}/logs/shaft_cb.log"),
    benchmark:
        res("{study}/{case}/benchmarks/shaft_cb.tsv")
    container:
        CONTAINERS["fem"]
    params:
        case=stage("shaft_cb"),
        code=code("shaft_cb"),
    script:
        "../../scripts/shaft_cb.py"
