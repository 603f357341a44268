#!/bin/sh
# Feature lines' cost (issue 16): each scene rendered with and without lines
# (Declare=Lines=0/1), one thread, one sample per pixel. Reports POV-Ray's own
# trace time (median of RUNS), the ratio, and the stencil rays per camera ray
# (the extra "Transmitted Rays" the lines add; Q-maps' cut-aways count there too).
# Needs a built tree (build/bin/povray-qmap).
#   bench/lines.sh [WIDTH HEIGHT RUNS]     default 640 480 3
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
pov="$build/bin/povray-qmap"
w=${1:-640}; h=${2:-480}; runs=${3:-3}
out="$build/bench-lines"; mkdir -p "$out"
export HOME="$build/povray-home"   # povray.conf that permits the tree (cmake/QMapPovrayHome.cmake)

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
stats() {  # scene lines declares... -> the statistics text of one render
  scene=$1; lines=$2; shift 2
  "$pov" +I"$scene" +O"$out/render.png" +W"$w" +H"$h" +WT1 -A -D +L"$root/include_files" \
    Declare=Lines="$lines" "$@" 2>&1
}
trace_time() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p'; }
field() { sed -n "s/^$1: *\([0-9]*\).*/\1/p" | head -n 1; }
row() {  # name scene declares...
  name=$1; scene=$2; shift 2
  off=$(for i in $(seq "$runs"); do stats "$scene" 0 "$@" | trace_time; done | median)
  on=$(for i in $(seq "$runs"); do stats "$scene" 1 "$@" | trace_time; done | median)
  s0=$(stats "$scene" 0 "$@"); s1=$(stats "$scene" 1 "$@")
  rays=$(echo "$s1" | field "Rays")
  t0=$(echo "$s0" | field "Transmitted Rays"); t1=$(echo "$s1" | field "Transmitted Rays")
  printf '| %s | %.3f | %.3f | %.2f | %.2f |\n' "$name" "$off" "$on" \
    "$(echo "$on / $off" | bc -l)" "$(echo "(${t1:-0} - ${t0:-0}) / $rays" | bc -l)"
}
echo "Feature lines at ${w}x${h}, +WT1, 1 spp: POV-Ray's trace time, median of $runs"
echo
echo "| scene | without lines (s) | with lines (s) | ratio | stencil rays per camera ray |"
echo "|---|---:|---:|---:|---:|"
row "still life (hatched; profile and inner of different widths)" "$root/scenes/demo_still_life.pov"
row "isosurface (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=0 Declare=Shape=1
row "CSG cube (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=1
