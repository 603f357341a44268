"""Messages, exit codes and running a program: what every part of qmap-farm uses."""

import subprocess
import sys
from collections.abc import Mapping, Sequence
from typing import NoReturn

PROG = "qmap-farm"
FARM_DIR = ".qmap-farm"          # inside the output folder: scripts, logs, status, temp frames

# Exit codes (tools/qmap-farm/README.md, "Exit status")
EXIT_OK = 0
EXIT_FAILED_FRAMES = 1           # some frames failed (render); no cluster (local-cluster status)
EXIT_USAGE = 2                   # a usage error, or --video without ffmpeg
EXIT_SLURM = 3                   # sbatch failed, squeue stopped answering, --timeout ran out
EXIT_MEDIA = 4                   # the contact sheet or the video failed


def say(msg: str, err: bool = False) -> None:
    print(f"{PROG}: {msg}", file=sys.stderr if err else sys.stdout, flush=True)


def die(msg: str, code: int = EXIT_USAGE) -> NoReturn:
    print(f"{PROG}: error: {msg}", file=sys.stderr, flush=True)
    sys.exit(code)


def run(cmd: Sequence[str], env: Mapping[str, str] | None = None,
        timeout: float = 60) -> tuple[int, str, str]:
    """Runs cmd; returns (rc, stdout, stderr). A missing program or a time-out is rc 127/124."""
    try:
        p = subprocess.run(list(cmd), capture_output=True, text=True, env=env, timeout=timeout)
        return p.returncode, p.stdout, p.stderr
    except FileNotFoundError:
        return 127, "", f"{cmd[0]}: not found"
    except subprocess.TimeoutExpired:
        return 124, "", f"{cmd[0]}: timed out after {timeout} s"
