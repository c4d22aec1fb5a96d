"""Disk cache of computed arrays, each entry an NPZ carrying its own manifest.

The manifest (a JSON string stored in the NPZ as ``_manifest``, so entry and manifest are one
file, renamed into place at once) holds the key that made the entry, the SHA-256 of its arrays
(the content digest) and the SHA-256 of the source of the code that computes it (the code
digest). An entry is used only if it reads, its key and code digest are the expected ones and
its arrays hash to the recorded digest; otherwise a warning names the file and the reason, and
the entry is recomputed and rewritten. A missing entry is an ordinary miss.

The workflow keeps every cache under ``results/cache/``; ``rm -rf results/cache`` empties them
all (they are recomputed on demand).

Jobs running at once that need the same entry (loaded-contact jobs of one gear set sharing a
tooth sector) take it in turn: an exclusive lock on ``<entry>.lock`` is held while the entry is
checked and, on a miss, computed, so the second job waits and reads what the first wrote
instead of computing it again.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import logging
import zipfile
import zlib
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .io import atomic_path

LOG = logging.getLogger(__name__)
MANIFEST = "_manifest"


def content_digest(arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of named arrays: names, dtypes, shapes and bytes, in name order."""
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"{name}|{a.dtype.str}|{a.shape}|".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _problem(path: Path, key: str, code: str) -> tuple[str | None, dict[str, np.ndarray]]:
    """Why the entry at ``path`` cannot be used (None if it can), and its arrays."""
    try:
        with np.load(path) as data:
            arrays = {k: data[k] for k in data.files}
    except (OSError, EOFError, ValueError, zipfile.BadZipFile, zlib.error) as err:
        return f"unreadable ({type(err).__name__}: {err})", {}
    if MANIFEST not in arrays:
        return "no manifest", {}
    try:
        manifest = json.loads(str(arrays.pop(MANIFEST)))
    except ValueError as err:
        return f"corrupt manifest ({err})", {}
    if manifest.get("key") != key:
        return f"made for key {manifest.get('key')}, not {key}", {}
    if manifest.get("code") != code:
        return "made by another version of the code (stale code digest)", {}
    if manifest.get("content") != content_digest(arrays):
        return "content does not match its digest", {}
    return None, arrays


def cached(path: str | Path, key: str, code: str,
           compute: Callable[[], dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """The arrays of the cache entry at ``path``, computed and written when it is missing or bad.

    Parameters
    ----------
    path : str or Path
        The entry's NPZ file.
    key : str
        Digest of every input of ``compute`` (the caller's cache key).
    code : str
        :func:`axlewhine.sources.source_digest` of the modules that compute the entry.
    compute : callable
        Returns the named arrays; called only on a miss.

    Returns
    -------
    dict of str to numpy.ndarray
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _locked(path.with_name(path.name + ".lock")):
        if path.exists():
            problem, arrays = _problem(path, key, code)
            if problem is None:
                return arrays
            LOG.warning("cache entry %s: %s; recomputing it", path, problem)
        arrays = compute()
        manifest = {"key": key, "code": code, "content": content_digest(arrays)}
        with atomic_path(path, suffix=".npz") as tmp:
            np.savez(tmp, **arrays, **{MANIFEST: np.array(json.dumps(manifest))})
        return arrays


@contextlib.contextmanager
def _locked(lock: Path):
    """Hold an exclusive lock on the file ``lock`` (created if missing) for the block; another
    process asking for it waits until the block ends (or its process does)."""
    with open(lock, "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
