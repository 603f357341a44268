#!/bin/bash
# The two paths of Stack::shade (include/qmap/isa.h) give the same bits:
# qmap_hashes (2,000 random Q-maps and stacks, degenerate inputs included)
# and the 12 qmap_points cases print the same with QMAP_ISA=baseline and
# QMAP_ISA=avx2. Also the paths' structure (src/isa_path.h): the library
# defines both entries, qmap::detail::baseline::shade and
# qmap::detail::avx2::shade; every symbol that the AVX2 compilation of
# src/shade_path.cpp defines is its own (in qmap::detail::avx2, or a member
# template instance for qmap::detail::avx2::Isa), and it defines no data
# (the tables and caches are the baseline's, one copy); no installed header
# names a path; and a bad QMAP_ISA is named.
#   isa_paths.sh QMAP_HASHES QMAP_POINTS INCLUDE_DIR LIBRARY [AVX2_OBJECT]
# Exit 77 (skipped) where this build or CPU has no AVX2 path.
set -u
hashes=$1 points=$2 include=$3 library=$4 object=${5:-}
fail=0
bad() { echo "FAIL: $*"; fail=1; }

msg=$(QMAP_ISA=sse9 "$points" plain 1 2>&1 >/dev/null)
case $msg in
  *"QMAP_ISA=sse9 is not one of auto, baseline, avx2; using"*) ;;
  *) bad "a bad QMAP_ISA is not named on stderr (got: $msg)" ;;
esac

named=$(grep -lE 'detail::(baseline|avx2)|qmap_shade_avx2|shadePath|kAvx2Path|__AVX2__' "$include"/qmap/*.h "$include"/qmap/detail/*.h)
[ -z "$named" ] || bad "installed headers name a path: $named"

symbols=$(nm -C --defined-only "$library" 2>/dev/null)
entry() { printf '%s\n' "$symbols" | grep -qF " T qmap::detail::$1::shade(qmap::Stack const&, qmap::ShadeInput const&)"; }
entry baseline || bad "the library does not define qmap::detail::baseline::shade"
if [ -z "$object" ]; then echo "this build has no AVX2 path"; [ $fail = 0 ] && exit 77; exit 1; fi
entry avx2 || bad "the library does not define qmap::detail::avx2::shade"
defined=$(nm -C --defined-only "$object")
[ -n "$defined" ] || bad "no symbols in $object"
foreign=$(printf '%s\n' "$defined" | awk '$2 ~ /^[A-Zu]$/' | grep -v 'qmap::detail::avx2::')
[ -z "$foreign" ] || bad "the AVX2 compilation defines symbols outside its path: $(echo $foreign | head -c 600)"
printf '%s\n' "$defined" | grep -qF ' T qmap::detail::avx2::shade(' || bad "the AVX2 compilation does not define its entry"
data=$(printf '%s\n' "$defined" | awk '$2 ~ /^[bBdDvVuGgSs]$/')
[ -z "$data" ] || bad "the AVX2 compilation defines data (a second copy of some table?): $(echo $data | head -c 400)"

if ! grep -qw avx2 /proc/cpuinfo; then echo "this CPU has no AVX2: the AVX2 path is not run"; [ $fail = 0 ] && exit 77; exit 1; fi
a=$(QMAP_ISA=baseline "$hashes" 2>/dev/null) || bad "qmap_hashes failed (baseline)"
b=$(QMAP_ISA=avx2 "$hashes" 2>/dev/null) || bad "qmap_hashes failed (avx2)"
lines=$(printf '%s\n' "$a" | wc -l)
[ "$lines" -gt 100 ] || bad "qmap_hashes printed $lines lines"
if [ "$a" != "$b" ]; then
  bad "qmap_hashes differs between the paths:"
  diff <(printf '%s\n' "$a") <(printf '%s\n' "$b") | head -8
fi
for c in plain plainf full fullf stack4 photoreal plainframe plainframef fullframe fullframef plaintone plainftone; do
  x=$(QMAP_ISA=baseline "$points" $c 4096 2>/dev/null) y=$(QMAP_ISA=avx2 "$points" $c 4096 2>/dev/null)
  [ -n "$x" ] && [ "$x" = "$y" ] || bad "qmap_points $c: baseline '$x', avx2 '$y'"
done
[ $fail = 0 ] && echo "same bits on both paths: qmap_hashes ($lines lines) and 12 qmap_points cases"
exit $fail
