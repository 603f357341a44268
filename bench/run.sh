#!/bin/sh
# The povray-qmap benchmark (issue 7): one command, one table.
#   bench/run.sh            full run (about 8 minutes on 2 cores)
#   bench/run.sh --quick    quick run (under 2 minutes)
#   bench/run.sh --help     options (runs, sizes, scenes, parallel callgrind jobs)
# Needs a built tree (cmake -S . -B build -G Ninja && cmake --build build), valgrind and
# /usr/bin/povray. Writes bench/results/results.md and results.csv (--quick: results-quick.*).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/bench.py" "$@"
