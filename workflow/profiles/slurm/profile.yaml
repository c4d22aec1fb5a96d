# SLURM cluster profile: `snakemake --profile workflow/profiles/slurm`
# Needs the executor plugin: `pip install snakemake-executor-plugin-slurm`.
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
retries: 1
default-resources:
  mem_mb: 2000
  runtime: 30          # minutes
  cpus_per_task: 1
set-resources:
  unloaded_tca:
    mem_mb: 4000
    runtime: 30
  dynamics_nonlinear:
    mem_mb: 2000
    runtime: 20
  bearing_stiffness:
    mem_mb: 2000
    runtime: 20
  shaft_cms:
    mem_mb: 2000
    runtime: 10
