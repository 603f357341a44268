#!/usr/bin/env bash
# The qmap-farm tests (tests/farm/CMakeLists.txt runs one CASE per ctest test):
#   start        bring up the local Slurm cluster            (fixture setup)
#   direct       render both animations directly, for reference
#   render       fig01 through the cluster == the direct frames; a rerun submits nothing
#   kill-rerun   scancel one task and kill another's povray mid-frame, damage a finished
#                frame; the failures are reported with logs, no partial frame is left, and a
#                rerun renders just those frames, giving the complete, identical set
#   sheet        contact sheet of the farm's frames; video, or the clear "no ffmpeg" message
#   stop         stop the cluster; no process of it may remain (fixture cleanup)
# Environment (from CMake): QMAP_FARM, QMAP_POVRAY, QMAP_COMPARE, FARM_STATE, FARM_WORK,
# FARM_SCENES (the repository's scenes/), FARM_TESTS (this folder), FARM_MESH_DIR.
set -u
CASE=${1:?usage: farm_test.sh CASE}
: "${QMAP_FARM:?}" "${QMAP_POVRAY:?}" "${QMAP_COMPARE:?}" "${FARM_STATE:?}" "${FARM_WORK:?}"
: "${FARM_SCENES:?}" "${FARM_TESTS:?}" "${FARM_MESH_DIR:?}"
export SLURM_CONF=$FARM_STATE/slurm.conf
SIZE_W=96 SIZE_H=72
FIG=$FARM_SCENES/fig01_style_animation
ANIM=$FARM_TESTS/farm_anim.pov

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

# direct_render OUTDIR ARGS...: one POV-Ray run over the whole animation, in OUTDIR
direct_render() {
  local dir=$1; shift
  rm -rf "$dir" && mkdir -p "$dir" || fail "cannot make $dir"
  ( cd "$dir" && "$QMAP_POVRAY" "$@" -D +WT1 +W$SIZE_W +H$SIZE_H ) > "$dir.log" 2>&1 \
    || { tail -20 "$dir.log"; fail "direct render into $dir failed"; }
}

# same_frames REFDIR DIR COUNT: the same frame files, pixel for pixel (never PNG bytes)
same_frames() {
  local ref=$1 dir=$2 n=$3 a b
  a=$(cd "$ref" && ls *.png | sort | tr '\n' ' ')
  b=$(cd "$dir" && ls *.png | sort | tr '\n' ' ')
  [ "$a" = "$b" ] || fail "frame names differ: direct [$a] farm [$b]"
  [ "$(echo $a | wc -w)" -eq "$n" ] || fail "expected $n frames, got [$a]"
  for f in $a; do
    "$QMAP_COMPARE" "$ref/$f" "$dir/$f" --fail 0 > "$dir.compare.log" 2>&1 \
      || { cat "$dir.compare.log"; fail "$f differs from the direct render"; }
  done
  # the first and the last frame must differ, or the clock would not be tested
  set -- $a
  "$QMAP_COMPARE" "$ref/$1" "$ref/${!#}" --fail 0 > /dev/null 2>&1 && fail "$1 == ${!#}: no clock?"
  echo "$n frames identical to the direct render: $a"
}

# wait_status FILE PATTERN SECONDS: wait until FILE holds PATTERN (bounded)
wait_status() {
  local i
  for ((i = 0; i < $3 * 20; i++)); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
  done
  return 1
}

case $CASE in
start)
  "$QMAP_FARM" local-cluster start --state "$FARM_STATE" || fail "local-cluster start"
  "$QMAP_FARM" local-cluster status --state "$FARM_STATE" || fail "local-cluster status"
  ;;

direct)
  step "fig01 directly (frames 1..24 of its .ini)"
  direct_render "$FARM_WORK/direct-fig01" "$FIG.ini" "+I$FIG.pov" "+L$FARM_SCENES" "+L$FARM_MESH_DIR"
  step "farm_anim directly (+KFI0 +KFF11)"
  direct_render "$FARM_WORK/direct-anim" "+I$ANIM" +KFI0 +KFF11 +Ofarm_anim
  ls "$FARM_WORK/direct-fig01" "$FARM_WORK/direct-anim"
  ;;

render)
  out=$FARM_WORK/farm-fig01
  rm -rf "$out"
  step "fig01 through the cluster, 2 frames per task"
  "$QMAP_FARM" render "$FIG.pov" --ini "$FIG.ini" --size ${SIZE_W}x$SIZE_H --out "$out" \
      --chunk 2 --povray "$QMAP_POVRAY" --poll 1 --timeout 600 -- "+L$FARM_MESH_DIR" \
      || fail "qmap-farm render exited $?"
  same_frames "$FARM_WORK/direct-fig01" "$out" 24
  step "a rerun finds every frame and submits nothing"
  log=$("$QMAP_FARM" render "$FIG.pov" --ini "$FIG.ini" --size ${SIZE_W}x$SIZE_H --out "$out" \
      --chunk 2 --povray "$QMAP_POVRAY" --poll 1 --timeout 60 -- "+L$FARM_MESH_DIR" 2>&1) \
      || { echo "$log"; fail "rerun exited non-zero"; }
  echo "$log"
  echo "$log" | grep -q "all 24 frames are already in" || fail "rerun did not see all frames"
  echo "$log" | grep -q "submitted" && fail "rerun submitted a job"
  step "a subset: frames 5-7 of the .ini into another folder"
  sub=$FARM_WORK/farm-fig01-subset
  rm -rf "$sub"
  "$QMAP_FARM" render "$FIG.pov" --ini "$FIG.ini" --frames 5-7 --size ${SIZE_W}x$SIZE_H \
      --out "$sub" --povray "$QMAP_POVRAY" --poll 1 --timeout 300 -- "+L$FARM_MESH_DIR" \
      || fail "subset render exited $?"
  for f in 05 06 07; do
    "$QMAP_COMPARE" "$FARM_WORK/direct-fig01/fig01_$f.png" "$sub/fig01_$f.png" --fail 0 \
      > /dev/null || fail "subset frame $f differs"
  done
  [ "$(ls "$sub" | wc -l)" -eq 3 ] || fail "subset folder holds more than frames 5-7: $(ls "$sub")"
  ;;

kill-rerun)
  out=$FARM_WORK/farm-anim
  rm -rf "$out"
  farm=("$QMAP_FARM" render "$ANIM" --frames 0-11 --size ${SIZE_W}x$SIZE_H --out "$out"
        --povray "$QMAP_POVRAY" --poll 0.5 --timeout 600)
  step "render frames 0-11 in the background"
  "${farm[@]}" > "$FARM_WORK/farm-anim.run1.log" 2>&1 &
  bg=$!
  st=$out/.qmap-farm/status
  wait_status "$st/frame-5" "^running task" 240 || { kill $bg; fail "frame 5 never started"; }
  task=$(sed -n 's/^running task \([0-9]*_[0-9]*\).*/\1/p' "$st/frame-5")
  step "frame 5 is being made by task $task: scancel it"
  scancel "$task" || fail "scancel $task"
  wait_status "$st/frame-8" "^running task" 240 || { kill $bg; fail "frame 8 never started"; }
  # kill frame 8's povray: its task names the pid in the frame's status file
  killed=$(sed -n 's/^running task [0-9_]* povray pid \([0-9]*\) .*/\1/p' "$st/frame-8")
  [ -n "$killed" ] || { kill $bg; fail "no povray pid in $(cat "$st/frame-8")"; }
  for ((i = 0; i < 100; i++)); do        # until the subshell has become povray-qmap
    [ "$(cat /proc/$killed/comm 2>/dev/null)" = povray-qmap ] && break
    sleep 0.02
  done
  kill -9 "$killed" || { kill $bg; fail "cannot kill povray pid $killed"; }
  step "frame 8's povray (pid $killed) killed"
  wait $bg
  rc=$?
  cat "$FARM_WORK/farm-anim.run1.log"
  [ $rc -eq 1 ] || fail "a run with failed frames exited $rc, not 1"
  log=$(cat "$FARM_WORK/farm-anim.run1.log")
  echo "$log" | grep -q "2 of 12 frames FAILED" || fail "the two failures are not reported"
  echo "$log" | grep -q "frame 5 (farm_anim05.png): its task ended before" \
    || fail "frame 5 (cancelled) not reported"
  echo "$log" | grep -q "frame 8 (farm_anim08.png): failed: povray exited with status" \
    || fail "frame 8 (povray killed) not reported"
  echo "$log" | grep -q "log: $out/.qmap-farm/logs/frame-8.log" || fail "no log path for frame 8"
  step "no partial frame: the folder holds exactly the 10 finished frames"
  names=$(cd "$out" && ls | tr '\n' ' ')
  [ "$(ls "$out" | wc -l)" -eq 10 ] || fail "expected 10 files, found: $names"
  [ -e "$out/farm_anim05.png" ] && fail "cancelled frame 5 is in the output folder"
  [ -e "$out/farm_anim08.png" ] && fail "killed frame 8 is in the output folder"
  step "damage finished frame 3 (truncate it), then rerun"
  head -c 300 "$out/farm_anim03.png" > "$out/farm_anim03.png.part" \
    && mv "$out/farm_anim03.png.part" "$out/farm_anim03.png"
  log=$("${farm[@]}" 2>&1)
  rc=$?
  echo "$log"
  [ $rc -eq 0 ] || fail "rerun exited $rc"
  echo "$log" | grep -q "frame 3: farm_anim03.png is damaged" || fail "damaged frame not seen"
  echo "$log" | grep -q "9 of 12 frames already in" || fail "rerun did not keep 9 frames"
  echo "$log" | grep -q "submitted job [0-9]*: 3 frames in 3 array tasks" \
    || fail "rerun did not render just the 3 missing frames"
  same_frames "$FARM_WORK/direct-anim" "$out" 12
  ;;

sheet)
  out=$FARM_WORK/farm-fig01
  sheet=$FARM_WORK/fig01_sheet.png
  rm -f "$sheet"
  "$QMAP_FARM" contact-sheet "$out" -o "$sheet" --columns 6 || fail "contact-sheet"
  info=$(oiiotool --info "$sheet") || fail "no readable sheet"
  echo "$info"
  # 6 x 4 frames of 96x72 with 2-pixel padding
  echo "$info" | grep -q ": *586 x  *294," || fail "sheet is not 6x4 frames: $info"
  if command -v ffmpeg > /dev/null; then
    "$QMAP_FARM" video "$out" -o "$FARM_WORK/fig01.mp4" --fps 12 || fail "video"
    [ -s "$FARM_WORK/fig01.mp4" ] || fail "empty video"
  else
    msg=$("$QMAP_FARM" video "$out" -o "$FARM_WORK/fig01.mp4" 2>&1)
    rc=$?
    echo "$msg"
    [ $rc -eq 4 ] || fail "video without ffmpeg exited $rc, not 4"
    echo "$msg" | grep -q "ffmpeg is not installed" || fail "no clear ffmpeg message"
    msg=$("$QMAP_FARM" render "$FIG.pov" --ini "$FIG.ini" --out "$FARM_WORK/none" \
          --video x.mp4 --povray "$QMAP_POVRAY" 2>&1)
    rc=$?
    echo "$msg"
    [ $rc -eq 2 ] && echo "$msg" | grep -q "ffmpeg is not installed" \
      || fail "render --video without ffmpeg did not stop before rendering"
    [ -e "$FARM_WORK/none" ] && fail "render --video without ffmpeg made an output folder"
  fi
  ;;

stop)
  "$QMAP_FARM" local-cluster stop --state "$FARM_STATE" || fail "local-cluster stop"
  left=$(ps -eo pid=,args= | grep -E "(munged|slurmctld|slurmd|slurmstepd).*$FARM_STATE" \
         | grep -v grep)
  [ -z "$left" ] || fail "still running: $left"
  "$QMAP_FARM" local-cluster status --state "$FARM_STATE" && fail "status says running"
  echo "no daemon of $FARM_STATE is left"
  ;;

*) fail "unknown case $CASE" ;;
esac
echo "PASS: farm $CASE"
