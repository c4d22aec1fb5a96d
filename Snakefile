# Axle gear whine: from gear blank data and bearing geometry to radiated sound power.
# Full reproduction: `snakemake --cores 2`; a tiny end-to-end run: add
# `--configfile config/test/config.yaml`. See README.md.
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config/config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/dynamics.smk"
include: "workflow/rules/figures.smk"


rule all:
    input:
        all_targets(),
    default_target: True
