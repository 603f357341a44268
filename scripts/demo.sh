#!/usr/bin/env bash
# File: scripts/demo.sh
# Sets up (Debian packages), builds povray-qmap and renders the demo: a
# cross-hatched CSG still life. Prints where the PNG is.
# Usage: scripts/demo.sh [WIDTH HEIGHT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
width=${1:-640}
height=${2:-480}
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target povray-qmap
mkdir -p "$build/demo"
out="$build/demo/still_life.png"
# povray-qmap enforces povray.conf; the build's HOME permits the sources and the
# build tree (cmake/QMapPovrayHome.cmake)
HOME="$build/povray-home" "$build/bin/povray-qmap" +I"$root/scenes/demo_still_life.pov" +O"$out" \
  +W"$width" +H"$height" -D -GA
echo "demo: wrote $out"
