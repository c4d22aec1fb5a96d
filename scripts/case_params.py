"""Write the merged parameters of one study case (traceability of every result)."""

import logging

from axlewhine import io, runlog

log = logging.getLogger("case_params")


def main(params: dict, output: str, warnings: list[str] = ()) -> None:
    """Write ``params`` (the validated merge of baseline and case overrides) as JSON.

    ``warnings`` (legal inputs outside a model's validity, :func:`axlewhine.case.checks.
    case_warnings`) are logged and recorded under the key ``warnings``, only when there are any.
    """
    for warning in warnings:
        log.warning("%s", warning)
    io.write_json(output, {**params, "warnings": list(warnings)} if warnings else params)
    log.info("wrote %s", output)


if __name__ == "__main__":
    runlog.configure(snakemake.log[0])  # noqa: F821
    sm = snakemake  # noqa: F821
    main(sm.params.case, sm.output[0], sm.params.warnings)
