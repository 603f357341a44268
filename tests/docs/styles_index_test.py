#!/usr/bin/python3
"""File: tests/docs/styles_index_test.py (ctest docs.styles_index)

include_files/qmap_styles.inc, its index and its list of styles agree with what the file
declares, and docs/styles.md with the list:

* each style section "N. ..." declares one finish identifier QMap_F_<Name> at the start of a
  line, made by the macro of the same name, QMap_<Name>(...) (or by a finish { } of its own);
* the one list QMap_Styles_List(), from which QMap_Styles[] and QMap_Style_Names[] are made,
  has one QMap_Styles_Entry("<Name>", QMap_F_<Name>) per style, in the sections' order;
* the index at the top of the file has one row per style (section number, identifier, macro)
  in the same order, and names every identifier and macro the file declares at its top level,
  and nothing it does not declare;
* docs/styles.md's table of styles lists the same styles, in the same order, with the same
  macros, and names no QMap_F_ identifier that the file does not declare.

Usage: styles_index_test.py [REPO_ROOT]   (exit 1 and one line per disagreement)
"""
import os
import re
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))
INC = os.path.join(ROOT, "include_files", "qmap_styles.inc")
DOC = os.path.join(ROOT, "docs", "styles.md")

# Declared by the file for itself, not for scenes: the include guard and the flags of the
# deprecated macros' warn-once.
PRIVATE = re.compile(r"^QMap_Styles_(Inc_Temp|Warned_\w+)$")

problems: list[str] = []


def problem(text: str) -> None:
    problems.append(text)


def read(path: str) -> list[str]:
    with open(path, encoding="utf-8") as f:
        return f.read().splitlines()


inc = read(INC)

# ---- the index: the comment block from "Index." to the first line that is not a comment ----
start = next((i for i, l in enumerate(inc) if re.match(r"^//\s+Index\.", l)), None)
if start is None:
    sys.exit(f"styles_index_test: {INC} has no index (a comment line '//    Index. ...')")
end = start
while end < len(inc) and inc[end].startswith("//"):
    end += 1
index = inc[start:end]
index_rows = []  # (section, identifier, macro or "-")
for l in index:
    m = re.match(r"^//\s+(\d+)\.\s+(QMap_F_\w+)\s+(QMap_\w+|-)\s+\S", l)
    if m:
        index_rows.append((int(m.group(1)), m.group(2), m.group(3)))
index_names = {n for n in re.findall(r"\bQMap_\w+", "\n".join(index)) if not n.endswith("_")}

# ---- what the file declares, section by section -------------------------------------------
sections = []  # [number, title, [identifiers at the start of a line], {identifier: maker}]
top_level = []  # every #declare / #macro name, in order (not array elements)
section = None
for n, l in enumerate(inc[end:], end + 1):
    m = re.match(r"^// (\d+)\.\s+(.*)", l)
    if m:
        section = [int(m.group(1)), m.group(2), [], {}]
        sections.append(section)
        continue
    if (re.match(r"^// [A-Z]", l) and inc[n - 2].startswith("// ====")
            and not inc[n - 3].startswith("//")):
        section = None  # an unnumbered section (binary textures, line styles, ...)
    m = re.match(r"^\s*#(?:declare|macro)\s+(QMap_\w+)\s*[=(]", l)
    if m:
        top_level.append(m.group(1))
    m = re.match(r"^#declare\s+(QMap_F_\w+)\s*=\s*(\S*)", l)
    if m:
        if section is None:
            problem(f"qmap_styles.inc line {n}: {m.group(1)} is declared outside the numbered "
                    "style sections")
            continue
        section[2].append(m.group(1))
        maker = re.match(r"(QMap_\w+)\(", m.group(2) or inc[n].strip())
        section[3][m.group(1)] = maker.group(1) if maker else "-"

styles = []  # (section, name, macro or "-")
expected_number = 1
for number, title, idents, makers in sections:
    if number != expected_number:
        problem(f"qmap_styles.inc: section {number} ({title}) follows section {expected_number - 1}")
    expected_number = number + 1
    if len(idents) != 1:
        problem(f"qmap_styles.inc section {number} ({title}): declares {idents or 'no'} QMap_F_ "
                "identifiers at the start of a line, not one")
        continue
    ident = idents[0]
    name = ident[len("QMap_F_"):]
    macro = makers[ident]
    if macro != "-" and macro != "QMap_" + name:
        problem(f"qmap_styles.inc section {number}: {ident} is made by the macro {macro}, "
                f"not by QMap_{name} (a style's macro and identifier share one name)")
    styles.append((number, name, macro))
if len(styles) < 20:
    problem(f"qmap_styles.inc: only {len(styles)} style sections found")

# Every macro of the form QMap_<Name>(...) of a style really is a macro of the file.
macros = set(re.findall(r"^#macro\s+(QMap_\w+)\s*\(", "\n".join(inc), re.M))
for number, name, macro in styles:
    if macro != "-" and macro not in macros:
        problem(f"qmap_styles.inc section {number}: {macro} is not a macro of the file")

# ---- the one list ---------------------------------------------------------------------------
text = "\n".join(inc)
body = re.search(r"^#macro\s+QMap_Styles_List\s*\(\s*\)\s*$(.*?)^#end", text, re.M | re.S)
if not body:
    problem("qmap_styles.inc: no '#macro QMap_Styles_List()' (the one list of the styles)")
    listed = []
else:
    listed = []
    for l in body.group(1).splitlines():
        if not l.strip() or l.strip().startswith("//"):
            continue
        m = re.match(r'^\s*QMap_Styles_Entry\(\s*"(\w+)"\s*,\s*(QMap_F_\w+)\s*\)\s*$', l)
        if not m:
            problem(f"QMap_Styles_List(): a line that is not one QMap_Styles_Entry: {l.strip()}")
            continue
        if m.group(2) != "QMap_F_" + m.group(1):
            problem(f'QMap_Styles_List(): the entry "{m.group(1)}" holds {m.group(2)}, '
                    f"not QMap_F_{m.group(1)}")
        listed.append(m.group(1))
    for what in (r"^#declare\s+QMap_Styles\s*=\s*array\[QMap_Styles_Count\]\s*;",
                 r"^#declare\s+QMap_Style_Names\s*=\s*array\[QMap_Styles_Count\]\s*;"):
        if not re.search(what, text, re.M):
            problem(f"qmap_styles.inc: no '{what}': the arrays are not made from the list")
    if re.search(r"^#declare\s+(QMap_Styles|QMap_Style_Names)\s*=\s*array\s*\[\s*\d"
                 r"|^#declare\s+QMap_Styles_Count\s*=\s*[1-9]", text, re.M):
        problem("qmap_styles.inc: a count or an array written by hand beside the list")
declared = [name for _, name, _ in styles]
if listed != declared:
    missing = [n for n in declared if n not in listed]
    extra = [n for n in listed if n not in declared]
    problem("QMap_Styles_List() is not the declared styles in their order:"
            + (f" missing {missing}" if missing else "") + (f" not styles {extra}" if extra else "")
            + ("" if missing or extra else f" list {listed}, sections {declared}"))

# ---- the index against the file -----------------------------------------------------------
want_rows = [(number, "QMap_F_" + name, macro) for number, name, macro in styles]
if index_rows != want_rows:
    for row in index_rows:
        if row not in want_rows:
            problem(f"index: the row {row[0]}. {row[1]} {row[2]} is not what section {row[0]} "
                    "declares")
    for row in want_rows:
        if row not in index_rows:
            problem(f"index: no row '{row[0]}. {row[1]} {row[2]}'")
    if sorted(index_rows) == sorted(want_rows):
        problem("index: the style rows are not in the sections' order")
declared_names = {n for n in top_level if not PRIVATE.match(n)}
for n in sorted(declared_names - index_names):
    problem(f"index: {n}, declared by qmap_styles.inc, is not in the index")
for n in sorted(index_names - declared_names):
    problem(f"index: {n} is not declared by qmap_styles.inc")

# ---- docs/styles.md ---------------------------------------------------------------------------
doc = read(DOC)
doc_rows = []
for l in doc:
    m = re.match(r"^\|\s*(\d+)\s*\|\s*`(QMap_F_\w+)`\s*\|\s*(?:`(QMap_\w+)\(|[-–])", l)
    if m:
        doc_rows.append((int(m.group(1)), m.group(2), m.group(3) or "-"))
if doc_rows != want_rows:
    for row in doc_rows:
        if row not in want_rows:
            problem(f"docs/styles.md: the row '{row[0]} | {row[1]} | {row[2]}' is not what "
                    f"qmap_styles.inc section {row[0]} declares")
    for row in want_rows:
        if row not in doc_rows:
            problem(f"docs/styles.md: no row '{row[0]} | {row[1]} | {row[2]}' in the table of styles")
all_f = set(re.findall(r"^\s*#declare\s+(QMap_F_\w+)\s*=", text, re.M))
for n in sorted(set(re.findall(r"\bQMap_F_\w+", "\n".join(doc))) - all_f):
    if n != "QMap_F_":
        problem(f"docs/styles.md names {n}, which qmap_styles.inc does not declare")

for p in problems:
    print(f"styles_index_test: {p}")
if problems:
    sys.exit(1)
print(f"styles_index_test: {len(styles)} styles, each with its one name in the sections, "
      f"QMap_Styles_List(), the index and docs/styles.md; {len(declared_names)} names in the index")
