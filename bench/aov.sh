#!/bin/sh
# AOV output's cost (issue 32): each scene rendered without and with +QAV (the
# OpenEXR layers, docs/qmap-reference.md section 16), one thread, one sample per
# pixel, and the ratio of the render phase's instructions (valgrind
# --tool=callgrind: inclusive pov::TraceTask::Run, which a loaded machine does
# not blur; the file itself is written after the render phase). The goal is at
# most 1.10x. Never a timed test: a measurement to report.
# Needs a built tree (build/bin/povray-qmap) and valgrind.
#   bench/aov.sh [WIDTH HEIGHT]     default 320 240 (about 5 minutes)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
pov="$build/bin/povray-qmap"
w=${1:-320}; h=${2:-240}
out="$build/bench-aov"; mkdir -p "$out"
export HOME="$build/povray-home"   # povray.conf that permits the tree (cmake/QMapPovrayHome.cmake)

. "$root/bench/render_phase.sh"
render_ir() {  # aov(0|1) scene declares... -> the render phase's instructions
  aov=$1; scene=$2; shift 2
  extra=""
  [ "$aov" = 1 ] && extra="+QAV$out/layers.exr"
  render_phase_instructions "$out/cg.out" "$pov" +I"$scene" +O"$out/render.png" \
    +W"$w" +H"$h" +WT1 -A -D -GA +L"$root/include_files" $extra "$@"
}
row() {  # name scene declares...
  name=$1; scene=$2; shift 2
  off=$(render_ir 0 "$scene" "$@"); on=$(render_ir 1 "$scene" "$@")
  printf '| %s | %s | %s | %.3f |\n' "$name" "$off" "$on" "$(echo "$on / $off" | bc -l)"
}
echo "AOV output at ${w}x${h}, +WT1, 1 spp: instructions of the render phase (callgrind)"
echo
echo "| scene | without AOVs | with +QAV | ratio |"
echo "|---|---:|---:|---:|"
row "still life (hatched, lines)" "$root/scenes/demo_still_life.pov"
row "bunny (75k smooth triangles, plain)" "$root/bench/scenes/bunny.pov" +L"$root/bench/scenes" +L"$build/scenes/meshes"
row "isosurface (flat white, lines)" "$root/tests/render/scenes/lines.pov" Declare=Scene=0 Declare=Shape=1
row "hatched sphere (aov test scene)" "$root/tests/render/scenes/aov.pov"
