"""On-demand integrity check of a workflow directory's results, for what Snakemake cannot see.

Snakemake compares modification times only, so a result damaged without a newer mtime (a bad
copy, a full disk, a restored backup) passes every run until a job reads it. Checking the
content on every run would cost a read of every result; this check is run by hand instead, in
the workflow's directory::

    .venv/bin/python -m axlewhine.verify            # list the damaged results
    .venv/bin/python -m axlewhine.verify --remove   # and remove them and what was made from them

It reads every NPZ (each member's CRC checked), JSON and CSV output Snakemake has a record of;
a JSON or CSV file must also end in a newline, as the writers of :mod:`axlewhine.io` leave it (a
cut file almost never does). After ``--remove`` the usual ``snakemake`` command rebuilds them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import io, runlog

READERS = {".npz": io.read_npz, ".json": io.read_json, ".csv": io.read_csv}


def damaged(paths) -> dict[str, str]:
    """Path -> reason, of the existing NPZ, JSON and CSV files among ``paths`` that are damaged."""
    found = {}
    for path in sorted(paths):
        read = READERS.get(Path(path).suffix)
        if read is None or not Path(path).exists():
            continue
        try:
            read(path)
        except io.UnreadableFileError as err:
            found[path] = err.reason
            continue
        if path.endswith((".json", ".csv")) and not Path(path).read_bytes().endswith(b"\n"):
            found[path] = "cut short: no final newline"
    return found


def main(argv: list[str] | None = None) -> int:
    """List the damaged results (exit status 1 if any); with --remove, remove them and the
    results made from them."""
    parser = argparse.ArgumentParser(prog="python -m axlewhine.verify", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--remove", action="store_true",
                        help="remove the damaged results and those made from them")
    args = parser.parse_args(argv)
    records = runlog.read_records()
    bad = damaged(records)
    for path, reason in bad.items():
        rule = records[path].get("rule")
        print(f"{path}: {reason} (made by rule {rule})")
    if args.remove:
        for path in sorted(runlog.downstream(records, set(bad))):
            runlog.remove(path, "damaged" if path in bad else "made from a damaged result")
    print(f"{len(bad)} damaged of {len(records)} recorded results", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
