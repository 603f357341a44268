#!/usr/bin/env bash
# File: tests/install/lintian_test.sh
# lintian on the Debian packages (`cpack -G DEB` from the built tree, cmake/QMapPackage.cmake):
# its whole output is printed, with I: and P: tags, and any E: line fails the test.
# Warnings are listed in the summary; the few that do not apply are overridden, each with
# its reason, in packaging/*.lintian-overrides (shipped in /usr/share/lintian/overrides).
# Without lintian (scripts/setup.sh installs it) the test is skipped: exit 77.
# Usage: lintian_test.sh BUILD_DIR WORK_DIR
set -uo pipefail
build=$1 work=$2
fail() { echo "lintian_test: $*" >&2; exit 1; }
command -v lintian > /dev/null || { echo "lintian_test: lintian is not installed: skipped"; exit 77; }
rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd -P)
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg") > "$work/cpack.log" 2>&1 ||
  { tail -n 30 "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
debs=("$work"/pkg/*.deb)
[ ${#debs[@]} -eq 3 ] || fail "expected 3 packages, cpack made: ${debs[*]}"
# lintian says "running with root privileges is not recommended!" as root; that is not a tag
lintian --display-info --pedantic "${debs[@]}" > "$work/lintian.txt" 2>&1; lrc=$?
cat "$work/lintian.txt"
e=$(grep -c '^E: ' "$work/lintian.txt") w=$(grep -c '^W: ' "$work/lintian.txt")
i=$(grep -c '^I: ' "$work/lintian.txt") p=$(grep -c '^P: ' "$work/lintian.txt")
echo "lintian_test: $(lintian --version): ${#debs[@]} packages, $e errors, $w warnings, $i info, $p pedantic"
[ "$e" -eq 0 ] || fail "lintian reports $e errors (above)"
[ $lrc -eq 0 ] || fail "lintian exited $lrc (above)"
echo "lintian_test: ok"
