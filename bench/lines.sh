#!/bin/sh
# Feature lines' cost (issue 16): each scene rendered with and without lines
# (Declare=Lines=0/1), one thread, one sample per pixel, the median of RUNS
# wall-clock times, and the ratio. Needs a built tree (build/bin/povray-qmap).
#   bench/lines.sh [WIDTH HEIGHT RUNS]     default 640 480 3
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
pov="$build/bin/povray-qmap"
w=${1:-640}; h=${2:-480}; runs=${3:-3}
out="$build/bench-lines"; mkdir -p "$out"
export HOME="$build/povray-home"   # povray.conf that permits the tree (cmake/QMapPovrayHome.cmake)

median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
time_one() {  # scene lines extra-declares... -> seconds
  scene=$1; lines=$2; shift 2
  for i in $(seq "$runs"); do
    t0=$(date +%s.%N)
    "$pov" +I"$scene" +O"$out/render.png" +W"$w" +H"$h" +WT1 -A -D -GA +L"$root/include_files" \
      Declare=Lines="$lines" "$@" >/dev/null 2>&1
    t1=$(date +%s.%N)
    echo "$t1 - $t0" | bc
  done | median
}
row() {  # name scene declares...
  name=$1; shift
  scene=$1; shift
  off=$(time_one "$scene" 0 "$@"); on=$(time_one "$scene" 1 "$@")
  printf '| %s | %.2f | %.2f | %.2f |\n' "$name" "$off" "$on" "$(echo "$on / $off" | bc -l)"
}
echo "Feature lines at ${w}x${h}, +WT1, 1 spp, median of $runs (wall seconds, start-up included)"
echo
echo "| scene | without lines | with lines | ratio |"
echo "|---|---|---|---|"
row "still life (hatched, 2 rings)" "$root/scenes/demo_still_life.pov"
row "isosurface (1 ring)" "$root/tests/render/scenes/lines.pov" Declare=Scene=0 Declare=Shape=1
row "CSG cube (1 ring)" "$root/tests/render/scenes/lines.pov" Declare=Scene=1
