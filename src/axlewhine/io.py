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

from .gears.mesh_table import MeshTable

VECTOR_COLUMNS = {"r_pinion": "Rp", "l_pinion": "Lp", "r_gear": "Rg", "l_gear": "Lg"}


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


def mesh_table_frame(table: MeshTable) -> pd.DataFrame:
    """The mesh table as a DataFrame with the documented column names."""
    cols = {"roll_angle": table.roll_angle, "pair": table.pair}
    for field, prefix in VECTOR_COLUMNS.items():
        v = getattr(table, field)
        for i, axis in enumerate("xyz"):
            cols[f"{prefix}_{axis}"] = v[:, i]
    cols.update(k_m=table.k_m, eps0=table.eps0, e_L=table.e_L)
    return pd.DataFrame(cols)


def mesh_table_from_frame(frame: pd.DataFrame) -> MeshTable:
    """Mesh table from a DataFrame; a missing column is an error naming it."""
    need = ["roll_angle", "pair", "k_m", "eps0", "e_L"] + [
        f"{p}_{a}" for p in VECTOR_COLUMNS.values() for a in "xyz"]
    missing = [c for c in need if c not in frame.columns]
    if missing:
        raise ValueError(f"mesh table lacks columns {missing}")
    vec = {f: frame[[f"{p}_{a}" for a in "xyz"]].to_numpy(float) for f, p in VECTOR_COLUMNS.items()}
    return MeshTable(frame["roll_angle"].to_numpy(float), frame["pair"].to_numpy(int), **vec,
                     k_m=frame["k_m"].to_numpy(float), eps0=frame["eps0"].to_numpy(float),
                     e_L=frame["e_L"].to_numpy(float))


def write_mesh_table(path: str | Path, table: MeshTable) -> None:
    """Write the condensed mesh table as CSV."""
    write_csv(path, mesh_table_frame(table))


def read_mesh_table(path: str | Path) -> MeshTable:
    """Read the condensed mesh table CSV."""
    return mesh_table_from_frame(pd.read_csv(path))
