# Figures of every study, registered for `snakemake --report` with their captions.

DYNAMICS_FIGURES = (
    "modal_frequencies",
    "mode_shapes",
    "strain_energy",
    "dte_dmf",
    "support_forces",
    "nonlinear_dmf",
)


def study_figures(study):
    """PNG paths of a study's figures (PDF and CSV are written beside them)."""
    return [f"results/{study}/figures/{name}.png" for name in DYNAMICS_FIGURES]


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
    log:
        "results/{study}/logs/dynamics_figures.log",
    benchmark:
        "results/{study}/benchmarks/dynamics_figures.tsv"
    script:
        "../../scripts/dynamics_figures.py"
