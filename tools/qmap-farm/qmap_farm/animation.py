"""Animation options, as POV-Ray's frontend/animationprocessing.cpp computes them: the frame
range, the clock, the frame-number width and the file names of one animation; the .ini
reading and the --frames/--size/--clock parsing behind them. Bad input ends in die()."""

import os
import re
from collections.abc import Iterable, Sequence

from .common import die

EXT_BY_TYPE: dict[str, str] = {"T": ".tga", "C": ".tga", "N": ".png", "J": ".jpg", "P": ".ppm",
                               "B": ".bmp", "E": ".exr", "H": ".hdr"}
# POV-Ray options that qmap-farm sets itself and that must not come through "--".
RESERVED_OPTS = re.compile(r"^([+-](O|SF|EF|KFI|KFF|KI|KF|KC|I)|-F)", re.I)
RESERVED_INI = re.compile(r"^(output_file_name|output_file_type|subset_start_frame|"
                          r"subset_end_frame|initial_frame|final_frame|initial_clock|"
                          r"final_clock|cyclic_animation|input_file_name)\s*=", re.I)


def parse_ini(lines: Iterable[str]) -> dict[str, str]:
    """The key=value pairs before the first [section], keys lower-cased, values unquoted;
    ';' starts a comment outside quotes."""
    opts: dict[str, str] = {}
    for raw in lines:
        line = raw.strip()
        if line.startswith("["):
            break
        out, quoted = "", False
        for ch in line:
            if ch == '"':
                quoted = not quoted
            if ch == ";" and not quoted:
                break
            out += ch
        line = out.strip()
        if "=" not in line:
            continue
        key, value = line.split("=", 1)
        opts[key.strip().lower()] = value.strip().strip('"')
    return opts


def read_ini(path: str) -> dict[str, str]:
    """The key=value pairs of an .ini file before its first [section], keys lower-cased."""
    try:
        with open(path, encoding="latin-1") as f:
            return parse_ini(f)
    except OSError as e:
        die(f"{path}: cannot read it: {e.strerror}")


def ini_bool(value: object) -> bool:
    return str(value).strip().lower() in ("on", "true", "yes", "1")


def ini_float(opts: dict[str, str], key: str, where: str) -> float:
    try:
        value = float(opts[key])
    except ValueError:
        die(f"{where}: {key} = {opts[key]!r} is not a number")
    if value != value or value in (float("inf"), float("-inf")):
        die(f"{where}: {key} = {opts[key]!r} is not a number")
    return value


def ini_int(opts: dict[str, str], key: str, where: str) -> int:
    return int(ini_float(opts, key, where))


def parse_frames(text: str | None) -> tuple[int, int]:
    """--frames A-B (or a single frame A) -> (A, B)."""
    m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+))?\s*", text or "")
    if not m:
        die(f"--frames {text!r}: expected A-B (e.g. 0-119)")
    a = int(m.group(1))
    b = int(m.group(2)) if m.group(2) is not None else a
    if b < a:
        die(f"--frames {text}: the last frame comes before the first")
    return a, b


def parse_size(text: str | None) -> tuple[int, int]:
    """--size WxH -> (W, H), both at least 1."""
    m = re.fullmatch(r"(\d+)[xX](\d+)", text or "")
    if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
        die(f"--size {text!r}: expected WxH (e.g. 96x72)")
    return int(m.group(1)), int(m.group(2))


def parse_clock(text: str) -> tuple[float, float]:
    """--clock C0,C1 -> (C0, C1)."""
    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError(text)
        return float(parts[0]), float(parts[1])
    except ValueError:
        die(f"--clock {text!r}: expected C0,C1")


def check_pov_args(pov_args: Sequence[str]) -> None:
    """The options after "--" must not be ones that qmap-farm sets itself."""
    for opt in pov_args:
        if RESERVED_OPTS.match(opt) or RESERVED_INI.match(opt):
            die(f"{opt}: qmap-farm sets this option itself (see --frames, --ini, --out)")


class Animation:
    """Frame range, clock and file names of one animation.

    With an .ini that sets Initial_Frame/Final_Frame, the .ini defines the animation
    (frame numbers, clock, cyclic) and --frames picks a subset of it (+SF/+EF), so frame N
    has exactly the clock it has in a direct render of the .ini. Without one, --frames A-B
    becomes Initial_Frame=A Final_Frame=B (+KFI/+KFF) with the clock running over
    Initial_Clock..Final_Clock (0..1 unless the .ini or --clock says otherwise).
    """

    def __init__(self, scene: str, ini: str | None, frames: tuple[int, int] | None,
                 clock: tuple[float, float] | None,
                 opts: dict[str, str] | None = None) -> None:
        """opts: the .ini's options when already read (tests), else read from ini."""
        if opts is None:
            opts = read_ini(ini) if ini else {}
        where = ini or scene
        self.pass_opts: list[str] = []          # extra ini-style options for every task
        if "frame_step" in opts and ini_int(opts, "frame_step", where) != 1:
            die(f"{where}: Frame_Step other than 1 is not supported")
        self.cyclic: bool = ini_bool(opts.get("cyclic_animation", "off"))
        has_range = "initial_frame" in opts or "final_frame" in opts
        lo: int
        hi: int
        if has_range:
            self.initial: int = max(ini_int(opts, "initial_frame", where)
                                    if "initial_frame" in opts else 1, 0)
            self.final: int = max(ini_int(opts, "final_frame", where)
                                  if "final_frame" in opts else 1, self.initial)
            lo, hi = self.initial, self.final
            for key in ("subset_start_frame", "subset_end_frame"):
                if key in opts and 0.0 < ini_float(opts, key, where) < 1.0:
                    die(f"{where}: a fractional {key} is not supported; use --frames")
            if "subset_start_frame" in opts:
                lo = max(ini_int(opts, "subset_start_frame", where), self.initial)
            if "subset_end_frame" in opts:
                hi = max(ini_int(opts, "subset_end_frame", where), lo)
            if frames:
                a, b = frames
                if a < self.initial or b > self.final:
                    die(f"--frames {a}-{b} is outside the animation of {ini} "
                        f"(Initial_Frame={self.initial}, Final_Frame={self.final})")
                lo, hi = a, b
            if clock:
                die("--clock: the .ini sets the animation; change its Initial_Clock/Final_Clock")
        else:
            if not frames:
                die("no frame range: give --frames A-B (or an --ini with Initial_Frame/Final_Frame)")
            self.initial, self.final = frames
            lo, hi = frames
            self.pass_opts += [f"Initial_Frame={self.initial}", f"Final_Frame={self.final}"]
            if clock:
                self.pass_opts += [f"Initial_Clock={clock[0]}", f"Final_Clock={clock[1]}"]
            if self.initial == self.final:
                die("a one-frame range is a still, not an animation: use at least two frames")
        self.frames: list[int] = list(range(lo, hi + 1))
        # frame-number width: the digits of Final_Frame (+1 when cyclic), as POV-Ray counts
        last = self.final + (1 if self.cyclic else 0)
        self.digits: int = len(str(last))
        ext = EXT_BY_TYPE.get((opts.get("output_file_type", "N")[:1] or "N").upper())
        if ext is None:
            die(f"{where}: Output_File_Type {opts['output_file_type']!r} is not supported")
        self.ext: str = ext
        # file base name: Output_File_Name's file part, else the scene's name without extension
        base = os.path.basename(opts.get("output_file_name", ""))
        if not base or base == self.ext:
            base = os.path.splitext(os.path.basename(scene))[0]
        elif base.endswith(".") or base.endswith(self.ext):
            base = base[:-1] if base.endswith(".") else base[:-len(self.ext)]
        self.base: str = base

    def apply_pov_args(self, pov_args: Sequence[str]) -> None:
        """+F<type> after "--" wins over the .ini's Output_File_Type."""
        for opt in pov_args:
            m = re.match(r"^\+F([A-Za-z])", opt)
            if m:
                ext = EXT_BY_TYPE.get(m.group(1).upper())
                if ext is None:
                    die(f"{opt}: output file type not supported")
                self.ext = ext

    def name(self, frame: int) -> str:
        return f"{self.base}{frame:0{self.digits}d}{self.ext}"
