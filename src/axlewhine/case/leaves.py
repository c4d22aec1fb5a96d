"""Leaves of a nested parameter mapping: dotted key paths, selection of a sub-tree, recording.

A *leaf path* names a value of the merged configuration by its dotted keys
(``system.pinion.mass``); a path that names a mapping stands for every leaf below it. A stage
receives exactly the leaves it reads (:func:`select`), so an edit elsewhere cannot rerun it,
and a read of a key it was not given fails at once instead of silently using a default.
:class:`RecordingDict` records which leaves code reads, so a test can hold every stage's
declaration against what its code really reads.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Mapping


def leaf_paths(tree: Mapping, prefix: str = "") -> list[str]:
    """Every leaf of ``tree`` as a dotted path (mappings are walked, lists are leaves)."""
    out = []
    for key, value in tree.items():
        path = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, Mapping) and value:
            out += leaf_paths(value, path)
        else:
            out.append(path)
    return out


def get(tree: Mapping, path: str):
    """The value at a dotted ``path`` (the whole tree for ``""``).

    Raises
    ------
    KeyError
        Naming the whole ``path`` if a key on it is missing.
    """
    node = tree
    for key in filter(None, path.split(".")):
        if not isinstance(node, Mapping) or key not in node:
            raise KeyError(f"config key {path!r} is missing")
        node = node[key]
    return node


def select(tree: Mapping, paths: Iterable[str]) -> dict:
    """A deep copy of ``tree`` holding only the sub-trees named by ``paths``.

    Raises
    ------
    KeyError
        If a path does not exist in ``tree`` (a declaration naming a key the config lacks).
    """
    out: dict = {}
    for path in paths:
        if not path:
            return copy.deepcopy(dict(tree))
        keys = path.split(".")
        node, target = tree, out
        for key in keys[:-1]:
            node = node[key]
            target = target.setdefault(key, {})
        target[keys[-1]] = copy.deepcopy(node[keys[-1]])
    return out


def covers(paths: Iterable[str], leaf: str) -> bool:
    """Whether ``leaf`` lies in a sub-tree named by one of ``paths``."""
    return any(not p or leaf == p or leaf.startswith(p + ".") for p in paths)


class RecordingDict(Mapping):
    """A read-only mapping that records the dotted path of every leaf read through it (tests).

    Every read goes through ``__getitem__`` (also ``get``, ``items``, ``values`` and ``**``
    unpacking, which a dict subclass would bypass); nested mappings are wrapped on the way out,
    so ``params["system"]["pinion"]["mass"]`` records ``system.pinion.mass``.
    """

    def __init__(self, data: Mapping, record: set | None = None, prefix: str = ""):
        self._data = data
        self.record = set() if record is None else record
        self._prefix = prefix

    def __getitem__(self, key):
        value = self._data[key]
        path = f"{self._prefix}.{key}" if self._prefix else str(key)
        if isinstance(value, Mapping) and value:
            return RecordingDict(value, self.record, path)
        self.record.add(path)
        return value

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)
