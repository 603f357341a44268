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
check readme "$root/README.md" '^## Using it'
check reference "$root/docs/qmap-reference.md" '^## 1\. Quick start'
exit $fail
