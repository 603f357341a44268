#!/usr/bin/env bash
# File: bench/tone.sh
# The cost of tone-true marks (docs/qmap-reference.md section 5.10): callgrind's instructions of
# the render phase (inclusive pov::TraceTask::Run, +WT1) of the same scene with `tone` and with
# the paper's Eq. 9, side by side in one run, on both of libqmap's paths:
#   * the demo still life without lines (scenes/demo_still_life.pov, Declare=Tone=0|1);
#   * Cross_Hatch on the tone sphere (tests/render/scenes/tone_sphere.pov, Declare=Tone=0|1;
#     baseline path only, as first measured: Valgrind 3.19 could not run the AVX2 path's
#     screen_gap code then).
# Writes the table to bench/results/tone.md (or the file given as $2).
# Usage: bench/tone.sh [BUILD_DIR] [OUT.md]   (~3 min)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/bench/results/tone.md}
pov=$build/bin/povray-qmap
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
W=160 H=120
. "$root/bench/render_phase.sh"
ir() {  # ir ISA SCENE DECLARES... -> the render phase's instructions
  local isa=$1 scene=$2; shift 2
  (cd "$work" && export QMAP_ISA=$isa &&
   render_phase_instructions "$work/cg.$RANDOM" "$pov" +I"$scene" +O"$work/out.png" +W$W +H$H -D -GA +WT1 "$@")
}
{
  echo "# Tone-true marks: cost (bench/tone.sh, $(date -u +%Y-%m-%d), ${W}x${H}, +WT1)"
  echo
  echo "Render-phase instructions (callgrind, inclusive pov::TraceTask::Run) with \`tone\` against"
  echo "the same Q-maps with the paper's Eq. 9. Tone-true Q-maps run on libqmap's baseline path"
  echo "(qmap/stack.h, Stack::shadeTone), so the AVX2 rows compare that with Eq. 9 on the AVX2 path."
  echo
  echo "| scene | path | Eq. 9 | tone | ratio |"
  echo "|---|---|---:|---:|---:|"
  for isa in baseline avx2; do
    for s in still_life tone_sphere; do
      # (as first measured: Valgrind 3.19 could not decode a VMOVQ of the AVX2 path's screen_gap code)
      [ $isa = avx2 ] && [ $s = tone_sphere ] && continue
      if [ $s = still_life ]; then scene=$root/scenes/demo_still_life.pov; d=(Declare=Lines=0);
      else scene=$root/tests/render/scenes/tone_sphere.pov; d=(Declare=Style=1); fi
      a=$(ir $isa "$scene" "${d[@]}" Declare=Tone=0) b=$(ir $isa "$scene" "${d[@]}" Declare=Tone=1)
      echo "| $s | $isa | $a | $b | $(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", b / a }') |"
    done
  done
} | tee "$out"
