"""Helpers of the workflow tests: a private copy of the workflow, the job counts of a dry run, a
run of the test configuration, and the modules each of its jobs imported (an import audit)."""

import json
import os
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: The folder whose sitecustomize.py records a script job's imports (AXLEWHINE_IMPORT_AUDIT).
IMPORT_AUDIT = Path(__file__).resolve().parent / "import_audit"
#: The audit folder inside the shared run of the test configuration (conftest.tiny_finished).
AUDIT = ".import_audit"
#: Where :func:`run_test_config` writes the largest thread count of its Snakemake process.
PEAK_THREADS = ".snakemake/peak_threads"


def session_folder(tmp_path_factory) -> Path:
    """The folder every worker of this session sees: the session's base temporary folder (under
    xdist, the parent of each worker's own)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if base.name.startswith("popen-gw") else base


def private_copy(dest: Path) -> Path:
    """Copy the workflow sources to ``dest`` so a test can edit its study files; the Snakefile path."""
    for item in ("Snakefile", "workflow", "profiles", "config", "scripts"):
        src = ROOT / item
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / item)
    return dest / "Snakefile"


def job_counts(out: str) -> dict[str, int]:
    """Rule name -> job count (and "total") from the output of ``snakemake -n``."""
    table = out[out.rindex("Job stats:"):]
    table = table[: table.index("Reasons:")] if "Reasons:" in table else table
    return {line.split()[0]: int(line.split()[1]) for line in table.splitlines()
            if len(line.split()) == 2 and line.split()[1].isdigit()}


def audit_env(folder: Path, pythonpath: str | None = None) -> dict[str, str]:
    """Environment additions under which every Snakemake script job writes the top-level modules
    it imported to ``folder`` at its exit (import_audit/sitecustomize.py; read by
    :func:`audited_imports`): the audit's folder after ``pythonpath`` (default: this process's)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = os.environ.get("PYTHONPATH", "") if pythonpath is None else pythonpath
    return {"AXLEWHINE_IMPORT_AUDIT": str(folder),
            "PYTHONPATH": os.pathsep.join(filter(None, (path, str(IMPORT_AUDIT))))}


def audited_imports(folder: Path) -> dict[str, dict[str, set[str | None]]]:
    """Rule -> each top-level module its jobs imported -> the top-level modules whose imports
    first loaded it in those jobs (``__main__``: the script; None: unknown), from an audit folder."""
    found: dict[str, dict[str, set[str | None]]] = {}
    for path in folder.glob("*.json"):
        record = json.loads(path.read_text())
        modules = found.setdefault(record["rule"], {})
        for module, importer in record["modules"].items():
            modules.setdefault(module, set()).add(importer)
    return found


def run_test_config(wd: Path, *args: str, configs=(), audit: Path | None = None) -> str:
    """Snakemake in the private copy ``wd`` (its Snakefile, its package copy wd/src) on the test
    configuration and the extra config files ``configs``, with the import audit into the folder
    ``audit`` if given; its output (asserting success)."""
    env = {**os.environ, "PYTHONPATH": str(wd / "src")}
    if audit is not None:
        env.update(audit_env(audit, env["PYTHONPATH"]))
    files = [str(ROOT / "config/test/config.yaml"), *map(str, configs)]
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "-s", str(wd / "Snakefile"), "-d",
                             str(wd), "--configfile", *files, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=wd, env=env)
    with ThreadPoolExecutor(1) as pool:
        peak = pool.submit(peak_threads, proc.pid)
        out, err = proc.communicate(timeout=1200)
    (wd / PEAK_THREADS).parent.mkdir(exist_ok=True)
    (wd / PEAK_THREADS).write_text(str(peak.result()))
    assert proc.returncode == 0, out[-3000:] + err[-3000:]
    return out + err


def peak_threads(pid: int, every: float = 0.05) -> int:
    """The largest thread count of process ``pid`` until it ends, sampled every ``every`` [s]
    (0 where /proc is missing)."""
    peak = 0
    while True:
        try:
            status = Path(f"/proc/{pid}/status").read_text()
        except (FileNotFoundError, ProcessLookupError):
            return peak
        if "State:\tZ" in status:            # ended, not yet reaped
            return peak
        peak = max(peak, int(status.split("Threads:")[1].split()[0]))
        time.sleep(every)


def rule_threads() -> dict[str, int]:
    """Rule -> its ``threads:`` (1 where it gives none), read from the rule files."""
    threads = {}
    for smk in (ROOT / "workflow/rules").glob("*.smk"):
        for block in re.split(r"^rule ", smk.read_text(), flags=re.M)[1:]:
            found = re.search(r"^    threads: (\d+)$", block, re.M)
            threads[block.split(":", 1)[0]] = int(found[1]) if found else 1
    return threads
