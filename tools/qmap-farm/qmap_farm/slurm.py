"""Slurm: the task script every array task runs, sbatch, and what squeue, sacct and
scontrol say about a job. Only the clients on PATH are used (any Slurm cluster whose nodes
share the output folder)."""

import argparse
import os
import re
import shlex
from collections.abc import Mapping, Sequence

from .common import EXIT_SLURM, EXIT_USAGE, die, run

TASK_TEMPLATE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "task.sh")
PLACEHOLDER = re.compile(r"@([A-Z_]+)@")
# squeue states of a task that is still pending or running
ACTIVE_STATES = ("PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "REQUEUED", "RESIZING",
                 "SUSPENDED")

TaskValue = str | int | list[str]


# ---------------------------------------------------------------------------------------------
# The task script (one per submission, run by every array task)
# ---------------------------------------------------------------------------------------------

def load_task_template(path: str = TASK_TEMPLATE) -> str:
    """The text of task.sh, read at run time (it is installed beside this module)."""
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        die(f"{path}: cannot read the task script template: {e.strerror}", EXIT_USAGE)


def fill_task_script(template: str, values: Mapping[str, TaskValue]) -> str:
    """The template with each @KEY@ replaced by values[KEY], quoted for bash (a list becomes
    space-separated quoted words, for an array). Every placeholder needs a value and every
    value a placeholder (ValueError otherwise: a mismatch is a bug in qmap-farm)."""
    wanted = set(PLACEHOLDER.findall(template))
    if wanted != set(values):
        raise ValueError(f"task script placeholders without a value: "
                         f"{sorted(wanted - set(values))}; values without a placeholder: "
                         f"{sorted(set(values) - wanted)}")
    text = template
    for key, value in values.items():
        if isinstance(value, list):
            quoted = " ".join(shlex.quote(v) for v in value)
        else:
            quoted = shlex.quote(str(value))
        text = text.replace(f"@{key}@", quoted)
    return text


def write_task_script(path: str, template: str, values: Mapping[str, TaskValue]) -> None:
    text = fill_task_script(template, values)
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, 0o755)


# ---------------------------------------------------------------------------------------------
# sbatch
# ---------------------------------------------------------------------------------------------

def slurm_env(args: argparse.Namespace) -> dict[str, str]:
    env = dict(os.environ)
    if getattr(args, "slurm_conf", None):
        env["SLURM_CONF"] = os.path.abspath(args.slurm_conf)
    return env


def sbatch_command(task: str, tasks: int, job_name: str, farm: str, cpus_per_task: int,
                   max_parallel: int | None = None, partition: str | None = None,
                   time_limit: str | None = None,
                   extra: Sequence[str] = ()) -> list[str]:
    """The sbatch command line of an array of `tasks` tasks running the script task."""
    array = f"0-{tasks - 1}" + (f"%{max_parallel}" if max_parallel else "")
    cmd = ["sbatch", "--parsable", f"--array={array}", f"--job-name={job_name}",
           f"--cpus-per-task={cpus_per_task}", "--ntasks=1",
           f"--output={os.path.join(farm, 'logs', 'slurm-%A_%a.out')}", f"--chdir={farm}"]
    if partition:
        cmd.append(f"--partition={partition}")
    if time_limit:
        cmd.append(f"--time={time_limit}")
    return cmd + list(extra) + [task]


def parse_sbatch_job(stdout: str) -> str | None:
    """The job id that `sbatch --parsable` printed ("123" or "123;cluster"), else None."""
    job = stdout.strip().split(";")[0]
    return job if job.isdigit() else None


def sbatch(cmd: Sequence[str], env: Mapping[str, str]) -> str:
    """Runs sbatch; returns the job id, or dies (exit 3)."""
    rc, stdout, stderr = run(cmd, env=env, timeout=120)
    if rc != 0:
        die(f"sbatch failed (status {rc}): {stderr.strip() or stdout.strip()}", EXIT_SLURM)
    job = parse_sbatch_job(stdout)
    if job is None:
        die(f"sbatch printed no job id: {stdout!r}", EXIT_SLURM)
    return job


# ---------------------------------------------------------------------------------------------
# What Slurm says about a job
# ---------------------------------------------------------------------------------------------

def parse_squeue(out: str) -> dict[str, str]:
    """{task id: state} of the still active tasks in `squeue -h -r -o "%K %T"` output."""
    tasks = {}
    for line in out.split("\n"):
        parts = line.split()
        if len(parts) == 2 and parts[1] in ACTIVE_STATES:
            tasks[parts[0]] = parts[1]
    return tasks


def job_active_tasks(job: str, env: Mapping[str, str]) -> dict[str, str] | None:
    """{task id: state} of the array's tasks that Slurm still lists as pending or running;
    None when squeue cannot be asked."""
    rc, out, err = run(["squeue", "-h", "-r", "-j", job, "-o", "%K %T"], env=env, timeout=30)
    if rc != 0:
        if "Invalid job id" in err:
            return {}
        return None
    return parse_squeue(out)


def parse_sacct(out: str) -> dict[str, str]:
    """{task id: 'STATE exit CODE'} from `sacct -n -P -X -o JobID,State,ExitCode` output."""
    states = {}
    for line in out.split("\n"):
        parts = line.split("|")
        if len(parts) == 3 and "_" in parts[0]:
            states[parts[0].split("_", 1)[1]] = f"{parts[1]} exit {parts[2]}"
    return states


def parse_scontrol(out: str) -> dict[str, str]:
    """{task id: 'STATE exit CODE'} from `scontrol -o show job` output."""
    states = {}
    for line in out.split("\n"):
        t = re.search(r"\bArrayTaskId=(\d+)\b", line)
        s = re.search(r"\bJobState=(\S+)", line)
        e = re.search(r"\bExitCode=(\S+)", line)
        if t and s:
            states[t.group(1)] = f"{s.group(1)} exit {e.group(1) if e else '?'}"
    return states


def job_final_states(job: str, env: Mapping[str, str]) -> dict[str, str]:
    """{task id: 'STATE exit'} from sacct, or else scontrol; {} when neither answers."""
    rc, out, _ = run(["sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State,ExitCode"],
                     env=env, timeout=30)
    states = parse_sacct(out) if rc == 0 else {}
    if states:
        return states
    rc, out, _ = run(["scontrol", "-o", "show", "job", job], env=env, timeout=30)
    return parse_scontrol(out) if rc == 0 else {}
