"""``python snakemake_polling.py ARGS``: Snakemake's command line, with the SLURM executor plugin's
status polls no further apart than Snakemake's own ``--seconds-between-status-checks``.

The plugin (snakemake-executor-plugin-slurm 1.x) sets its next poll 40 s after every round in
which a job ended and 10 s later after each round in which none did, up to 180 s, with no setting
to change either; on a cluster of one node and a DAG of short jobs its run time is those waits.
Here the plugin's chosen interval is capped by the user's setting; submission (sbatch), status
(sacct) and everything else stay the plugin's own. For the SLURM integration test only.
"""

import sys

import snakemake_executor_plugin_slurm as slurm
from snakemake.cli import main

_PLAIN = slurm.Executor.next_seconds_between_status_checks


def _capped(executor, seconds: float) -> None:
    """Set the executor's next poll interval to ``seconds`` [s], at most the user's setting [s]."""
    _PLAIN.fset(executor, min(seconds, executor.workflow.remote_execution_settings.seconds_between_status_checks))


slurm.Executor.next_seconds_between_status_checks = _PLAIN.setter(_capped)

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
