"""`qmap-farm render`: submit the missing frames as a Slurm job array, wait while showing
progress, and report every frame that failed with its cause and its log."""

import argparse
import os
import re
import shutil
import time
from collections.abc import Mapping, Sequence

from . import slurm
from .animation import Animation, check_pov_args, parse_clock, parse_frames, parse_size
from .common import (EXIT_FAILED_FRAMES, EXIT_OK, EXIT_SLURM, FARM_DIR, die, say)
from .frames import count_done, frame_complete, missing_frames
from .media import check_fps, find_oiiotool, make_sheet, make_video

# the folder of the qmap-farm entry point (and of this package): povray-qmap is looked for there
TOOL_DIR = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))


def chunked(frames: Sequence[int], size: int) -> list[list[int]]:
    """frames in consecutive chunks of `size` (the last may be shorter): one per array task."""
    return [list(frames[i:i + size]) for i in range(0, len(frames), size)]


def find_povray(given: str | None) -> str:
    """The first of --povray, $QMAP_FARM_POVRAY, a povray-qmap beside qmap-farm, PATH."""
    povray = given or os.environ.get("QMAP_FARM_POVRAY")
    if not povray:
        beside = os.path.join(TOOL_DIR, "povray-qmap")
        povray = beside if os.access(beside, os.X_OK) else shutil.which("povray-qmap")
    if not povray or not os.access(povray, os.X_OK):
        die("povray-qmap not found: give --povray PATH (or set QMAP_FARM_POVRAY)")
    return os.path.abspath(povray)


def failure_reason(status: str) -> str:
    """Why a frame is missing, from its status file (`queued`, `running ...`, `failed: ...`):
    a frame whose task never gave a verdict was killed, cancelled or timed out."""
    if status.startswith("running") or status == "queued":
        return "its task ended before the frame was finished (killed, cancelled or timed out)"
    return status


def status_task(status: str) -> tuple[str, str] | None:
    """(JOB_TASK, TASK) named in a status file's text ("... task 95_8 ..."), else None."""
    m = re.search(r"task (\d+_(\d+))", status)
    return (m.group(1), m.group(2)) if m else None


def cmd_render(args: argparse.Namespace, pov_args: list[str]) -> int:
    scene = os.path.abspath(args.scene)
    if not os.path.isfile(scene):
        die(f"{args.scene}: no such scene file")
    ini = os.path.abspath(args.ini) if args.ini else None
    if ini and not os.path.isfile(ini):
        die(f"{args.ini}: no such .ini file")
    check_pov_args(pov_args)
    frames = parse_frames(args.frames) if args.frames else None
    clock = parse_clock(args.clock) if args.clock else None
    anim = Animation(scene, ini, frames, clock)
    anim.apply_pov_args(pov_args)
    size = parse_size(args.size) if args.size else None
    if args.chunk < 1:
        die("--chunk must be at least 1")
    if args.video:
        check_fps(args.fps)
    if args.video and not shutil.which("ffmpeg"):
        die("--video: ffmpeg is not installed (Debian package ffmpeg); nothing rendered")
    povray = find_povray(args.povray)
    oiiotool = find_oiiotool()
    template = slurm.load_task_template()
    env = slurm.slurm_env(args)
    # Without a configuration Slurm's clients fall back to a DNS SRV look-up: never that.
    conf = env.get("SLURM_CONF") or "/etc/slurm/slurm.conf"
    if not os.path.isfile(conf):
        die(f"no Slurm configuration ({conf} does not exist): set SLURM_CONF, give --slurm-conf, "
            'or start a test cluster: eval "$(qmap-farm local-cluster start)"')

    out = os.path.abspath(args.out or f"{os.path.splitext(os.path.basename(scene))[0]}-frames")
    farm = os.path.join(out, FARM_DIR)
    for sub in ("logs", "status", "tmp", "jobs", "rejected"):
        os.makedirs(os.path.join(farm, sub), exist_ok=True)

    # A job of an earlier run that is still queued or running: wait for it, submit nothing.
    job = None
    job_file = os.path.join(farm, "job")
    if os.path.isfile(job_file):
        with open(job_file) as fh:
            old = fh.read().strip()
        active = slurm.job_active_tasks(old, env) if old else {}
        if active:
            job = old
            say(f"job {job} of an earlier run is still active ({len(active)} tasks): waiting for it")

    if job is None:
        todo = []
        for f in anim.frames:
            path = os.path.join(out, anim.name(f))
            if os.path.exists(path) and not frame_complete(path):
                os.replace(path, os.path.join(farm, "rejected", anim.name(f)))
                say(f"frame {f}: {anim.name(f)} is damaged; moved to {FARM_DIR}/rejected/, "
                    "rendering it again")
            if not os.path.exists(path):
                todo.append(f)
        have = len(anim.frames) - len(todo)
        if not todo:
            say(f"all {len(anim.frames)} frames are already in {out}")
        else:
            if have:
                say(f"{have} of {len(anim.frames)} frames already in {out}; "
                    f"rendering the {len(todo)} missing")
            job = submit(args, anim, scene, ini, size, pov_args, povray, oiiotool, template,
                         out, farm, todo, env)
            with open(job_file, "w") as fh:
                fh.write(job + "\n")

    if job is not None and args.no_wait:
        say(f"not waiting (--no-wait): run the same command again to wait for job {job}, "
            "collect its frames and render what is missing")
        return EXIT_OK
    if job is not None:
        rc = wait_and_report(args, anim, out, farm, job, env)
        if rc != 0:
            return rc
    if args.sheet:
        rc = make_sheet(out, args.sheet, args.columns, anim)
        if rc:
            return rc
    if args.video:
        rc = make_video(out, args.video, args.fps, anim)
        if rc:
            return rc
    return EXIT_OK


def submit(args: argparse.Namespace, anim: Animation, scene: str, ini: str | None,
           size: tuple[int, int] | None, pov_args: list[str], povray: str, oiiotool: str,
           template: str, out: str, farm: str, todo: list[int],
           env: Mapping[str, str]) -> str:
    """Writes the chunk list and the task script of the frames todo and submits them as one
    array job; returns its id."""
    chunks = chunked(todo, args.chunk)
    stamp = time.strftime("%Y%m%d-%H%M%S") + f"-{os.getpid()}"
    chunk_file = os.path.join(farm, "jobs", f"chunks-{stamp}.txt")
    with open(chunk_file, "w") as f:
        for c in chunks:
            f.write(" ".join(str(x) for x in c) + "\n")
    base_args = ([ini] if ini else []) + [f"+I{scene}", "-D"] + anim.pass_opts + list(pov_args)
    if size:
        base_args += [f"+W{size[0]}", f"+H{size[1]}"]
    task = os.path.join(farm, "jobs", f"task-{stamp}.sh")
    slurm.write_task_script(task, template, {
        "OUT": out, "FARM": farm, "CHUNKS": chunk_file, "POVRAY": povray, "OIIOTOOL": oiiotool,
        "SCENE_DIR": os.path.dirname(scene), "POV_ARGS": base_args, "BASE": anim.base,
        "EXT": anim.ext, "DIGITS": anim.digits,
        "WIDTH": size[0] if size else 0, "HEIGHT": size[1] if size else 0,
    })
    for f in todo:        # a frame of this submission has no verdict until its task gives one
        st = os.path.join(farm, "status", f"frame-{f}")
        with open(st, "w") as fh:
            fh.write("queued\n")
    cmd = slurm.sbatch_command(task, len(chunks), f"qmap-farm-{anim.base.rstrip('_') or 'frames'}",
                               farm, args.cpus_per_task, args.max_parallel, args.partition,
                               args.time_limit, args.sbatch_arg or [])
    job = slurm.sbatch(cmd, env)
    say(f"submitted job {job}: {len(todo)} frames in {len(chunks)} array tasks "
        f"(chunk {args.chunk}) -> {out}")
    return job


def wait_and_report(args: argparse.Namespace, anim: Animation, out: str, farm: str, job: str,
                    env: Mapping[str, str]) -> int:
    """Waits (bounded by --timeout, in polls of --poll seconds) until Slurm lists no task of
    job any more, then reports the frames that are missing. Returns the exit status."""
    total = len(anim.frames)
    deadline = time.monotonic() + args.timeout
    max_polls = int(args.timeout / args.poll) + 2
    last, last_print, unknown = None, 0.0, 0
    for _ in range(max_polls):
        active = slurm.job_active_tasks(job, env)
        done = count_done(anim, out)
        if active is None:
            unknown += 1
            if unknown > 10:
                die(f"squeue does not answer about job {job}; frames so far: {done}/{total}",
                    EXIT_SLURM)
        else:
            unknown = 0
        queued = sum(1 for s in (active or {}).values()
                     if s in ("PENDING", "REQUEUED", "SUSPENDED"))
        running = len(active or {}) - queued
        now = time.monotonic()
        line = f"{done}/{total} frames done (job {job}: {running} tasks running, {queued} queued)"
        if line != last or now - last_print > 30:
            say(line)
            last, last_print = line, now
        if active == {}:
            break
        if now > deadline:
            say(f"timed out after {args.timeout:g} s; job {job} is still active. Rerun the same "
                "command to wait for it again, or scancel it.")
            return EXIT_SLURM
        time.sleep(args.poll)

    missing = missing_frames(anim, out)
    if not missing:
        say(f"all {total} frames done in {out}")
        return EXIT_OK
    states = slurm.job_final_states(job, env)
    say(f"{len(missing)} of {total} frames FAILED (job {job}):")
    for f in missing:
        st_file = os.path.join(farm, "status", f"frame-{f}")
        if os.path.isfile(st_file):
            with open(st_file) as fh:
                status = fh.read().strip()
        else:
            status = "no status"
        task = status_task(status)
        slurm_state = states.get(task[1]) if task else None
        log = os.path.join(farm, "logs", f"frame-{f}.log")
        say(f"  frame {f} ({anim.name(f)}): {failure_reason(status)}"
            + (f"; Slurm: {slurm_state}" if slurm_state else "")
            + (f"\n    log: {log}" if os.path.isfile(log) else "\n    (no log: the task never started it)"))
        if os.path.isfile(log):
            with open(log, errors="replace") as fh:
                tail = fh.read().splitlines()[-args.log_lines:]
            for t in tail:
                print(f"    | {t}")
        if task:
            slog = os.path.join(farm, "logs", f"slurm-{task[0]}.out")
            if os.path.isfile(slog) and os.path.getsize(slog):
                print(f"    Slurm output: {slog}")
    say("rerun the same command to render the missing frames")
    return EXIT_FAILED_FRAMES
