# Design studies (config/studies/<study>.yaml with a `sensitivity:` or `robustness:` entry):
# one job per study perturbs the study's first case in-process (axlewhine.case.evaluate) on
# the cached results of its expensive stages (contact table, housing modal inputs, band ATVs);
# the functions are in design_common.smk.


rule design_sensitivity:
    input:
        unpack(design_inputs),
    output:
        **design_figures("tornado", OUTPUTS),
        table=res("{study}/design/sensitivity.csv"),
        summary=res("{study}/design/sensitivity.json"),
    log:
        res("{study}/logs/design_sensitivity.log"),
    benchmark:
        res("{study}/benchmarks/design_sensitivity.tsv")
    container:
        CONTAINERS["fem"]
    threads: 2
    resources:
        mem_mb=3000,
    params:
        case=design_case,
        design=design_entry("sensitivity"),
        method=lambda w: PLAN.first(w.study).method,
        cache_dir=rules.loaded_tca.params.cache_dir,
        code=code("design_sensitivity"),
    script:
        "../../scripts/design_sensitivity.py"


# the housing parameters of a sensitivity study: the baseline mesh morphed at each step and
# reanalysed on the baseline's response basis as rule housing_modes stored it, enriched with each
# step's own shapes (one factorisation of the baseline, no eigen-solve, no remesh, no new BEM)
rule design_housing_reanalysis:
    input:
        unpack(reanalysis_inputs),
    output:
        reanalysis=res("{study}/design/housing_reanalysis.npz"),
        summary=res("{study}/design/housing_reanalysis.json"),
    log:
        res("{study}/logs/design_housing_reanalysis.log"),
    benchmark:
        res("{study}/benchmarks/design_housing_reanalysis.tsv")
    container:
        CONTAINERS["fem"]
    threads: 2
    resources:
        mem_mb=8000,
    params:
        # the housing FE's keys only, so that a change elsewhere keeps the cached job
        case=lambda w: PLAN.first(w.study).stage("housing_modes"),
        design=housing_design,
        code=code("design_sensitivity_housing"),
    script:
        "../../scripts/design_sensitivity_housing.py"


rule design_robustness:
    input:
        unpack(housing_inputs),
    output:
        **design_figures("robustness", ROBUSTNESS_OUTPUTS),
        samples=res("{study}/design/robustness_samples.csv"),
        percentiles=res("{study}/design/robustness_percentiles.csv"),
        summary=res("{study}/design/robustness.json"),
    log:
        res("{study}/logs/design_robustness.log"),
    benchmark:
        res("{study}/benchmarks/design_robustness.tsv")
    container:
        CONTAINERS["fem"]
    # the samples run on the job's threads (forked workers of about 2.3 GB each)
    threads: 2
    resources:
        mem_mb=7000,
    params:
        case=lambda w: PLAN.first(w.study).stage("design_robustness"),
        design=design_entry("robustness"),
        method=lambda w: PLAN.first(w.study).method,
        cache_dir=rules.loaded_tca.params.cache_dir,
        code=code("design_robustness"),
    script:
        "../../scripts/design_robustness.py"
