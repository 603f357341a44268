#!/usr/bin/env python3
"""The patch series' own rules (issue 28), checked against the pristine Debian source.

  series_check.py [--patches DIR] (--source DIR | --dsc FILE | --build DIR) [--work DIR]
                  [--summary]

Checks pov_patch/ (DIR, default: the checkout's pov_patch) and prints every problem:

  1. `series` lists exactly the .patch files of the folder, each once;
  2. each patch has a DEP-3 header with Description, Author, Forwarded and Last-Update,
     and a `Changes:` list in its description that names each file the patch touches
     (its path, its path under source/, or its file name), and whose bullets start
     only with files the patch touches (`  * backend/frame.h, ray.cpp: ...`);
  3. source/backend/render/trace.cpp is touched by at most three patches;
  4. the series applies to the pristine source with quilt, one patch at a time, with
     --fuzz=0 (as scripts/build-povray.sh applies it);
  5. no patch removes or rewrites a line that an earlier patch of the series added: a
     patch may add lines next to earlier patches' lines, and edit upstream's (Debian's)
     lines only. Every line of every touched file carries the name of the patch that
     added it; a hunk's `-` lines must all be upstream's.

The pristine source is Debian's povray source package with Debian's own patches applied
(what build-povray.sh starts from): a tree given with --source, a .dsc unpacked with
dpkg-source -x (--dsc, $POVRAY_DSC, or the one build-povray.sh fetched into
BUILD/.povray-fetch), or, from --build alone, the files rebuilt from the build tree's
quilt backups (BUILD/povray-3.7*/.pc-qmap). Only the files the series touches are copied
into the work directory, where the series is pushed.

Exit status: 0 all rules hold, 1 a rule is broken, 77 no pristine source or no quilt (the
series' application skipped, the other rules hold), 2 usage.
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

TRACE_CPP = "source/backend/render/trace.cpp"
TRACE_CPP_MAX = 3
DEP3_FIELDS = ("Description", "Author", "Forwarded", "Last-Update")
FILE_TOKEN = re.compile(r"[A-Za-z0-9_./-]+\.(?:cpp|h|ac|am|sh|in)\b")


class Problem(Exception):
    pass


# ---------------------------------------------------------------------------------------
# Reading a patch: its DEP-3 header and its hunks.
# ---------------------------------------------------------------------------------------

class FilePatch:
    def __init__(self, old, new):
        self.old, self.new = old, new        # paths without a/ b/, or None for /dev/null
        self.hunks = []                       # (old_start, old_count, [(tag, text)])

    @property
    def path(self):
        return self.new if self.new is not None else self.old


def strip_path(p):
    p = p.split("\t")[0].strip()
    if p == "/dev/null":
        return None
    return p.split("/", 1)[1] if "/" in p else p


def parse_patch(path):
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    # the header: everything before the first file's ---/+++ pair (or diff/Index line)
    header_end = len(lines)
    for i, line in enumerate(lines):
        if line.startswith("diff ") or line.startswith("Index: ") or \
           (line.startswith("--- ") and i + 1 < len(lines) and lines[i + 1].startswith("+++ ")):
            header_end = i
            break
    header = lines[:header_end]
    # a lone "---" ends a DEP-3 header
    if "---" in header:
        header = header[:header.index("---")]
    files = []
    i = header_end
    while i < len(lines):
        line = lines[i]
        if line.startswith("--- ") and i + 1 < len(lines) and lines[i + 1].startswith("+++ "):
            fp = FilePatch(strip_path(line[4:]), strip_path(lines[i + 1][4:]))
            files.append(fp)
            i += 2
            while i < len(lines) and lines[i].startswith("@@"):
                m = re.match(r"@@ -(\d+)(?:,(\d+))? \+(\d+)(?:,(\d+))? @@", lines[i])
                if not m:
                    raise Problem("%s: bad hunk header: %s" % (os.path.basename(path), lines[i]))
                old_start, old_count = int(m.group(1)), int(m.group(2) or 1)
                new_count = int(m.group(4) or 1)
                i += 1
                body, o, n = [], 0, 0
                while (o < old_count or n < new_count) and i < len(lines):
                    t = lines[i][:1]
                    text = lines[i][1:]
                    if t == " " or lines[i] == "":
                        body.append((" ", text)); o += 1; n += 1
                    elif t == "-":
                        body.append(("-", text)); o += 1
                    elif t == "+":
                        body.append(("+", text)); n += 1
                    elif t == "\\":
                        pass
                    else:
                        raise Problem("%s: hunk of %s ends early at: %s" %
                                      (os.path.basename(path), fp.path, lines[i]))
                    i += 1
                while i < len(lines) and lines[i].startswith("\\"):
                    i += 1
                fp.hunks.append((old_start, old_count, body))
            continue
        i += 1
    return header, files


def dep3_fields(header):
    """{field: text} of a DEP-3 header (continuation lines start with a space)."""
    fields, current = {}, None
    for line in header:
        m = re.match(r"([A-Za-z][A-Za-z0-9-]*):(.*)$", line)
        if m and not line.startswith(" "):
            current = m.group(1)
            fields[current] = [m.group(2).strip()]
        elif current is not None and line.startswith(" "):
            fields[current].append(line[1:])
    return {k: "\n".join(v) for k, v in fields.items()}


def changes_list(description):
    """The text of the description's `Changes:` list, or None."""
    lines = description.split("\n")
    for i, line in enumerate(lines):
        if line.strip() == "Changes:":
            out = []
            for l in lines[i + 1:]:
                if l.strip() == ".":
                    break
                out.append(l)
            return "\n".join(out)
    return None


def names_file(token, path):
    """Whether a file name as the Changes list writes it (a path, or its tail) is path."""
    return path == token or path.endswith("/" + token)


def check_changes(name, fields, files, problems):
    missing = [f for f in DEP3_FIELDS if f not in fields or not fields[f].strip()]
    if missing:
        problems.append("%s: the DEP-3 header lacks %s" % (name, ", ".join(missing)))
    changes = changes_list(fields.get("Description", ""))
    touched = sorted(set(fp.path for fp in files))
    if changes is None:
        problems.append("%s: the description has no Changes: list" % name)
        return
    tokens = FILE_TOKEN.findall(changes)
    for path in touched:
        if not any(names_file(t, path) for t in tokens):
            problems.append("%s: its Changes list does not name %s, which the patch touches" % (name, path))
    # each bullet's head (up to its first ": ") names only files the patch touches
    for bullet in re.findall(r"^\s*\* (.*)$", changes, flags=re.M):
        head = re.split(r":(?:\s|$)", bullet, maxsplit=1)[0]
        for t in FILE_TOKEN.findall(head):
            if not any(names_file(t, p) for p in touched):
                problems.append("%s: its Changes list names %s, which the patch does not touch" % (name, t))


# ---------------------------------------------------------------------------------------
# The pristine source.
# ---------------------------------------------------------------------------------------

def read_lines(path):
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        return f.read().splitlines()


def pristine_from_dsc(dsc, work):
    """Unpacks the .dsc once into work/pristine (kept while the .dsc is the same)."""
    dest = os.path.join(work, "pristine")
    stamp = os.path.join(work, "pristine.stamp")
    key = "%s %d\n" % (os.path.abspath(dsc), int(os.stat(dsc).st_mtime))
    if os.path.isdir(dest) and os.path.exists(stamp) and open(stamp).read() == key:
        return dest
    shutil.rmtree(dest, ignore_errors=True)
    if os.path.exists(stamp):
        os.remove(stamp)
    r = subprocess.run(["dpkg-source", "--no-check", "-x", os.path.abspath(dsc), dest],
                       cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise Problem("dpkg-source -x %s failed:\n%s" % (dsc, r.stdout))
    with open(stamp, "w") as f:
        f.write(key)
    return dest


class BuildTreeSource:
    """The pristine files rebuilt from a build tree: a file some applied patch touches is
    the quilt backup of the first applied patch that touches it (an empty backup: the file
    did not exist); any other file is the tree's own."""

    def __init__(self, tree):
        self.tree = tree
        pc = os.path.join(tree, ".pc-qmap")
        applied = os.path.join(pc, "applied-patches")
        self.backups = []
        if os.path.exists(applied):
            self.backups = [os.path.join(pc, p) for p in read_lines(applied) if p.strip()]

    def get(self, path):
        for b in self.backups:
            f = os.path.join(b, path)
            if os.path.exists(f):
                return None if os.path.getsize(f) == 0 else f
        f = os.path.join(self.tree, path)
        return f if os.path.exists(f) else None


class TreeSource:
    def __init__(self, tree):
        self.tree = tree

    def get(self, path):
        f = os.path.join(self.tree, path)
        return f if os.path.exists(f) else None


def find_source(a, work):
    if a.source:
        return TreeSource(a.source), "the tree %s" % a.source
    dsc = a.dsc or os.environ.get("POVRAY_DSC") or None
    if not dsc and a.build:
        found = sorted(glob.glob(os.path.join(a.build, ".povray-fetch", "povray_*.dsc")))
        dsc = found[-1] if found else None
    if dsc and os.path.exists(dsc):
        return TreeSource(pristine_from_dsc(dsc, work)), "%s (dpkg-source -x)" % dsc
    if a.build:
        trees = sorted(d for d in glob.glob(os.path.join(a.build, "povray-3.7*")) if os.path.isdir(d))
        if trees:
            return BuildTreeSource(trees[-1]), "%s and its quilt backups (.pc-qmap)" % trees[-1]
    return None, None


# ---------------------------------------------------------------------------------------
# Applying the series, line by line, with each line's author.
# ---------------------------------------------------------------------------------------

def locate(lines, old, guess):
    """Where old (texts) matches lines exactly: the guess, then after it, then before it
    (GNU patch's order, fuzz 0)."""
    n = len(old)

    def at(p):
        return 0 <= p and p + n <= len(lines) and all(lines[p + k][0] == old[k] for k in range(n))

    if at(guess):
        return guess
    for d in range(1, len(lines) + 1):
        if at(guess + d):
            return guess + d
        if at(guess - d):
            return guess - d
    return None


def apply_in_memory(name, fp, content, violations):
    """Applies one file's hunks to content ([text, author] lines, or None: no file);
    returns the new content (None: deleted)."""
    lines = [] if content is None else content
    offset = 0
    for old_start, old_count, body in fp.hunks:
        old = [t for tag, t in body if tag != "+"]
        guess = (old_start - 1 if old_count > 0 else old_start) + offset
        pos = locate(lines, old, guess)
        if pos is None:
            raise Problem("%s: a hunk of %s at line %d does not match exactly" % (name, fp.path, old_start))
        offset = pos - (old_start - 1 if old_count > 0 else old_start)
        new, k = [], pos
        for tag, text in body:
            if tag == " ":
                new.append(lines[k]); k += 1
            elif tag == "-":
                author = lines[k][1]
                if author is not None:
                    violations.append((name, fp.path, k + 1, author, text))
                k += 1
            else:
                new.append([text, name])
        lines = lines[:pos] + new + lines[pos + len(old):]
    if fp.new is None:
        return None
    return lines


def quilt(args, cwd, env):
    return subprocess.run(["quilt", "--quiltrc=/dev/null"] + args, cwd=cwd, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--patches", default=os.path.join(here, "..", "..", "pov_patch"))
    ap.add_argument("--source", help="a pristine povray-3.7 tree (Debian's patches applied)")
    ap.add_argument("--dsc", help="Debian's povray .dsc to unpack")
    ap.add_argument("--build", help="a build directory of scripts/build-povray.sh")
    ap.add_argument("--work", help="work directory (default: a temporary one)")
    ap.add_argument("--summary", action="store_true", help="print each patch's lines and files")
    a = ap.parse_args()

    patches = os.path.abspath(a.patches)
    problems = []

    # 1. series == the folder's .patch files
    series_file = os.path.join(patches, "series")
    if not os.path.exists(series_file):
        print("series_check: no series in %s" % patches)
        return 1
    series = []
    for line in read_lines(series_file):
        line = line.split("#", 1)[0].strip()
        if line:
            series.append(line.split()[0])
    folder = sorted(os.path.basename(p) for p in glob.glob(os.path.join(patches, "*.patch")))
    for p in sorted(set(series)):
        if series.count(p) > 1:
            problems.append("series: %s is listed %d times" % (p, series.count(p)))
    for p in series:
        if p not in folder:
            problems.append("series: %s is listed but is not in %s" % (p, patches))
    for p in folder:
        if p not in series:
            problems.append("series: %s is in the folder but not listed" % p)
    series = [p for i, p in enumerate(series) if p in folder and p not in series[:i]]

    # 2. DEP-3 headers and Changes lists; 3. trace.cpp
    parsed = {}
    for p in series:
        try:
            header, files = parse_patch(os.path.join(patches, p))
        except Problem as e:
            problems.append(str(e))
            continue
        parsed[p] = files
        if not files:
            problems.append("%s: touches no file" % p)
        check_changes(p, dep3_fields(header), files, problems)
    trace_patches = [p for p in series if p in parsed and any(fp.path == TRACE_CPP for fp in parsed[p])]
    if len(trace_patches) > TRACE_CPP_MAX:
        problems.append("%s is touched by %d patches (at most %d): %s" %
                        (TRACE_CPP, len(trace_patches), TRACE_CPP_MAX, ", ".join(trace_patches)))

    if a.summary:
        for p in series:
            if p not in parsed:
                continue
            add = sum(1 for fp in parsed[p] for h in fp.hunks for t, _ in h[2] if t == "+")
            rem = sum(1 for fp in parsed[p] for h in fp.hunks for t, _ in h[2] if t == "-")
            print("  %-44s +%-4d -%-4d %s" % (p, add, rem, " ".join(sorted(set(fp.path for fp in parsed[p])))))

    # 4. and 5.: push the series, one patch at a time
    work = a.work or tempfile.mkdtemp(prefix="series_check.")
    os.makedirs(work, exist_ok=True)
    try:
        return apply_series(a, patches, series, parsed, trace_patches, problems, work)
    finally:
        if not a.work:
            shutil.rmtree(work, ignore_errors=True)


def apply_series(a, patches, series, parsed, trace_patches, problems, work):
    try:
        source, where = find_source(a, work)
    except Problem as e:
        print("series_check: %s" % e)
        return 1
    if source is None:
        for msg in problems:
            print("series_check: " + msg)
        print("series_check: SKIPPED the series' application: no pristine source "
              "(give --source, --dsc or --build; build-povray.sh fetches one)")
        return 1 if problems else 77

    if shutil.which("quilt") is None:
        for msg in problems:
            print("series_check: " + msg)
        print("series_check: SKIPPED the series' application: no quilt (scripts/setup.sh installs it)")
        return 1 if problems else 77

    tree = os.path.join(work, "tree")
    shutil.rmtree(tree, ignore_errors=True)
    os.makedirs(tree)
    content = {}
    for path in sorted(set(fp.path for files in parsed.values() for fp in files) |
                       set(fp.old for files in parsed.values() for fp in files if fp.old)):
        f = source.get(path)
        if f is None:
            content[path] = None
            continue
        dest = os.path.join(tree, path)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copyfile(f, dest)
        content[path] = [[t, None] for t in read_lines(dest)]
    qp = os.path.join(tree, ".qmap-patches")
    os.makedirs(qp)
    for p in series:
        shutil.copyfile(os.path.join(patches, p), os.path.join(qp, p))
    with open(os.path.join(qp, "series"), "w") as f:
        f.write("".join(p + "\n" for p in series))
    env = dict(os.environ, QUILT_PC=".pc-qmap", QUILT_PATCHES=".qmap-patches")

    violations = []
    for p in series:
        r = quilt(["push", "-q", "--fuzz=0", p], tree, env)
        if r.returncode != 0:
            problems.append("%s does not apply with quilt --fuzz=0 (on %s):\n    %s" %
                            (p, where, r.stdout.strip().replace("\n", "\n    ")))
            break
        if p not in parsed:
            continue
        for fp in parsed[p]:
            try:
                if fp.old is not None and fp.old != fp.path:
                    content[fp.path] = content.get(fp.old)
                content[fp.path] = apply_in_memory(p, fp, content.get(fp.path), violations)
            except Problem as e:
                problems.append("series_check: internal: %s (quilt applied it)" % e)
                content[fp.path] = None
                continue
            on_disk = os.path.join(tree, fp.path)
            disk = read_lines(on_disk) if os.path.exists(on_disk) else None
            mine = None if content[fp.path] is None else [t for t, _ in content[fp.path]]
            if disk != mine:
                problems.append("series_check: internal: %s: %s differs from quilt's result" % (p, fp.path))

    by_patch = {}
    for name, path, line, author, text in violations:
        by_patch.setdefault((name, author), []).append((path, line, text))
    for (name, author), items in sorted(by_patch.items(), key=lambda kv: series.index(kv[0][0])):
        files = sorted(set(path for path, _, _ in items))
        problems.append("%s removes or rewrites %d line(s) that %s added (%s):%s" %
                        (name, len(items), author, ", ".join(files),
                         "".join("\n    %s:%d: %s" % (path, line, text.strip())
                                 for path, line, text in items[:6])
                         + ("\n    ..." if len(items) > 6 else "")))

    for msg in problems:
        print("series_check: " + msg)
    if problems:
        print("series_check: FAILED: %d problem(s) in the %d patches of %s" % (len(problems), len(series), patches))
        return 1
    print("series_check: OK: %d patches; each applies with --fuzz=0 to %s; none rewrites an earlier "
          "patch's line; %s is touched by %d (%s)" %
          (len(series), where, TRACE_CPP, len(trace_patches), ", ".join(trace_patches)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
