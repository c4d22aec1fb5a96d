"""Start-up cost of every workflow script: a fresh interpreter that imports the script (its
module level, not ``__main__``), as a Snakemake ``script:`` job does before any work.

For each script: wall time of the fresh process (best of ``--repeat``) and, from
``python -X importtime``, the cumulative import time of the heavy packages it pulls in. Results
are stored under ``--label`` (e.g. before / after an import change) in
benchmarks/results/bench_startup.json, so that one file holds both. Run with the project's
interpreter and the worktree's src first on PYTHONPATH.
"""

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from bench_record import RESULTS, write_result

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("numba", "bempp", "gmsh", "skfem", "matplotlib", "pypardiso", "scipy", "pandas", "meshio",
         "numpy", "snakemake")


def heavy_imports(script: Path) -> dict[str, float]:
    """Cumulative import time [s] of each heavy top-level package the script imports."""
    code = f"import runpy; runpy.run_path({str(script)!r}, run_name='startup')"
    proc = subprocess.run([sys.executable, "-X", "importtime", "-c", code], capture_output=True,
                          text=True, cwd=ROOT)
    out = {}
    for line in proc.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        _, cumulative, name = (part.strip() for part in line[len("import time:"):].split("|"))
        if name in HEAVY:
            out[name] = max(out.get(name, 0.0), int(cumulative) * 1e-6)
    return out


def start_up(script: Path, repeat: int) -> float:
    """Best wall time [s] of a fresh interpreter importing the script."""
    code = f"import runpy; runpy.run_path({str(script)!r}, run_name='startup')"
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, capture_output=True)
        best = min(best, time.perf_counter() - t)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--label", required=True, help="name of this measurement (before, after)")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    bare = time.perf_counter() - t
    scripts = {p.stem: {"start_up_s": start_up(p, args.repeat), "imports_s": heavy_imports(p)}
               for p in sorted((ROOT / "scripts").glob("*.py"))}
    path = RESULTS / "bench_startup.json"
    result = json.loads(path.read_text()) if path.exists() else {}
    result[args.label] = {"bare_interpreter_s": bare, "total_start_up_s": sum(
        s["start_up_s"] for s in scripts.values()), "scripts": scripts}
    write_result("bench_startup", result, echo=False)
    for name, s in scripts.items():
        print(f"{name:28s} {s['start_up_s']:6.2f} s  " + ", ".join(
            f"{k} {v:.2f}" for k, v in sorted(s["imports_s"].items(), key=lambda kv: -kv[1])[:4]))


if __name__ == "__main__":
    main()
