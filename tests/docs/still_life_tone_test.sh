#!/usr/bin/env bash
# File: tests/docs/still_life_tone_test.sh
# The demo still life (scenes/demo_still_life.pov, the README's picture) carries the tone of
# its light: its tone curve through `qmap-compare --tone` (10 bins of the photo's intensity,
# linear light: File_Gamma=1.0) against the same finish's lit colour (Declare=Photo=1) is
# monotone, and every bin with at least 500 pixels lies within 0.10 of the photo's own
# luminance in that bin. Mutation: QMAP_TONE_DECLARE=Declare=Tone=0 (the paper's Eq. 9) misses it.
# Usage: still_life_tone_test.sh POVRAY_QMAP QMAP_COMPARE REPO_ROOT WORK_DIR
set -euo pipefail
pov=$1 compare=$2 root=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cd "$work"
render() {  # render NAME DECLARES...
  local name=$1; shift
  "$pov" +I"$root/scenes/demo_still_life.pov" +O"$work/$name.png" +W480 +H360 -D -GA +WT2 File_Gamma=1.0 "$@" \
    > "$work/$name.log" 2>&1 || { echo "FAIL: $name does not render"; tail -n 8 "$work/$name.log"; exit 1; }
}
render photo Declare=Photo=1 Declare=Lines=0
render drawing Declare=Lines=0 ${QMAP_TONE_DECLARE:-}
"$compare" photo.png photo.png --tone photo.csv --bins 10 --fail 1 > /dev/null
"$compare" photo.png drawing.png --tone drawing.csv --bins 10 --fail 1 > /dev/null || true
# the CSV: a header, then per bin: bin,intensity_lo,intensity_hi,count,mean_test_luminance,ink_coverage
verdict() {
  paste -d, photo.csv drawing.csv | awk -F, -v tol=0.10 '
    NR == 1 { next }
    $4 >= 500 { n++; d = $11 - $5; if (d < 0) d = -d; if (d > worst) worst = d
                if (n > 1 && $11 < last - 0.01) mono = 0
                printf "  I %.1f-%.1f: drawing %.3f, photo %.3f (%d px)\n", $2, $3, $11, $5, $4; last = $11 }
    BEGIN { mono = 1; worst = 0 }
    END { printf "  worst difference %.3f, %s\n", worst, mono ? "monotone" : "NOT monotone"
          exit !(mono && worst <= tol && n >= 5) }'
}
if verdict; then echo "ok   the still life carries the photo's tone"; else echo "FAIL: the still life's tone curve"; exit 1; fi
