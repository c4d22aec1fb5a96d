"""Digests of the package's source: of given files (what a cache entry was computed with), and
of every module a workflow script imports, so that a code edit reruns exactly its dependants.

Snakemake reruns a job when its script changes, not when a module the script imports does.
Each rule therefore carries, among its parameters, a digest of the source of every
``axlewhine`` module its script imports, directly or through other modules (read from the
import statements, including those inside functions, and the packages' ``__init__``): editing
``bearings/tapered_roller.py`` changes the digest of the bearing stages and of nothing that does
not import it.
"""

from __future__ import annotations

import ast
import functools
import hashlib
from collections.abc import Iterable
from pathlib import Path

PACKAGE = "axlewhine"
#: The package's source folder.
PACKAGE_DIR = Path(__file__).resolve().parent


def source_digest(paths: Iterable[str | Path]) -> str:
    """SHA-256 (hex) of the bytes of the source files ``paths``, in the order given."""
    h = hashlib.sha256()
    for path in paths:
        h.update(Path(path).read_bytes())
    return h.hexdigest()


@functools.cache
def _module_file(module: str) -> Path | None:
    """Source file of a dotted ``axlewhine`` module, or None if there is none."""
    rel = PACKAGE_DIR.joinpath(*module.split(".")[1:])
    for path in (rel.parent / f"{rel.name}.py", rel / "__init__.py"):
        if path.is_file():
            return path
    return None


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE_DIR.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@functools.cache
def _imported(path: Path) -> frozenset[str]:
    """Dotted ``axlewhine`` modules named by the imports of one file (resolved if relative);
    each file parsed once per process (the workflow digests some 40 scripts that share most of
    their modules)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    here = _module_name(path).split(".") if path.is_relative_to(PACKAGE_DIR) else []
    package = here if path.name == "__init__.py" else here[:-1]
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == PACKAGE}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                module = ".".join([*base, *([node.module] if node.module else [])])
            else:
                module = node.module or ""
            if module.split(".")[0] != PACKAGE:
                continue
            out.add(module)
            out |= {f"{module}.{a.name}" for a in node.names}   # `from pkg import module`
    return frozenset(out)


@functools.cache
def imported_modules(script: str | Path) -> tuple[Path, ...]:
    """Source files of every package module ``script`` imports, transitively, sorted."""
    seen: dict[str, Path] = {}
    todo = list(_imported(Path(script)))
    while todo:
        module = todo.pop()
        parts = module.split(".")
        for k in range(1, len(parts) + 1):   # a module imports its parent packages
            name = ".".join(parts[:k])
            path = _module_file(name)
            if name in seen or path is None:
                continue
            seen[name] = path
            todo += sorted(_imported(path))
    return tuple(sorted(seen.values()))


@functools.cache
def code_digest(script: str | Path) -> str:
    """:func:`source_digest` (16 hex digits) of the package modules ``script`` imports."""
    return source_digest(imported_modules(script))[:16]
