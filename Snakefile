# Axle gear whine: from gear blank data and bearing geometry to radiated sound power.
# Full reproduction: `snakemake --cores 2`; a tiny end-to-end run: add
# `--configfile config/test/config.yaml`. See README.md.
import os

from snakemake.utils import min_version

from axlewhine.case.loading import load_yaml, validate
from axlewhine.param_serialization import lazy_pandas
from axlewhine.scheduler_wakeups import coalesce

min_version("9.0")
# Snakemake 9's scheduler starts a 1 s wake-up timer chain per finished job while jobs wait for
# cores (40 % of a core in the full reproduction): keep one pending wake-up (scheduler_wakeups).
coalesce()
# Its params check imports pandas (0.3 s a run) though no param here is a pandas object: only
# when pandas is imported (param_serialization).
lazy_pandas()


configfile: os.path.join(workflow.current_basedir, "config", "config.yaml")


# Stops before any job with a message naming every wrong key (dotted path, value, expectation).
SCHEMA = load_yaml(
    os.path.join(workflow.current_basedir, "workflow", "schemas", "config.schema.yaml")
)
validate(config, SCHEMA, "config")
# Snakemake reads the config files with plain YAML, which keeps the last of a repeated key:
# read them again to refuse one, naming the file, the key and its line.
for path in workflow.configfiles:
    load_yaml(path)


include: "workflow/rules/common.smk"
include: "workflow/rules/contact.smk"
include: "workflow/rules/dynamics.smk"
include: "workflow/rules/bearings.smk"
include: "workflow/rules/nonlinear_bearings.smk"
include: "workflow/rules/shafts.smk"
include: "workflow/rules/housing.smk"
include: "workflow/rules/acoustics.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/operating_map.smk"
include: "workflow/rules/design_common.smk"
include: "workflow/rules/design_studies.smk"


# The result tables (per study, of the run, the findings scorecard) read a few small files each:
# on a cluster they run on the submitting node, not through the queue, where every job waits a
# round of status checks (40 s after a job ends, with the SLURM plugin).
localrules:
    study_summary,
    summary,
    findings,


rule all:
    default_target: True
    input:
        all_targets(),
        design_targets(),
        convergence_targets(),
