#!/usr/bin/env python3
"""The Q-map hook's and the ray cone's instructions per shading point (bench/RESULTS.md,
"Fourth pass: the hook and the ray cone"), for one or more povray-qmap binaries.

  bench/hook.sh [--scene still_life] [--size 160x120] [--work DIR] LABEL=BINARY ...
  bench/hook.sh before=/work/main/build/bin/povray-qmap after=build/bin/povray-qmap

Each binary renders bench/scenes/SCENE.pov under callgrind, +WT1 -A, at SIZE (bench/run.sh's
callgrind arguments), QMAP_ISA=baseline, in QM_Mode 0 (no qmap), 4 (one Q-map, filter off:
no ray cones, the same hook) and 1 (one Q-map, filtered: with ray cones). Per shading point
means per call of qmap::Stack::shade (its shadeHere, on the baseline path).

  * hook: the self cost of the POV-Ray functions around the call (Trace::
    ComputeLightedTexture and, where the compiler left them out of line, Ray::ConeWidthAt,
    QMap_Cone_Width_At and QMap_Shade_Input), mode 4 less mode 0;
  * cone: what a filtering Q-map adds in POV-Ray's own functions on top of that (self cost
    of TracePixel::operator(), CreateCameraRay, SetRayCone, SetPerspectiveRayCone, the
    functions above), mode 1 less mode 4.

Callgrind counts do not depend on the machine's load; the renders run one after the other.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")

HOOK = ("pov::Trace::ComputeLightedTexture(", "pov::Ray::ConeWidthAt(", "QMap_Cone_Width_At(",
        "QMap_Shade_Input(")
CONE = HOOK + ("pov::TracePixel::operator()(", "pov::TracePixel::CreateCameraRay(",
               "pov::TracePixel::SetRayCone(", "pov::TracePixel::SetPerspectiveRayCone(")
SHADE = ("qmap::Stack::shadeHere(", "qmap_shade_avx2", "qmap::detail::baseline::shade(",
         "qmap::detail::avx2::shade(")  # Stack::shade's paths (include/qmap/isa.h), old and new names


def render(binary, scene, mode, size, work, label):
    out = os.path.join(work, "%s-%s-m%d.callgrind" % (label, scene, mode))
    args = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, binary,
            "+I" + os.path.join(SCENES, scene + ".pov"), "+L" + SCENES, "+L" + work,
            "Declare=QM_Mode=%d" % mode, "+W%d" % size[0], "+H%d" % size[1],
            "-D", "+WT1", "-V", "+GS", "+GR", "-GW", "-GD", "+FN", "-A",
            "+O" + os.path.join(work, "%s-%s-m%d.png" % (label, scene, mode))]
    env = dict(os.environ, QMAP_ISA="baseline")
    p = subprocess.run(args, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    if p.returncode != 0 or "POV-Ray finished" not in p.stdout:
        sys.exit("hook: %s failed:\n%s" % (" ".join(args), p.stdout[-2000:]))
    return out


def self_costs(path):
    """{function: self Ir} from callgrind_annotate."""
    ann = subprocess.run(["callgrind_annotate", "--inclusive=no", "--threshold=100", path],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    costs = {}
    for line in ann.splitlines():
        m = re.match(r"^\s*([0-9,]+)\s+(?:\(.*?\)\s+)?(\S.*)$", line)
        if m and not m.group(2).startswith("PROGRAM TOTALS"):
            name = m.group(2).split(" [", 1)[0]
            name = name.split(":", 1)[1] if re.match(r"^[^:(]*\.(?:cpp|h|c):", name) else name
            costs[name] = costs.get(name, 0) + int(m.group(1).replace(",", ""))
    return costs


def calls_to(path, names_of):
    """How many calls callgrind recorded to the functions whose names contain one of names_of."""
    names, count, target = {}, 0, None
    with open(path) as f:
        for line in f:
            m = re.match(r"^cfn=\((\d+)\)(?: (.*))?$", line.rstrip("\n"))
            if m:
                if m.group(2) is not None:
                    names[m.group(1)] = m.group(2)
                target = names.get(m.group(1), "")
                continue
            if line.startswith("fn="):
                m = re.match(r"^fn=\((\d+)\)(?: (.*))?$", line.rstrip("\n"))
                if m and m.group(2) is not None:
                    names[m.group(1)] = m.group(2)
                target = None
                continue
            if line.startswith("calls=") and target is not None:
                if any(n in target for n in names_of):
                    count += int(line.split("=", 1)[1].split()[0])
                target = None
    return count


def share(costs, names):
    return sum(v for k, v in costs.items() if any(n in k for n in names))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("binaries", nargs="+", metavar="LABEL=BINARY")
    ap.add_argument("--scene", default="still_life")
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--work")
    a = ap.parse_args()
    size = tuple(int(v) for v in a.size.split("x"))
    work = a.work or tempfile.mkdtemp(prefix="hook.")
    os.makedirs(work, exist_ok=True)
    rows = []
    for item in a.binaries:
        label, _, binary = item.partition("=")
        if not binary or not os.access(binary, os.X_OK):
            sys.exit("hook: %s is not LABEL=BINARY with an executable BINARY" % item)
        cg = {m: render(binary, a.scene, m, size, work, label) for m in (0, 4, 1)}
        cost = {m: self_costs(cg[m]) for m in cg}
        calls = calls_to(cg[4], SHADE)
        calls1 = calls_to(cg[1], SHADE)
        hook = (share(cost[4], HOOK) - share(cost[0], HOOK)) / calls
        cone = (share(cost[1], CONE) - share(cost[4], CONE)) / calls1
        rows.append((label, calls, hook, cone))
        print("hook: %s: %d shade calls; hook %.1f, cone %.1f instructions per shading point" %
              (label, calls, hook, cone), file=sys.stderr)
    print("| binary | scene, size | Stack::shade calls | hook / point | cone / point |")
    print("|---|---|---:|---:|---:|")
    for label, calls, hook, cone in rows:
        print("| %s | %s, %dx%d | %d | %.1f | %.1f |" % (label, a.scene, size[0], size[1], calls, hook, cone))
    return 0


if __name__ == "__main__":
    sys.exit(main())
