#!/bin/sh
# Feature lines' cost (issue 16): each scene rendered with and without lines
# (Declare=Lines=0/1), one thread, one sample per pixel. Reports POV-Ray's own
# trace time (median of RUNS), the ratio, and the stencil rays per camera ray
# (the extra "Transmitted Rays" the lines add; Q-maps' cut-aways count there too).
# Needs a built tree (build/bin/povray-qmap).
#   bench/lines.sh [WIDTH HEIGHT RUNS]     default 640 480 3
# With CALLGRIND=1 it counts instructions instead (valgrind --tool=callgrind, the
# render phase: inclusive pov::TraceTask::Run), which a loaded machine does not
# blur; use a small size (320 240 1 takes about 4 minutes).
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
render_ir() {  # lines scene declares... -> "trace-Ir lines-Ir"
  lines=$1; scene=$2; shift 2
  cg="$out/cg.out"
  valgrind --tool=callgrind --callgrind-out-file="$cg" "$pov" +I"$scene" +O"$out/render.png" \
    +W"$w" +H"$h" +WT1 -A -D -GA +L"$root/include_files" Declare=Lines="$lines" "$@" >/dev/null 2>&1
  callgrind_annotate --inclusive=yes --threshold=100 "$cg" 2>/dev/null | awk '
    /pov::TraceTask::Run\(\) \[/ && !t { gsub(",", "", $1); t = $1 }
    END { print (t ? t : 0) }'
}
row_ir() {  # name scene declares...
  name=$1; scene=$2; shift 2
  set -- "$scene" "$@"
  t0=$(render_ir 0 "$@"); t1=$(render_ir 1 "$@")
  printf '| %s | %s | %s | %.3f |\n' "$name" "$t0" "$t1" "$(echo "$t1 / $t0" | bc -l)"
}
row() {  # name scene declares...
  if [ "${CALLGRIND:-0}" = 1 ]; then row_ir "$@"; return; fi
  name=$1; scene=$2; shift 2
  off=$(for i in $(seq "$runs"); do stats "$scene" 0 "$@" | trace_time; done | median)
  on=$(for i in $(seq "$runs"); do stats "$scene" 1 "$@" | trace_time; done | median)
  s0=$(stats "$scene" 0 "$@"); s1=$(stats "$scene" 1 "$@")
  rays=$(echo "$s1" | field "Rays")
  t0=$(echo "$s0" | field "Transmitted Rays"); t1=$(echo "$s1" | field "Transmitted Rays")
  printf '| %s | %.3f | %.3f | %.2f | %.2f |\n' "$name" "$off" "$on" \
    "$(echo "$on / $off" | bc -l)" "$(echo "(${t1:-0} - ${t0:-0}) / $rays" | bc -l)"
}
if [ "${CALLGRIND:-0}" = 1 ]; then
  echo "Feature lines at ${w}x${h}, +WT1, 1 spp: instructions of the render phase (callgrind)"
  echo
  echo "| scene | without lines | with lines | ratio |"
  echo "|---|---:|---:|---:|"
else
  echo "Feature lines at ${w}x${h}, +WT1, 1 spp: POV-Ray's trace time, median of $runs"
  echo
  echo "| scene | without lines (s) | with lines (s) | ratio | stencil rays per camera ray |"
  echo "|---|---:|---:|---:|---:|"
fi
row "still life (hatched; profile and inner of different widths)" "$root/scenes/demo_still_life.pov"
row "bunny (75k smooth triangles, plain)" "$root/bench/scenes/bunny.pov" +L"$root/bench/scenes" +L"$build/scenes/meshes"
row "isosurface (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=0 Declare=Shape=1
row "CSG cube (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=1
