#!/usr/bin/env python3
"""povray-qmap benchmark (issue 7): the cost of Q-mapping, measured side by side.

Renders the benchmark scenes (bench/scenes) with stock POV-Ray and povray-qmap, with and
without Q-maps, and prints one table:

  * trace time: POV-Ray's own "Trace Time" (wall) and its CPU-seconds, medians of several
    interleaved runs (+WT1), at a timing size;
  * instructions: callgrind's count of the render phase (inclusive cost of
    pov::TraceTask::Run, +WT1) at a callgrind-friendly size; the qmap share is the inclusive
    cost of qmap::Stack::shade. Stock povray is stripped, so the stock row compares whole
    processes (parse + render) of both binaries;
  * samples per pixel of the +A0.3 rows (hatch edges trigger more antialiasing samples);
  * libqmap's per-point benchmark (Google Benchmark ns, and callgrind instructions per point).

Writes bench/results/results.md and results.csv (--quick: results-quick.*), the raw
measurements to build/bench/raw.json and the callgrind files to build/bench/callgrind/. Run through bench/run.sh.
"""
import argparse
import concurrent.futures
import csv
import datetime
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tarfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCENES = os.path.join(HERE, "scenes")

MODES = {0: "no qmap", 1: "one Q-map", 4: "one Q-map, filter off", 2: "full model", 3: "stack of four"}
SCENE_TITLES = {"still_life": "still life", "bunny": "bunny mesh"}
ISA_TITLES = {"baseline": "baseline path", "avx2": "AVX2 path"}


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------------------------
# Set-up: the bunny mesh include (generated once from libcgal-demo's bunny00.off)
# ----------------------------------------------------------------------------------------------
def ensure_bunny(build, work):
    inc = os.path.join(work, "bunny.inc")
    if os.path.exists(inc):
        return
    tarball = "/usr/share/doc/libcgal-dev/data.tar.gz"
    off = os.path.join(work, "bunny00.off")
    with tarfile.open(tarball) as t:
        member = t.getmember("data/meshes/bunny00.off")
        with t.extractfile(member) as src, open(off, "wb") as dst:
            shutil.copyfileobj(src, dst)
    subprocess.run([os.path.join(build, "bin", "qmap-mesh"), off, "-o", inc, "--name", "Bunny"],
                   check=True, stdout=subprocess.DEVNULL)


# ----------------------------------------------------------------------------------------------
# One render
# ----------------------------------------------------------------------------------------------
class Config:
    """isa: libqmap's path for povray-qmap's Q-maps (QMAP_ISA: baseline or avx2; include/qmap/isa.h),
    None for renders without a Q-map, which do not reach libqmap."""
    def __init__(self, scene, binary, mode, aa, isa=None):
        self.scene, self.binary, self.mode, self.aa = scene, binary, mode, aa
        self.isa = isa if binary == "qmap" and mode else None

    @property
    def key(self):
        return (self.scene, self.binary, self.mode, self.aa, self.isa)

    @property
    def name(self):
        return "%s-%s-m%d%s%s" % (self.scene, self.binary, self.mode, "-aa" if self.aa else "",
                                  "-" + self.isa if self.isa else "")

    @property
    def env(self):
        env = dict(os.environ)
        env["QMAP_ISA"] = self.isa or "baseline"
        return env


def pov_args(cfg, exe, work, size, out):
    args = [exe, "+I" + os.path.join(SCENES, cfg.scene + ".pov"), "+L" + SCENES, "+L" + work,
            "Declare=QM_Mode=%d" % cfg.mode, "+W%d" % size[0], "+H%d" % size[1],
            "-D", "+WT1", "-V", "+GS", "+GR", "-GW", "-GD", "+FN", "+O" + out]
    if cfg.aa:
        args += ["+A0.3"]
    else:
        args += ["-A"]
    return args


TRACE_RE = re.compile(r"Trace Time:.*\(\s*([0-9.]+) seconds\)\s*\n\s*using \d+ thread\(s\) with ([0-9.]+) CPU-seconds")
PIXELS_RE = re.compile(r"Pixels:\s+(\d+)\s+Samples:\s+(\d+)\s+Smpls/Pxl:\s+([0-9.]+)")
RAYS_RE = re.compile(r"^Rays:\s+(\d+)", re.M)


def run_pov(args, cwd, name, check, env=None):
    """Runs POV-Ray; retries twice when it fails (on a loaded machine POV-Ray 3.7 can give up
    with "Timed out waiting for worker thread startup")."""
    for attempt in range(3):
        p = subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        if p.returncode == 0 and check(p.stdout):
            return p
        log("bench:   %s failed (attempt %d), retrying: %s" % (name, attempt + 1, p.stdout.strip().splitlines()[-1:]))
    raise RuntimeError("render failed: %s\n%s" % (name, p.stdout[-2000:]))


def render_time(cfg, exes, work, size):
    out = os.path.join(work, cfg.name + ".png")
    p = run_pov(pov_args(cfg, exes[cfg.binary], work, size, out), work, cfg.name,
                lambda text: TRACE_RE.search(text) is not None, cfg.env)
    m = TRACE_RE.search(p.stdout)
    px = PIXELS_RE.search(p.stdout)
    pixels, samples = (int(px.group(1)), int(px.group(2))) if px else (0, 0)
    return float(m.group(1)), float(m.group(2)), pixels, samples


def callgrind(cfg, exes, work, size, cgdir):
    out = os.path.join(cgdir, cfg.name + ".callgrind")
    img = os.path.join(work, cfg.name + "-cg.png")
    args = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + \
        pov_args(cfg, exes[cfg.binary], work, size, img)
    p = run_pov(args, work, cfg.name + " (callgrind)", lambda text: "POV-Ray finished" in text, cfg.env)
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    res = {"total": None, "trace": None, "qmap": 0}
    for line in ann.splitlines():
        m = re.match(r"^\s*([0-9,]+)\s+\(.*?\)\s+(.*)$", line)
        if not m:
            continue
        n, what = int(m.group(1).replace(",", "")), m.group(2)
        if what.startswith("PROGRAM TOTALS") and res["total"] is None:
            res["total"] = n
        elif "pov::TraceTask::Run() [" in what and res["trace"] is None:
            res["trace"] = n
        elif ("qmap::detail::baseline::shade(" in what or "qmap::detail::avx2::shade(" in what):
            res["qmap"] += n  # Stack::shade's two paths (libqmap/src/shade_path.cpp, include/qmap/isa.h)
    px = PIXELS_RE.search(p.stdout)
    res["pixels"], res["samples"] = (int(px.group(1)), int(px.group(2))) if px else (0, 0)
    rays = RAYS_RE.search(p.stdout)
    res["rays"] = int(rays.group(1)) if rays else 0
    return cfg.key, res


# ----------------------------------------------------------------------------------------------
# libqmap per point
# ----------------------------------------------------------------------------------------------
def libqmap_points(build, quick, cgdir):
    """Per case: (case, benchmark name, {isa: ns}, {isa: instructions per point}), each libqmap
    path forced by QMAP_ISA (include/qmap/isa.h); the two benchmark runs alternate."""
    rows = []
    bench = os.path.join(build, "libqmap", "qmap_bench")
    ns = {}
    isas = ("baseline", "avx2")
    for isa in isas:
        if not os.path.exists(bench):
            break
        p = subprocess.run([bench, "--benchmark_min_time=%s" % ("0.05" if quick else "0.3"),
                            "--benchmark_format=csv"], stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, text=True, env=dict(os.environ, QMAP_ISA=isa))
        for r in csv.DictReader(l for l in p.stdout.splitlines() if not l.startswith("#")):
            if r.get("name") and r.get("cpu_time"):
                ns.setdefault(r["name"], {})[isa] = float(r["cpu_time"])
    points = os.path.join(build, "libqmap", "qmap_points")
    cases = [("plain", "BM_PlainSlabs"), ("plainf", "BM_PlainFiltered"), ("full", "BM_FullModel/fracture_samples:4"),
             ("fullf", "BM_FullFiltered"), ("stack4", "BM_StackOfFour"), ("photoreal", "BM_Photoreal")]
    count = 4096 * 5
    for case, bm in cases:
        ir = {}
        for isa in isas:
            if not os.path.exists(points):
                break
            out = os.path.join(cgdir, "qmap_points-%s-%s.callgrind" % (case, isa))
            p = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out,
                                "--toggle-collect=qmap_bench_shade*", points, case, str(count)],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               env=dict(os.environ, QMAP_ISA=isa))
            m = re.search(r"Collected : (\d+)", p.stdout)
            if m:
                ir[isa] = int(m.group(1)) / count
        rows.append((case, bm, ns.get(bm, {}), ir))
    return rows


# ----------------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer runs, smaller images (about 2 minutes)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--runs", type=int, help="timing runs per configuration (default 5, quick 3)")
    ap.add_argument("--size", help="timing image size WxH (default 640x480, quick 320x240)")
    ap.add_argument("--cg-size", default="160x120", help="callgrind image size (default 160x120)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel callgrind runs (counts do not depend on load)")
    ap.add_argument("--scenes", default="still_life,bunny")
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--report-only", action="store_true",
                    help="print the table again from the last run's measurements (build/bench/raw.json)")
    a = ap.parse_args()

    runs = a.runs or (3 if a.quick else 5)
    size = tuple(int(v) for v in (a.size or ("320x240" if a.quick else "640x480")).split("x"))
    cg_size = tuple(int(v) for v in a.cg_size.split("x"))
    scenes = a.scenes.split(",")
    build = os.path.abspath(a.build)
    # povray-qmap enforces povray.conf: run it with the build's HOME, whose
    # povray.conf permits the sources and the build tree (cmake/QMapPovrayHome.cmake)
    if os.path.isdir(os.path.join(build, "povray-home")):
        os.environ["HOME"] = os.path.join(build, "povray-home")
    exes = {"stock": "/usr/bin/povray", "qmap": os.path.join(build, "bin", "povray-qmap")}
    for e in exes.values():
        if not os.access(e, os.X_OK):
            sys.exit("bench: %s not found (build first: cmake --build build)" % e)
    work = os.path.join(build, "bench")
    cgdir = os.path.join(work, "callgrind")
    os.makedirs(cgdir, exist_ok=True)
    os.makedirs(a.out, exist_ok=True)
    if "bunny" in scenes:
        ensure_bunny(build, work)

    # Rows: (label, A config, B config) per scene.
    rows = []
    for s in scenes:
        rows.append((s, "stock povray vs povray-qmap, no qmap", Config(s, "stock", 0, False), Config(s, "qmap", 0, False)))
        # quick mode: the mesh scene without its AA rows (its parse dominates every run)
        for aa in ((False,) if a.quick and s == "bunny" else (False, True)):
            # libqmap's baseline path (as Debian builds it), and without AA its AVX2 path too
            # (QMAP_ISA forces each; include/qmap/isa.h)
            for isa in (("baseline",) if aa else ("baseline", "avx2")):
                for m in (1, 4, 2, 3):
                    rows.append((s, "plain vs %s%s, %s" % (MODES[m], " +A0.3" if aa else "", ISA_TITLES[isa]),
                                 Config(s, "qmap", 0, aa), Config(s, "qmap", m, aa, isa)))
    configs = {}
    for _, _, A, B in rows:
        configs.setdefault(A.key, A)
        configs.setdefault(B.key, B)
    order = list(configs.values())

    t0 = datetime.datetime.now()
    raw_path = os.path.join(work, "raw-quick.json" if a.quick else "raw.json")
    if a.report_only:
        with open(raw_path) as fh:
            raw = json.load(fh)
        times = {tuple(json.loads(k)): v for k, v in raw["times"].items()}
        cg = {tuple(json.loads(k)): v for k, v in raw["cg"].items()}
        per_point = raw["per_point"]
        runs, size, cg_size, a.quick = raw["runs"], raw["size"], raw["cg_size"], raw["quick"]
        t0 = datetime.datetime.fromisoformat(raw["t0"])
    else:
        times, cg, per_point = measure(a, order, exes, work, cgdir, build, runs, size, cg_size, configs)
        with open(raw_path, "w") as fh:
            json.dump({"times": {json.dumps(list(k)): v for k, v in times.items()},
                       "cg": {json.dumps(list(k)): v for k, v in cg.items()},
                       "per_point": per_point, "runs": runs, "size": list(size), "cg_size": list(cg_size),
                       "quick": a.quick, "t0": t0.isoformat()}, fh)
    report(a, rows, times, cg, per_point, runs, size, cg_size, t0)


def measure(a, order, exes, work, cgdir, build, runs, size, cg_size, configs):
    # ---- timing: interleaved runs, one at a time ----------------------------------------------
    times = {k: [] for k in configs}
    log("bench: timing %d configurations x %d runs at %dx%d (+WT1)" % (len(order), runs, size[0], size[1]))
    for r in range(runs):
        rot = order[r % len(order):] + order[:r % len(order)]  # rotate the order every run
        for cfg in rot:
            times[cfg.key].append(render_time(cfg, exes, work, size))
        log("bench:   run %d/%d done" % (r + 1, runs))

    # ---- callgrind: the instruction counts (repeatable; run in parallel) ---------------------
    cg = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        # the slow (mesh) runs first, so the pool stays full
        # quick mode: callgrind on the still life only (the mesh costs 30 s per run under
        # valgrind, nearly all of it parsing)
        todo = [c for c in order if not (a.quick and c.scene == "bunny")]
        log("bench: callgrind on %d configurations at %dx%d (%d parallel)" % (len(todo), cg_size[0], cg_size[1], a.jobs))
        futs = [ex.submit(callgrind, c, exes, work, cg_size, cgdir)
                for c in sorted(todo, key=lambda c: c.scene != "bunny")]
        for f in futs:
            k, res = f.result()
            cg[k] = res

    log("bench: libqmap per-point benchmark")
    per_point = libqmap_points(build, a.quick, cgdir)
    return times, cg, per_point


def report(a, rows, times, cg, per_point, runs, size, cg_size, t0):

    # ---- the table ---------------------------------------------------------------------------
    def med(k, i):
        return statistics.median(t[i] for t in times[k])

    def spp(k, src):
        if src == "time":
            px, smp = times[k][0][2], times[k][0][3]
        else:
            px, smp = cg[k]["pixels"], cg[k]["samples"]
        return smp / px if px and smp else None

    table = []
    for s, label, A, B in rows:
        ta, tb = med(A.key, 0), med(B.key, 0)
        ca, cb = med(A.key, 1), med(B.key, 1)
        none = {"total": None, "trace": None, "qmap": 0, "rays": 0, "pixels": 0, "samples": 0}
        cga, cgb = cg.get(A.key, none), cg.get(B.key, none)
        if A.binary == "stock":
            ia, ib = cga["total"], cgb["total"]
            what = "whole process"
        else:
            ia, ib = cga["trace"], cgb["trace"]
            what = "render"
        share = cgb["qmap"] / cgb["trace"] if cgb["trace"] else 0.0
        table.append({
            "scene": SCENE_TITLES.get(s, s), "comparison": label,
            "trace_s_A": ta, "trace_s_B": tb, "trace_ratio": tb / ta if ta else float("nan"),
            "cpu_ratio": cb / ca if ca else float("nan"),
            "Ir_A": ia, "Ir_B": ib, "Ir_ratio": ib / ia if ia and ib else None, "Ir_of": what,
            "qmap_Ir_share": share if B.mode else 0.0,
            "spp_A": spp(A.key, "time") if A.aa else None, "spp_B": spp(B.key, "time") if B.aa else None,
            # cost per camera ray (every AA sample is one): the Q-map's own cost
            # once the extra samples it triggers are taken out
            "Ir_per_ray_ratio": ((ib / cgb["rays"]) / (ia / cga["rays"])
                                 if A.aa and ia and ib and cga["rays"] and cgb["rays"] else None),
        })

    stamp = t0.strftime("%Y-%m-%d %H:%M")
    head = ("povray-qmap benchmark, %s, %s mode: trace time = median of %d interleaved runs at %dx%d, "
            "instructions = callgrind at %dx%d, all +WT1" %
            (stamp, "quick" if a.quick else "full", runs, size[0], size[1], cg_size[0], cg_size[1]))

    def f(x, d=3):
        return "-" if x is None else ("%.*f" % (d, x))

    md = ["# Benchmark results", "", head, "",
          "| scene | comparison | trace s (A) | trace s (B) | **trace ratio** | CPU-s ratio | Ir A (M) | Ir B (M) | **Ir ratio** | qmap share of B's Ir | spp A | spp B | Ir/ray ratio |",
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in table:
        md.append("| %s | %s | %s | %s | **%s** | %s | %s | %s | **%s** | %s | %s | %s | %s |" % (
            r["scene"], r["comparison"], f(r["trace_s_A"]), f(r["trace_s_B"]), f(r["trace_ratio"], 2),
            f(r["cpu_ratio"], 2), f(r["Ir_A"] and r["Ir_A"] / 1e6, 1), f(r["Ir_B"] and r["Ir_B"] / 1e6, 1),
            f(r["Ir_ratio"], 3),
            ("%.1f%%" % (100 * r["qmap_Ir_share"])) if r["qmap_Ir_share"] else "-",
            f(r["spp_A"], 2), f(r["spp_B"], 2), f(r["Ir_per_ray_ratio"], 3)))
    md += ["", "A is the first of the comparison, B the second. Ir of the stock row: whole process "
           "(stock povray is stripped); every other row: the render phase (pov::TraceTask::Run). "
           "spp: antialiasing samples per pixel (POV-Ray's Smpls/Pxl). Ir/ray ratio (AA rows): "
           "instructions per camera ray (POV-Ray's Rays, every AA sample is one), B over A: the cost "
           "of the Q-map per sample, with the extra samples its hatch edges trigger taken out.", "",
           "## libqmap per point, each path forced (QMAP_ISA)", "",
           "| case | ns, baseline | ns, AVX2 | ns ratio | instructions, baseline | instructions, AVX2 | instructions ratio |",
           "|---|---:|---:|---:|---:|---:|---:|"]

    def ratio(d):
        return d["avx2"] / d["baseline"] if d.get("avx2") and d.get("baseline") else None

    for case, bm, ns, ir in per_point:
        if not isinstance(ns, dict):  # raw.json of a run before the two paths
            ns, ir = {"baseline": ns}, {"baseline": ir}
        md.append("| %s (%s) | %s | %s | %s | %s | %s | %s |" % (
            case, bm, f(ns.get("baseline"), 1), f(ns.get("avx2"), 1), f(ratio(ns), 2),
            f(ir.get("baseline"), 0), f(ir.get("avx2"), 0), f(ratio(ir), 3)))
    elapsed = (datetime.datetime.now() - t0).total_seconds()
    md += ["", "Bench run took %.0f s." % elapsed, ""]
    text = "\n".join(md)
    print(text)
    base = "results-quick" if a.quick else "results"  # a quick run never replaces the full table
    with open(os.path.join(a.out, base + ".md"), "w") as fh:
        fh.write(text)
    with open(os.path.join(a.out, base + ".csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(table[0].keys()))
        w.writeheader()
        for r in table:
            w.writerow(r)
    log("bench: wrote %s/%s.md and %s.csv" % (a.out, base, base))


if __name__ == "__main__":
    main()
