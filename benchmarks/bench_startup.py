"""Start-up cost of every workflow script: a fresh interpreter that imports the script (its
module level, not ``__main__``), as a Snakemake ``script:`` job does before any work.

For each script: wall time of the fresh process (best of ``--repeat``) and, from
``python -X importtime``, the cumulative import time of the heavy packages it pulls in. Results
are stored under ``--label`` (e.g. before / after an import change, the package of each first on
PYTHONPATH) in benchmarks/results/bench_startup.json, so that one file holds both. Under load
the CPU time is the figure to compare.
"""

import argparse
import json
import resource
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


def start_up(script: Path, repeat: int) -> tuple[float, float]:
    """Best wall time and best CPU time (user + system, less sensitive to other load) [s] of a
    fresh interpreter importing the script."""
    code = f"import runpy; runpy.run_path({str(script)!r}, run_name='startup')"
    wall = cpu = float("inf")
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, capture_output=True)
        wall = min(wall, time.perf_counter() - t)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = min(cpu, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--label", required=True, help="name of this measurement (before, after)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scripts", nargs="*", help="only these scripts (names without .py)")
    parser.add_argument("--scripts-dir", type=Path, default=ROOT / "scripts",
                        help="the scripts of another checkout (e.g. the one before a change)")
    args = parser.parse_args()
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    bare = time.perf_counter() - t
    scripts = {}
    for p in sorted(args.scripts_dir.glob("*.py")):
        if args.scripts is None or p.stem in args.scripts:
            wall, cpu = start_up(p, args.repeat)
            scripts[p.stem] = {"start_up_s": wall, "start_up_cpu_s": cpu, "imports_s": heavy_imports(p)}
    path = RESULTS / "bench_startup.json"
    result = json.loads(path.read_text()) if path.exists() else {}
    result[args.label] = {"bare_interpreter_s": bare, "total_start_up_s": sum(
        s["start_up_s"] for s in scripts.values()), "scripts": scripts}
    write_result("bench_startup", result, echo=False)
    for name, s in scripts.items():
        print(f"{name:28s} {s['start_up_s']:6.2f} s, CPU {s['start_up_cpu_s']:5.2f} s  " + ", ".join(
            f"{k} {v:.2f}" for k, v in sorted(s["imports_s"].items(), key=lambda kv: -kv[1])[:4]))


if __name__ == "__main__":
    main()
