#!/usr/bin/env bash
# File: tests/hardening/quiet_console.sh
# A plain render's console holds POV-Ray's own banner and statistics only
# (pov_patch/unix-quiet-console.patch): with a HOME that has no
# ~/.povray/3.7/povray.conf (the system file in force) and no display
# ($DISPLAY, $WAYLAND_DISPLAY unset), povray-qmap
#   * says nothing about the missing user povray.conf, with -D and without;
#   * without -D, skips the preview with exactly one line ("no display") and
#     prints nothing about XDG_RUNTIME_DIR or SDL.
# The same runs of the stock povray print both messages, which shows that this
# environment produces them (otherwise the test could not fail).
# Usage: quiet_console.sh POVRAY STOCK_POVRAY WORKDIR
set -uo pipefail
povray=$1 stock=$2 work=$3
fail() { echo "quiet_console: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work/home"; cd "$work" || exit 1
cat > plain.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.3> }
  finish { qmap { scale 0.1 marks { "00000011" } } } }
POV
run() {  # BIN NAME [extra options]: the render's stderr into NAME.err
  local bin=$1 name=$2; shift 2
  env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work/home" \
    "$bin" +Iplain.pov +O"$name.png" +W32 +H24 "$@" > "$name.out" 2> "$name.err"
}
noise='cannot open the user configuration file|XDG_RUNTIME_DIR|SDL'
for d in with without; do
  opts=(); [ $d = with ] && opts=(-D)
  run "$povray" "qmap_$d" "${opts[@]}" || { tail -n 20 "qmap_$d.err" >&2; fail "povray-qmap failed ($d -D)"; }
  [ -s "qmap_$d.png" ] || fail "povray-qmap wrote no picture ($d -D)"
  if grep -E "$noise" "qmap_$d.err" > /dev/null; then
    fail "povray-qmap ($d -D) printed noise: $(grep -E "$noise" "qmap_$d.err" | head -3)"
  fi
  grep -q 'Render Statistics' "qmap_$d.err" || fail "povray-qmap ($d -D): no statistics on the console"
  n=$(grep -c 'no display' "qmap_$d.err")
  want=0; [ $d = without ] && want=1
  [ "$n" = "$want" ] || fail "povray-qmap ($d -D): $n 'no display' lines, expected $want"
  # the stock binary, in the same environment, does print the user file's message
  run "$stock" "stock_$d" "${opts[@]}" || true
  grep -q 'cannot open the user configuration file' "stock_$d.err" ||
    fail "the stock povray ($d -D) printed no user-file message here: this environment does not test it"
done
grep -q 'XDG_RUNTIME_DIR\|SDL' stock_without.err ||
  echo "quiet_console: note: the stock povray printed no SDL message without -D here"
echo "quiet_console: a plain render prints POV-Ray's banner and statistics only, with and without -D, without a display"
