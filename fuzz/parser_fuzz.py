#!/usr/bin/env python3
"""Mutation fuzzer for povray-qmap's qmap block parser (and the render behind it).

Each round takes a seed scene (fuzz/corpus/parser/*.pov: small scenes whose qmap
blocks come from the project's scenes and include files, and hand-written
seeds with lines blocks), mutates its qmap blocks or its lines blocks (numbers
replaced by special values, tokens deleted, duplicated or swapped, keywords of
either grammar inserted, braces dropped, mark strings rewritten), or adds a
random lines block (kinds, widths and bands, angle, samples, a qmap inside) to
a finish, so that the two grammars meet; renders it
at 32x24 with one thread and checks that povray-qmap

  * never dies by a signal (segfault, abort, sanitizer report under ASan),
  * never runs past the timeout (a hang),
  * either reports a parse error, or renders an image with no NaN pixel
    (OpenEXR output, counted with oiiotool --stats).

Failing scenes are copied to OUT/crash-*.pov, hang-*.pov or nan-*.pov.
Deterministic for a given --seed.

  fuzz/parser_fuzz.py --seconds 60 [--povray build/bin/povray-qmap]
  fuzz/parser_fuzz.py --replay DIR_OR_FILES...  (regression mode: every file must pass;
                                                 a "// expect: ok|error" line fixes the verdict)
  fuzz/parser_fuzz.py --make-seeds               (rewrites fuzz/corpus/parser/seed*.pov from scenes/)
"""
import argparse
import glob
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus", "parser")

SPECIAL = ["0", "-0", "-1", "1", "0.5", "2", "3", "13", "14", "63", "64", "65", "180", "181",
           "4096", "4097", "1e-9", "1e-13", "1e-300", "1e300", "1e308*10", "-1e308*10",
           "1e16", "2147483648", "-2147483649", "0.999999", "1.000001", "1e-320", "pi", "clock",
           "(1e300*1e300-1e300*1e300)"]  # the last is NaN where POV-Ray allows it
KEYWORDS = ["gap", "gap_base", "gap_bands", "width", "width_base", "width_bands", "scale",
            "rotate", "translate", "light_opacity", "diffuse_opacity", "width_adjust",
            "squiggle { amplitude %s wavelength %s }",
            "squiggle { amplitude 0.2 amplitude_noise { range <%s, 1> samples %s period 1 seed 1 } }",
            "squiggle { amplitude 0.3 wavelength_noise { range <%s, 2> samples 4 period %s } }",
            "fracture { angle %s period %s samples %s seed %s }",
            "slab_set { normal <%s, 0, 1> origin <0, %s, 0> gap %s width %s }",
            "marks { \"%s\" }", "in { color rgb %s operators %s, %s }",
            "out { color rgbft <1, 1, 1, %s, %s> operators %s, %s restore_light %s }",
            "in { color_map { [0 rgb 0] [%s rgb 1] } }", "matrix <%s,0,0, 0,1,0, 0,0,%s, 0,0,0>",
            "transform { scale %s }", "qmap { }", "{", "}", ",", "\"0101\"",
            "scale_base %s scale_bands %s", "rotate_base <0, %s, 30> rotate_bands %s",
            "fracture { angle %s angle_base %s angle_bands %s samples %s }",
            "screen_gap %s", "screen_gap 0.02 screen_foreshortening %s",
            "pattern { bozo scale %s threshold %s threshold_base %s threshold_bands %s }",
            "blend qmap { gap %s }, qmap { gap 2 width %s }, %s", "blend", "QMap_F_Cross_Hatch"]
# Items of a `lines` block (reference section 14), each kind as a switch and as a block.
LINE_ITEMS = "width %s width_base %s width_bands %s color rgbt <0, 0, 0, %s>"
LINES_KEYWORDS = ["profile %s", "inner %s", "boundary %s", "angle %s", "samples %s",
                  "profile { " + LINE_ITEMS + " }", "inner { " + LINE_ITEMS + " angle %s }",
                  "boundary { off " + LINE_ITEMS + " }", "profile { width %s }", "inner { angle %s }",
                  "qmap { scale %s marks { \"%s\" } }", "qmap { gap %s gap_base %s gap_bands %s }",
                  "qmap { pattern { bozo threshold %s } }", "lines { }", "{", "}", "off", "on",
                  "Outline"]
NUMBER = re.compile(r"(?<![A-Za-z_0-9.])-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|(?<![A-Za-z_0-9])\.\d+")
TOKEN = re.compile(r"\"[^\"]*\"|[A-Za-z_][A-Za-z_0-9]*|-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\S")


def qmap_blocks(text, keyword="qmap"):
    """(start, end) of every `qmap { ... }` (or `lines { ... }`: keyword), braces matched,
    outermost only."""
    spans, i = [], 0
    for m in re.finditer(r"\b%s\s*\{" % keyword, text):
        if m.start() < i:
            continue
        depth, j = 0, m.end() - 1
        while j < len(text):
            if text[j] == "{":
                depth += 1
            elif text[j] == "}":
                depth -= 1
                if depth == 0:
                    break
            j += 1
        spans.append((m.start(), j + 1))
        i = j + 1
    return spans


def value(rng):
    return rng.choice(SPECIAL) if rng.random() < 0.7 else repr(round(rng.uniform(-5, 70), rng.choice([0, 1, 3])))


def fill(kw, rng):
    """A keyword template with values (and, for marks, a mark string)."""
    n = kw.count("%s")
    if kw.startswith("marks") or "marks {" in kw:
        parts = []
        for k in range(n):
            if kw.split("%s")[k].rstrip().endswith('"'):
                parts.append("".join(rng.choice("0110x") for _ in range(rng.choice([1, 2, 4, 8, 9]))))
            else:
                parts.append(value(rng))
        return kw % tuple(parts)
    return kw % tuple(value(rng) for _ in range(n))


def mutate_block(block, rng, keywords=None):
    keywords = keywords or KEYWORDS
    for _ in range(1 if rng.random() < 0.6 else rng.randint(2, 4)):
        kind = rng.randrange(7)
        if kind <= 1:  # replace a number
            nums = list(NUMBER.finditer(block))
            if nums:
                m = rng.choice(nums)
                block = block[:m.start()] + value(rng) + block[m.end():]
                continue
        toks = list(TOKEN.finditer(block))
        if len(toks) < 3:
            continue
        t = rng.choice(toks[2:])  # keep "qmap {"
        if kind == 2:  # delete a token
            block = block[:t.start()] + block[t.end():]
        elif kind == 3:  # duplicate a token
            block = block[:t.start()] + t.group() + " " + block[t.start():]
        elif kind == 4:  # insert a keyword with values
            kw = rng.choice(keywords)
            if "%s" in kw:
                kw = fill(kw, rng)
            elif kw in ("{", "}", ",", "\"0101\"", "qmap { }", "lines { }", "on", "off"):
                pass
            else:
                kw = kw + " " + value(rng)
            block = block[:t.start()] + " " + kw + " " + block[t.start():]
        elif kind == 5:  # swap two tokens
            u = rng.choice(toks[2:])
            if u.start() > t.end():
                block = block[:t.start()] + u.group() + block[t.end():u.start()] + t.group() + block[u.end():]
        else:  # rewrite a mark string
            strs = [m for m in toks if m.group().startswith('"')]
            if strs:
                m = rng.choice(strs)
                s = "".join(rng.choice("01") for _ in range(rng.choice([0, 1, 2, 4, 8, 16])))
                block = block[:m.start()] + '"' + s + '"' + block[m.end():]
    return block


def random_lines(rng):
    """A lines block of random kinds, widths, bands, angle, samples and, now and then, a qmap."""
    items = []
    for _ in range(rng.randint(1, 5)):
        items.append(fill(rng.choice(LINES_KEYWORDS[:13]), rng))
    return "lines { " + " ".join(items) + " }"


def mutate(text, rng):
    """Mutates the scene's qmap blocks or its lines blocks; now and then adds a lines block
    to a finish that has a qmap, so that the two grammars meet."""
    lines = qmap_blocks(text, "lines")
    if rng.random() < 0.15:
        m = re.search(r"finish\s*\{", text)
        if m:
            text = text[:m.end()] + " " + random_lines(rng) + " " + text[m.end():]
        return text
    if lines and rng.random() < 0.35:
        start, end = rng.choice(lines)
        return text[:start] + mutate_block(text[start:end], rng, LINES_KEYWORDS) + text[end:]
    spans = qmap_blocks(text)
    if not spans:
        return text
    picks = rng.sample(spans, k=1 if rng.random() < 0.8 else rng.randint(1, len(spans)))
    for start, end in sorted(picks, reverse=True):
        text = text[:start] + mutate_block(text[start:end], rng) + text[end:]
    return text


def nan_count(exr):
    try:
        out = subprocess.run(["oiiotool", "--stats", exr], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.TimeoutExpired):
        return 0
    m = re.search(r"NanCount:\s*([\d\s]+)", out)
    return sum(int(x) for x in m.group(1).split()) if m else 0


def ub_in_libqmap(err):
    """A UBSan report whose stack has a libqmap frame. libqmap's sanitizer build
    aborts on its own undefined behaviour (-fno-sanitize-recover); POV-Ray
    3.7.0.10 has some of its own (parse.cpp's Post_Process casts every compound
    object, light sources too, to CSG), which UBSan reports and goes on."""
    for report in err.split("runtime error:")[1:]:
        frames = re.findall(r"^\s+#\d+ .*$", report.split("\n\n")[0], re.M)
        if any(re.search(r"qmap::|QMap|/libqmap/", f) for f in frames):
            return True
    return False


def run(povray, scene, work, timeout):
    """('ok' | 'error' | 'crash' | 'hang' | 'nan', detail)."""
    pov = os.path.join(work, "scene.pov")
    exr = os.path.join(work, "out.exr")
    with open(pov, "w") as f:
        f.write(scene)
    if os.path.exists(exr):
        os.remove(exr)
    cmd = [povray, "+I" + pov, "+O" + exr, "+FE", "+W32", "+H24", "-D", "+WT1", "-V",
           "+L" + os.path.join(ROOT, "include_files")]
    env = dict(os.environ, HOME=work)
    env.setdefault("ASAN_OPTIONS", "detect_leaks=0")
    try:
        p = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, errors="replace",
                           timeout=timeout, start_new_session=True)
    except subprocess.TimeoutExpired:
        return "hang", "timeout after %d s" % timeout
    err = p.stderr
    if p.returncode < 0:
        return "crash", "signal %s\n%s" % (signal.Signals(-p.returncode).name, err[-2000:])
    if "AddressSanitizer" in err or "ThreadSanitizer" in err or ub_in_libqmap(err):
        return "crash", err[-4000:]
    if p.returncode != 0:
        if "Parse Error" in err or "Fatal error" in err or "Render failed" in err:
            m = re.search(r"Parse Error: .*", err)
            return "error", m.group() if m else err[-300:]
        return "crash", "exit %d\n%s" % (p.returncode, err[-2000:])
    if os.path.exists(exr):
        n = nan_count(exr)
        if n:
            return "nan", "%d NaN channel values" % n
    return "ok", ""


def seeds():
    files = sorted(glob.glob(os.path.join(CORPUS, "*.pov")))
    if not files:
        sys.exit("parser_fuzz: no seeds in %s (run --make-seeds)" % CORPUS)
    return [(f, open(f).read()) for f in files]


TEMPLATE = """// Seed for fuzz/parser_fuzz.py, generated by --make-seeds from %s
#version 3.7;
#include "qmap.inc"
#include "qmap_styles.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { diffuse 0.8 specular 0.2
    %s
  }
}
plane { y, -1 pigment { color rgb 0.9 } finish { qmap { scale 0.1 marks { "00000001" } } } }
"""


def make_seeds(povray):
    os.makedirs(CORPUS, exist_ok=True)
    for f in glob.glob(os.path.join(CORPUS, "seed*.pov")):  # the hand-written seeds stay
        os.remove(f)
    sources = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.pov")) +
                     glob.glob(os.path.join(ROOT, "tests", "render", "scenes", "*.pov")) +
                     glob.glob(os.path.join(ROOT, "include_files", "qmap_styles.inc")))
    blocks, seen = [], set()
    for src in sources:
        text = open(src).read()
        for start, end in qmap_blocks(text):
            b = text[start:end]
            key = re.sub(r"\s+", " ", b)
            if key not in seen and len(b) < 1500:
                seen.add(key)
                blocks.append((os.path.relpath(src, ROOT), b))
    kept = 0
    with tempfile.TemporaryDirectory() as work:
        for src, b in blocks:
            scene = TEMPLATE % (src, b.replace("\n", "\n    "))
            status, _ = run(povray, scene, work, 60)
            if status == "ok":
                kept += 1
                with open(os.path.join(CORPUS, "seed%03d.pov" % kept), "w") as f:
                    f.write(scene)
    print("parser_fuzz: %d of %d qmap blocks kept as seeds in %s" % (kept, len(blocks), CORPUS))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--povray", default=os.environ.get("QMAP_POVRAY", os.path.join(ROOT, "build", "bin", "povray-qmap")))
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--runs", type=int, default=0, help="stop after this many scenes (0: no limit)")
    ap.add_argument("--timeout", type=int, default=30, help="seconds per scene before it counts as a hang")
    ap.add_argument("--seed", type=int, default=int(time.time()))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "fuzz", "parser-findings"))
    ap.add_argument("--replay", nargs="*", help="files or directories that must all pass")
    ap.add_argument("--make-seeds", action="store_true")
    a = ap.parse_args()
    if not os.access(a.povray, os.X_OK):
        sys.exit("parser_fuzz: no povray-qmap at %s (build it, or --povray)" % a.povray)
    if a.make_seeds:
        make_seeds(a.povray)
        return 0
    if a.replay is not None:
        files = []
        for x in a.replay or [CORPUS]:
            files += sorted(glob.glob(os.path.join(x, "*.pov"))) if os.path.isdir(x) else [x]
        bad = 0
        with tempfile.TemporaryDirectory() as work:
            for f in files:
                text = open(f).read()
                status, detail = run(a.povray, text, work, a.timeout)
                # A scene may state its verdict: "// expect: ok" or "// expect: error".
                m = re.search(r"^// expect: (ok|error)\b", text, re.M)
                if status in ("crash", "hang", "nan") or (m and status != m.group(1)):
                    bad += 1
                    print("FAIL %s: %s (expected %s) %s" % (f, status, m.group(1) if m else "no failure", detail))
        print("parser_fuzz: replayed %d scenes, %d failures" % (len(files), bad))
        return 1 if bad else 0

    rng = random.Random(a.seed)
    corpus = seeds()
    os.makedirs(a.out, exist_ok=True)
    counts = {}
    end = time.time() + a.seconds
    n = 0
    with tempfile.TemporaryDirectory() as work:
        while time.time() < end and (a.runs == 0 or n < a.runs):
            name, text = rng.choice(corpus)
            scene = mutate(text, rng)
            status, detail = run(a.povray, scene, work, a.timeout)
            counts[status] = counts.get(status, 0) + 1
            n += 1
            if status in ("crash", "hang", "nan"):
                path = os.path.join(a.out, "%s-%d-%d.pov" % (status, a.seed, n))
                with open(path, "w") as f:
                    f.write("// %s from %s: %s\n" % (status, os.path.basename(name), detail.splitlines()[0] if detail else ""))
                    f.write(scene)
                print("parser_fuzz: %s -> %s\n%s" % (status, path, detail[:1500]), flush=True)
    print("parser_fuzz: seed %d, %d scenes in %.0f s: %s" % (
        a.seed, n, a.seconds, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    return 1 if any(counts.get(k) for k in ("crash", "hang", "nan")) else 0


if __name__ == "__main__":
    sys.exit(main())
