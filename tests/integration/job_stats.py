"""Reading a Snakemake dry run: the job counts of its last "Job stats" table."""


def job_counts(out: str) -> dict[str, int]:
    """Rule name -> job count (and "total") from the output of ``snakemake -n``."""
    table = out[out.rindex("Job stats:"):]
    table = table[: table.index("Reasons:")] if "Reasons:" in table else table
    return {line.split()[0]: int(line.split()[1]) for line in table.splitlines()
            if len(line.split()) == 2 and line.split()[1].isdigit()}
