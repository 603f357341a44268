#!/bin/bash
# The two paths of Stack::shade (include/qmap/isa.h) give the same bits:
# qmap_hashes (2,000 random Q-maps and stacks, degenerate inputs included)
# and the six qmap_points cases print the same with QMAP_ISA=baseline and
# QMAP_ISA=avx2. Also: the AVX2 copy's object defines one global symbol and
# no COMDAT group (src/avx2_path.cpp), and a bad QMAP_ISA is named.
#   isa_paths.sh QMAP_HASHES QMAP_POINTS [AVX2_OBJECT]
# Exit 77 (skipped) where this build or CPU has no AVX2 path.
set -u
hashes=$1 points=$2 object=${3:-}
fail=0
bad() { echo "FAIL: $*"; fail=1; }

msg=$(QMAP_ISA=sse9 "$points" plain 1 2>&1 >/dev/null)
case $msg in
  *"QMAP_ISA=sse9 is not one of auto, baseline, avx2; using"*) ;;
  *) bad "a bad QMAP_ISA is not named on stderr (got: $msg)" ;;
esac

if [ -z "$object" ]; then echo "this build has no AVX2 copy"; exit 77; fi
globals=$(nm --defined-only "$object" | awk '$2 ~ /^[A-Z]$/ || $2 == "u"' | awk '{print $3}')
[ "$globals" = "qmap_shade_avx2" ] || bad "the AVX2 copy defines other global symbols: $(echo $globals | head -c 400)"
if readelf -g "$object" | grep -q "COMDAT group"; then bad "the AVX2 copy still has COMDAT groups"; fi

if ! grep -qw avx2 /proc/cpuinfo; then echo "this CPU has no AVX2: the AVX2 path is not run"; [ $fail = 0 ] && exit 77; exit 1; fi
a=$(QMAP_ISA=baseline "$hashes" 2>/dev/null) || bad "qmap_hashes failed (baseline)"
b=$(QMAP_ISA=avx2 "$hashes" 2>/dev/null) || bad "qmap_hashes failed (avx2)"
lines=$(printf '%s\n' "$a" | wc -l)
[ "$lines" -gt 100 ] || bad "qmap_hashes printed $lines lines"
if [ "$a" != "$b" ]; then
  bad "qmap_hashes differs between the paths:"
  diff <(printf '%s\n' "$a") <(printf '%s\n' "$b") | head -8
fi
for c in plain plainf full fullf stack4 photoreal; do
  x=$(QMAP_ISA=baseline "$points" $c 4096) y=$(QMAP_ISA=avx2 "$points" $c 4096)
  [ -n "$x" ] && [ "$x" = "$y" ] || bad "qmap_points $c: baseline '$x', avx2 '$y'"
done
[ $fail = 0 ] && echo "same bits on both paths: qmap_hashes ($lines lines) and 6 qmap_points cases"
exit $fail
