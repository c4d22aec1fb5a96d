# Default profile (Snakemake loads it automatically): one machine, two cores.
cores: 2
# A job killed mid-run leaves its outputs marked incomplete; rerun such jobs instead of stopping.
rerun-incomplete: true
show-failed-logs: true
