"""Write the merged parameters of one study case (traceability of every result)."""

import logging

from axlewhine import io, runlog

log = logging.getLogger("case_params")


def main(params: dict, output: str) -> None:
    """Write ``params`` (the validated merge of baseline and case overrides) as JSON."""
    io.write_json(output, params)
    log.info("wrote %s", output)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    main(snakemake.params.case, snakemake.output[0])  # noqa: F821
