"""The container images of a test session, built once by containers/build.sh: under pytest-xdist,
started in the background by the session's controller as the session starts (tests/conftest.py),
so that the build, mostly downloads, unpacking and single-threaded pip, overlaps the other tests
instead of holding a worker; tests/integration/test_containers.py waits for it (or, in a session
that did not start it, runs it). Its report and exit status are files of the session's folder.
"""

import os
import shutil
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PODMAN = str(ROOT / "containers/podman.sh")
BUILD = str(ROOT / "containers/build.sh")
TESTS = ROOT / "tests/integration/test_containers.py"
#: Files of the session's folder: the build was started; its output; its exit status.
STARTED, OUTPUT, STATUS = "containers_build.started", "containers_build.out", "containers_build.status"
#: Longest a build may take [s].
TIMEOUT = 2400


def why_not() -> str | None:
    """Why the images cannot be built here, or None when they can."""
    for tool in ("podman", "debootstrap", "runc"):
        if shutil.which(tool) is None:
            return f"{tool} is not installed (.ci/run installs podman, buildah, debootstrap, runc with apt-get)"
    if os.geteuid() != 0:
        return "the build needs root (debootstrap, and the image store of containers/podman/storage.conf)"
    info = subprocess.run([PODMAN, "info"], capture_output=True, text=True)
    if info.returncode:
        return f"podman cannot run here: {info.stderr.strip()[-300:]}"
    return None


def start(folder: Path) -> subprocess.Popen:
    """Start the build in the background (a process group of its own), writing its output and
    then its exit status to ``folder``."""
    (folder / STARTED).touch()
    script = '"$1" >"$2" 2>&1; echo $? >"$3.part" && mv "$3.part" "$3"'
    return subprocess.Popen(["bash", "-c", script, "build", BUILD, str(folder / OUTPUT), str(folder / STATUS)],
                            cwd=ROOT, start_new_session=True, stdin=subprocess.DEVNULL)


def stop(build: subprocess.Popen) -> None:
    """End a background build still running (its whole process group) when the session ends."""
    if build.poll() is None:
        os.killpg(build.pid, 15)
        build.wait(timeout=60)


def finished(folder: Path) -> tuple[int, str]:
    """Exit status and output of the session's build: the background one's, waited for, or, when
    none was started, a build run here."""
    if not (folder / STARTED).exists():
        done = subprocess.run([BUILD], capture_output=True, text=True, timeout=TIMEOUT, cwd=ROOT)
        return done.returncode, done.stdout + done.stderr
    deadline = time.monotonic() + TIMEOUT
    while not (folder / STATUS).exists():
        assert time.monotonic() < deadline, f"the background build did not end in {TIMEOUT} s"
        time.sleep(1.0)
    return int((folder / STATUS).read_text()), (folder / OUTPUT).read_text()
