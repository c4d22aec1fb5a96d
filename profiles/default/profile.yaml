# Workflow profile: Snakemake 9 loads `profiles/default/` beside the Snakefile (or in the working
# directory) on every run, also under `--profile workflow/profiles/slurm`, whose keys it overrides.
# So no `cores` here: it would cap every cluster job's threads at this number. Give `--cores 2`
# on the command line, as README.md does.
# A job killed mid-run leaves its outputs marked incomplete; rerun such jobs instead of stopping.
rerun-incomplete: true
show-failed-logs: true
# The greedy job selection: the default ILP one solves an integer programme over the ready jobs
# whenever a job ends; on 900 trivial jobs (300 ready at once, as the full reproduction has
# hundreds) it took 52.5 s against 11.4 s (this machine, 2 cores), and the full reproduction's
# jobs all fit the two cores one or two at a time, which the greedy selection fills as well.
scheduler: greedy
