"""The contact sheet (oiiotool --mosaic) and the video (ffmpeg) of a folder of frames."""

import math
import os
import shutil
import sys

from .animation import Animation
from .common import EXIT_MEDIA, EXIT_OK, FARM_DIR, PROG, die, run, say
from .frames import frames_in


def find_oiiotool() -> str:
    tool = shutil.which("oiiotool")
    if not tool:
        die("oiiotool not found (Debian package openimageio-tools)")
    return tool


def sheet_grid(count: int, columns: int | None) -> tuple[int, int]:
    """(columns, rows) of a contact sheet of count frames: --columns, else about square."""
    cols = columns or math.ceil(math.sqrt(count))
    return cols, math.ceil(count / cols)


def sheet_command(oiiotool: str, frames: list[tuple[int, str]], cols: int, rows: int,
                  output: str) -> list[str]:
    """oiiotool's command line: each frame labelled with its number, then the mosaic."""
    cmd = [oiiotool]
    for n, path in frames:
        cmd += [path, "--text:x=3:y=13:size=12:font=DejaVuSans:color=1,0,0", str(n)]
    return cmd + ["--mosaic:pad=2", f"{cols}x{rows}", "-o", os.path.abspath(output)]


def make_sheet(folder: str, output: str, columns: int | None,
               anim: Animation | None = None) -> int:
    frames = frames_in(folder, anim)
    if not frames:
        die(f"{folder}: no frames to put on a contact sheet")
    oiiotool = find_oiiotool()
    cols, rows = sheet_grid(len(frames), columns)
    rc, _, err = run(sheet_command(oiiotool, frames, cols, rows, output), timeout=300)
    if rc != 0:
        die(f"oiiotool failed making the contact sheet: {err.strip()}", EXIT_MEDIA)
    say(f"contact sheet of {len(frames)} frames ({cols}x{rows}) -> {output}")
    return EXIT_OK


def concat_list(frames: list[tuple[int, str]], fps: float) -> str:
    """The input of ffmpeg's concat demuxer, which takes any list of files, whatever their
    numbering: each frame shown for 1/fps s."""
    return "".join(f"file '{path}'\nduration {1.0 / fps}\n" for _, path in frames)


def check_fps(fps: float) -> None:
    if not fps > 0 or fps == float("inf"):
        die(f"--fps {fps:g}: must be a number of frames per second above 0")


def make_video(folder: str, output: str, fps: float, anim: Animation | None = None) -> int:
    check_fps(fps)
    frames = frames_in(folder, anim)     # a missing folder or no frames: a usage error first
    if not frames:
        die(f"{folder}: no frames to make a video of")
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        print(f"{PROG}: ffmpeg is not installed (Debian package ffmpeg): no video made. "
              f"The frames are in {folder}.", file=sys.stderr, flush=True)
        return EXIT_MEDIA
    lst = os.path.join(folder, FARM_DIR, "video-frames.txt")
    os.makedirs(os.path.dirname(lst), exist_ok=True)
    with open(lst, "w") as f:
        f.write(concat_list(frames, fps))
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i", lst,
           "-vf", f"fps={fps},pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
           os.path.abspath(output)]
    rc, _, err = run(cmd, timeout=600)
    if rc != 0:
        die(f"ffmpeg failed: {err.strip()}", EXIT_MEDIA)
    say(f"video of {len(frames)} frames at {fps} fps -> {output}")
    return EXIT_OK
