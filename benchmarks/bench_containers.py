"""Build time and size of every image, and the wall time the container tests add to CI.

Runs containers/build.sh (with --cold: into an empty image store of its own, as on a new machine,
removed afterwards; the project's store is left as it is), then the container tests
(tests/integration/test_containers.py, which reuse the images just built), and writes
benchmarks/results/bench_containers.json. With
--source-edit, a rebuild after an edit of the package source follows (a comment appended to
src/axlewhine/__init__.py for the rebuild, then removed): the cost of the layers after the
dependency stage.
Run as root from the project root: .venv/bin/python benchmarks/bench_containers.py [--cold] [--source-edit]
"""

import argparse
import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_record import write_result

ROOT = Path(__file__).resolve().parents[1]


@contextlib.contextmanager
def empty_store():
    """An empty image store of its own for every containers/podman.sh call inside the block
    (AXLEWHINE_IMAGE_STORE), removed with its images at the end."""
    folder = tempfile.mkdtemp(prefix="axlewhine-store-", dir="/var/tmp")
    os.environ["AXLEWHINE_IMAGE_STORE"] = folder
    try:
        yield folder
    finally:
        # its images, then its folder (not `podman system reset`, which also removes the machine's networks)
        subprocess.run([str(ROOT / "containers/podman.sh"), "rmi", "--all", "--force"], capture_output=True)
        del os.environ["AXLEWHINE_IMAGE_STORE"]
        shutil.rmtree(folder, ignore_errors=True)


def timed(command: list[str]) -> tuple[float, str]:
    """Wall time [s] and stdout of a command that must succeed."""
    start = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode:
        raise SystemExit(f"{command[0]} failed:\n{(done.stdout + done.stderr)[-3000:]}")
    return time.perf_counter() - start, done.stdout


def images_of(report: str) -> list[dict]:
    """Image, build time [s] and size [MB] of each "built" line of build.sh's report."""
    images = []
    for line in report.splitlines():
        if line.startswith("built "):
            _, name, seconds, _, size, _ = line.split()
            images.append({"image": name, "build_s": int(seconds), "size_mb": int(size)})
    return images


def rebuild_after_source_edit() -> dict:
    """Wall time [s] and per-image report of build.sh after a comment is appended to the
    package's __init__.py (restored afterwards)."""
    init = ROOT / "src/axlewhine/__init__.py"
    text = init.read_text()
    init.write_text(text + "\n# an edit (benchmarks/bench_containers.py --source-edit)\n")
    try:
        seconds, report = timed([str(ROOT / "containers/build.sh")])
    finally:
        init.write_text(text)
    return {"build_s": round(seconds, 1), "images": images_of(report)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cold", action="store_true", help="start from an empty image store")
    parser.add_argument("--source-edit", action="store_true", help="then time a rebuild after a source edit")
    args = parser.parse_args()
    with empty_store() if args.cold else contextlib.nullcontext():
        build_s, report = timed([str(ROOT / "containers/build.sh")])
        images = images_of(report)
        tests_s, tests = timed([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                                "tests/integration/test_containers.py"])
        result = {"cold": args.cold, "build_s": round(build_s, 1), "images": images,
                  "tests_after_build_s": round(tests_s, 1), "tests": tests.strip().splitlines()[-1],
                  "ci_time_added_s": round(build_s + tests_s, 1), "load_average": os.getloadavg()}
        if args.source_edit:
            result["after_source_edit"] = rebuild_after_source_edit()
    write_result("bench_containers", result)


if __name__ == "__main__":
    main()
