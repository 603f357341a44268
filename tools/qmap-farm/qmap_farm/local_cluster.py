"""`qmap-farm local-cluster start|stop|status|env`: a single-node Slurm cluster on localhost,
with its own munged and private ports, all its state in one folder (--state). For trying
qmap-farm, or using it, on one machine without a Slurm installation; the farm tests
(tests/farm) run on it too. Needs root and Debian's slurm-wlm and munge."""

import argparse
import os
import shlex
import shutil
import signal
import socket
import sys
import time
from collections.abc import Callable
from typing import NoReturn

from .common import EXIT_OK, EXIT_SLURM, PROG, die, run, say

MUNGED = "/usr/sbin/munged"
SLURMCTLD = "/usr/sbin/slurmctld"
SLURMD = "/usr/sbin/slurmd"
NODE = "qmapfarm"
DAEMONS = ("slurmd", "slurmctld", "munged")      # stop order
MARK = "QMAP_FARM_CLUSTER"     # in the environment of every process of a cluster: its state


def state_paths(state: str) -> dict[str, str]:
    return {
        "conf": os.path.join(state, "slurm.conf"),
        "key": os.path.join(state, "munge", "munge.key"),
        "socket": os.path.join(state, "munge", "munge.socket.2"),
        "munged.pid": os.path.join(state, "munge", "munged.pid"),
        "slurmctld.pid": os.path.join(state, "slurmctld.pid"),
        "slurmd.pid": os.path.join(state, "slurmd.pid"),
        "log": os.path.join(state, "log"),
    }


def free_ports(n: int) -> list[int]:
    socks, ports = [], []
    for _ in range(n):
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        s.bind(("127.0.0.1", 0))
        socks.append(s)
        ports.append(s.getsockname()[1])
    for s in socks:
        s.close()
    return ports


def slurm_conf_text(state: str, p: dict[str, str], ctld_port: int, slurmd_port: int,
                    cpus: int) -> str:
    return f"""# Single-node Slurm cluster on localhost, written by qmap-farm local-cluster start.
ClusterName=qmapfarm
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={p['socket']}
CredType=cred/munge
StateSaveLocation={state}/slurmctld
SlurmdSpoolDir={state}/slurmd
SlurmctldPidFile={p['slurmctld.pid']}
SlurmdPidFile={p['slurmd.pid']}
SlurmctldLogFile={p['log']}/slurmctld.log
SlurmdLogFile={p['log']}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MaxArraySize=100001
MinJobAge=600
KillWait=5
SlurmctldTimeout=60
SlurmdTimeout=60
InactiveLimit=0
NodeName={NODE} NodeHostname=localhost NodeAddr=127.0.0.1 CPUs={cpus} RealMemory=1000 State=UNKNOWN
PartitionName=farm Nodes={NODE} Default=YES MaxTime=INFINITE State=UP
"""


def read_pid(path: str) -> int | None:
    try:
        with open(path) as f:
            return int(f.read().strip())
    except (OSError, ValueError):
        return None


def pid_is(pid: int | None, program: str) -> bool:
    """True when pid is alive and runs program (guards against a reused pid)."""
    if not pid:
        return False
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            argv0 = f.read().split(b"\0")[0].decode(errors="replace")
        with open(f"/proc/{pid}/stat") as f:
            if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                return False
    except OSError:
        return False
    return os.path.basename(argv0) == program or argv0.endswith("/" + program)


def marked_processes(state: str) -> list[tuple[int, str]]:
    """Processes of this cluster: those carrying its mark in their environment (the daemons
    and the slurmstepd they start) and all their descendants (job scripts, povray)."""
    mark = f"{MARK}={os.path.abspath(state)}".encode()
    parent: dict[int, int] = {}
    marked: set[int] = set()
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        pid = int(entry)
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if fields[0] == "Z":
                continue
            parent[pid] = int(fields[1])
            with open(f"/proc/{pid}/environ", "rb") as f:
                if mark in f.read().split(b"\0"):
                    marked.add(pid)
        except (OSError, IndexError, ValueError):
            continue
    found = set(marked)
    for _ in range(64):                      # descendants, a bounded number of generations
        more = {pid for pid, ppid in parent.items() if ppid in found and pid not in found}
        if not more:
            break
        found |= more
    result = []
    for pid in sorted(found):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as c:
                result.append((pid, c.read().replace(b"\0", b" ").decode(errors="replace").strip()))
        except OSError:
            continue
    return result


def wait_for(check: Callable[[], bool], seconds: float, step: float = 0.25) -> bool:
    """Polls check() until it is true, at most `seconds` long (a bounded loop)."""
    for _ in range(int(seconds / step) + 1):
        if check():
            return True
        time.sleep(step)
    return check()


def cluster_env(state: str) -> dict[str, str]:
    env = dict(os.environ)
    env["SLURM_CONF"] = state_paths(state)["conf"]
    env[MARK] = os.path.abspath(state)
    return env


def cluster_status(state: str, quiet: bool = False) -> dict[str, bool]:
    p = state_paths(state)
    alive = {d: pid_is(read_pid(p[f"{d}.pid"]), d) for d in DAEMONS}
    if not quiet:
        for d in reversed(DAEMONS):
            pid = read_pid(p[f"{d}.pid"])
            print(f"{d:10s} {'running, pid ' + str(pid) if alive[d] else 'not running'}")
    return alive


def node_idle(env: dict[str, str]) -> bool:
    rc, out, _ = run(["sinfo", "-h", "-n", NODE, "-o", "%T"], env=env, timeout=15)
    return rc == 0 and out.strip().rstrip("*") in ("idle", "mixed", "allocated")


def cmd_local_cluster(args: argparse.Namespace) -> int:
    state = os.path.abspath(args.state)
    p = state_paths(state)
    if args.action == "env":
        print(f"export SLURM_CONF={shlex.quote(p['conf'])}")
        return EXIT_OK
    if args.action == "status":
        if not os.path.isfile(p["conf"]):
            say(f"no local cluster in {state}")
            return 1
        alive = cluster_status(state)
        if all(alive.values()):
            rc, out, _ = run(["sinfo", "-N", "-o", "%N %T %c"], env=cluster_env(state), timeout=15)
            print(out.strip())
            print(f"export SLURM_CONF={shlex.quote(p['conf'])}")
            return EXIT_OK
        return 1
    if args.action == "stop":
        return cluster_stop(state)
    return cluster_start(state, args.cpus)


def cluster_start(state: str, cpus: int) -> int:
    if os.geteuid() != 0:
        die("local-cluster start runs munged, slurmctld and slurmd as root: run it as root")
    for prog in (MUNGED, SLURMCTLD, SLURMD):
        if not os.access(prog, os.X_OK):
            die(f"{prog} not found: apt-get install slurm-wlm munge")
    p = state_paths(state)
    marker = os.path.join(state, ".qmap-farm-cluster")
    if os.path.isdir(state) and os.listdir(state) and not os.path.isfile(marker):
        die(f"{state} is not empty and holds no qmap-farm cluster: pick another --state")
    if os.path.isfile(p["conf"]):
        alive = cluster_status(state, quiet=True)
        if all(alive.values()) and node_idle(cluster_env(state)):
            say(f"the local cluster in {state} is already running", err=True)
            print(f"export SLURM_CONF={shlex.quote(p['conf'])}")
            return EXIT_OK
        if any(alive.values()):
            say(f"stopping what is left of an earlier local cluster in {state}", err=True)
            if cluster_stop(state, quiet=True) != 0:
                die(f"cannot stop the earlier cluster in {state}", EXIT_SLURM)
    # a fresh start: no job of an earlier cluster is recovered
    for sub in ("slurmctld", "slurmd", "log"):
        shutil.rmtree(os.path.join(state, sub), ignore_errors=True)
    if len(p["socket"]) > 100:
        die(f"state folder {state} is too long a path for munge's socket: pick a shorter one")
    for sub in ("munge", "log", "slurmctld", "slurmd"):
        os.makedirs(os.path.join(state, sub), exist_ok=True)
    os.chmod(state, 0o755)
    with open(marker, "w") as f:
        f.write("state folder of a qmap-farm local cluster\n")
    os.chmod(os.path.join(state, "munge"), 0o700)
    with open(p["key"], "wb") as fb:
        fb.write(os.urandom(1024))
    os.chmod(p["key"], 0o600)
    ctld_port, slurmd_port = free_ports(2)
    with open(p["conf"], "w") as f:
        f.write(slurm_conf_text(state, p, ctld_port, slurmd_port, cpus))
    env = cluster_env(state)
    log = p["log"]

    def fail(what: str, logfile: str) -> NoReturn:
        tail = ""
        if os.path.isfile(logfile):
            with open(logfile, errors="replace") as fh:
                tail = "\n".join(fh.read().splitlines()[-15:])
        cluster_stop(state, quiet=True)
        die(f"{what}\n{tail}", EXIT_SLURM)

    rc, _, err = run([MUNGED, "--force", f"--socket={p['socket']}", f"--key-file={p['key']}",
                      f"--pid-file={p['munged.pid']}", f"--log-file={log}/munged.log",
                      f"--seed-file={state}/munge/munged.seed"], env=env, timeout=30)
    if rc != 0 or not wait_for(lambda: os.path.exists(p["socket"]), 15):
        fail(f"munged did not start: {err.strip()}", f"{log}/munged.log")
    rc, _, err = run([SLURMCTLD, "-f", p["conf"]], env=env, timeout=60)
    if rc != 0 or not wait_for(
            lambda: run(["scontrol", "ping"], env=env, timeout=10)[1].find("UP") >= 0, 30, 0.5):
        fail(f"slurmctld did not start: {err.strip()}", f"{log}/slurmctld.log")
    rc, _, err = run([SLURMD, "-f", p["conf"], "-N", NODE], env=env, timeout=60)
    if rc != 0 or not wait_for(lambda: node_idle(env), 60, 0.5):
        fail(f"slurmd did not register node {NODE}: {err.strip()}", f"{log}/slurmd.log")
    say(f"local Slurm cluster up in {state}: node {NODE} ({cpus} CPUs), slurmctld on "
        f"127.0.0.1:{ctld_port}, slurmd on :{slurmd_port}", err=True)
    print(f"export SLURM_CONF={shlex.quote(p['conf'])}")
    return EXIT_OK


def cluster_stop(state: str, quiet: bool = False) -> int:
    p = state_paths(state)
    if not os.path.isdir(state):
        if not quiet:
            say(f"no local cluster in {state}")
        return EXIT_OK
    env = cluster_env(state)
    alive = cluster_status(state, quiet=True)
    if alive["slurmctld"] and os.path.isfile(p["conf"]):
        # cancel every job so that slurmd ends their steps; wait a bounded while
        run(["scancel", "--full", "--quiet", "--user=root"], env=env, timeout=30)
        wait_for(lambda: run(["squeue", "-h", "-t", "PD,R,CG"], env=env, timeout=10)[1].strip()
                 == "", 15, 0.5)
    for d in DAEMONS:
        pid = read_pid(p[f"{d}.pid"])
        if pid is not None and pid_is(pid, d):
            os.kill(pid, signal.SIGTERM)
            if not wait_for(lambda: not pid_is(pid, d), 15):
                os.kill(pid, signal.SIGKILL)
                wait_for(lambda: not pid_is(pid, d), 5)
    # whatever is left of what the daemons started (slurmstepd and its children)
    for attempt in range(3):
        left = marked_processes(state)
        if not left:
            break
        for pid, _ in left:
            try:
                os.kill(pid, signal.SIGTERM if attempt == 0 else signal.SIGKILL)
            except OSError:
                pass
        wait_for(lambda: not marked_processes(state), 5)
    still: list[tuple[int | None, str]] = []
    still += marked_processes(state)
    still += [(read_pid(p[f"{d}.pid"]), d) for d in DAEMONS if pid_is(read_pid(p[f"{d}.pid"]), d)]
    if still:
        for spid, cmd in still:
            print(f"{PROG}: still running: pid {spid}: {cmd}", file=sys.stderr)
        return 1
    if not quiet:
        say(f"local cluster in {state} stopped; no daemon of it is left")
    return EXIT_OK
