"""The frames on disk: is a frame finished, which frames a folder holds."""

import os
import re

from .animation import Animation
from .common import die


def frame_complete(path: str) -> bool:
    """A cheap check of a frame already in the output folder. The task checked the frame in
    full before renaming it into place; this guards against later damage (a truncated copy)."""
    try:
        size = os.path.getsize(path)
    except OSError:
        return False
    if size == 0:
        return False
    if path.endswith(".png"):
        with open(path, "rb") as f:
            head = f.read(8)
            f.seek(max(0, size - 12))
            tail = f.read(12)
        return head == b"\x89PNG\r\n\x1a\n" and tail[4:8] == b"IEND"
    return True


def missing_frames(anim: Animation, out: str) -> list[int]:
    """The frames of anim that are not (yet) in the folder out."""
    return [f for f in anim.frames if not os.path.exists(os.path.join(out, anim.name(f)))]


def count_done(anim: Animation, out: str) -> int:
    return len(anim.frames) - len(missing_frames(anim, out))


FRAME_NAME = re.compile(r"(.*?)(\d+)\.(png|tga|jpg|ppm|bmp|exr|hdr)")


def pick_frames(names: list[str]) -> list[tuple[int, str]]:
    """[(frame number, name)] of the frame files among names, in frame order: of the names
    that end in a number and an image extension, those of the most common base, extension
    and number width (the frames, not a stray contact sheet)."""
    found = []
    for name in names:
        m = FRAME_NAME.fullmatch(name)
        if m:
            found.append((m.group(1), m.group(3), len(m.group(2)), int(m.group(2)), name))
    if not found:
        return []
    keys: dict[tuple[str, str, int], int] = {}
    for b, e, w, _, _ in found:
        keys[(b, e, w)] = keys.get((b, e, w), 0) + 1
    key = max(keys, key=lambda k: keys[k])
    return sorted((n, name) for b, e, w, n, name in found if (b, e, w) == key)


def frames_in(folder: str, anim: Animation | None = None) -> list[tuple[int, str]]:
    """[(frame number, path)] of the finished frames in folder, in frame order. A folder that
    does not exist, or cannot be listed, is a usage error (die)."""
    if anim is not None:
        return [(f, os.path.join(folder, anim.name(f))) for f in anim.frames
                if os.path.exists(os.path.join(folder, anim.name(f)))]
    if not os.path.isdir(folder):
        die(f"{folder}: " + ("is not a folder" if os.path.exists(folder) else "no such folder"))
    try:
        names = [n for n in os.listdir(folder) if os.path.isfile(os.path.join(folder, n))]
    except OSError as e:
        die(f"{folder}: cannot list the folder: {e.strerror}")
    return [(n, os.path.join(folder, name)) for n, name in pick_frames(names)]
