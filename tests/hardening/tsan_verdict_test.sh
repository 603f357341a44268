#!/usr/bin/env bash
# File: tests/hardening/tsan_verdict_test.sh
# scripts/tsan-verdict.sh on synthetic TSan reports: POV-Ray's own races with TSan's exit 66
# are clean; a race through libqmap, another exit status or a missing picture fails.
# Usage: tsan_verdict_test.sh VERDICT_SCRIPT WORKDIR
set -uo pipefail
verdict=$1 work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
race() {  # file, frame
  cat >> "$1" <<R
==================
WARNING: ThreadSanitizer: data race (pid=1)
  Write of size 8 at 0x7b0400000000 by thread T2:
    #0 $2 /src/file.cpp:10 (povray-qmap+0x1)
SUMMARY: ThreadSanitizer: data race /src/file.cpp:10 in $2
==================
R
}
echo png > pic.png
race pov.1 'pov::TraceThreadData::foo()'; race pov.2 'pov_base::Timer::bar()'
race ours.1 'pov::TraceThreadData::foo()'; race ours.1 'qmap::Stack::evaluate(qmap::Sample const&)'
status=0
expect() {  # want-exit description args...
  local want=$1 what=$2; shift 2
  local out; out=$("$verdict" "$@" 2>&1); local rc=$?
  if [ $rc -ne "$want" ]; then
    echo "tsan_verdict: $what: exit $rc, expected $want:"; echo "$out"; status=1
  fi
  LAST=$out
}
expect 0 "POV-Ray's races, exit 66" pov 66 pic.png
grep -q "2 race reports: 0 with a libqmap frame" <<<"$LAST" || { echo "count: $LAST"; status=1; }
grep -q "exit 66 is TSan's exit code" <<<"$LAST" || { echo "no word on exit 66: $LAST"; status=1; }
expect 0 "no race, exit 0" none 0 pic.png
expect 1 "a race through libqmap" ours 66 pic.png
grep -q "1 race report(s) through libqmap" <<<"$LAST" || { echo "reason: $LAST"; status=1; }
expect 1 "exit 1" pov 1 pic.png
expect 1 "exit 66 with no report" none 66 pic.png
expect 1 "no picture" pov 66 missing.png
[ $status -eq 0 ] && echo "tsan_verdict: 6 cases as expected"
exit $status
