#!/usr/bin/env python3
"""Screen-stable marks benchmark: object-space (filter on) against screen_gap 0.02 (filter on).

On bench/screen/scenes/screen_plane_dolly.pov (bench/aa's receding plane: the ground below a
horizon on row H/3, cross-hatched; one image row is one depth), for screen_gap with
screen_foreshortening on (the option's default) and off:

  * spacing: per band of rows, the dominant spacing of the lines along the depth (the row
    spectrum), against the target 0.02 * W;
  * tone: per band of rows, the mean ink of the cross-hatch against the object-space Q-map's;
  * flicker: bench/aa.sh's own measure over its static region (the rows just below the horizon);
  * swimming: render_swimming's measure on the plane's dolly (render_swimming_plane), with the
    frequency clamp's contrast changes counted apart from the fading octaves;
  * cost: render-phase instructions against the object-space Q-map.

On bench/screen/scenes/screen_wall.pov (a wall receding over more than 20x in depth, hatched with
vertical lines across its slant; one image column is one depth), with screen_foreshortening off
(the lines across the slant kept at the target), it measures, from renders by
build/bin/povray-qmap:

  * spacing: per band of 40 columns, the dominant line spacing in pixels from the row spectrum
    (Hann window, power summed over every 4th row of the middle half); near / mid / far and the
    range over all bands, against the target 0.02 * W;
  * tone: per band, the mean ink (1 - the linear pixel value), and its difference to the
    object-space Q-map's;
  * flicker: a 16-frame dolly toward the wall (0.04 a frame, from 1 unit away to 0.4), the mean
    over consecutive frame pairs of the mean absolute difference of the pixels over the wall
    (bench/aa.sh's measure, here over every wall column from 4 columns right of the vanishing
    point), raw and motion-compensated (frame t sampled where it saw frame t + 1's wall point);
    and bench/aa.sh's own flicker on its receding plane (a copy with the option), over its
    static region;
  * swimming, from the renders of the wall dolly (render_swimming): of the wall pixels that are
    ink in frame t + 1 or at the same wall point in frame t (reprojected), the share whose ink
    changes, all of them and those not in a fading octave; the same for a swimming control
    (Declare=Swim=1: lines fixed to the image); and beside it qmap_screen's analytic
    surface-point measure (libqmap/bench/screen_sim.h);
  * cost: POV-Ray's trace time, the median of interleaved +WT1 runs, side by side, and its ratio.

Writes bench/results/screen.md, docs/images/screen_plane.png (object-space | screen_gap |
screen_gap with foreshortening off, the first and the last frame of the plane's dolly) and
docs/images/screen_wall.png (object-space | screen_gap with foreshortening off, the first and the
last frame of the wall's dolly). Run through bench/screen.sh.
"""
import argparse
import cmath
import math
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENE = os.path.join(HERE, "screen", "scenes", "screen_wall.pov")
TRACE_RE = re.compile(r"Trace Time:\s+(\d+) hours\s+(\d+) minutes\s+(\d+) seconds \((\d+\.\d+) seconds\)")
CONFIGS = [("object", 0), ("screen", 1)]
SCREEN_GAP = 0.02
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def callgrind(exe, qms, size, work, name, scene=SCENE, declares=None):
    out = os.path.join(work, name + ".callgrind")
    declares = declares if declares is not None else ["Declare=QMS=%d" % qms]
    args = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, exe, "+I" + scene] + declares + [
            "+W%d" % size[0], "+H%d" % size[1], "-D", "+WT1", "-V", "-GA", "-F", "-A"]
    # libqmap's baseline path, as the earlier measurements were taken (valgrind 3.19's VEX does
    # not decode the register form of VMOVQ, 66 0F D6, which the AVX2 path once held)
    env = dict(os.environ, QMAP_ISA="baseline")
    subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, cwd=work, env=env)
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    for line in ann.splitlines():
        m = re.match(r"^\s*([0-9,]+)\s+\(.*?\)\s+(.*)$", line)
        if m and "pov::TraceTask::Run() [" in m.group(2):
            return int(m.group(1).replace(",", ""))
    raise RuntimeError("callgrind: no pov::TraceTask::Run in " + out)


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts, i = [], 0
    while len(parts) < 4:  # P6 W H MAX
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n":
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        parts.append(data[i:j])
        i = j
    i += 1
    w, h, mx = int(parts[1]), int(parts[2]), int(parts[3])
    step = 2 if mx > 255 else 1
    px = data[i:]
    img = []
    for y in range(h):
        row = []
        for x in range(w):
            o = ((y * w + x) * 3) * step
            v = (px[o] << 8 | px[o + 1]) if step == 2 else px[o]
            row.append(v / mx)  # the red channel: the picture is grey
        img.append(row)
    return img


def render(exe, qms, size, out, extra=(), scene=SCENE, declares=None):
    """One linear PPM render of scene (the wall's, with Declare=QMS=qms, unless declares are
    given); its trace time in seconds."""
    declares = declares if declares is not None else ["Declare=QMS=%d" % qms]
    args = [exe, "+I" + scene] + list(declares) + ["+W%d" % size[0], "+H%d" % size[1], "-D", "+WT1",
            "-V", "+GS", "+GR", "-GW", "-GD", "+FP", "File_Gamma=1.0", "-A", "+O" + out] + list(extra)
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=os.path.dirname(out))
    if p.returncode != 0 or "POV-Ray finished" not in p.stdout:
        raise RuntimeError("render failed: %s\n%s" % (" ".join(args), p.stdout[-2000:]))
    m = TRACE_RE.search(p.stdout)
    return float(m.group(4)) if m else None


def dominant_period(rows):
    n = len(rows[0])
    hann = [0.5 - 0.5 * math.cos(2 * math.pi * (x + 0.5) / n) for x in range(n)]
    best, best_p = 0.0, 0.0
    period = 2.0
    while period <= n / 1.5:
        power = 0.0
        for row in rows:
            mean = sum(row) / n
            s = sum(hann[x] * (row[x] - mean) * cmath.exp(-2j * math.pi * x / period) for x in range(n))
            power += abs(s) ** 2
        if power > best:
            best, best_p = power, period
        period *= 1.01
    return best_p


def bands(size):
    w = size[0]
    band = 40
    first = int(w / 6) + 4
    return [(x0, x0 + band) for x0 in range(first, w - band + 1, band)], band


def depth_of(size, column):
    w, h = size
    aspect = w / h
    t = math.tan(math.radians(30))
    yaw = math.atan(2 * t / 3)
    x0 = (column + 0.5) / w - 0.5
    d = (math.sin(yaw) * aspect / (2 * t) + math.cos(yaw) * aspect * x0, math.cos(yaw) * aspect / (2 * t) - math.sin(yaw) * aspect * x0)
    return d[1] / d[0]  # z at x = 1, camera at z = 0 (the distance along z)


def column_in_previous(size, u, t):
    """The column of frame t (0-based) that sees the wall point of column u in frame t + 1: the
    camera moves 0.04 toward the wall (x) a frame and the lines are vertical, so the row does not
    matter."""
    w, h = size
    aspect = w / h
    tn = math.tan(math.radians(30))
    yaw = math.atan(2 * tn / 3)
    k = aspect / (2 * tn)
    D = (math.sin(yaw) * k, math.cos(yaw) * k)
    R = (math.cos(yaw) * aspect, -math.sin(yaw) * aspect)
    x0 = (u + 0.5) / w - 0.5
    zw = (1 - 0.04 * (t + 1)) * (D[1] + R[1] * x0) / (D[0] + R[0] * x0)  # the wall point's z
    q = zw / (1 - 0.04 * t)
    x0p = (q * D[0] - D[1]) / (R[1] - q * R[0])
    return (x0p + 0.5) * w - 0.5


def compensated(a, b, size, t, x_first):
    """Motion-compensated flicker: the mean |b(u) - a(u')| over the wall, a sampled (linearly)
    where frame t saw frame t + 1's wall point: what changed beyond the wall's own motion."""
    w, h = size
    s, n = 0.0, 0
    for u in range(x_first, w):
        up = column_in_previous(size, u, t)
        if up < x_first or up > w - 1:
            continue
        i = int(up)
        f = up - i
        j = min(i + 1, w - 1)
        for y in range(h):
            s += abs(b[y][u] - ((1 - f) * a[y][i] + f * a[y][j]))
            n += 1
    return s / n if n else 0.0


# ---- swimming from the renders ------------------------------------------------------------
# The measure the issue asks for, on the rendered dolly: each wall pixel of frame t + 1 is
# paired with the point of frame t that shows the same wall point (reprojection through the
# two cameras), and frame t is read there by bilinear interpolation. A pixel is ink where
# its value is below INK (0.5: halfway between the hatch colour, rgb 0, and the paper, rgb 1;
# the output is linear, so the value is 1 - the coverage). A pair counts when either side is
# ink; it changed when one side is ink by a margin and the other paper by a margin (value
# below INK - TOL against above INK + TOL, TOL = 0.15): a line's edge pixel moves by a
# sub-pixel amount from frame to frame, the bilinear reading of a box-filtered edge (a
# 1-pixel ramp) is off by up to 0.0625 at the threshold, and a line under a pixel wide (the
# object-space lines 2 to 3 pixels apart) swings its peak pixel by up to 0.4 with its
# sub-pixel phase; so only a swing of more than 0.3 across the threshold counts, and the
# table shows the share at other margins too. A line that slides on the surface by a pixel
# or more, or appears or vanishes at once, swings its pixels by up to 1. It
# is fading when some octave fades on the wall point between the two frames: the point's
# lambda = log2(2 T f / g0) (libqmap/src/screen.cpp, qmap-reference.md section 5.9; f the
# footprint extent from the scene's camera, as pov_patch's ray cones give it) passes
# through a fade window [k + 0.375, k + 0.625] on the way from frame t to frame t + 1
# (libqmap/bench/screen_sim.h's windowsBetween). Object-space marks have no octave: nothing
# fades.
INK = 0.5
TOL = 0.15
TOLS = (TOL, 0.0, 0.05, 0.1, 0.2)  # the margin, then others, for the sensitivity row
FADE_START, FADE_END = 0.375, 0.625  # qmap::kScreenFadeStart, kScreenFadeEnd
WALL_GAP = 0.05  # the slab set's gap g0 in screen_wall.pov


def wall_camera(size, t):
    """Frame t's (0-based) camera of screen_wall.pov: origin, direction, right, up."""
    w, h = size
    aspect = w / h
    tn = math.tan(math.radians(30))
    yaw = math.atan(2 * tn / 3)
    k = aspect / (2 * tn)
    return ((0.04 * t, 0.0, 0.0), (math.sin(yaw) * k, 0.0, math.cos(yaw) * k),
            (math.cos(yaw) * aspect, 0.0, -math.sin(yaw) * aspect), (0.0, 1.0, 0.0))


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def camera_ray(cam, size, px, py):
    """The ray of cam through pixel (px, py) (0, 0 the top left pixel's centre), at
    CreateCameraRay's scale."""
    o, d, r, u = cam
    x0, y0 = (px + 0.5) / size[0] - 0.5, 0.5 - (py + 0.5) / size[1]
    return tuple(d[i] + r[i] * x0 + u[i] * y0 for i in range(3))


def wall_point(cam, size, px, py):
    """The point of the wall x = 1 under pixel (px, py)."""
    o = cam[0]
    ray = camera_ray(cam, size, px, py)
    s = (1.0 - o[0]) / ray[0]
    return tuple(o[i] + ray[i] * s for i in range(3))


def project(cam, size, p):
    """The pixel coordinates (as wall_point takes them) where cam sees the point p."""
    o, d, r, u = cam
    v = tuple(p[i] - o[i] for i in range(3))
    along = _dot(v, d) / _dot(d, d)
    x0 = _dot(v, r) / _dot(r, r) / along
    y0 = _dot(v, u) / _dot(u, u) / along
    return (x0 + 0.5) * size[0] - 0.5, (0.5 - y0) * size[1] - 0.5


def cone_width(cam, size, p):
    """The ray cone's width W at the point p (the RMS over the right and up pixel steps of the
    angle to the ray, times the distance; SetRayCone's closed form), and v = p - the camera."""
    o, d, r, u = cam
    w, h = size
    v = tuple(p[i] - o[i] for i in range(3))
    ray = tuple(c * _dot(d, d) / _dot(v, d) for c in v)  # at CreateCameraRay's scale
    rr = _dot(ray, ray)
    s2 = 0.0
    for e in ((r[0] / w, r[1] / w, r[2] / w), (u[0] / h, u[1] / h, u[2] / h)):
        s2 += (_dot(e, e) - _dot(e, ray) ** 2 / rr) / rr
    return math.sqrt(s2 / 2.0) * math.sqrt(_dot(v, v)), v


def wall_lambda(cam, size, p, target, scale=1.0):
    """log2(2 T f / g0) at the wall point p (screen_foreshortening off): the ray cone's width
    there, projected onto the wall and taken along the set's gradient (0, 0, 1 / scale):
    f = W |H|, H = G - n (G . v) / (n . v) (libqmap/src/footprint.h)."""
    cone, v = cone_width(cam, size, p)
    f = cone * math.sqrt(1.0 + (v[2] / v[0]) ** 2) / scale
    return math.log2(2.0 * target * f / WALL_GAP)


def fading_between(la, lb):
    lo, hi = min(la, lb), max(la, lb)
    return math.floor(hi - FADE_START) >= math.ceil(lo - FADE_END)


def bilinear(img, x, y):
    i, j = int(x), int(y)
    fx, fy = x - i, y - j
    i1, j1 = min(i + 1, len(img[0]) - 1), min(j + 1, len(img) - 1)
    top = (1 - fx) * img[j][i] + fx * img[j][i1]
    bottom = (1 - fx) * img[j1][i] + fx * img[j1][i1]
    return (1 - fy) * top + fy * bottom


# ---- the receding plane: screen_foreshortening on (the option's default) ---------------------
PLANE = os.path.join(HERE, "screen", "scenes", "screen_plane_dolly.pov")
PLANE_CONFIGS = [("object", ["Declare=QMS=0"]), ("foreshortened", ["Declare=QMS=1"]),
                 ("screen", ["Declare=QMS=1", "Declare=QMSF=0"])]
CROWD_FULL, CROWD_GREY = 4.0, 2.0  # qmap::kScreenCrowdFull, kScreenCrowdGrey


def render_plane(exe, declares, size, out, extra=()):
    """The plane in black and white (Declare=Ink=1), linear PPM."""
    render(exe, 0, size, out, extra, PLANE, ["Declare=Ink=1"] + list(declares))


def plane_camera(size, t):
    """Frame t's (0-based) camera of screen_plane_dolly.pov: origin, direction, right, up."""
    w, h = size
    aspect = w / h
    thv = math.tan(math.radians(30)) / aspect
    tilt = math.atan(thv / 3)
    return ((0.0, 1.0, 0.24 * t), (0.0, -math.sin(tilt) / (2 * thv), math.cos(tilt) / (2 * thv)),
            (aspect, 0.0, 0.0), (0.0, math.cos(tilt), math.sin(tilt)))


def ground_point(cam, size, px, py):
    """The point of the plane y = 0 under pixel (px, py), or None above the horizon."""
    o = cam[0]
    ray = camera_ray(cam, size, px, py)
    if not ray[1] < 0.0:
        return None
    s = -o[1] / ray[1]
    return tuple(o[i] + ray[i] * s for i in range(3))


def smooth_contrast(q):
    """beta(q), qmap::screenContrast."""
    if not q < CROWD_FULL:
        return 1.0
    if not q > CROWD_GREY:
        return 0.0
    t = (q - CROWD_GREY) / (CROWD_FULL - CROWD_GREY)
    return t * t * (3.0 - 2.0 * t)


def plane_octaves(cam, size, p, target):
    """At the ground point p, screen_foreshortening on: lambda = log2(2 T f_t / g0), the same
    for both sets (f_t = W: x and z lie in the plane), and each set's beta(q), q = T f_t / f,
    f = W |H|, H = G - n (G . v) / (n . v) with n = y: |H| = sqrt(1 + (v_x / v_y)^2) for the
    set of normal x, sqrt(1 + (v_z / v_y)^2) for normal z."""
    cone, v = cone_width(cam, size, p)
    lam = math.log2(2.0 * target * cone / WALL_GAP)
    return lam, [smooth_contrast(target / math.sqrt(1.0 + (v[k] / v[1]) ** 2)) for k in (0, 2)]


def follow_swimming(frames, size, camera, point, x0, y0, windows, tols=TOLS):
    """The swimming counts over every consecutive pair of frames: each pixel of frame t + 1
    from column x0 and row y0 on is paired with the place where frame t shows the same
    surface point (camera(t + 1)'s point under it, projected by camera(t)), when that lies in
    the same region, and frame t is read there bilinearly. Pairs of which either side is ink
    count ("ink"); windows(t, ca, cb, p) says whether an octave fades there between the frames
    ("fading") and, when not, whether the clamp's contrast changes ("clamp"). Per margin in
    tols: how many changed ("changed"), of them while fading or in the clamp, and the shares
    share_all and share_not_fading (neither fading nor in the clamp)."""
    w, h = size
    r = {"ink": 0, "fading": 0, "clamp": 0, "changed": [0] * len(tols), "fading_changed": [0] * len(tols),
         "clamp_changed": [0] * len(tols)}
    for t in range(len(frames) - 1):
        a, b = frames[t], frames[t + 1]
        ca, cb = camera(size, t), camera(size, t + 1)
        for y in range(y0, h):
            for x in range(x0, w):
                p = point(cb, size, x, y)
                ax, ay = project(ca, size, p)
                if ax < x0 or ax > w - 1 or ay < y0 or ay > h - 1:
                    continue
                vb, va = b[y][x], bilinear(a, ax, ay)
                if not (vb < INK or va < INK):
                    continue
                fade, clamp = windows(t, ca, cb, p)
                clamp = clamp and not fade
                lo, hi = min(va, vb), max(va, vb)
                r["ink"] += 1
                r["fading"] += fade
                r["clamp"] += clamp
                for i, tol in enumerate(tols):
                    if lo < INK - tol and hi > INK + tol:
                        r["changed"][i] += 1
                        r["fading_changed"][i] += fade
                        r["clamp_changed"][i] += clamp
    n = max(1, r["ink"])
    r["share_all"] = [c / n for c in r["changed"]]
    r["share_not_fading"] = [(c - f - k) / n for c, f, k in zip(r["changed"], r["fading_changed"], r["clamp_changed"])]
    return r


def render_swimming_plane(frames, size, target, tols=TOLS):
    """follow_swimming on the plane dolly (0.24 a frame along z), for screen_foreshortening
    on: a pair is in a fading octave when lambda passes a fade window between the frames, and
    in the clamp (when not fading) when some set's beta differs. From 2 rows below the horizon
    down."""
    def windows(t, ca, cb, p):
        la, ba = plane_octaves(ca, size, p, target)
        lb, bb = plane_octaves(cb, size, p, target)
        return fading_between(la, lb), ba != bb
    return follow_swimming(frames, size, plane_camera, ground_point, 0, int(math.ceil(size[1] / 3)) + 2, windows,
                           tols)


def plane_bands(h):
    """Bands of rows r below the horizon (row h/3): [3, 6), [6, 12), ..., [96, 2h/3)."""
    out, r = [], 3
    while r < 96:
        out.append((r, 2 * r))
        r *= 2
    out.append((96, 2 * h // 3))
    return out


def plane_depth(size, r):
    """The distance along z from the camera to the plane r rows below the horizon."""
    p = ground_point(plane_camera(size, 0), size, size[0] / 2, size[1] / 3 + r - 0.5)
    return p[2]


def render_swimming(frames, size, x_first, target, octaves, scales=None, tols=TOLS):
    """follow_swimming on the wall dolly, from column x_first: a pair fades when the wall
    point's lambda passes a fade window between the frames (no clamp: the wall is drawn with
    screen_foreshortening off). octaves: whether the marks have octaves (screen_gap) at all;
    scales: each frame's Q-map scale along z (the swimming control), all 1 when None."""
    def windows(t, ca, cb, p):
        sa = scales[t] if scales else 1.0
        sb = scales[t + 1] if scales else 1.0
        return octaves and fading_between(wall_lambda(ca, size, p, target, sa),
                                          wall_lambda(cb, size, p, target, sb)), False
    return follow_swimming(frames, size, wall_camera, wall_point, x_first, 0, windows, tols)


def aa_flicker(exe, qcmp, size, frames, work):
    """bench/aa.sh's flicker on its receding plane (screen_plane_dolly.pov): the mean over the
    consecutive pairs of qmap-compare's mean abs diff over the static region; and each
    configuration's first and last frame (PNG)."""
    sys.path.insert(0, HERE)
    import aa  # noqa: E402  (its regions)
    reg = aa.regions(*size)["static"]
    out, first_last = {}, {}
    for k, declares in PLANE_CONFIGS:
        d = os.path.join(work, "plane_" + k)
        os.makedirs(d, exist_ok=True)
        args = [exe, "+I" + PLANE] + declares + [
                "+W%d" % size[0], "+H%d" % size[1], "-D", "+WT1", "-V", "+GS", "+GR", "-GW", "-GD", "+FN", "-A",
                "+KFI1", "+KFF%d" % frames, "+O" + os.path.join(d, "frame.png")]
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=d)
        if p.returncode != 0:
            raise RuntimeError(p.stdout[-2000:])
        names = sorted((f for f in os.listdir(d) if f.endswith(".png")), key=lambda f: int(re.search(r"(\d+)\.png$", f).group(1)))
        vals = []
        for t in range(len(names) - 1):
            text = subprocess.run([qcmp, os.path.join(d, names[t]), os.path.join(d, names[t + 1]), "--region",
                                   "%d,%d,%d,%d" % reg], stdout=subprocess.PIPE, text=True).stdout
            vals.append(float(re.search(r"^mean abs diff: (\S+)$", text, re.M).group(1)))
        out[k] = statistics.mean(vals)
        first_last[k] = (os.path.join(d, names[0]), os.path.join(d, names[-1]))
    return out, reg, first_last


def labelled_mosaic(panels, size, columns, picture, work, tag):
    """panels: (image, label) in reading order, each shown at size with its label above."""
    labelled = []
    for i, (img_path, label) in enumerate(panels):
        out = os.path.join(work, "%s_panel%d.png" % (tag, i))
        args = ["oiiotool", img_path, "--resize", "%dx%d" % size, "--pattern", "constant:color=1,1,1",
                "%dx%d" % (size[0], size[1] + 24), "3", "--paste", "+0+24"]
        if os.path.exists(FONT):
            args += ["--text:x=6:y=18:size=15:color=0,0,0:font=%s" % FONT, label]
        subprocess.run(args + ["-o", out], check=True, stdout=subprocess.DEVNULL)
        labelled.append(out)
    os.makedirs(os.path.dirname(picture), exist_ok=True)
    subprocess.run(["oiiotool"] + labelled + ["--mosaic:pad=4", "%dx%d" % (columns, len(panels) // columns), "-o",
                   picture], check=True, stdout=subprocess.DEVNULL)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="640x240")
    ap.add_argument("--frames", type=int, default=16)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(HERE, "results", "screen.md"))
    ap.add_argument("--picture", default=os.path.join(ROOT, "docs", "images", "screen_wall.png"))
    ap.add_argument("--plane-picture", default=os.path.join(ROOT, "docs", "images", "screen_plane.png"))
    a = ap.parse_args()
    size = tuple(int(v) for v in a.size.split("x"))
    build = os.path.abspath(a.build)
    if os.path.isdir(os.path.join(build, "povray-home")):
        os.environ["HOME"] = os.path.join(build, "povray-home")
    exe = os.path.join(build, "bin", "povray-qmap")
    work = os.path.join(build, "bench", "screen")
    os.makedirs(work, exist_ok=True)

    # cost: interleaved runs, side by side
    times = {k: [] for k, _ in CONFIGS}
    for r in range(a.runs):
        for k, q in (CONFIGS if r % 2 == 0 else CONFIGS[::-1]):
            times[k].append(render(exe, q, (2 * size[0], 2 * size[1]), os.path.join(work, k + "_timing.ppm")))
    for k, q in CONFIGS:
        render(exe, q, size, os.path.join(work, k + ".ppm"))
    img = {k: read_ppm(os.path.join(work, k + ".ppm")) for k, _ in CONFIGS}

    bl, band = bands(size)
    h = size[1]
    rows_y = list(range(h // 4, 3 * h // 4, 4))
    table = []
    for x0, x1 in bl:
        entry = {"x0": x0, "depth": depth_of(size, (x0 + x1) / 2)}
        for k, _ in CONFIGS:
            rows = [[1.0 - img[k][y][x] for x in range(x0, x1)] for y in rows_y]
            entry[k + "_spacing"] = dominant_period(rows)
            entry[k + "_ink"] = sum(sum(r) for r in rows) / (len(rows) * band)
        table.append(entry)

    # tone on wide bands (about 9 line periods each, so that a partial period biases the mean
    # by at most r (1 - r) / 9): far, middle and near thirds of the wall
    first = int(size[0] / 6) + 4
    third = (size[0] - first) // 3
    tone_bands = []
    for i in range(3):
        x0, x1 = first + i * third, first + (i + 1) * third
        e = {"x0": x0, "x1": x1, "depth0": depth_of(size, x0), "depth1": depth_of(size, x1 - 1)}
        for k, _ in CONFIGS:
            e[k] = sum(1.0 - img[k][y][x] for y in range(h) for x in range(x0, x1)) / (h * (x1 - x0))
        tone_bands.append(e)

    # flicker over the dolly
    flicker = {}
    flicker_mc = {}
    first_last = {}
    swim_r = {}
    for k, q in CONFIGS:
        d = os.path.join(work, k + "_dolly")
        os.makedirs(d, exist_ok=True)
        render(exe, q, size, os.path.join(d, "frame.ppm"), ["+KFI1", "+KFF%d" % a.frames])
        names = sorted((f for f in os.listdir(d) if f.endswith(".ppm")), key=lambda f: int(re.search(r"(\d+)\.ppm$", f).group(1)))
        frames = [read_ppm(os.path.join(d, f)) for f in names]
        x_first = int(size[0] / 6) + 4
        diffs = []
        for t in range(len(frames) - 1):
            s, n = 0.0, 0
            for y in range(h):
                for x in range(x_first, size[0]):
                    s += abs(frames[t][y][x] - frames[t + 1][y][x])
                    n += 1
            diffs.append(s / n)
        flicker[k] = statistics.mean(diffs)
        flicker_mc[k] = statistics.mean(compensated(frames[t], frames[t + 1], size, t, x_first) for t in range(len(frames) - 1))
        first_last[k] = (os.path.join(d, names[0]), os.path.join(d, names[-1]))
        swim_r[k] = render_swimming(frames, size, x_first, SCREEN_GAP * size[0], q == 1)
    # the swimming control: screen_gap with the Q-map scaled by the camera's distance (Swim=1),
    # so that the lines stay put on the image and slide over the wall
    d = os.path.join(work, "swim_dolly")
    os.makedirs(d, exist_ok=True)
    render(exe, 1, size, os.path.join(d, "frame.ppm"), ["+KFI1", "+KFF%d" % a.frames, "Declare=Swim=1"])
    names = sorted((f for f in os.listdir(d) if f.endswith(".ppm")), key=lambda f: int(re.search(r"(\d+)\.ppm$", f).group(1)))
    frames = [read_ppm(os.path.join(d, f)) for f in names]
    swim_r["control"] = render_swimming(frames, size, int(size[0] / 6) + 4, SCREEN_GAP * size[0], True,
                                        [1 - 0.04 * t for t in range(len(frames))])

    swim = "".join(subprocess.run([os.path.join(build, "libqmap", "qmap_screen"), str(size[0]), str(size[1]),
                                   str(a.frames), step, axis], stdout=subprocess.PIPE, text=True, check=True).stdout
                   for step, axis in (("0.04", "x"), ("0.02", "x"), ("0.24", "z")))
    analytic = {}
    for k, _ in CONFIGS:
        m = re.search(r"^%s toward the wall 0\.04 a frame: .*share_all (\S+) share_not_fading (\S+)$" % k, swim, re.M)
        analytic[k] = (m.group(1), m.group(2))
    plane_size = (size[0], size[0] * 3 // 4)
    aa_fl, aa_reg, plane_frames = aa_flicker(exe, os.path.join(build, "bin", "qmap-compare"), plane_size, a.frames,
                                             work)

    # the pictures: object-space | screen-stable, first and last dolly frame, labelled
    off = "screen_gap 0.02, foreshortening off"
    labelled_mosaic([(first_last["object"][0], "object-space, frame 1"), (first_last["screen"][0], off + ", frame 1"),
                     (first_last["object"][1], "object-space, frame %d" % a.frames),
                     (first_last["screen"][1], off + ", frame %d" % a.frames)], size, 2, a.picture, work, "wall")
    names = {"object": "object-space", "foreshortened": "screen_gap 0.02", "screen": "foreshortening off"}
    labelled_mosaic([(plane_frames[k][i], "%s, frame %d" % (names[k], 1 if i == 0 else a.frames))
                     for i in (0, 1) for k, _ in PLANE_CONFIGS], (plane_size[0] // 2, plane_size[1] // 2), 3,
                    a.plane_picture, work, "plane")

    # the plane, screen_foreshortening on: spacing of the lines along z per band of rows (the
    # row spectrum over every 4th row of the middle half of the columns), tone per band (the
    # cross-hatch), swimming in the dolly
    pw, ph = size
    horizon = ph // 3
    pbands = plane_bands(ph)
    plane = {}
    for k, declares in PLANE_CONFIGS:
        single = os.path.join(work, "plane_%s_lines.ppm" % k)
        cross = os.path.join(work, "plane_%s_cross.ppm" % k)
        render_plane(exe, declares + ["Declare=Sets=1"], size, single)
        render_plane(exe, declares, size, cross)
        si, ci = read_ppm(single), read_ppm(cross)
        plane[k] = []
        for r0, r1 in pbands:
            ys = list(range(horizon + r0, min(ph, horizon + r1)))
            rows = [[1.0 - si[y][x] for x in range(pw // 4, 3 * pw // 4)] for y in ys[::4]]
            ink = sum(1.0 - ci[y][x] for y in ys for x in range(pw)) / (len(ys) * pw)
            plane[k].append({"spacing": dominant_period(rows), "ink": ink})
    d = os.path.join(work, "plane_swim")
    os.makedirs(d, exist_ok=True)
    render_plane(exe, ["Declare=QMS=1"], size, os.path.join(d, "frame.ppm"), ["+KFI1", "+KFF%d" % a.frames])
    names_ = sorted((f for f in os.listdir(d) if f.endswith(".ppm")), key=lambda f: int(re.search(r"(\d+)\.ppm$", f).group(1)))
    plane_swim = render_swimming_plane([read_ppm(os.path.join(d, f)) for f in names_], size, SCREEN_GAP * size[0])

    # cost, repeatable: callgrind's inclusive count of the render phase, side by side
    ir = {k: callgrind(exe, q, (size[0] // 2, size[1] // 2), work, k) for k, q in CONFIGS}
    ir_plane = {k: callgrind(exe, 0, (size[0] // 2, size[1] // 2), work, "plane_" + k, PLANE,
                             declares + ["Declare=Ink=1"]) for k, declares in PLANE_CONFIGS[:2]}

    target = SCREEN_GAP * size[0]
    pl_sp = [e["spacing"] for e in plane["foreshortened"]]
    pl_tone = max(abs(e["ink"] - o["ink"]) for e, o in zip(plane["foreshortened"], plane["object"]))
    lines = ["# Screen-stable marks (screen_gap %g), %dx%d" % (SCREEN_GAP, size[0], size[1]), "",
             "Written by bench/screen.sh (bench/screen.py). Target spacing %.1f pixels, filter on throughout." % target, "",
             "## The receding plane: screen_gap with screen_foreshortening on (the default)", "",
             "Scene: bench/screen/scenes/screen_plane_dolly.pov, the ground plane below a horizon on row H/3, "
             "cross-hatched (lines along x and z, gap 0.05 width 0.015); one image row is one depth, from %.1f units "
             "at the bottom to %.0f at %d rows below the horizon (%.0fx). Spacing: the lines along z alone (Sets=1), "
             "the row spectrum over every 4th row of the middle half of the columns. Ink: the cross-hatch, black on "
             "white, linear output." % (plane_depth(size, pbands[-1][1] - 1), plane_depth(size, pbands[0][0]),
                                       pbands[0][0], plane_depth(size, pbands[0][0]) / plane_depth(size, pbands[-1][1] - 1)),
             "",
             "| rows below the horizon | depth | object-space spacing (px) | screen_gap spacing (px) | off: spacing (px) | object ink | screen_gap ink | off: ink |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for i, (r0, r1) in enumerate(pbands):
        o, f, s = plane["object"][i], plane["foreshortened"][i], plane["screen"][i]
        lines.append("| %d-%d | %.1f | %.1f | %.1f | %.1f | %.3f | %.3f | %.3f |" % (
            r0, r1 - 1, plane_depth(size, (r0 + r1) / 2), o["spacing"], f["spacing"], s["spacing"], o["ink"], f["ink"],
            s["ink"]))
    ps = plane_swim
    lines += ["",
              "| measure | object-space | screen_gap 0.02 | screen_gap, foreshortening off | goal |", "|---|---:|---:|---:|---|",
              "| spacing of the lines along the depth, over all bands (px) | %.1f .. %.1f | %.1f .. %.1f (%.2f .. %.2f of target) | %.1f .. %.1f | 0.5 .. 2 of target |" % (
                  min(e["spacing"] for e in plane["object"]), max(e["spacing"] for e in plane["object"]),
                  min(pl_sp), max(pl_sp), min(pl_sp) / target, max(pl_sp) / target,
                  min(e["spacing"] for e in plane["screen"]), max(e["spacing"] for e in plane["screen"])),
              "| tone: worst band's difference of mean ink to object-space | - | %.3f | %.3f | <= 0.05 |" % (
                  pl_tone, max(abs(e["ink"] - o["ink"]) for e, o in zip(plane["screen"], plane["object"]))),
              "| flicker as bench/aa.sh: receding plane %dx%d, static region %s (dolly 0.24 a frame, %d frames) | %.4f | %.4f | %.4f | screen_gap <= object |" % (
                  plane_size[0], plane_size[1], ",".join(str(v) for v in aa_reg), a.frames, aa_fl["object"],
                  aa_fl["foreshortened"], aa_fl["screen"]),
              "| swimming from the renders, plane dolly: ink pixels; share in a fading octave; share in the clamp (not fading) | - | %d; %.3f; %.3f | - | - |" % (
                  ps["ink"], ps["fading"] / max(1, ps["ink"]), ps["clamp"] / max(1, ps["ink"])),
              "| swimming from the renders, plane dolly: share of ink pixels that change, all (margin %.2f) | - | %.5f | - | - |" % (
                  TOL, ps["share_all"][0]),
              "| swimming from the renders, plane dolly: share that change outside a fading octave and the clamp (margin %.2f) | - | %.5f | - | < 0.01 |" % (
                  TOL, ps["share_not_fading"][0]),
              "| the same at the margins %s | - | %s | - | - |" % (
                  " / ".join("%g" % v for v in TOLS[1:]), " / ".join("%.4f" % v for v in ps["share_not_fading"][1:])),
              "| cost: render-phase instructions at %dx%d (callgrind, TraceTask::Run, Ink=1, baseline path) | %d | %d (ratio %.3f) | - | ratio <= 1.05 |" % (
                  size[0] // 2, size[1] // 2, ir_plane["object"], ir_plane["foreshortened"],
                  ir_plane["foreshortened"] / ir_plane["object"]),
              "",
              "Swimming on the plane: as on the wall below, through the plane's cameras, from 2 rows below the "
              "horizon; a pair is in a fading octave when lambda = log2(2 T f_t / g0) (f_t the ray cone's width, "
              "the same for both sets) passes a fade window, and in the clamp when, not fading, some set's beta(q), "
              "q = T f_t / f, differs between the frames (qmap-reference.md section 5.9).",
              "",
              "## The receding wall: screen_gap with screen_foreshortening off", "",
             "Scene: bench/screen/scenes/screen_wall.pov, a wall "
             "receding from %.2f to %.1f units (%.0fx), vertical lines (across its slant) gap 0.05 width 0.015, "
             "screen_foreshortening off (Declare=QMSF=0, the scene's default)." % (
                 table[-1]["depth"], table[0]["depth"], table[0]["depth"] / table[-1]["depth"]), "",
             "| columns | depth | object-space spacing (px) | screen spacing (px) | object ink | screen ink | ink difference |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for e in table:
        lines.append("| %d-%d | %.2f | %.1f | %.1f | %.3f | %.3f | %+.3f |" % (
            e["x0"], e["x0"] + band - 1, e["depth"], e["object_spacing"], e["screen_spacing"], e["object_ink"],
            e["screen_ink"], e["screen_ink"] - e["object_ink"]))
    sp = [e["screen_spacing"] for e in table]
    osp = [e["object_spacing"] for e in table]
    tone = max(abs(e["screen"] - e["object"]) for e in tone_bands)
    band_tone = max(abs(e["screen_ink"] - e["object_ink"]) for e in table)
    far, mid, near = table[0], table[len(table) // 2], table[-1]
    lines += ["",
              "| measure | object-space | screen-stable | goal |", "|---|---:|---:|---|",
              "| spacing near / mid / far (px) | %.1f / %.1f / %.1f | %.1f / %.1f / %.1f | within 2x of %.1f |" % (
                  near["object_spacing"], mid["object_spacing"], far["object_spacing"],
                  near["screen_spacing"], mid["screen_spacing"], far["screen_spacing"], target),
              "| spacing range over all bands (px) | %.1f .. %.1f (%.1fx) | %.1f .. %.1f (%.2fx of target: %.2f .. %.2f) | 0.5 .. 2 |" % (
                  min(osp), max(osp), max(osp) / min(osp), min(sp), max(sp), max(sp) / min(sp), min(sp) / target, max(sp) / target),
              "| tone: mean ink far / mid / near third (w/g = 0.3) | %s | %s | within 0.05 |" % (
                  " / ".join("%.3f" % e["object"] for e in tone_bands), " / ".join("%.3f" % e["screen"] for e in tone_bands)),
              "| tone: worst third's difference to object-space | - | %.3f | <= 0.05 |" % tone,
              "| tone: worst 40-column band's difference (a band holds about 3 periods) | - | %.3f | - |" % band_tone,
              "| flicker, wall dolly, raw frame difference (mean abs diff) | %.4f | %.4f | - |" % (flicker["object"], flicker["screen"]),
              "| flicker, wall dolly, motion-compensated (mean abs diff) | %.4f | %.4f | screen <= object |" % (flicker_mc["object"], flicker_mc["screen"]),
              "| flicker as bench/aa.sh: receding plane %dx%d, static region %s (screen_foreshortening off) | %.4f | %.4f | - |" % (
                  plane_size[0], plane_size[1], ",".join(str(v) for v in aa_reg), aa_fl["object"], aa_fl["screen"]),
              "| cost: render-phase instructions at %dx%d (callgrind, TraceTask::Run, baseline path) | %d | %d (ratio %.3f) | ratio <= 1.05 |" % (
                  size[0] // 2, size[1] // 2, ir["object"], ir["screen"], ir["screen"] / ir["object"]),
              "| trace time at twice the size, median of %d interleaved runs (s) | %.3f | %.3f (ratio %.3f) | - |" % (
                  a.runs, statistics.median(times["object"]), statistics.median(times["screen"]),
                  statistics.median(times["screen"]) / max(1e-9, statistics.median(times["object"]))),
              "| swimming from the renders, wall dolly 0.04 a frame: ink pixels (in frame t + 1 or t), share in a fading octave | %d, %.3f | %d, %.3f | - |" % (
                  swim_r["object"]["ink"], swim_r["object"]["fading"] / max(1, swim_r["object"]["ink"]),
                  swim_r["screen"]["ink"], swim_r["screen"]["fading"] / max(1, swim_r["screen"]["ink"])),
              "| swimming from the renders: share of ink pixels that change, all (margin %.2f) | %.5f | %.5f | - |" % (
                  TOL, swim_r["object"]["share_all"][0], swim_r["screen"]["share_all"][0]),
              "| swimming from the renders: share that change and are not in a fading octave (margin %.2f) | %.5f | %.5f | screen < 0.01 |" % (
                  TOL, swim_r["object"]["share_not_fading"][0], swim_r["screen"]["share_not_fading"][0]),
              "| the same at the margins %s | %s | %s | - |" % (
                  " / ".join("%g" % v for v in TOLS[1:]),
                  " / ".join("%.4f" % v for v in swim_r["object"]["share_not_fading"][1:]),
                  " / ".join("%.4f" % v for v in swim_r["screen"]["share_not_fading"][1:])),
              "| swimming analytic (qmap_screen below, surface points, 0.04 a frame): share all / not fading | %s / %s | %s / %s | - |" % (
                  analytic["object"] + analytic["screen"]),
              "| swimming control (Declare=Swim=1: screen_gap, lines fixed to the image), from the renders: all / not fading | - | %.3f / %.3f | large |" % (
                  swim_r["control"]["share_all"][0], swim_r["control"]["share_not_fading"][0]),
              "", "Swimming from the renders: each wall pixel of frame t + 1 is paired with the point of frame t that "
              "shows the same wall point (reprojection through the two cameras) and frame t is read there "
              "bilinearly; ink is a value below %.1f (halfway between the hatch, rgb 0, and the paper, rgb 1, in linear "
              "output); a pixel changed when one frame is below %.2f and the other above %.2f (the margin %.2f keeps "
              "a line edge's sub-pixel motion and the phase swing of lines under a pixel wide out); it is in a fading "
              "octave when its wall point's lambda = log2(2 T f / g0), f from the scene's camera, passes through a fade "
              "window [k + 0.375, k + 0.625] between the frames (qmap-reference.md section 5.9). "
              "Counted from %d columns right of the vanishing point, over every pair of the %d frames." % (
                  INK, INK - TOL, INK + TOL, TOL, 4, a.frames),
              "", "Swimming (qmap_screen, surface points, %d frames):" % a.frames, "", "```", swim.strip(), "```", ""]
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
