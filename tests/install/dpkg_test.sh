#!/usr/bin/env bash
# File: tests/install/dpkg_test.sh
# A real install and removal of the Debian packages (cpack -G DEB from the built tree), as
# root, next to the stock povray:
#   * dpkg -i povray-qmap, povray-qmap-tools and libqmap-dev; dpkg says they are installed
#     and /etc/povray-qmap/3.7/povray.conf is povray-qmap's conffile;
#   * from an unrelated folder, with a HOME that has no povray.conf, `povray-qmap` found on
#     PATH is /usr/bin/povray-qmap and renders the demo, hatched (ink and paper); it reads
#     the package's povray.conf (a refused write names it); qmap-video on PATH renders a
#     frame with it; the man pages are found; a libqmap program builds with find_package(qmap)
#     (no hint) and runs;
#   * the stock povray is untouched: the checksums of every file of the packages povray and
#     povray-includes (/usr/bin/povray, /etc/povray/3.7/povray.conf, ...) are the same
#     before and after, dpkg --verify finds nothing, and /usr/bin/povray still renders;
#   * dpkg -r keeps the conffile, dpkg --purge removes it; then dpkg knows none of the
#     three packages (dpkg -L fails), and no file or directory of theirs is left.
# If the test fails half-way, the packages are purged on the way out.
# Exit 77 (ctest: skipped) when not root, and when a povray-qmap package or file is on the
# machine already (the test would replace and then remove it): it says which.
# Usage: dpkg_test.sh BUILD_DIR WORK_DIR SOURCE_DIR
set -uo pipefail
build=$1 work=$2 src=$3
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "dpkg_test: $*" >&2; exit 1; }
skip() { echo "dpkg_test: skipped: $*"; exit 77; }
packages=(povray-qmap povray-qmap-tools libqmap-dev)
# dpkg wants root's PATH (ldconfig, start-stop-daemon); the renders get a plain user PATH
dpkg() { PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin command dpkg "$@"; }

[ "$(id -u)" -eq 0 ] || skip "not root (dpkg -i needs root; CI runs as root)"
command -v dpkg > /dev/null || skip "no dpkg"
exec 9> /tmp/povray-qmap-dpkg-test.lock || fail "cannot open /tmp/povray-qmap-dpkg-test.lock"
flock -w 300 9 || fail "another dpkg_test has held /tmp/povray-qmap-dpkg-test.lock for 300 s"
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev} ${Version}' "$p" 2>/dev/null) || continue
  case $status in
    un*|"") ;;
    *) skip "$p is on this machine already (dpkg: $status); this test would replace and remove it" ;;
  esac
done
for f in /usr/bin/povray-qmap /usr/bin/qmap-video /usr/share/povray-qmap /etc/povray-qmap /usr/include/qmap; do
  [ ! -e "$f" ] || skip "$f exists already (not from a povray-qmap package); this test would overwrite and remove it"
done
for p in povray povray-includes; do
  dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null | grep -q '^ii' || fail "the stock $p is not installed"
done

rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd -P)
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg") > "$work/cpack.log" 2>&1 ||
  { tail -n 30 "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
debs=()
for p in "${packages[@]}"; do
  d=$(ls "$work"/pkg/"$p"_3.7.0.10-*_amd64.deb 2>/dev/null | head -n 1)
  [ -n "$d" ] || fail "cpack made no $p package"
  debs+=("$d")
done

# the stock povray's files, before
stock_sums() {
  dpkg -L povray povray-includes | while read -r f; do if [ -f "$f" ] && [ ! -L "$f" ]; then echo "$f"; fi; done |
    LC_ALL=C sort | xargs -d '\n' sha256sum
}
stock_sums > "$work/stock.before" || fail "cannot checksum the stock povray's files"
grep -q ' /usr/bin/povray$' "$work/stock.before" || fail "/usr/bin/povray is not in dpkg -L povray"

installed=0
cleanup() {
  if [ $installed -eq 1 ]; then
    echo "dpkg_test: purging the packages on the way out" >&2
    dpkg --purge "${packages[@]}" > "$work/cleanup.log" 2>&1 || cat "$work/cleanup.log" >&2
  fi
}
trap cleanup EXIT

installed=1
dpkg -i "${debs[@]}" > "$work/install.log" 2>&1 || { cat "$work/install.log" >&2; fail "dpkg -i failed"; }
echo "dpkg_test: dpkg -i: $(grep -c '^Setting up' "$work/install.log") packages set up"
for p in "${packages[@]}"; do
  [ "$(dpkg-query -W -f='${Status}' "$p")" = "install ok installed" ] || fail "$p is not installed"
  dpkg -L "$p" > "$work/$p.files" || fail "dpkg -L $p failed"
done
dpkg-query -W -f='${Conffiles}\n' povray-qmap | grep -q '^ /etc/povray-qmap/3.7/povray.conf [0-9a-f]\{32\}$' ||
  fail "/etc/povray-qmap/3.7/povray.conf is not povray-qmap's conffile: $(dpkg-query -W -f='${Conffiles}' povray-qmap)"

export HOME=$work/home PATH=/usr/bin:/bin
unset QMAP_POVRAY QMAP_INCLUDE_DIR QMAP_FARM_POVRAY
mkdir -p "$HOME" "$work/elsewhere"
cd "$work/elsewhere" || exit 1
[ "$(command -v povray-qmap)" = /usr/bin/povray-qmap ] || fail "povray-qmap on PATH is $(command -v povray-qmap)"
cp /usr/share/doc/povray-qmap/examples/demo_still_life.pov . || fail "no installed demo scene"
povray-qmap +Idemo_still_life.pov +Odemo.ppm +FP +W160 +H120 -D -V > demo.log 2>&1 ||
  { tail -n 15 demo.log >&2; fail "the installed povray-qmap did not render the demo"; }
stats=$(python3 "$here/ppm_stats.py" demo.ppm) || fail "demo.ppm: unreadable"
echo "dpkg_test: /usr/bin/povray-qmap, demo.ppm: $stats"
python3 -c "import sys; ink, paper, grey, marked = map(float, sys.argv[2::2]); sys.exit(0 if marked > 0.04 and paper > 0.3 else 1)" $stats ||
  fail "demo.ppm is not hatched ($stats)"
out=$(povray-qmap +Idemo_still_life.pov +O/proc/refused.ppm +FP +W8 +H8 -D -V 2>&1) &&
  fail "a write to /proc/refused.ppm was permitted"
grep -q "I/O restrictions of /etc/povray-qmap/3.7/povray.conf permit writing" <<<"$out" ||
  fail "the installed povray-qmap does not read /etc/povray-qmap/3.7/povray.conf: $out"
# the installed example itself, without +O, from this folder: its picture comes here, not into
# /usr/share/doc (pov_patch/frontend-output-where-writable.patch), with one line that says so
ex=/usr/share/doc/povray-qmap/examples
before=$(find "$ex" | sort)
povray-qmap +I$ex/demo_still_life.pov +W80 +H60 -D -V > example.log 2>&1 ||
  { tail -n 15 example.log >&2; fail "the installed example did not render without +O"; }
[ -s demo_still_life.png ] || fail "the installed example's picture is not in the working folder"
[ "$(find "$ex" | sort)" = "$before" ] || fail "rendering the installed example wrote into $ex"
grep -q "povray-qmap: $ex/ is a system folder: the picture goes to the working folder, as demo_still_life.png" example.log ||
  fail "no line says where the picture went: $(grep povray-qmap: example.log)"
# ... and as an ordinary user, in a folder of their own
runuser=$(PATH=/usr/sbin:/sbin:$PATH command -v runuser || true)  # (sbin is not on the renders' PATH)
if [ -n "$runuser" ] && id nobody > /dev/null 2>&1; then
  mine=$(mktemp -d /tmp/qmap-nobody.XXXXXX) && chown nobody "$mine"
  (cd "$mine" && "$runuser" -u nobody -- env HOME="$mine" PATH="$PATH" povray-qmap +I$ex/demo_still_life.pov +W80 +H60 -D -V) \
    > nobody.log 2>&1 || { tail -n 15 nobody.log >&2; fail "as nobody, the installed example did not render"; }
  [ -s "$mine/demo_still_life.png" ] || fail "as nobody, the picture is not in the working folder"
  [ "$(find "$ex" | sort)" = "$before" ] || fail "as nobody, rendering the installed example wrote into $ex"
  rm -rf "$mine"
else
  echo "dpkg_test: no runuser or no user nobody: the ordinary user's render is not tried"
fi
qmap-video demo.ppm -o video --style QMap_F_Half_Tone --size 48x36 --quiet > video.log 2>&1 ||
  { cat video.log >&2; fail "the installed qmap-video failed"; }
[ -s video/frame_0001.png ] || fail "the installed qmap-video wrote no frame"
if command -v man > /dev/null; then
  for m in povray-qmap qmap-compare qmap-mesh qmap-video qmap-farm; do
    [ "$(man -w "$m" 2>/dev/null)" = "/usr/share/man/man1/$m.1.gz" ] || fail "man -w $m: $(man -w "$m" 2>&1)"
  done
fi

# libqmap-dev: find_package(qmap) finds /usr/lib/<triplet>/cmake/qmap with no hint, and the program runs
cmake_dir=/usr/lib/$(gcc -print-multiarch)/cmake/qmap
cmake -S "$src/libqmap/tests/consumer" -B consumer -DCMAKE_BUILD_TYPE=Release > consumer.log 2>&1 &&
  cmake --build consumer >> consumer.log 2>&1 ||
  { tail -n 20 consumer.log >&2; fail "a libqmap consumer does not build with the installed libqmap-dev"; }
grep -q "$cmake_dir" consumer/CMakeCache.txt || fail "find_package(qmap) did not use $cmake_dir"
consumer/qmap_consumer > consumer.out 2>&1 || fail "the libqmap consumer failed: $(cat consumer.out)"

# the stock povray: its files unchanged, and it still renders (with its own conf)
stock_sums > "$work/stock.after"
cmp -s "$work/stock.before" "$work/stock.after" ||
  { diff "$work/stock.before" "$work/stock.after" >&2; fail "the stock povray's files changed"; }
verify=$(dpkg --verify povray povray-includes 2>&1)
[ -z "$verify" ] || fail "dpkg --verify povray: $verify"
cat > stock.pov <<'POV'
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 }
light_source { <-3, 4, -5> color White }
background { color White }
sphere { 0, 1 pigment { color Red } finish { ambient 0.2 diffuse 0.8 } }
POV
povray +Istock.pov +Ostock.ppm +FP +W48 +H36 -D -V > stock.log 2>&1 ||
  { tail -n 15 stock.log >&2; fail "the stock povray no longer renders"; }
python3 - stock.ppm <<'PY' || fail "the stock povray's picture is not a red sphere on white"
import sys
d = open(sys.argv[1], "rb").read()
i, f = 0, []
while len(f) < 4:                      # P6 header, POV-Ray writes a comment line
    while d[i:i+1].isspace(): i += 1
    if d[i:i+1] == b"#": i = d.index(b"\n", i) + 1; continue
    j = i
    while not d[j:j+1].isspace(): j += 1
    f.append(d[i:j]); i = j
w, h = int(f[1]), int(f[2]); px = d[i+1:]
def at(x, y): k = 3 * (y * w + x); return tuple(px[k:k+3])
r, g, b = at(w // 2, h // 2)
sys.exit(0 if r > 120 and g < 60 and b < 60 and min(at(1, 1)) > 240 else 1)
PY
echo "dpkg_test: the stock povray is untouched ($(wc -l < "$work/stock.before") files) and renders"

# remove: the conffile stays; purge: nothing stays
dpkg -r "${packages[@]}" > "$work/remove.log" 2>&1 || { cat "$work/remove.log" >&2; fail "dpkg -r failed"; }
[ -f /etc/povray-qmap/3.7/povray.conf ] || fail "dpkg -r removed the conffile (only --purge should)"
[ ! -e /usr/bin/povray-qmap ] || fail "dpkg -r left /usr/bin/povray-qmap"
dpkg --purge "${packages[@]}" > "$work/purge.log" 2>&1 || { cat "$work/purge.log" >&2; fail "dpkg --purge failed"; }
installed=0
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null)
  case $status in un*|"") ;; *) fail "$p is still known to dpkg after --purge: $status" ;; esac
  dpkg -L "$p" > /dev/null 2>&1 && fail "dpkg -L $p still lists files after --purge"
  left=()
  while read -r f; do
    [ "$f" = "/." ] && continue
    if [ -d "$f" ] && [ ! -L "$f" ]; then
      # a directory may stay only if another package owns it (/usr/bin, /usr/share/man/man1)
      [ -n "$(ls -A "$f" 2>/dev/null)" ] || dpkg -S "$f" > /dev/null 2>&1 || left+=("$f (empty)")
    elif [ -e "$f" ] || [ -L "$f" ]; then
      left+=("$f")
    fi
  done < "$work/$p.files"
  [ ${#left[@]} -eq 0 ] || fail "after --purge, $p left: ${left[*]}"
  echo "dpkg_test: $p purged, none of its $(wc -l < "$work/$p.files") paths left"
done
for d in /usr/share/povray-qmap /usr/share/doc/povray-qmap /usr/share/doc/povray-qmap-tools \
         /usr/share/doc/libqmap-dev /etc/povray-qmap /usr/include/qmap "$cmake_dir"; do
  [ ! -e "$d" ] || fail "after --purge, $d is left"
done
stock_sums > "$work/stock.purged"
cmp -s "$work/stock.before" "$work/stock.purged" || fail "the stock povray's files changed on removal"
echo "dpkg_test: ok"
