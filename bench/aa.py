#!/usr/bin/env python3
"""povray-qmap anti-aliasing benchmark (issue 10): filtered marks against supersampling.

For each still scene of bench/aa/scenes (tone sphere, still life, receding plane) it renders
with build/bin/povray-qmap

  * the reference: +A0.0 +AM1 +R4 +J1.0, filter off: every pixel supersampled on a jittered
    4x4 grid (POV-Ray 3.7 averages the 16 grid rays with the pixel's centre ray: 17 rays);
  * 1 sample per pixel (-A), filter off and on;
  * adaptive +A0.3 (+AM1 +R3 +J1.0, POV-Ray's defaults made explicit), filter off and on;

and measures, against the reference and the 1-sample filter-off render:

  * RMSE (qmap-compare, over the RGB values of the whole image);
  * trace time: POV-Ray's own Trace Time, the median of several interleaved runs (+WT1), and
    its ratio to the 1-sample filter-off render;
  * instructions: callgrind's inclusive count of pov::TraceTask::Run (the render phase,
    +WT1) at a small size, and its ratio: the repeatable cost figure;
  * samples per pixel: camera rays per image pixel, (POV-Ray's Pixels + Samples) / (W H);
  * receding plane: the moire figure, qmap-compare --lowfreq 0.1 against the reference over
    the rows from just below the horizon to two thirds of the height;
  * receding plane, 8-frame dolly (receding_plane_dolly.pov): the temporal flicker, the mean
    over the 7 consecutive frame pairs of qmap-compare's mean absolute difference over the
    static region (the rows just below the horizon, whose ideal image does not change).

Writes bench/results/aa.md and aa.csv (--quick: aa-quick.*), docs/images/aa_crops.png (the
receding plane near the horizon: 1 spp off | 1 spp on | +A0.3 off), the raw measurements to
build/bench/aa/raw.json and the images and callgrind files to build/bench/aa/. --smoke
(32x24, one run, for ctest) writes everything under --out (default build/bench/aa-smoke).
Run through bench/aa.sh.
"""
import argparse
import concurrent.futures
import csv
import datetime
import glob
import json
import math
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import bench  # noqa: E402  (run_pov, the statistics regexes, log)

SCENES_DIR = os.path.join(HERE, "aa", "scenes")
BENCH_SCENES_DIR = os.path.join(HERE, "scenes")
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
LOWFREQ_CUTOFF = 0.1  # cycles per pixel: moire patterns 10 pixels or more across

# (key, scene file, title)
STILLS = [("tone_sphere", "tone_sphere.pov", "tone sphere"),
          ("still_life", "still_life_filter.pov", "still life"),
          ("receding_plane", "receding_plane.pov", "receding plane")]
DOLLY = ("receding_plane_dolly", "receding_plane_dolly.pov", "receding plane, 8-frame dolly")

# (key, label, POV-Ray antialiasing options, filter)
REFERENCE = "ref"
BASELINE = "off1"
METHODS = [
    (REFERENCE, "reference: 16 spp (+A0.0 +AM1 +R4), filter off", ["+A0.0", "+AM1", "+R4", "+J1.0"], 0),
    ("off1", "1 spp (-A), filter off", ["-A"], 0),
    ("on1", "1 spp (-A), filter on", ["-A"], 1),
    ("aa_off", "+A0.3, filter off", ["+A0.3", "+AM1", "+R3", "+J1.0"], 0),
    ("aa_on", "+A0.3, filter on", ["+A0.3", "+AM1", "+R3", "+J1.0"], 1),
]
METHOD = {m[0]: m for m in METHODS}
CROP_METHODS = ["off1", "on1", "aa_off"]

MEAN_RE = re.compile(r"^mean abs diff: (\S+)$", re.M)
RMSE_RE = re.compile(r"^RMSE:\s+(\S+)$", re.M)
LOWFREQ_RE = re.compile(r"^lowfreq:\s+(\S+) ", re.M)


def log(msg):
    bench.log(msg)


# ----------------------------------------------------------------------------------------------
# Regions of the receding plane (its horizon is at row H/3 at any size, see the scene)
# ----------------------------------------------------------------------------------------------
def regions(w, h):
    top = math.ceil(h / 3) + 1  # the first row wholly below the horizon, plus one
    static_end = max(top + 1, math.floor(h / 3 + 0.08 * h))
    moire_end = max(top + 1, math.floor(2 * h / 3))
    cw, ch = max(1, w // 4), max(1, h // 4)
    cy = max(0, round(h / 3 - h / 24))
    return {
        # the flicker region: r = 1 .. 0.08 H rows below the horizon
        "static": (0, top, w, min(h, static_end)),
        # the moire region: from just below the horizon to 2/3 of the height
        "moire": (0, top, w, min(h, moire_end)),
        # the crop of the picture: the middle quarter of the width, H/4 rows from H/24 above
        # the horizon
        "crop": (w // 2 - cw // 2, cy, w // 2 - cw // 2 + cw, min(h, cy + ch)),
    }


def region_arg(r):
    return "%d,%d,%d,%d" % r


# ----------------------------------------------------------------------------------------------
# Rendering
# ----------------------------------------------------------------------------------------------
class Job:
    """One scene rendered by one method."""

    def __init__(self, scene, method):
        self.scene, self.method = scene, method

    @property
    def key(self):
        return "%s/%s" % (self.scene[0], self.method)

    @property
    def name(self):
        return "%s-%s" % (self.scene[0], self.method)


def pov_args(exe, job, size, out, keyword, extra=()):
    aa, filt = METHOD[job.method][2], METHOD[job.method][3]
    args = [exe, "+I" + os.path.join(SCENES_DIR, job.scene[1]), "+L" + SCENES_DIR, "+L" + BENCH_SCENES_DIR,
            "Declare=QMF=%d" % filt, "+W%d" % size[0], "+H%d" % size[1],
            "-D", "+WT1", "-V", "+GS", "+GR", "-GW", "-GD", "+FN", "+O" + out] + aa
    if not keyword:
        args.append("Declare=QMF_Keyword=0")
    return args + list(extra)


def probe_filter(exe, work):
    """True when povray-qmap parses `filter` in a qmap block, False when it rejects it (a
    povray-qmap from before the filter). The reason is returned as the second value."""
    out = os.path.join(work, "probe.png")
    job = Job(STILLS[0], "on1")
    p = subprocess.run(pov_args(exe, job, (8, 6), out, True), cwd=work, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    if p.returncode == 0 and "POV-Ray finished" in p.stdout:
        return True, ""
    lines = p.stdout.splitlines()
    err = [l for i, l in enumerate(lines) if "Parse Error" in l or (i and "Parse Error" in lines[i - 1])]
    p0 = subprocess.run(pov_args(exe, Job(STILLS[0], "off1"), (8, 6), out, False), cwd=work,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p0.returncode != 0:
        raise RuntimeError("povray-qmap cannot render %s even without the filter keyword:\n%s"
                           % (job.scene[1], p0.stdout[-2000:]))
    return False, " ".join(" ".join(err).split())[:200]


def stats_of(text, size):
    px = bench.PIXELS_RE.search(text)
    pixels, samples = (int(px.group(1)), int(px.group(2))) if px else (0, 0)
    return {"pixels": pixels, "samples": samples,
            "rays_per_pixel": (pixels + samples) / float(size[0] * size[1]) if pixels else None}


def render_time(exe, job, size, work, keyword):
    out = os.path.join(work, job.name + ".png")
    p = bench.run_pov(pov_args(exe, job, size, out, keyword), work, job.name,
                      lambda text: bench.TRACE_RE.search(text) is not None)
    m = bench.TRACE_RE.search(p.stdout)
    st = stats_of(p.stdout, size)
    st["trace_s"] = float(m.group(1))
    return st


def callgrind(exe, job, size, cgdir, keyword):
    out = os.path.join(cgdir, job.name + ".callgrind")
    img = os.path.join(cgdir, job.name + ".png")
    args = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + \
        pov_args(exe, job, size, img, keyword)
    bench.run_pov(args, cgdir, job.name + " (callgrind)", lambda text: "POV-Ray finished" in text)
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    for line in ann.splitlines():
        m = re.match(r"^\s*([0-9,]+)\s+\(.*?\)\s+(.*)$", line)
        if m and "pov::TraceTask::Run() [" in m.group(2):
            return job.key, int(m.group(1).replace(",", ""))
    raise RuntimeError("callgrind: no pov::TraceTask::Run in %s" % out)


def render_frames(exe, job, size, frames, work, keyword):
    d = os.path.join(work, job.name)
    os.makedirs(d, exist_ok=True)
    for f in glob.glob(os.path.join(d, "*.png")):
        os.remove(f)
    bench.run_pov(pov_args(exe, job, size, os.path.join(d, "frame.png"), keyword,
                           ["+KFI1", "+KFF%d" % frames]),
                  work, job.name, lambda text: "POV-Ray finished" in text)
    # POV-Ray numbers the frames with as many digits as the last one needs
    names = sorted(glob.glob(os.path.join(d, "frame*.png")),
                   key=lambda p: int(re.search(r"(\d+)\.png$", p).group(1)))
    if len(names) != frames:
        raise RuntimeError("%s: expected %d frames, found %d" % (job.name, frames, len(names)))
    return names


def compare(qcmp, ref, test, *opts):
    p = subprocess.run([qcmp, ref, test] + list(opts), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode not in (0, 1):
        raise RuntimeError("qmap-compare %s %s %s: %s" % (ref, test, " ".join(opts), p.stderr.strip()))
    return p.stdout


def first_float(regex, text):
    m = regex.search(text)
    if not m:
        raise RuntimeError("qmap-compare printed no %s:\n%s" % (regex.pattern, text))
    return float(m.group(1))


# ----------------------------------------------------------------------------------------------
# The crops picture
# ----------------------------------------------------------------------------------------------
def crops_picture(images, labels, crop, out):
    x0, y0, x1, y1 = crop
    w, h = x1 - x0, y1 - y0
    scale = 2 if w <= 400 else 1
    pw, ph, strip = w * scale, h * scale, 24
    tmp = []
    for i, (img, label) in enumerate(zip(images, labels)):
        panel = out + ".panel%d.png" % i
        args = ["oiiotool", img, "--cut", "%dx%d+%d+%d" % (w, h, x0, y0),
                "--resample:interp=0", "%dx%d" % (pw, ph),
                "--pattern", "constant:color=1,1,1", "%dx%d" % (pw, ph + strip), "3",
                "--paste", "+0+%d" % strip]
        if os.path.exists(FONT):
            args += ["--text:x=6:y=18:size=15:color=0,0,0:font=%s" % FONT, label]
        subprocess.run(args + ["-o", panel], check=True, stdout=subprocess.DEVNULL)
        tmp.append(panel)
    subprocess.run(["oiiotool"] + tmp + ["--mosaic:pad=4", "%dx1" % len(tmp), "-o", out], check=True,
                   stdout=subprocess.DEVNULL)
    for t in tmp:
        os.remove(t)
    if not os.path.exists(FONT):
        log("aa: warning: no %s (fonts-dejavu-core): the crops are not labelled" % FONT)


# ----------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true", help="320x240, 3 runs, no callgrind of the reference")
    mode.add_argument("--smoke", action="store_true",
                      help="32x24, one run, 2 frames, callgrind of the tone sphere's 1-spp renders only (ctest)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, help="timing runs per configuration (default 5, quick 3, smoke 1)")
    ap.add_argument("--size", help="image size WxH (default 640x480, quick 320x240, smoke 32x24)")
    ap.add_argument("--cg-size", help="callgrind image size (default 160x120, smoke 32x24)")
    ap.add_argument("--frames", type=int, help="frames of the dolly (default 8, smoke 2)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel callgrind runs and comparisons")
    ap.add_argument("--out", help="where the table goes (default bench/results; smoke: build/bench/aa-smoke)")
    ap.add_argument("--crops", help="the crops picture (default docs/images/aa_crops.png; "
                                    "quick and smoke: build/bench/aa-quick or aa-smoke)")
    ap.add_argument("--report-only", action="store_true",
                    help="print the table again from the last run's measurements (raw.json)")
    a = ap.parse_args()

    tag = "smoke" if a.smoke else ("quick" if a.quick else "full")
    runs = a.runs or {"smoke": 1, "quick": 3, "full": 5}[tag]
    size = tuple(int(v) for v in (a.size or {"smoke": "32x24", "quick": "320x240", "full": "640x480"}[tag]).split("x"))
    cg_size = tuple(int(v) for v in (a.cg_size or ("32x24" if a.smoke else "160x120")).split("x"))
    frames = a.frames or (2 if a.smoke else 8)
    if frames < 2:
        sys.exit("aa: --frames needs at least 2 (the flicker compares consecutive frames)")
    build = os.path.abspath(a.build)
    # povray-qmap enforces povray.conf: run it with the build's HOME, whose
    # povray.conf permits the sources and the build tree (cmake/QMapPovrayHome.cmake)
    if os.path.isdir(os.path.join(build, "povray-home")):
        os.environ["HOME"] = os.path.join(build, "povray-home")
    exe = os.path.join(build, "bin", "povray-qmap")
    qcmp = os.path.join(build, "bin", "qmap-compare")
    for e in (exe, qcmp):
        if not os.access(e, os.X_OK):
            sys.exit("aa: %s not found (build first: cmake --build build)" % e)
    work = os.path.join(build, "bench", "aa" if tag == "full" else "aa-" + tag)
    out_dir = os.path.abspath(a.out or (work if a.smoke else os.path.join(HERE, "results")))
    base = "aa" if tag == "full" else "aa-" + tag
    crops = os.path.abspath(a.crops or (os.path.join(ROOT, "docs", "images", "aa_crops.png") if tag == "full"
                                        else os.path.join(work, base + "_crops.png")))
    cgdir = os.path.join(work, "callgrind")
    for d in (work, cgdir, out_dir, os.path.dirname(crops)):
        os.makedirs(d, exist_ok=True)
    raw_path = os.path.join(work, "raw.json")

    if a.report_only:
        with open(raw_path) as fh:
            raw = json.load(fh)
    else:
        raw = measure(a, tag, exe, qcmp, work, cgdir, crops, runs, size, cg_size, frames)
        with open(raw_path, "w") as fh:
            json.dump(raw, fh, indent=1)
    report(raw, out_dir, base, crops)


def measure(a, tag, exe, qcmp, work, cgdir, crops, runs, size, cg_size, frames):
    t0 = datetime.datetime.now()
    keyword, why = probe_filter(exe, work)
    methods = [m[0] for m in METHODS if keyword or not m[3]]
    if not keyword:
        log("aa: povray-qmap does not know the filter keyword (%s): measuring the filter-off "
            "methods only" % why)
    jobs = [Job(s, m) for s in STILLS for m in methods]

    # ---- timing: interleaved runs, one render at a time ------------------------------------
    times = {j.key: [] for j in jobs}
    log("aa: timing %d renders x %d runs at %dx%d (+WT1)" % (len(jobs), runs, size[0], size[1]))
    for r in range(runs):
        rot = jobs[r % len(jobs):] + jobs[:r % len(jobs)]  # rotate the order every run
        for j in rot:
            times[j.key].append(render_time(exe, j, size, work, keyword))
        log("aa:   run %d/%d done" % (r + 1, runs))

    # ---- the dolly's frames ----------------------------------------------------------------
    log("aa: rendering the dolly, %d frames at %dx%d, %d methods" % (frames, size[0], size[1], len(methods)))
    frame_files = {m: render_frames(exe, Job(DOLLY, m), size, frames, work, keyword) for m in methods}

    # ---- callgrind -------------------------------------------------------------------------
    cg_jobs = [j for j in jobs if not (tag == "quick" and j.method == REFERENCE)
               and not (tag == "smoke" and (j.scene[0] != "tone_sphere" or j.method not in ("off1", "on1")))]
    log("aa: callgrind on %d renders at %dx%d (%d parallel)" % (len(cg_jobs), cg_size[0], cg_size[1], a.jobs))
    ir = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for k, n in ex.map(lambda j: callgrind(exe, j, cg_size, cgdir, keyword),
                           sorted(cg_jobs, key=lambda j: j.method != REFERENCE)):
            ir[k] = n

    # ---- image measures --------------------------------------------------------------------
    log("aa: comparing")
    reg = regions(*size)
    img = {j.key: os.path.join(work, j.name + ".png") for j in jobs}
    quality = {}
    tasks = []
    for j in jobs:
        ref = img["%s/%s" % (j.scene[0], REFERENCE)]
        tasks.append((j.key, "rmse", [ref, img[j.key]]))
        if j.scene[0] == "receding_plane":
            tasks.append((j.key, "moire", [ref, img[j.key], "--region", region_arg(reg["moire"]),
                                           "--lowfreq", str(LOWFREQ_CUTOFF)]))
    for m in methods:
        for i in range(frames - 1):
            tasks.append(("%s/%s" % (DOLLY[0], m), "pair%d" % i,
                          [frame_files[m][i], frame_files[m][i + 1], "--region", region_arg(reg["static"])]))

    def run_task(t):
        key, what, args = t
        text = compare(qcmp, *args)
        if what == "rmse":
            return key, what, first_float(RMSE_RE, text)
        if what == "moire":
            return key, what, first_float(LOWFREQ_RE, text)
        return key, what, first_float(MEAN_RE, text)

    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for key, what, v in ex.map(run_task, tasks):
            quality.setdefault(key, {})[what] = v
    flicker = {}
    for m in methods:
        q = quality.get("%s/%s" % (DOLLY[0], m), {})
        pairs = [q["pair%d" % i] for i in range(frames - 1)]
        flicker[m] = statistics.mean(pairs) if pairs else None

    # ---- the crops -------------------------------------------------------------------------
    crop_methods = [m for m in CROP_METHODS if m in methods]  # without the filter: two panels
    crops_picture([img["receding_plane/%s" % m] for m in crop_methods],
                  [METHOD[m][1] for m in crop_methods], reg["crop"], crops)
    log("aa: wrote %s" % crops)

    return {"t0": t0.isoformat(), "tag": tag, "runs": runs, "size": list(size), "cg_size": list(cg_size),
            "frames": frames, "filter_keyword": keyword, "filter_missing_why": why, "methods": methods,
            "times": times, "ir": ir, "quality": quality, "flicker": flicker, "regions": reg,
            "elapsed_s": (datetime.datetime.now() - t0).total_seconds(),
            "povray_qmap": subprocess.run(["git", "-C", ROOT, "log", "-1", "--format=%h %s"],
                                          stdout=subprocess.PIPE, text=True).stdout.strip()}


def report(raw, out_dir, base, crops):
    methods = raw["methods"]
    size, cg_size = raw["size"], raw["cg_size"]

    def med(key):
        t = raw["times"].get(key)
        return statistics.median(x["trace_s"] for x in t) if t else None

    rows = []
    for s in STILLS:
        base_t = med("%s/%s" % (s[0], BASELINE))
        base_ir = raw["ir"].get("%s/%s" % (s[0], BASELINE))
        for m in METHODS:
            key = "%s/%s" % (s[0], m[0])
            have = m[0] in methods
            t = med(key) if have else None
            irv = raw["ir"].get(key)
            q = raw["quality"].get(key, {})
            rows.append({
                "scene": s[2], "method": m[1], "available": have,
                "spp": raw["times"][key][0]["rays_per_pixel"] if have else None,
                "rmse": q.get("rmse") if have and m[0] != REFERENCE else None,
                "trace_s": t, "time_ratio": t / base_t if t is not None and base_t else None,  # a 0 s render is 0x; a 0 s base has no ratio
                "Ir_M": irv / 1e6 if irv else None,
                "Ir_ratio": irv / base_ir if irv and base_ir else None,
                "moire": q.get("moire") if have and m[0] != REFERENCE else None,
                "flicker": raw["flicker"].get(m[0]) if have and s[0] == "receding_plane" else None,
            })

    def f(x, fmt):
        return "-" if x is None else (fmt % x)

    def bold(text):
        return text if text == "-" else "**%s**" % text

    stamp = datetime.datetime.fromisoformat(raw["t0"]).strftime("%Y-%m-%d %H:%M")
    reg = raw["regions"]
    head = ("povray-qmap anti-aliasing benchmark, %s, %s mode (%s): images %dx%d, trace time = median "
            "of %d interleaved runs, instructions = callgrind at %dx%d, all +WT1" %
            (stamp, raw["tag"], raw["povray_qmap"], size[0], size[1], raw["runs"], cg_size[0], cg_size[1]))
    md = ["# Anti-aliasing benchmark results", "", head, "",
          "| scene | method | spp | RMSE vs reference | trace s | **time ratio** | Ir (M) | **Ir ratio** "
          "| moire (x1e-4) | flicker |",
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if not r["available"]:
            md.append("| %s | %s | n/a | n/a | n/a | n/a | n/a | n/a | %s | %s |" % (
                r["scene"], r["method"], "n/a" if r["scene"] == "receding plane" else "-",
                "n/a" if r["scene"] == "receding plane" else "-"))
            continue
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["method"], f(r["spp"], "%.2f"), f(r["rmse"], "%.4f"), f(r["trace_s"], "%.3f"),
            bold(f(r["time_ratio"], "%.2f")), f(r["Ir_M"], "%.1f"), bold(f(r["Ir_ratio"], "%.3f")),
            f(None if r["moire"] is None else r["moire"] * 1e4, "%.2f"),
            f(r["flicker"], "%.4f")))
    md += ["",
           "spp: camera rays per image pixel, (POV-Ray's Pixels + Samples) / (W H); +AM1 also traces "
           "each render block's top and left neighbours, and averages a supersampled pixel's centre "
           "ray with its 16 (+R4) or 9 (+R3) grid rays. RMSE: qmap-compare against the reference, "
           "over the RGB values of the whole image. time ratio and Ir ratio: against the 1-spp "
           "filter-off render of the same scene (Ir: callgrind, inclusive pov::TraceTask::Run). "
           "moire: qmap-compare --lowfreq %g against the reference over the region %s (rows from "
           "just below the horizon to 2/3 of the height), times 1e4. flicker: the mean absolute "
           "frame-to-frame difference (qmap-compare's mean abs diff over RGB, mean of %d pairs) of "
           "receding_plane_dolly.pov over the static region %s (the rows just below the horizon)." %
           (LOWFREQ_CUTOFF, region_arg(reg["moire"]), raw["frames"] - 1, region_arg(reg["static"]))]
    if not raw["filter_keyword"]:
        md += ["", "**The filter rows are missing:** this povray-qmap does not parse `filter` inside "
               "`qmap` (%s). The filter-off rows were rendered without the keyword "
               "(`Declare=QMF_Keyword=0`), which gives the binary marks." % raw["filter_missing_why"]]
    # the goal of issue 10, per scene
    goal = []
    for s in STILLS:
        by = {r["method"]: r for r in rows if r["scene"] == s[2]}
        on, aa = by[METHOD["on1"][1]], by[METHOD["aa_off"][1]]
        if on["available"] and on["rmse"] is not None and aa["rmse"] is not None:
            cost = on["Ir_ratio"] if on["Ir_ratio"] is not None else on["time_ratio"]
            goal.append("| %s | %.4f | %.4f | %s | %s | %s |" % (
                s[2], on["rmse"], aa["rmse"], "yes" if on["rmse"] <= aa["rmse"] else "no",
                f(cost, "%.3f"), "yes" if cost is not None and cost <= 1.15 else "no"))
    if goal:
        md += ["", "Goal (issue 10): filtered 1-spp RMSE at or below +A0.3's, at no more than 1.15x the "
               "1-spp cost (Ir ratio).", "",
               "| scene | RMSE 1 spp filter on | RMSE +A0.3 filter off | RMSE goal met | cost ratio | cost goal met |",
               "|---|---:|---:|---|---:|---|"] + goal
    md += ["", "Crops of the receding plane near the horizon (1 spp off | 1 spp on | +A0.3 off): %s, "
           "region %s." % (os.path.relpath(crops, ROOT), region_arg(reg["crop"])),
           "", "Benchmark run took %.0f s." % raw["elapsed_s"], ""]
    text = "\n".join(md)
    print(text)
    with open(os.path.join(out_dir, base + ".md"), "w") as fh:
        fh.write(text)
    with open(os.path.join(out_dir, base + ".csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow(r)
    log("aa: wrote %s/%s.md and %s.csv" % (out_dir, base, base))


if __name__ == "__main__":
    main()
