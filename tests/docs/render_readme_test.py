#!/usr/bin/python3
"""File: tests/docs/render_readme_test.py (ctest docs.render_readme)

tests/render/README.md names every test of tests/render, so that it cannot go stale:

* every TEST / TEST_F / TEST_P of tests/render/*.cpp has a row of the README's table whose
  first cell is its ctest name: `Suite.Name`, or for a value-parameterised test
  `Prefix/Suite.Name/*` (the prefix of its INSTANTIATE_TEST_SUITE_P, `*` its parameters);
* every row names such a test (no row for a test that is gone or renamed), once;
* every test that tests/render/CMakeLists.txt registers by hand (add_test(NAME ...)) is named
  in the README.

Usage: render_readme_test.py [REPO_ROOT]   (exit 1 and one line per disagreement)
"""
import glob
import os
import re
import sys

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))
DIR = os.path.join(ROOT, "tests", "render")


def strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


tests = []      # (kind, suite, name)
prefixes = {}   # suite -> [INSTANTIATE_TEST_SUITE_P prefixes]
for path in sorted(glob.glob(os.path.join(DIR, "*.cpp"))):
    with open(path, encoding="utf-8") as f:
        code = strip_comments(f.read())
    for kind, suite, name in re.findall(r"\b(TEST|TEST_F|TEST_P)\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)", code):
        tests.append((kind, suite, name))
    for prefix, suite in re.findall(r"\bINSTANTIATE_TEST_SUITE_P\s*\(\s*(\w+)\s*,\s*(\w+)\s*,", code):
        prefixes.setdefault(suite, []).append(prefix)

problems = []
names = []  # the ctest names as the README writes them
for kind, suite, name in tests:
    if kind == "TEST_P":
        if suite not in prefixes:
            problems.append(f"{suite}.{name} is a TEST_P without an INSTANTIATE_TEST_SUITE_P")
        names += [f"{p}/{suite}.{name}/*" for p in prefixes.get(suite, [])]
    else:
        names.append(f"{suite}.{name}")
if len(names) < 50:
    problems.append(f"only {len(names)} tests found in {DIR}/*.cpp")

with open(os.path.join(DIR, "README.md"), encoding="utf-8") as f:
    readme = f.read()
rows = re.findall(r"^\|\s*`([^`]+)`", readme, re.M)
rows = [r for r in rows if not re.fullmatch(r"ctest name.*", r)]
seen = set()
for r in rows:
    if r in seen:
        problems.append(f"README.md: two rows for `{r}`")
    seen.add(r)
    if r not in names:
        problems.append(f"README.md: the row `{r}` names no test of tests/render/*.cpp")
for n in names:
    if n not in seen:
        problems.append(f"README.md: no row for `{n}`")

with open(os.path.join(DIR, "CMakeLists.txt"), encoding="utf-8") as f:
    cmake = f.read()
for n in re.findall(r"\badd_test\s*\(\s*NAME\s+([\w.]+)", cmake):
    if f"`{n}`" not in readme:
        problems.append(f"README.md does not name `{n}`, a test of tests/render/CMakeLists.txt")

for p in problems:
    print(f"render_readme_test: {p}")
if problems:
    sys.exit(1)
suites = len({s for _, s, _ in tests})
print(f"render_readme_test: the README has a row for each of the {len(names)} tests of "
      f"{suites} suites in tests/render/*.cpp, and names the tests CMakeLists.txt adds")
