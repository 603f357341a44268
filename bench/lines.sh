#!/bin/sh
# Feature lines' cost (issues 16, 29): each scene rendered without lines
# (Declare=Lines=0), with the stencil at every pixel (QMAP_LINES=stencil) and with
# lines found in image space (the default), one thread, one sample per pixel,
# side by side in one run. Reports POV-Ray's own trace time (median of RUNS),
# both ratios, the stencil rays per camera ray (the extra "Transmitted Rays" the
# lines add; Q-maps' cut-aways count there too) and the pixels traced again.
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
stats() {  # scene lines mode declares... -> the statistics text of one render
  scene=$1; lines=$2; mode=$3; shift 3
  QMAP_LINES=$mode "$pov" +I"$scene" +O"$out/render.png" +W"$w" +H"$h" +WT1 -A -D +L"$root/include_files" \
    Declare=Lines="$lines" "$@" 2>&1
}
trace_time() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p'; }
field() { sed -n "s/^$1: *\([0-9]*\).*/\1/p" | head -n 1; }
. "$root/bench/render_phase.sh"
render_ir() {  # lines mode scene declares... -> the render phase's instructions
  lines=$1; mode=$2; scene=$3; shift 3
  (QMAP_LINES=$mode; export QMAP_LINES
   render_phase_instructions "$out/cg.out" "$pov" +I"$scene" +O"$out/render.png" \
     +W"$w" +H"$h" +WT1 -A -D -GA +L"$root/include_files" Declare=Lines="$lines" "$@")
}
ratio() { echo "$1 / $2" | bc -l; }
row_ir() {  # name scene declares...
  name=$1; scene=$2; shift 2
  t0=$(render_ir 0 image "$scene" "$@"); ts=$(render_ir 1 stencil "$scene" "$@"); ti=$(render_ir 1 image "$scene" "$@")
  printf '| %s | %s | %s | %s | %.3f | %.3f |\n' "$name" "$t0" "$ts" "$ti" "$(ratio "$ts" "$t0")" "$(ratio "$ti" "$t0")"
}
row() {  # name scene declares...
  if [ "${CALLGRIND:-0}" = 1 ]; then row_ir "$@"; return; fi
  name=$1; scene=$2; shift 2
  off=$(for i in $(seq "$runs"); do stats "$scene" 0 image "$@" | trace_time; done | median)
  st=$(for i in $(seq "$runs"); do stats "$scene" 1 stencil "$@" | trace_time; done | median)
  im=$(for i in $(seq "$runs"); do stats "$scene" 1 image "$@" | trace_time; done | median)
  s0=$(stats "$scene" 0 image "$@"); ss=$(stats "$scene" 1 stencil "$@"); si=$(stats "$scene" 1 image "$@")
  pixels=$((w * h))
  t0=$(echo "$s0" | field "Transmitted Rays"); tss=$(echo "$ss" | field "Transmitted Rays"); tsi=$(echo "$si" | field "Transmitted Rays")
  r0=$(echo "$s0" | field "Rays"); ri=$(echo "$si" | field "Rays")
  printf '| %s | %.3f | %.3f | %.3f | %.2f | %.2f | %.2f | %.2f | %.1f%% |\n' "$name" "$off" "$st" "$im" \
    "$(ratio "$st" "$off")" "$(ratio "$im" "$off")" \
    "$(echo "(${tss:-0} - ${t0:-0}) / $pixels" | bc -l)" "$(echo "(${tsi:-0} - ${t0:-0}) / $pixels" | bc -l)" \
    "$(echo "100 * (${ri:-0} - ${r0:-0}) / $pixels" | bc -l)"
}
if [ "${CALLGRIND:-0}" = 1 ]; then
  echo "Feature lines at ${w}x${h}, +WT1, 1 spp: instructions of the render phase (callgrind)"
  echo
  echo "| scene | without lines | stencil everywhere | image space | ratio, stencil | ratio, image space |"
  echo "|---|---:|---:|---:|---:|---:|"
else
  echo "Feature lines at ${w}x${h}, +WT1, 1 spp: POV-Ray's trace time, median of $runs"
  echo
  echo "| scene | without lines (s) | stencil (s) | image space (s) | ratio, stencil | ratio, image space | stencil rays per camera ray, stencil | the same, image space | pixels traced again |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
fi
row "still life (hatched; profile and inner of different widths)" "$root/scenes/demo_still_life.pov"
row "bunny (75k smooth triangles, plain)" "$root/bench/scenes/bunny.pov" +L"$root/bench/scenes" +L"$build/scenes/meshes"
row "isosurface (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=0 Declare=Shape=1
row "CSG cube (flat white, no light)" "$root/tests/render/scenes/lines.pov" Declare=Scene=1
