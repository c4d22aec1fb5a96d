# Figures of every study, registered for `snakemake --report` with their captions.

rule dynamics_figures:
    input:
        modes=case_files("results/{study}/{case}/dynamics/modes.csv"),
        lti=case_files("results/{study}/{case}/dynamics/lti_response.csv"),
        nonlinear=case_files("results/{study}/{case}/dynamics/nonlinear_response.npz"),
        spectra=case_files("results/{study}/{case}/dynamics/nonlinear_spectrum.csv"),
    output:
        **{
            name: report(
                f"results/{{study}}/figures/{name}.png",
                caption=f"../report/{name}.rst",
                category="{study}",
                subcategory="dynamics",
            )
            for name in DYNAMICS_FIGURES
        },
        pdf=[f"results/{{study}}/figures/{name}.pdf" for name in DYNAMICS_FIGURES],
        csv=[f"results/{{study}}/figures/{name}.csv" for name in DYNAMICS_FIGURES],
    params:
        cases=lambda w: list(CASES[w.study]),
    container:
        CONTAINERS["core"]
    log:
        "results/{study}/logs/dynamics_figures.log",
    benchmark:
        "results/{study}/benchmarks/dynamics_figures.tsv"
    script:
        "../../scripts/dynamics_figures.py"
