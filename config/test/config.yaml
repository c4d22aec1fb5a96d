# A tiny configuration that runs the workflow end to end in a few minutes (CI, smoke tests).
# It overrides the baseline config/config.yaml: `snakemake --configfile config/test/config.yaml`.
run:
  studies: [ch6_pinion_inertia]
  # its own results folder, so a tiny run never overwrites a full reproduction's results
  results: results_test
dynamics:
  n_frequencies: 200
  nonlinear:
    mesh_cycles: 12
    settle_cycles: 8
    steps_per_cycle: 64
