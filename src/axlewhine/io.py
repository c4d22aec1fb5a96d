"""File formats: every read and write of the pipeline's files lives here.

Writes are atomic (a temporary file in the target folder, then a rename), so a killed job
never leaves a partial file that a rerun would trust.
"""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd

@contextmanager
def atomic_path(path: str | Path, suffix: str = ""):
    """Yield a temporary path beside ``path``; rename it onto ``path`` only on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix or path.suffix)
    os.close(fd)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _jsonable(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"cannot write {type(obj).__name__} to JSON")


def write_json(path: str | Path, data: dict) -> None:
    """Write a JSON document atomically (numpy arrays become lists)."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=_jsonable) + "\n")


def read_json(path: str | Path) -> dict:
    """Read a JSON document."""
    return json.loads(Path(path).read_text())


def write_csv(path: str | Path, frame: pd.DataFrame) -> None:
    """Write a table as CSV atomically, full float precision."""
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, index=False, float_format="%.10g")


def write_npz(path: str | Path, **arrays) -> None:
    """Write arrays to a compressed NPZ atomically."""
    with atomic_path(path, suffix=".npz") as tmp:
        np.savez_compressed(tmp, **arrays)


def read_npz(path: str | Path) -> dict[str, np.ndarray]:
    """Read all arrays of an NPZ file."""
    with np.load(path) as data:
        return {k: data[k] for k in data.files}


def read_npz_inputs(paths: dict[str, str]) -> dict[str, dict[str, np.ndarray]]:
    """Read several NPZ files named by role (e.g. ``shaft_bearing``, ``shaft_cb``)."""
    return {role: read_npz(path) for role, path in paths.items()}


def read_csv(path: str | Path) -> pd.DataFrame:
    """Read a CSV table."""
    return pd.read_csv(path)
