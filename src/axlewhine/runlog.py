"""Logging of the workflow's jobs: one log file per job, timings and progress included."""

from __future__ import annotations

import logging
import sys
from pathlib import Path


def configure(path: str | Path | None = None, level: int = logging.INFO) -> None:
    """Send the package's log records to ``path`` (and stderr), with timestamps.

    Parameters
    ----------
    path : str or Path, optional
        Log file of the job (Snakemake's ``log:``); stderr only when None.
    level : int
        Logging level.
    """
    handlers: list[logging.Handler] = [logging.StreamHandler(sys.stderr)]
    if path is not None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(path, mode="w"))
    logging.basicConfig(level=level, handlers=handlers, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
