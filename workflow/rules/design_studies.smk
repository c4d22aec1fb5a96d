# Design studies (config/studies/<study>.yaml with a `sensitivity:` or `robustness:` entry):
# one job per study perturbs the study's first case in-process (axlewhine.case.evaluate) on
# the cached results of its expensive stages (contact table, housing modal inputs, band ATVs);
# the functions are in design_common.smk. The three are among the run's longest jobs and need
# only a housing's modes (and a few bands, a contact table): priority 1 starts them as soon as
# those are made, beside the short jobs, rather than last. For the reanalysis (6.5 GB) this kept
# the 4 GB loaded-contact jobs off the run's 8 GB for 403 s with a core idle (session 12's full
# reproduction); loaded_tca at priority 1 and the reanalysis at 0 instead only moved the idle
# core to the end (35:21 against 35:02), so this stays until the reanalysis needs less memory.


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
    priority: 1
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
    priority: 1
    container:
        CONTAINERS["fem"]
    # two threads: 262 s of wall and 428 s of CPU, peak 4.9 GB in session 15's full reproduction
    # (441 s in session 14's, before PARDISO's refinement steps were dropped). On one thread its
    # 6.5 GB kept the loaded-contact jobs (4 GB), on which most of the DAG waits, off the 8 GB
    # cap, so a second core beside it had nothing to run: session 13's full reproduction ran it
    # alone on one core for 442 s (minutes 19-26).
    threads: 2
    resources:
        mem_mb=6500,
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
    priority: 1
    container:
        CONTAINERS["fem"]
    # one thread: on one the job took 350 s of wall and 317 s of CPU (idle machine), on two
    # (forked workers of about 2.3 GB each) 261 s in session 11's full reproduction, which held
    # 522 core-s; either number of threads gives the same samples
    threads: 1
    resources:
        mem_mb=2500,
    params:
        case=lambda w: PLAN.first(w.study).stage("design_robustness"),
        design=design_entry("robustness"),
        method=lambda w: PLAN.first(w.study).method,
        cache_dir=rules.loaded_tca.params.cache_dir,
        code=code("design_robustness"),
    script:
        "../../scripts/design_robustness.py"
