#!/bin/sh
# The Q-map hook's and the ray cone's instructions per shading point, by callgrind, for one or
# more povray-qmap binaries (bench/RESULTS.md, the fourth pass's split):
#   bench/hook.sh before=/work/main/build/bin/povray-qmap after=build/bin/povray-qmap
# About a minute per binary at 160x120. Options: bench/hook.py --help.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/hook.py" "$@"
