#!/usr/bin/env bash
# File: tests/docs/first_scenes_test.sh
# The first scenes a newcomer copies render as written: the README's `pov` block under
# "Using it" and the reference manual's section 1 (docs/qmap-reference.md), each saved as
# first.pov in a folder of its own and rendered with the one command line the docs give,
# from another folder. The picture must exist and hold ink (dark pixels) and paper.
# Usage: first_scenes_test.sh POVRAY_QMAP REPO_ROOT WORK_DIR
set -euo pipefail
pov=$1 root=$2 work=$3
rm -rf "$work" && mkdir -p "$work/elsewhere"
fail=0
# extract FILE START_PATTERN: the first fenced block after the first line matching START_PATTERN
extract() {
  awk -v start="$2" 'found == 0 && $0 ~ start { found = 1; next }
                     found == 1 && /^```/ { found = 2; next }
                     found == 2 && /^```/ { exit }
                     found == 2 { print }' "$1"
}
check() {
  local name=$1 file=$2 start=$3 dir="$work/$1"
  mkdir -p "$dir"
  extract "$file" "$start" > "$dir/first.pov"
  if ! grep -q 'qmap' "$dir/first.pov"; then
    echo "FAIL $name: no scene found after '$start' in $file"; fail=1; return
  fi
  if ! (cd "$work/elsewhere" && "$pov" +I"$dir/first.pov" +W160 +H120 -D -GA > "$dir/log" 2>&1); then
    echo "FAIL $name: the scene does not render as written:"; tail -n 8 "$dir/log"; fail=1; return
  fi
  if [ ! -f "$dir/first.png" ]; then
    echo "FAIL $name: no first.png beside the scene"; fail=1; return
  fi
  # ink and paper: some pixel below 64 and some above 192 (of 255), in every channel
  local min max
  min=$(oiiotool "$dir/first.png" --printstats 2>/dev/null | awk '/Stats Min:/ { print ($3 > $4 ? ($3 > $5 ? $3 : $5) : ($4 > $5 ? $4 : $5)) }')
  max=$(oiiotool "$dir/first.png" --printstats 2>/dev/null | awk '/Stats Max:/ { print ($3 < $4 ? ($3 < $5 ? $3 : $5) : ($4 < $5 ? $4 : $5)) }')
  if [ -z "$min" ] || [ "$min" -ge 64 ] || [ "$max" -le 192 ]; then
    echo "FAIL $name: no ink on paper in $dir/first.png (darkest $min, brightest $max)"; fail=1; return
  fi
  echo "ok   $name: $dir/first.png has ink ($min) and paper ($max)"
}
# mean NAME CROP: the mean of the first channel of $work/NAME/first.png over CROP (WxH+X+Y)
mean() { oiiotool "$work/$1/first.png" --crop "$2" --printstats 2>/dev/null | awk '/Stats Avg:/ { print $3 }'; }
# The README's comment says "cross-hatch in the dark, dots in the light": at 400x300 the lit
# upper left of the sphere holds ink (dots: not blank paper) and the shadowed lower right more.
readme_marks() {
  local dir="$work/readme" lit dark
  if ! (cd "$work/elsewhere" && "$pov" +I"$dir/first.pov" +W400 +H300 -D -GA > "$dir/log" 2>&1); then
    echo "FAIL readme at 400x300:"; tail -n 8 "$dir/log"; fail=1; return
  fi
  lit=$(mean readme 40x40+140+80) dark=$(mean readme 40x40+250+200)
  if ! awk -v l="$lit" -v d="$dark" 'BEGIN { exit !(l > 0.4 && l < 0.95 && d < l - 0.2) }'; then
    echo "FAIL readme: the lit side's mean $lit (want 0.4..0.95: dots on paper), the dark side's $dark (want 0.2 below)"
    fail=1; return
  fi
  echo "ok   readme at 400x300: the lit side $lit (dots), the dark side $dark (cross-hatch)"
}
check readme "$root/README.md" '^## Using it'
check reference "$root/docs/qmap-reference.md" '^## 1\. Quick start'
readme_marks
exit $fail
