# Workflow profile: Snakemake 9 loads `profiles/default/` beside the Snakefile (or in the working
# directory) on every run, also under `--profile workflow/profiles/slurm`, whose keys it overrides.
# So no `cores` here: it would cap every cluster job's threads at this number. Give `--cores 2`
# on the command line, as README.md does.
# A job killed mid-run leaves its outputs marked incomplete; rerun such jobs instead of stopping.
rerun-incomplete: true
show-failed-logs: true
