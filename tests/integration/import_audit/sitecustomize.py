"""The import audit of the workflow tests (tests/integration/workflow_runs.py puts this folder on
the jobs' PYTHONPATH): with AXLEWHINE_IMPORT_AUDIT naming a folder, a Snakemake script job (a
process whose ``__main__`` holds Snakemake's ``snakemake`` object, as its script preamble sets it)
writes at its exit its rule and every top-level module it imported, each with the top-level name
of the module whose import statement first loaded it (``__main__`` for the script), to
``<folder>/<rule>.<pid>.json``. Modules of the interpreter's start-up (what site's .pth files load
in every process of the environment: setuptools' distutils hook, an editable install's finder) are
not counted. Any other process, or any process without the variable, writes nothing."""

import atexit
import os
import sys

#: Modules whose frames are the import machinery's, not an importer's.
_MACHINERY = ("importlib", "_frozen_importlib", "_frozen_importlib_external", "zipimport", __name__)


class _Importers:
    """A meta path finder that finds nothing: it notes who imports each top-level module first."""

    def __init__(self):
        self.importer: dict[str, str | None] = {}

    def find_spec(self, name, path=None, target=None):
        if path is None and name not in self.importer:
            try:
                self.importer[name] = _importer()
            except Exception:  # the audit never breaks an import
                self.importer[name] = None
        return None


def _importer() -> str | None:
    """Top-level name of the module of the first frame outside the import machinery (None where
    it has no name: code run by exec with other globals, as Snakemake runs a Snakefile)."""
    frame = sys._getframe(2)
    while frame is not None:
        caller = frame.f_globals.get("__name__")
        if not isinstance(caller, str):
            return None
        if caller.split(".")[0] not in _MACHINERY:
            return caller.split(".")[0]
        frame = frame.f_back
    return None


def _top_level(names) -> set[str]:
    return {name.split(".")[0] for name in names}


def _record(folder: str, start_up: set[str], importers: _Importers) -> None:
    rule = getattr(getattr(sys.modules.get("__main__"), "snakemake", None), "rule", None)
    if not isinstance(rule, str):
        return
    modules = {name: importers.importer.get(name) for name in sorted(_top_level(list(sys.modules)) - start_up)}
    import json

    with open(os.path.join(folder, f"{rule}.{os.getpid()}.json"), "w") as out:
        json.dump({"rule": rule, "modules": modules}, out)


if os.environ.get("AXLEWHINE_IMPORT_AUDIT"):
    _importers = _Importers()
    sys.meta_path.insert(0, _importers)
    atexit.register(_record, os.environ["AXLEWHINE_IMPORT_AUDIT"], _top_level(list(sys.modules)), _importers)
