"""A private single-node Slurm for a test: munged, slurmctld and slurmd from
Debian's packages (slurm-wlm 22.05, munge), every file (config, key, sockets,
state, spool, logs, pid files) under one folder, daemons on 127.0.0.1 only and
on ports free at start, the node's CPUs from nproc. Jobs are logged by
jobcomp/filetxt (sacct would need slurmdbd). The daemons are stopped when the
context ends, however it ends, and at interpreter exit as a last resort."""
import atexit
import contextlib
import getpass
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

DAEMONS = ["munged", "slurmctld", "slurmd"]
CLIENTS = ["srun", "sinfo", "squeue", "scancel"]


# The daemons are in /usr/sbin, which a user's PATH often lacks.
SEARCH_PATH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/sbin", "/sbin"])


def program(name):
    return shutil.which(name, path=SEARCH_PATH)


def missing_programs():
    """The programs this needs that are not installed (empty: it can run)."""
    return [p for p in DAEMONS + CLIENTS if program(p) is None]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def slurm_conf(root, host, cpus, user):
    return "\n".join([
        "ClusterName=brdfibl-test",
        f"SlurmctldHost={host}(127.0.0.1)",
        f"SlurmUser={user}", f"SlurmdUser={user}",
        f"SlurmctldPort={free_port()}", f"SlurmdPort={free_port()}",
        # Daemons listen on the loopback address only, not on every interface.
        "CommunicationParameters=NoCtldInAddrAny,NoInAddrAny",
        "AuthType=auth/munge", "CredType=cred/munge", f"AuthInfo=socket={root}/munge/munge.socket",
        f"StateSaveLocation={root}/state", f"SlurmdSpoolDir={root}/spool",
        f"SlurmctldPidFile={root}/slurmctld.pid", f"SlurmdPidFile={root}/slurmd.pid",
        f"SlurmctldLogFile={root}/slurmctld.log", f"SlurmdLogFile={root}/slurmd.log",
        "SlurmctldDebug=info", "SlurmdDebug=info",
        # No cgroups: plain process tracking works in a container and as root.
        "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "MpiDefault=none",
        "SchedulerType=sched/builtin", "SelectType=select/cons_tres", "SelectTypeParameters=CR_CPU",
        "JobCompType=jobcomp/filetxt", f"JobCompLoc={root}/jobcomp.txt",
        "AccountingStorageType=accounting_storage/none", "JobAcctGatherType=jobacct_gather/none",
        "MailProg=/bin/true", "ReturnToService=2", "KillWait=5",
        f"NodeName=node0 NodeAddr=127.0.0.1 NodeHostname={host} CPUs={cpus} State=UNKNOWN",
        "PartitionName=local Nodes=node0 Default=YES MaxTime=INFINITE State=UP",
    ]) + "\n"


class PrivateSlurm:
    def __init__(self, root):
        self.root = Path(root)
        self.conf = self.root / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        self.procs = []

    def start(self):
        root = self.root
        for d in ["state", "spool", "munge"]:
            (root / d).mkdir(parents=True, exist_ok=True)
        (root / "munge").chmod(0o700)
        key = root / "munge" / "munge.key"
        key.write_bytes(secrets.token_bytes(1024))
        key.chmod(0o400)
        host = socket.gethostname().split(".")[0]
        self.conf.write_text(slurm_conf(root, host, os.cpu_count(), getpass.getuser()))
        # --force: munged refuses a socket folder under /tmp (sticky, world-writable
        # parents) and, as root, some key checks; -F and -D keep each daemon our child.
        self.spawn("munged", ["munged", "-F", "--force", "-S", f"{root}/munge/munge.socket",
                              f"--key-file={key}", f"--pid-file={root}/munge/munged.pid",
                              f"--seed-file={root}/munge/munged.seed", f"--log-file={root}/munge/munged.log"])
        self.wait_for(lambda: (root / "munge" / "munge.socket").exists(), "munged's socket")
        self.spawn("slurmctld", ["slurmctld", "-D", "-i", "-f", str(self.conf)])
        self.spawn("slurmd", ["slurmd", "-D", "-N", "node0", "-f", str(self.conf)])
        self.wait_for(lambda: self.node_state() in ("idle", "mixed", "allocated"), "node0 idle in sinfo")
        return self

    def spawn(self, name, argv):
        log = open(self.root / f"{name}.out", "w")
        self.procs.append((name, subprocess.Popen([program(argv[0])] + argv[1:], stdout=log, stderr=subprocess.STDOUT, env=self.env,
                                                  stdin=subprocess.DEVNULL)))
        log.close()

    def wait_for(self, ready, what, timeout=60):
        end = time.time() + timeout
        while not ready():
            for name, proc in self.procs:
                if proc.poll() is not None:
                    raise RuntimeError(f"{name} exited {proc.returncode} while waiting for {what}:\n{self.logs()}")
            if time.time() > end:
                raise RuntimeError(f"no {what} after {timeout} s:\n{self.logs()}")
            time.sleep(0.2)

    def node_state(self):
        proc = subprocess.run([program("sinfo"), "-h", "-n", "node0", "-o", "%T"], capture_output=True, text=True,
                              env=self.env, timeout=30)
        return proc.stdout.strip().rstrip("*") if proc.returncode == 0 else ""

    def logs(self):
        return "\n".join(f"--- {p.name}:\n{p.read_text(errors='replace')[-3000:]}"
                         for p in sorted(self.root.glob("*.out")) + sorted(self.root.glob("*.log")))

    def jobs(self):
        """Finished jobs from the job completion log: one dict of its KEY=VALUE fields each."""
        path = self.root / "jobcomp.txt"
        if not path.exists():
            return []
        return [dict(re.findall(r"(\w+)=(\S*)", line)) for line in path.read_text().splitlines() if line.strip()]

    def stop(self):
        """Stops every daemon: by its Popen, and by its pid file for one that forked
        anyway; slurmd and slurmctld first, munged last."""
        for name, proc in reversed(self.procs):
            pid_file = self.root / ("munge/munged.pid" if name == "munged" else f"{name}.pid")
            pids = {proc.pid}
            with contextlib.suppress(OSError, ValueError):
                pids.add(int(pid_file.read_text().split()[0]))
            for pid in pids:
                with contextlib.suppress(ProcessLookupError, PermissionError):
                    os.kill(pid, signal.SIGTERM)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        self.procs = []


@contextlib.contextmanager
def private_slurm(root):
    cluster = PrivateSlurm(root)
    atexit.register(cluster.stop)  # if the context's own exit never runs (an interpreter torn down)
    try:
        yield cluster.start()
    finally:
        cluster.stop()
        atexit.unregister(cluster.stop)
