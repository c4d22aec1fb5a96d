"""A private single-node SLURM cluster (munged, slurmctld, slurmd) for integration tests.

Everything lives in one scratch directory: its own munge key and socket, a MariaDB instance
holding the accounting database of slurmdbd (the SLURM executor plugin polls job states with
``sacct``, which Slurm 22.05 refuses without slurmdbd), slurm.conf and slurmdbd.conf on free TCP
ports, state, spool and log files. Nothing under /etc, /run or /var is touched, so the
cluster cannot collide with a system SLURM or with a second test run. Clients reach it through
the ``SLURM_CONF`` environment variable in :attr:`SlurmCluster.env`.

:func:`single_node_cluster` raises :class:`ClusterUnavailable` with the precise cause when the
machine cannot start SLURM; the test turns that into a skip.
"""

import contextlib
import os
import pwd
import secrets
import shutil
import signal
import socket
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

NODE = "localhost"
PARTITION = "debug"
DAEMONS = ("munged", "mariadbd", "slurmdbd", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "squeue", "sinfo", "scancel", "sacct", "sacctmgr", "srun", "munge",
           "unmunge", "mariadb-install-db")
CLUSTER = "axlewhine-test"


class ClusterUnavailable(RuntimeError):
    """This machine cannot run the private SLURM cluster; the message says why."""


@dataclass(frozen=True)
class SlurmCluster:
    """A running cluster: its directory, client environment and daemon log files."""

    root: Path
    env: dict
    cpus: int
    real_memory_mb: int

    def log(self, daemon: str) -> Path:
        """Log file of ``daemon`` (one of :data:`DAEMONS`)."""
        return self.root / "log" / f"{daemon}.log"

    def run(self, *args: str, timeout: float = 30) -> subprocess.CompletedProcess:
        """Run a SLURM client command against this cluster."""
        return subprocess.run(args, env=self.env, capture_output=True, text=True,
                              timeout=timeout)


def free_port() -> int:
    """A TCP port on the loopback interface that nothing listens on right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def total_memory_mb() -> int:
    """MemTotal of this machine in MB, from /proc/meminfo."""
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(line.split()[1]) // 1024
    raise ClusterUnavailable("/proc/meminfo has no MemTotal line")


def slurmdbd_conf(root: Path, munge_socket: Path, dbd_port: int, db_port: int) -> str:
    """slurmdbd.conf: the accounting daemon storing into the private MariaDB over TCP."""
    return f"""\
AuthType=auth/munge
AuthInfo=socket={munge_socket}
DbdHost=localhost
DbdPort={dbd_port}
SlurmUser=root
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort={db_port}
StorageUser=root
StorageLoc=slurm_acct_db
PidFile={root}/run/slurmdbd.pid
LogFile={root}/log/slurmdbd.log
"""


def slurm_conf(root: Path, cpus: int, real_memory_mb: int, munge_socket: Path,
               dbd_port: int) -> str:
    """A minimal slurm.conf: one node, one default partition, accounting through slurmdbd
    without enforcement (no associations needed), no cgroups."""
    return f"""\
ClusterName={CLUSTER}
SlurmctldHost={NODE}
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/run/slurmctld.pid
SlurmdPidFile={root}/run/slurmd.pid
SlurmctldLogFile={root}/log/slurmctld.log
SlurmdLogFile={root}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort={dbd_port}
# the munge socket for the slurmdbd connection (AuthInfo does not reach it in Slurm 22.05)
AccountingStoragePass={munge_socket}
AccountingStoreFlags=job_comment
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName={NODE} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={real_memory_mb} State=UNKNOWN
PartitionName={PARTITION} Nodes={NODE} Default=YES MaxTime=INFINITE State=UP
"""


def start(cmd: list, env: dict, log: Path) -> subprocess.Popen:
    """Start a daemon in the foreground, in its own process group (so stop() reaches the
    slurmstepd processes slurmd forks), with its stdout/stderr appended to ``log``."""
    with open(log, "a") as out:
        return subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)


def stop(proc: subprocess.Popen, grace_s: float = 10.0) -> None:
    """SIGTERM the daemon's process group, SIGKILL it after ``grace_s`` seconds."""
    for sig, wait in ((signal.SIGTERM, grace_s), (signal.SIGKILL, 5.0)):
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, sig)
        try:
            proc.wait(timeout=wait)
            break
        except subprocess.TimeoutExpired:
            continue
    # slurmstepd children may outlive slurmd in the same group: make sure the group is gone
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)


def tail(path: Path, n: int = 15) -> str:
    """The last ``n`` lines of a log file, for skip and failure messages."""
    if not path.exists():
        return f"({path} was not written)"
    return "\n".join(path.read_text(errors="replace").splitlines()[-n:])


def port_open(port: int) -> bool:
    """Whether something accepts TCP connections on 127.0.0.1:``port``."""
    with socket.socket() as s:
        s.settimeout(1.0)
        return s.connect_ex(("127.0.0.1", port)) == 0


def wait_until(predicate, timeout_s: float, procs: dict) -> bool:
    """Poll ``predicate`` every 0.5 s until it is true; stop early if a daemon died."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return True
        for name, proc in procs.items():
            if proc.poll() is not None:
                raise ClusterUnavailable(f"{name} exited with code {proc.returncode}")
        time.sleep(0.5)
    return False


def check_machine() -> None:
    """Raise ClusterUnavailable if a binary is missing or we are not root."""
    missing = [b for b in DAEMONS + CLIENTS if shutil.which(b, path=os.environ["PATH"]
                                                             + ":/usr/sbin:/sbin") is None]
    if missing:
        raise ClusterUnavailable(
            f"SLURM/munge binaries not found: {', '.join(missing)} "
            "(install Debian packages slurm-wlm and munge)")
    if os.geteuid() != 0:
        raise ClusterUnavailable(f"slurmd must run as root to start jobs; euid is {os.geteuid()}")


@contextlib.contextmanager
def single_node_cluster(root: Path, cpus: int = 2, idle_timeout_s: float = 60.0):
    """Start munged, slurmctld and slurmd under ``root`` and yield a :class:`SlurmCluster`
    once ``sinfo`` reports the node idle. On exit cancel every job and kill the daemons, also
    when the body raised or the start failed half way.

    Parameters
    ----------
    root : Path
        Empty scratch directory for keys, sockets, configuration, state and logs.
    cpus : int
        CPUs of the node (capped at this machine's count).
    idle_timeout_s : float
        Seconds to wait for the node to become idle, in s.
    """
    check_machine()
    cpus = min(cpus, os.cpu_count() or 1)
    # half the machine, at most 8 GB: above every per-rule mem_mb of the profile, below MemTotal
    real_memory_mb = min(total_memory_mb() // 2, 8192)
    for sub in ("munge", "state", "spool", "run", "log"):
        (root / sub).mkdir(parents=True, exist_ok=True)
    os.chmod(root / "munge", 0o700)
    key = root / "munge" / "munge.key"
    key.write_bytes(secrets.token_bytes(1024))
    os.chmod(key, 0o400)
    munge_socket = root / "munge" / "munge.socket"
    db_port, dbd_port = free_port(), free_port()
    conf = root / "slurm.conf"
    conf.write_text(slurm_conf(root, cpus, real_memory_mb, munge_socket, dbd_port))
    dbd_conf = root / "slurmdbd.conf"  # slurmdbd reads it next to SLURM_CONF; must be 0600
    dbd_conf.write_text(slurmdbd_conf(root, munge_socket, dbd_port, db_port))
    os.chmod(dbd_conf, 0o600)
    # USER: the executor plugin reads it to guess an account (unset in some CI containers)
    env = {**os.environ, "SLURM_CONF": str(conf), "USER": pwd.getpwuid(os.geteuid()).pw_name,
           "PATH": os.environ["PATH"] + ":/usr/sbin:/sbin"}
    cluster = SlurmCluster(root=root, env=env, cpus=cpus, real_memory_mb=real_memory_mb)
    procs = {}
    try:
        procs["munged"] = start(
            ["munged", "--foreground", "--force", f"--key-file={key}", f"--socket={munge_socket}",
             f"--pid-file={root}/run/munged.pid", f"--seed-file={root}/munge/munged.seed",
             f"--log-file={cluster.log('munged')}"], env, root / "log" / "munged.out")
        if not wait_until(munge_socket.exists, 15, procs):
            raise ClusterUnavailable("munged did not create its socket within 15 s:\n"
                                     + tail(cluster.log("munged")))
        cred = subprocess.run(["munge", "-S", str(munge_socket), "-n"], capture_output=True,
                              text=True, timeout=10)
        check = subprocess.run(["unmunge", "-S", str(munge_socket)], input=cred.stdout,
                               capture_output=True, text=True, timeout=10)
        if check.returncode != 0:
            raise ClusterUnavailable(f"munge credential round trip failed: {check.stderr}")
        init = subprocess.run(
            ["mariadb-install-db", "--no-defaults", f"--datadir={root}/db", "--user=root",
             "--auth-root-authentication-method=normal", "--skip-test-db"],
            capture_output=True, text=True, timeout=120)
        if init.returncode != 0:
            raise ClusterUnavailable(f"mariadb-install-db failed: {init.stderr[-2000:]}")
        procs["mariadbd"] = start(
            ["mariadbd", "--no-defaults", f"--datadir={root}/db", "--user=root",
             f"--socket={root}/run/mariadb.sock", f"--port={db_port}", "--bind-address=127.0.0.1",
             f"--pid-file={root}/run/mariadb.pid", f"--log-error={cluster.log('mariadbd')}"],
            env, root / "log" / "mariadbd.out")
        if not wait_until(lambda: port_open(db_port), 60, procs):
            raise ClusterUnavailable("MariaDB did not listen within 60 s:\n"
                                     + tail(cluster.log("mariadbd")))
        procs["slurmdbd"] = start(["slurmdbd", "-D"], env, root / "log" / "slurmdbd.out")
        if not wait_until(lambda: port_open(dbd_port), 60, procs):
            raise ClusterUnavailable("slurmdbd did not listen within 60 s:\n"
                                     + tail(cluster.log("slurmdbd")))
        add = cluster.run("sacctmgr", "-i", "add", "cluster", CLUSTER)
        if add.returncode != 0:
            raise ClusterUnavailable(f"sacctmgr add cluster {CLUSTER} failed: {add.stderr}")
        procs["slurmctld"] = start(["slurmctld", "-D", "-i", "-f", str(conf)], env,
                                   root / "log" / "slurmctld.out")
        procs["slurmd"] = start(["slurmd", "-D", "-N", NODE, "-f", str(conf)], env,
                                root / "log" / "slurmd.out")

        def node_idle():
            out = cluster.run("sinfo", "-h", "-N", "-n", NODE, "-o", "%t", timeout=10)
            return out.returncode == 0 and out.stdout.strip() == "idle"

        try:
            idle = wait_until(node_idle, idle_timeout_s, procs)
        except ClusterUnavailable as err:
            raise ClusterUnavailable(f"{err}:\n{tail(cluster.log('slurmctld'))}\n"
                                     f"{tail(cluster.log('slurmd'))}") from None
        if not idle:
            state = cluster.run("sinfo", "-h", "-N", "-o", "%N %t %E", timeout=10)
            raise ClusterUnavailable(
                f"node {NODE} not idle within {idle_timeout_s:.0f} s (sinfo: "
                f"{state.stdout.strip() or state.stderr.strip()}):\n"
                f"{tail(cluster.log('slurmd'))}")
        yield cluster
    finally:
        if "slurmctld" in procs and procs["slurmctld"].poll() is None:
            with contextlib.suppress(subprocess.TimeoutExpired):
                cluster.run("scancel", "--user", "root", timeout=10)
                wait_until(lambda: not cluster.run("squeue", "-h", timeout=10).stdout.strip(),
                           30, {})
        for name in reversed(list(procs)):
            stop(procs[name])
