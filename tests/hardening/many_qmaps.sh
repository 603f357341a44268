#!/usr/bin/env bash
# File: tests/hardening/many_qmaps.sh
# A scene with N (default 10000) distinct Q-maps parses and renders without
# drama: it writes the scene (N small spheres, each with its own qmap block,
# every 10th a copy of a declared one), renders it at 160x120 with povray-qmap,
# and renders the same scene without the qmap blocks as a baseline. Reports
# parse and render times (POV-Ray's statistics) and peak RSS (/usr/bin/time -v;
# without GNU time the RSS checks are skipped), and the
# memory per Q-map as (RSS with - RSS without) / N.
# Fails when a render fails, or takes longer than LIMIT_S (default 300) or
# more than LIMIT_MB (default 2048) of peak RSS.
# Usage: many_qmaps.sh POVRAY WORKDIR [N]
set -euo pipefail
povray=$1 work=$2 n=${3:-10000}
limit_s=${LIMIT_S:-300} limit_mb=${LIMIT_MB:-2048}
mkdir -p "$work"
cd "$work"

write_scene() {  # $1 = with|without
  awk -v n="$n" -v mode="$1" 'BEGIN {
    print "#version 3.7;"
    print "global_settings { assumed_gamma 1 }"
    print "camera { location <0.5, 0.5, -1.2> look_at <0.5, 0.5, 0> }"
    print "light_source { <2, 3, -4> color rgb 1 }"
    print "background { color rgb 0.5 }"
    if (mode == "with")
      print "#declare Pen = qmap { scale 0.004 gap 1 gap_base 2 gap_bands 3 width 0.25 marks { \"01111111\", \"00000001\" } }"
    side = int(sqrt(n)); if (side * side < n) side++
    for (i = 0; i < n; i++) {
      x = (i % side + 0.5) / side; y = (int(i / side) + 0.5) / side
      printf "sphere { <%.5f, %.5f, 0>, %.5f pigment { color rgb <%.3f, 0.4, 0.3> } finish { diffuse 0.8", x, y, 0.45 / side, (i % 97) / 97
      if (mode == "with") {
        if (i % 10 == 0) printf " qmap { Pen rotate <0, 0, %d> }", i % 90
        else printf " qmap { scale %.6f gap %.4f width %.4f marks { \"0111\", \"0001\" } slab_set { normal <1, %.3f, 0> } slab_set { normal y } in { color rgb %.3f operators 3, 1 } }", 0.001 + (i % 13) * 0.0003, 1 + (i % 7) * 0.1, 0.2 + (i % 5) * 0.02, (i % 11) / 11, (i % 3) / 3
      }
      print " } }"
    }
  }' > "scene_$1.pov"
}

measure() {  # $1 = with|without; prints "parse_s render_s rss_kb"
  local log=render_$1.log
  if [ -x /usr/bin/time ]; then
    /usr/bin/time -v -o time_$1.txt "$povray" +Iscene_$1.pov +Oout_$1.png +W160 +H120 -D +WT2 -GR > "$log" 2>&1
  else
    "$povray" +Iscene_$1.pov +Oout_$1.png +W160 +H120 -D +WT2 -GR > "$log" 2>&1
  fi || { tail -n 20 "$log" >&2; echo "many_qmaps: render $1 failed" >&2; exit 1; }
  local parse render rss
  # "Parse Time:  0 hours  0 minutes  1 seconds (1.234 seconds)"; the render's is "Trace Time:"
  parse=$(sed -n -E 's/.*Parse Time: .*\(([0-9.]+) seconds\).*/\1/p' "$log" | head -n 1)
  render=$(sed -n -E 's/.*Trace Time: .*\(([0-9.]+) seconds\).*/\1/p' "$log" | head -n 1)
  rss=0
  [ -f time_$1.txt ] && rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' time_$1.txt)
  echo "${parse:-?} ${render:-?} ${rss:-0}"
}

start=$(date +%s)
write_scene with
write_scene without
read -r p1 r1 m1 < <(measure with)
read -r p0 r0 m0 < <(measure without)
elapsed=$(( $(date +%s) - start ))
qmaps=$(grep -o 'qmap {' scene_with.pov | wc -l)
echo "many_qmaps: $n objects, $((qmaps - 1)) qmap blocks, scene $(( $(stat -c %s scene_with.pov) / 1024 )) KB"
echo "many_qmaps: with Q-maps:    parse ${p1} s, render ${r1} s, peak RSS $((m1 / 1024)) MB"
echo "many_qmaps: without Q-maps: parse ${p0} s, render ${r0} s, peak RSS $((m0 / 1024)) MB"
if [ "$m1" -gt 0 ]; then
  echo "many_qmaps: memory per Q-map (RSS difference / $n): $(( (m1 - m0) * 1024 / n )) bytes"
fi
[ "$elapsed" -le "$limit_s" ] || { echo "many_qmaps: took ${elapsed} s > ${limit_s} s" >&2; exit 1; }
[ "$((m1 / 1024))" -le "$limit_mb" ] || { echo "many_qmaps: peak RSS $((m1 / 1024)) MB > ${limit_mb} MB" >&2; exit 1; }
echo "many_qmaps: ok (${elapsed} s in total)"
