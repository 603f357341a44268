"""qmap-farm: render a POV-Ray animation as a Slurm job array, frame by frame.

  qmap-farm render SCENE.pov [--frames A-B] [--size WxH] [--ini FILE] [--out DIR] [--chunk N]
                   [--sheet FILE] [--video FILE] [...] [-- POVRAY_OPTIONS...]
  qmap-farm contact-sheet DIR [-o FILE] [--columns N]
  qmap-farm video DIR [-o FILE] [--fps N]
  qmap-farm local-cluster start|stop|status|env [--state DIR]

`render` submits one array task per chunk of frames with sbatch, waits (printing how many
frames are done), and leaves every frame in one folder under the name a direct render of the
same .ini would give it. Each task renders a frame to a temporary folder beside the output,
checks that POV-Ray exited 0 and that the whole image decodes (`oiiotool --info --stats`),
and only then renames it into place: a file in the output folder is always a finished frame.
Rerunning renders only the frames that are missing; a failed frame is reported with its log.

It uses sbatch/squeue (and sacct or scontrol when they answer) from PATH, so it works on any
Slurm cluster whose nodes share the output folder. `local-cluster` brings up a single-node
cluster on localhost (own munged, private ports, all state in one folder): to render on one
machine without a Slurm installation, and for the tests. See tools/qmap-farm/README.md.
"""

import argparse
import os
import sys
from collections.abc import Sequence

from .common import PROG, die
from .local_cluster import cmd_local_cluster
from .media import make_sheet, make_video
from .render import cmd_render

try:
    from ._version import VERSION          # written by the build (tools/qmap-farm/CMakeLists.txt)
except ImportError:
    VERSION = "unknown (run from the source tree)"


def split_pov_args(argv: Sequence[str]) -> tuple[list[str], list[str]]:
    """(qmap-farm's arguments, POV-Ray's): those after the first "--" are POV-Ray's."""
    argv = list(argv)
    if "--" in argv:
        i = argv.index("--")
        return argv[:i], argv[i + 1:]
    return argv, []


class Parser(argparse.ArgumentParser):
    """argparse with GNU-style usage errors: "PROG: error: PROBLEM" and "Try 'PROG --help'.",
    not the usage text."""

    def error(self, message: str):  # type: ignore[override]
        print(f"{self.prog}: error: {message}\nTry '{self.prog} --help'.", file=sys.stderr)
        sys.exit(2)


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog=PROG, description=(__doc__ or "").split("\n\n")[0])
    ap.add_argument("--version", action="version", version=f"{PROG} (povray-qmap) {VERSION}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=Parser)

    r = sub.add_parser("render", help="render an animation on Slurm (options after -- go to POV-Ray)")
    r.add_argument("scene", help="the .pov file")
    r.add_argument("--frames", help="A-B: the frames to render (a subset when --ini sets the animation)")
    r.add_argument("--size", help="WxH image size (+W/+H)")
    r.add_argument("--ini", help="POV-Ray .ini that defines the animation and other options")
    r.add_argument("--out", help="folder for the frames (default ./SCENE-frames); shared by all nodes")
    r.add_argument("--chunk", type=int, default=1, help="frames per array task (default 1)")
    r.add_argument("--clock", help="C0,C1: clock range without an --ini (default 0,1)")
    r.add_argument("--povray", help="the povray-qmap binary (default: beside qmap-farm, then PATH)")
    r.add_argument("--cpus-per-task", type=int, default=1, help="CPUs and render threads per task")
    r.add_argument("--max-parallel", type=int, help="at most N array tasks at once (--array=...%%N)")
    r.add_argument("--partition", help="Slurm partition")
    r.add_argument("--time-limit", help="Slurm time limit per task (--time)")
    r.add_argument("--sbatch-arg", action="append", help="an extra sbatch option (repeatable)")
    r.add_argument("--slurm-conf", help="use this slurm.conf (sets SLURM_CONF)")
    r.add_argument("--timeout", type=float, default=3600, help="give up waiting after S seconds")
    r.add_argument("--no-wait", action="store_true", help="submit and return; rerun to wait")
    r.add_argument("--poll", type=float, default=2.0, help="seconds between progress checks")
    r.add_argument("--log-lines", type=int, default=15, help="lines of a failed frame's log to show")
    r.add_argument("--sheet", help="then write a contact sheet of the frames to FILE (oiiotool)")
    r.add_argument("--columns", type=int, help="contact sheet columns (default: about square)")
    r.add_argument("--video", help="then write a video of the frames to FILE (ffmpeg)")
    r.add_argument("--fps", type=float, default=24, help="video frame rate (default 24)")

    s = sub.add_parser("contact-sheet", help="a contact sheet of the frames in DIR (oiiotool)")
    s.add_argument("dir")
    s.add_argument("-o", "--output", default="contact_sheet.png")
    s.add_argument("--columns", type=int)

    v = sub.add_parser("video", help="a video of the frames in DIR (ffmpeg)")
    v.add_argument("dir")
    v.add_argument("-o", "--output", default="animation.mp4")
    v.add_argument("--fps", type=float, default=24)

    c = sub.add_parser("local-cluster", help="a single-node Slurm cluster on localhost")
    c.add_argument("action", choices=["start", "stop", "status", "env"])
    c.add_argument("--state", default=os.environ.get("QMAP_FARM_STATE", "/tmp/qmap-farm-cluster"),
                   help="folder for its key, sockets, pids, spool and logs "
                        "(default $QMAP_FARM_STATE or /tmp/qmap-farm-cluster)")
    c.add_argument("--cpus", type=int, default=min(2, os.cpu_count() or 1),
                   help="CPUs of the node (default 2)")
    return ap


def check_output(path: str) -> None:
    """The folder an output file goes to exists and is writable (before any work)."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        die(f"{path}: no such folder {folder}")
    if not os.access(folder, os.W_OK):
        die(f"{path}: cannot write in {folder}")


def main(argv: Sequence[str]) -> int:
    """The command line; a file the system refuses is a one-line error, never a traceback."""
    try:
        return run_command(argv)
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        die(f"{where}{e.strerror or e}")
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130


def run_command(argv: Sequence[str]) -> int:
    argv, pov_args = split_pov_args(argv)
    args = build_parser().parse_args(argv)
    if args.command == "render":
        return cmd_render(args, pov_args)
    if pov_args:
        die("options after -- are for render only")
    if args.command in ("contact-sheet", "video"):
        check_output(args.output)
    if args.command == "contact-sheet":
        return make_sheet(args.dir, args.output, args.columns)
    if args.command == "video":
        return make_video(args.dir, args.output, args.fps)
    return cmd_local_cluster(args)
