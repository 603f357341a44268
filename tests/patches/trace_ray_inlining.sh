#!/bin/sh
# trace_ray_inlining.sh BINARY: fails when pov::Trace::TraceRay calls FindIntersection
# out of line.
#
# The lines code shares trace.cpp with stock code. When that unit grows (two copies of a
# stencil lambda, rings inlined into it), GCC stops inlining FindIntersection into
# TraceRay, and every ray of every render pays for the call: +6 to +10 M instructions on
# the CSG cube at 320x240, with lines or without (one binary). Nothing else shows it, so
# this reads the code the compiler made: TraceRay's own instructions (its symbol's range,
# objdump) hold no call to any pov::Trace::FindIntersection. Exit 77 (skipped) without
# the binary, nm or objdump.
set -eu
bin=${1:?usage: trace_ray_inlining.sh BINARY}
[ -x "$bin" ] || { echo "trace_ray_inlining: no binary $bin (skipped)"; exit 77; }
if ! command -v nm >/dev/null 2>&1 || ! command -v objdump >/dev/null 2>&1; then
  echo "trace_ray_inlining: no nm or objdump (skipped)"
  exit 77
fi

# TraceRay's own symbol (not its .cold part): address and size
sym=$(nm -C -S "$bin" | grep ' pov::Trace::TraceRay(pov::Ray const&' | grep -v '\.cold' | head -n 1)
if [ -z "$sym" ]; then
  echo "trace_ray_inlining: FAILED: $bin has no symbol pov::Trace::TraceRay (stripped, or renamed)"
  exit 1
fi
set -- $sym
start=$((0x$1)); stop=$((0x$1 + 0x$2))
calls=$(objdump -d -C --no-show-raw-insn --start-address="$start" --stop-address="$stop" "$bin" |
  grep -E '\bcall' || true)
if [ -z "$calls" ]; then
  echo "trace_ray_inlining: FAILED: objdump shows no call in TraceRay at all ($1, size $2): the check reads nothing"
  exit 1
fi
bad=$(echo "$calls" | grep 'pov::Trace::FindIntersection' || true)
if [ -n "$bad" ]; then
  echo "trace_ray_inlining: FAILED: TraceRay calls FindIntersection out of line (GCC no longer inlines it:"
  echo "  trace.cpp grew; keep what the lines add there out of line, as QMap_Trace_Stencil is):"
  echo "$bad" | sed 's/^/    /'
  exit 1
fi
echo "trace_ray_inlining: OK: TraceRay ($(echo "$calls" | wc -l) calls) inlines FindIntersection"
