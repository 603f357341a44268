#!/bin/sh
# File: tests/patches/series_check.sh
# The patch series' rules (issue 28): series == the folder's patches, DEP-3 headers with
# true Changes lists, trace.cpp in at most three patches, and no patch that removes or
# rewrites a line an earlier patch added, checked by pushing pov_patch/ one patch at a time
# onto Debian's pristine povray source. Details and options: series_check.py --help.
#   tests/patches/series_check.sh --build build           the source build-povray.sh fetched
#   tests/patches/series_check.sh --dsc povray_3.7.0.10-2.dsc
#   tests/patches/series_check.sh --patches DIR --build build   another series (e.g. an old one)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/series_check.py" "$@"
