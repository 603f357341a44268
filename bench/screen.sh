#!/bin/sh
# Screen-stable marks benchmark (screen_gap): spacing per depth band, tone, swimming, flicker
# and cost, object-space against screen-stable, on bench/screen/scenes/screen_wall.pov.
#   bench/screen.sh [--size WxH] [--frames N] [--runs N] [--build DIR]
# Writes bench/results/screen.md and docs/images/screen_wall.png.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/screen.py" "$@"
