#!/usr/bin/env bash
# File: tests/install/man_options_test.sh
# The tools' man pages (docs/man/*.1) stay true to their --help: every long option that a
# tool's --help (and, for qmap-farm, each subcommand's --help) lists is in its man page, and
# every long option the man page names is in the --help (or is --help / --version).
# Usage: man_options_test.sh BIN_DIR MAN_DIR
set -uo pipefail
bin=$1 man=$2
fail=0
opts() { grep -oE -- '(^|[^a-z0-9-])--[a-z][a-z0-9-]*' | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u; }
for t in qmap-compare qmap-mesh qmap-video qmap-svg qmap-farm; do
  help=$("$bin/$t" --help 2>&1) || { echo "man_options_test: $t --help failed: $help" >&2; exit 1; }
  if [ "$t" = qmap-farm ]; then
    for sc in render contact-sheet video local-cluster; do
      help+=$'\n'$("$bin/$t" "$sc" --help 2>&1) || { echo "man_options_test: $t $sc --help failed" >&2; exit 1; }
    done
  fi
  in_help=$(opts <<<"$help")
  in_man=$(sed 's/\\-/-/g; s/\\f[BIRP]//g' "$man/$t.1" | opts)
  missing=$(comm -23 <(echo "$in_help") <(echo "$in_man") | grep -v -x -e --help -e --version)
  extra=$(comm -13 <(echo "$in_help") <(echo "$in_man") | grep -v -x -e --help -e --version)
  [ -z "$missing" ] || { echo "man_options_test: $t(1) lacks $(echo $missing) (in its --help)" >&2; fail=1; }
  [ -z "$extra" ] || { echo "man_options_test: $t(1) names $(echo $extra), not in its --help" >&2; fail=1; }
  echo "man_options_test: $t: $(wc -w <<<"$in_help") options in --help"
done
[ $fail -eq 0 ] && echo "man_options_test: ok"
exit $fail
