"""The whole summary: the per-study summaries of this run and of the other studies already in
the results folder, one table sorted by study.

A run of some studies rewrites only their summaries; the rows of the others come from their
own ``<results>/<study>/summary.csv``, written by an earlier run (atomically, so never partial),
and are kept as they are. The studies are sorted by name and each keeps its cases' order, so the
table depends only on the summaries present, not on the order of ``run.studies``.
"""

import logging
from pathlib import Path

import pandas as pd

from axlewhine import io, runlog

log = logging.getLogger("summary")


def main(studies: list[str], summaries: list[str], output: str) -> None:
    """Write ``<results>/summary.csv`` from the study summaries.

    Parameters
    ----------
    studies : list of str
        This run's studies, one per path of ``summaries``.
    summaries : list of str
        Their summary files (``<results>/<study>/summary.csv``).
    output : str
        Path of the whole table, ``<results>/summary.csv``: the other ``*/summary.csv`` of its
        folder are the other studies' (kept).
    """
    files = dict(zip(studies, summaries))
    others = {p.parent.name: str(p) for p in Path(output).parent.glob("*/summary.csv")
              if p.parent.name not in files}
    files.update(others)
    table = pd.concat([io.read_csv(files[s]) for s in sorted(files)], ignore_index=True)
    io.write_csv(output, table)
    log.info("summary of %d cases in %d studies (%d of this run; kept %s)", len(table),
             len(files), len(studies), sorted(others))


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.studies, list(sm.input), sm.output[0])
