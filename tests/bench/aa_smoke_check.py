#!/usr/bin/env python3
"""Runs bench/aa.sh --smoke and checks what it writes: the Markdown table (header, one row
per scene and method, ten cells each, numbers where numbers belong), the CSV, the raw
measurements and the crops picture. Timings are never checked, only that they are numbers.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys

SCENES = ["tone sphere", "still life", "receding plane"]
METHODS = ["reference: 16 spp (+A0.0 +AM1 +R4), filter off", "1 spp (-A), filter off",
           "1 spp (-A), filter on", "+A0.3, filter off", "+A0.3, filter on"]
HEADER = ("| scene | method | spp | RMSE vs reference | trace s | **time ratio** | Ir (M) | **Ir ratio** "
          "| moire (x1e-4) | flicker |")
CSV_FIELDS = ["scene", "method", "available", "spp", "rmse", "trace_s", "time_ratio", "Ir_M", "Ir_ratio",
              "moire", "flicker"]
NUMBER = re.compile(r"^\**-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?\**$")

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--aa", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    p = subprocess.run(["sh", a.aa, "--smoke", "--build", a.build, "--out", a.out],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode != 0:
        sys.exit("bench/aa.sh --smoke failed with exit status %d" % p.returncode)

    with open(os.path.join(a.build, "bench", "aa-smoke", "raw.json")) as fh:
        raw = json.load(fh)
    filt = raw["filter_keyword"]
    md_path = os.path.join(a.out, "aa-smoke.md")
    with open(md_path) as fh:
        lines = fh.read().splitlines()
    check(HEADER in lines, "%s: no table header %r" % (md_path, HEADER))
    start = lines.index(HEADER) + 2 if HEADER in lines else len(lines)
    check(start <= len(lines) and lines[start - 1].startswith("|---|"), "no separator row under the header")
    rows = []
    for l in lines[start:]:
        if not l.startswith("|"):
            break
        rows.append([c.strip() for c in l.strip("|").split("|")])
    check(len(rows) == len(SCENES) * len(METHODS),
          "expected %d rows, found %d" % (len(SCENES) * len(METHODS), len(rows)))
    for i, cells in enumerate(rows):
        where = "row %d (%s)" % (i + 1, " | ".join(cells[:2]))
        if len(cells) != 10:
            check(False, "%s: %d cells, expected 10" % (where, len(cells)))
            continue
        scene, method = cells[0], cells[1]
        check(scene == SCENES[i // len(METHODS)], "%s: scene %r" % (where, scene))
        check(method == METHODS[i % len(METHODS)], "%s: method %r" % (where, method))
        available = filt or "filter on" not in method
        if not available:
            check(all(c in ("n/a", "-") for c in cells[2:]), "%s: a missing method with numbers" % where)
            continue
        ref = method.startswith("reference")
        plane = scene == "receding plane"
        # spp, RMSE, trace s, time ratio, Ir (M), Ir ratio, moire, flicker
        want = {2: True, 3: not ref, 4: True, 5: True,
                6: scene == "tone sphere" and "1 spp" in method, 7: scene == "tone sphere" and "1 spp" in method,
                8: plane and not ref, 9: plane}
        # A base render that took 0.000 s (below the timer's resolution at the smoke size) has no
        # time ratio: every other cell is still checked.
        b = (i // len(METHODS)) * len(METHODS) + 1  # the scene's 1 spp, filter off row
        base_zero = b < len(rows) and len(rows[b]) > 4 and rows[b][4] == "0.000"
        for col, numeric in want.items():
            c = cells[col]
            if col == 5 and base_zero and c == "-":
                continue
            if numeric:
                check(bool(NUMBER.match(c)), "%s: cell %d is %r, expected a number" % (where, col + 1, c))
            else:
                check(c == "-", "%s: cell %d is %r, expected -" % (where, col + 1, c))
        if not ref and "1 spp (-A), filter off" == method:
            check(cells[2] == "1.00", "%s: 1 spp must trace 1.00 rays per pixel, got %s" % (where, cells[2]))
            # its own time ratio is 1.00, or "-" when it took 0.000 s (no ratio to give)
            want_ratio = "-" if base_zero else "**1.00**"
            check(cells[5] == want_ratio, "%s: the baseline's time ratio must be %s, got %s"
                  % (where, want_ratio.strip("*"), cells[5]))

    csv_path = os.path.join(a.out, "aa-smoke.csv")
    with open(csv_path, newline="") as fh:
        r = list(csv.DictReader(fh))
    check(len(r) == len(SCENES) * len(METHODS), "%s: %d rows" % (csv_path, len(r)))
    check(r and list(r[0].keys()) == CSV_FIELDS, "%s: fields %s" % (csv_path, r and list(r[0].keys())))
    crops = os.path.join(a.build, "bench", "aa-smoke", "aa-smoke_crops.png")
    check(os.path.exists(crops) and os.path.getsize(crops) > 100, "no crops picture %s" % crops)
    if not filt:
        check(any("The filter rows are missing" in l for l in lines), "no note on the missing filter rows")

    if failures:
        print("\n".join(["bench.aa.smoke: FAILED"] + failures))
        sys.exit(1)
    print("bench.aa.smoke: table, CSV and crops are well-formed (filter keyword %s)"
          % ("known" if filt else "not known yet: filter rows n/a"))


if __name__ == "__main__":
    main()
