#!/usr/bin/env bash
# File: scripts/tsan-verdict.sh
# The verdict of a TSan render (scripts/sanitize.sh --tsan-render): the run is judged by the
# races TSan attributes to libqmap, not by POV-Ray's exit status. POV-Ray 3.7.0.10 has races
# of its own (about 90 reports with +WT2), and TSan then ends the process with its exit code
# 66; that exit is expected, as long as the picture was written. Any other non-zero exit, a
# missing picture, or one report with a libqmap frame (qmap::, QMap, /libqmap/) fails.
#
# Usage: scripts/tsan-verdict.sh REPORT_PREFIX EXIT_STATUS IMAGE
#   REPORT_PREFIX  TSan's log_path (reports are REPORT_PREFIX.<pid>)
#   EXIT_STATUS    povray-qmap's exit status
#   IMAGE          the picture the render was to write
# Prints one line per finding and "tsan-verdict: clean" or "tsan-verdict: FAILED: ..."; exit 0/1.
set -uo pipefail
[ $# -eq 3 ] || { echo "usage: $0 REPORT_PREFIX EXIT_STATUS IMAGE" >&2; exit 2; }
rep=$1 rc=$2 image=$3
races=$(cat "$rep".* 2>/dev/null | grep -c 'WARNING: ThreadSanitizer' || true)
ours=$(cat "$rep".* 2>/dev/null | awk '/WARNING: ThreadSanitizer/{r=1; q=0} r && /qmap::|QMap|\/libqmap\//{q=1}
                                      /^SUMMARY/{if(r&&q)n++; r=0} END{print n+0}')
theirs=$((races - ours))
echo "tsan-verdict: $races race reports: $ours with a libqmap frame (qmap::, QMap), $theirs POV-Ray's own (reports: $rep.*)"
why=()
[ "$ours" -eq 0 ] || why+=("$ours race report(s) through libqmap")
case $rc in
  0) ;;
  66) if [ "$races" -gt 0 ]; then
        echo "tsan-verdict: exit 66 is TSan's exit code for the $races report(s) above, not a failure by itself"
      else
        why+=("exit 66 with no race report")
      fi ;;
  *) why+=("povray-qmap exited $rc") ;;
esac
[ -s "$image" ] || why+=("no picture at $image")
if [ ${#why[@]} -eq 0 ]; then
  echo "tsan-verdict: clean (no race attributed to libqmap)"
  exit 0
fi
(IFS=';'; echo "tsan-verdict: FAILED: ${why[*]}")
exit 1
