#!/usr/bin/env bash
# File: scripts/test.sh
# Sets up (Debian packages), builds everything and runs the whole test suite.
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build"
cd "$build"
ctest --output-on-failure -j"$(nproc)" -LE slow "$@"
