#!/usr/bin/env bash
# Written by qmap-farm from its template qmap_farm/task.sh (the values below filled in):
# renders the frames of line (SLURM_ARRAY_TASK_ID + 1) of the chunk list, one POV-Ray run
# per frame. A frame is rendered into a temporary folder, checked
# (exit status 0, the image decodes in full, the size is right) and only then renamed into
# the output folder, so the output folder never holds a partial frame.
set -u
OUT=@OUT@
FARM=@FARM@
CHUNKS=@CHUNKS@
POVRAY=@POVRAY@
OIIOTOOL=@OIIOTOOL@
SCENE_DIR=@SCENE_DIR@
POV_ARGS=(@POV_ARGS@)
BASE=@BASE@
EXT=@EXT@
DIGITS=@DIGITS@
WIDTH=@WIDTH@
HEIGHT=@HEIGHT@

task=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
tag="${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-0}}_${task}"
frames=$(sed -n "$((task + 1))p" "$CHUNKS")
threads=${SLURM_CPUS_PER_TASK:-1}
status=0
for f in $frames; do
  name=$(printf '%s%0*d%s' "$BASE" "$DIGITS" "$f" "$EXT")
  final="$OUT/$name"
  log="$FARM/logs/frame-$f.log"
  st="$FARM/status/frame-$f"
  if [ -f "$final" ]; then continue; fi           # already there (a requeued task)
  tmp="$FARM/tmp/frame-$f.$tag"
  rm -rf "$tmp" && mkdir -p "$tmp" || { echo "failed: cannot make $tmp" > "$st"; status=1; continue; }
  {
    echo "qmap-farm: frame $f, array task $tag, host $(hostname), $(date '+%F %T')"
    echo "qmap-farm: cd $tmp && $POVRAY ${POV_ARGS[*]} +WT$threads Subset_Start_Frame=$f Subset_End_Frame=$f +O$BASE"
  } > "$log"
  # POV-Ray writes only below its working folder (restricted file I/O): run it in $tmp.
  ( cd "$tmp" && exec "$POVRAY" "${POV_ARGS[@]}" "+WT$threads" "+L$SCENE_DIR" \
        "Subset_Start_Frame=$f" "Subset_End_Frame=$f" "+O$BASE" ) >> "$log" 2>&1 &
  pid=$!
  echo "running task $tag povray pid $pid on $(hostname) since $(date '+%F %T')" > "$st"
  wait "$pid"
  rc=$?
  why=""
  if [ "$rc" -ne 0 ]; then
    why="povray exited with status $rc"
  elif [ ! -f "$tmp/$name" ]; then
    why="povray exited 0 but wrote no $name"
  else
    info=$("$OIIOTOOL" --info --stats "$tmp/$name" 2>&1)
    rc=$?
    echo "$info" >> "$log"
    if [ "$rc" -ne 0 ]; then
      why="$name does not decode (oiiotool --info --stats failed)"
    elif [ "$WIDTH" -gt 0 ] && ! printf '%s\n' "$info" | head -n1 | grep -q ": *$WIDTH x *$HEIGHT,"; then
      why="$name is not ${WIDTH}x${HEIGHT}"
    fi
  fi
  if [ -z "$why" ] && mv -f "$tmp/$name" "$final"; then
    echo "qmap-farm: frame $f done -> $final" >> "$log"
    echo "ok task $tag" > "$st"
  else
    why=${why:-"cannot move $name into $OUT"}
    echo "qmap-farm: frame $f FAILED: $why" >> "$log"
    echo "failed: $why (task $tag)" > "$st"
    status=1
  fi
  rm -rf "$tmp"
done
exit $status
