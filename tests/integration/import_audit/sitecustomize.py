"""The import audit of the workflow tests (tests/integration/workflow_runs.py puts this folder on
the jobs' PYTHONPATH): with AXLEWHINE_IMPORT_AUDIT naming a folder, a Snakemake script job (a
process whose ``__main__`` holds Snakemake's ``snakemake`` object, as its script preamble sets it)
writes at its exit its rule and the top-level name of every module it imported, to
``<folder>/<rule>.<pid>.json``: those imported after the interpreter's start-up, so not the
modules site's .pth files load in every process of the environment (setuptools' distutils hook,
an editable install's finder). Any other process, or any process without the variable, writes nothing."""

import atexit
import os
import sys


def _top_level(names) -> set[str]:
    return {name.split(".")[0] for name in names}


def _record(folder: str, start_up: set[str]) -> None:
    rule = getattr(getattr(sys.modules.get("__main__"), "snakemake", None), "rule", None)
    if not isinstance(rule, str):
        return
    modules = sorted(_top_level(list(sys.modules)) - start_up)
    import json

    with open(os.path.join(folder, f"{rule}.{os.getpid()}.json"), "w") as out:
        json.dump({"rule": rule, "modules": modules}, out)


if os.environ.get("AXLEWHINE_IMPORT_AUDIT"):
    atexit.register(_record, os.environ["AXLEWHINE_IMPORT_AUDIT"], _top_level(list(sys.modules)))
