"""File formats: every read and write of the pipeline's files lives here.

Writes are atomic (a temporary file in the target folder, then a rename), so a killed job
never leaves a partial file that a rerun would trust; the renamed file gets the mode a plain
``open()`` would give it under the process umask. Reads that fail on a missing, truncated or
malformed file raise :class:`UnreadableFileError` naming the file.

numpy and pandas are imported by the functions that use them, not with the module: a job that
writes only JSON (the case record) starts without them.
"""

from __future__ import annotations

import glob
import json
import os
import tempfile
import zipfile
import zlib
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

if TYPE_CHECKING:
    import numpy as np
    import pandas as pd


class UnreadableFileError(OSError):
    """A pipeline file that is missing, truncated or malformed.

    Attributes
    ----------
    path : str
        The file, as the reader was given it.
    reason : str
        ``<ExceptionType>: <message>`` of the underlying failure.
    corrupt : bool
        The file is there but its content is bad (not a missing file, nor a permission or
        disk error): remaking it is the remedy.
    """

    def __init__(self, path: str | Path, reason: str, corrupt: bool):
        super().__init__(f"{path} is unreadable ({reason})")
        self.path, self.reason, self.corrupt = str(path), reason, corrupt


#: What the readers below turn into UnreadableFileError: numpy's, zipfile's, zlib's, json's
#: and pandas' errors on a missing, truncated or altered file (pandas' ParserError and
#: EmptyDataError are ValueErrors).
READ_ERRORS = (OSError, EOFError, ValueError, KeyError, zipfile.BadZipFile, zlib.error)


@contextmanager
def reading(path: str | Path):
    """Turn any failure while reading ``path`` into an UnreadableFileError naming it."""
    try:
        yield
    except UnreadableFileError:
        raise
    except READ_ERRORS as err:
        raise UnreadableFileError(path, f"{type(err).__name__}: {err}",
                                  corrupt=not isinstance(err, OSError)) from err


def _umask() -> int:
    """The process umask (reading it means setting it; set straight back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path: str | Path, suffix: str = ""):
    """Yield a temporary path beside ``path``; rename it onto ``path`` only on success.

    ``mkstemp`` creates the temporary file with mode 0600; before the rename it gets
    ``0o666 & ~umask``, what ``open()`` would have given, so the group can read the results.
    A temporary file of ``path`` left by a killed writer is removed. A folder that cannot be
    written raises OSError naming it.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # a writer killed before its rename left its temporary file: one writer per result
        # file at a time (Snakemake's lock), so any such file is stale
        for stale in path.parent.glob(f".{glob.escape(path.name)}.*"):
            stale.unlink(missing_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.",
                                   suffix=suffix or path.suffix)
    except OSError as err:
        raise OSError(err.errno, f"cannot write {path.name} in the folder {path.parent} "
                                 f"({err.strerror}): check its permissions and free space") from err
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _jsonable(obj):
    import numpy as np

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
    """Read a JSON document; an unreadable one raises UnreadableFileError."""
    with reading(path):
        return json.loads(Path(path).read_text())


#: Format of a float in the CSV tables (full double precision, as pandas' ``float_format``).
FLOAT_FORMAT = "%.10g"


def write_csv(path: str | Path, table: pd.DataFrame | Mapping[str, Sequence]) -> None:
    """Write a table as CSV atomically, full float precision: a DataFrame, or its columns by
    name (equal lengths; numbers, strings and bools, NaN and None as empty fields), which are
    written without pandas in the same format as the DataFrame's."""
    if hasattr(table, "to_csv"):
        with atomic_path(path) as tmp:
            table.to_csv(tmp, index=False, float_format=FLOAT_FORMAT)
        return
    import csv

    names = list(table)
    columns = [_csv_fields(table[name]) for name in names]
    lengths = {name: len(col) for name, col in zip(names, columns)}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"{path}: columns of different lengths {lengths}")
    with atomic_path(path) as tmp, open(tmp, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(names)
        writer.writerows(zip(*columns))


def _csv_fields(column: Sequence) -> list[str]:
    """The fields of one column as pandas writes them with :data:`FLOAT_FORMAT`."""
    import numpy as np

    values = np.asarray(column)
    if values.dtype.kind == "f":
        return ["" if v != v else FLOAT_FORMAT % v for v in values.tolist()]
    if values.dtype.kind in "biu":
        return [str(v) for v in values.tolist()]
    fields = []                                  # strings, or mixed (object) columns
    for v in values.tolist():
        if isinstance(v, str):
            fields.append(v)
        elif v is None or v != v:
            fields.append("")
        else:
            fields.extend(_csv_fields([v]))
    return fields


def read_columns(path: str | Path) -> dict[str, np.ndarray]:
    """Read a CSV table as columns by name without pandas: a column whose fields are all numbers
    (or empty: NaN) as a float array, any other as a str array; an unreadable or ragged file
    raises UnreadableFileError."""
    import csv

    import numpy as np

    with reading(path):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise ValueError("no header")
        names, body = rows[0], rows[1:]
        if any(len(row) != len(names) for row in body):
            raise ValueError(f"rows of other lengths than the header's {len(names)} fields")
        columns = {}
        for name, fields in zip(names, zip(*body) if body else [()] * len(names)):
            try:
                columns[name] = np.array([float(x) if x else np.nan for x in fields], dtype=float)
            except ValueError:
                columns[name] = np.array(fields, dtype=str)
        return columns


def read_csv(path: str | Path) -> pd.DataFrame:
    """Read a CSV table; an unreadable one raises UnreadableFileError."""
    import pandas as pd

    with reading(path):
        return pd.read_csv(path)


def write_npz(path: str | Path, **arrays) -> None:
    """Write arrays to a compressed NPZ atomically."""
    import numpy as np

    with atomic_path(path, suffix=".npz") as tmp:
        np.savez_compressed(tmp, **arrays)


def read_npz(path: str | Path) -> dict[str, np.ndarray]:
    """Read all arrays of an NPZ file (each member's CRC checked); an unreadable one raises
    UnreadableFileError."""
    import numpy as np

    with reading(path), np.load(path) as data:
        return {k: data[k] for k in data.files}


def read_npz_inputs(paths: dict[str, str]) -> dict[str, dict[str, np.ndarray]]:
    """Read several NPZ files named by role (e.g. ``shaft_bearing``, ``shaft_cb``)."""
    return {role: read_npz(path) for role, path in paths.items()}


