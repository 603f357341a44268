#!/bin/sh
# qmap-svg's speed (issue 32: under 5 s for a 1280x960 drawing). Times qmap-svg, median of
# RUNS, on the AOV layers of
#   * the synthetic hatched sphere of tools/qmap-svg/test_aov.h (qmap-svg-testdata), and
#   * the demo still life rendered by povray-qmap with +QAV, when that binary writes AOV
#     layers (the render itself, a few minutes at 1280x960, is not timed);
# and prints its --stats (layers, strokes, pen-up travel before and after ordering).
# Wall time and the CPU time of the process (user + sys, which other work on a loaded
# machine does not inflate as much). Never a timed test: a measurement to report.
# Needs a built tree (build/bin/qmap-svg, qmap-svg-testdata; povray-qmap for the demo,
# or the one $QMAP_SVG_POVRAY names).
#   bench/svg.sh [WIDTH HEIGHT RUNS]     default 1280 960 3
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
w=${1:-1280}; h=${2:-960}; runs=${3:-3}
out="$build/bench-svg"; mkdir -p "$out"
export HOME="$build/povray-home"   # povray.conf that permits the tree (cmake/QMapPovrayHome.cmake)

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
bench() {  # name file.exr
  name=$1; exr=$2
  : > "$out/times"
  i=0
  while [ "$i" -lt "$runs" ]; do
    /usr/bin/time -f '%e %U %S' -o "$out/time" "$build/bin/qmap-svg" "$exr" -o "$out/$name.svg" \
      --force --stats > "$out/$name.stats"
    cat "$out/time" >> "$out/times"
    i=$((i + 1))
  done
  wall=$(awk '{print $1}' "$out/times" | median)
  cpu=$(awk '{print $2 + $3}' "$out/times" | median)
  echo "$name, ${w}x${h}: qmap-svg $wall s wall, $cpu s CPU (median of $runs)"
  sed 's/^/    /' "$out/$name.stats"
}

"$build/bin/qmap-svg-testdata" "$out" "${w}x${h}"
bench sphere "$out/sphere.exr"

pov=${QMAP_SVG_POVRAY:-$build/bin/povray-qmap}   # another povray-qmap: QMAP_SVG_POVRAY=...
if [ -x "$pov" ] && "$pov" +I"$root/scenes/demo_still_life.pov" +O"$out/demo.png" +W"$w" +H"$h" \
     -D -GA +L"$root/include_files" +QAV"$out/demo.exr" > "$out/render.log" 2>&1 &&
   [ -s "$out/demo.exr" ]; then
  bench demo "$out/demo.exr"
else
  echo "demo: not measured ($pov writes no AOV layers with +QAV; see $out/render.log)"
fi
