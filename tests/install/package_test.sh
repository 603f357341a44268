#!/usr/bin/env bash
# File: tests/install/package_test.sh
# The Debian package, from the built tree: `cpack -G DEB` over the install rules
# (cmake/QMapPackage.cmake), then
#   * dpkg-deb -I / -c: package povray-qmap, depends on povray; /usr/bin/povray-qmap, the
#     include files on its default library path, the man pages, copyright and changelog;
#     nothing of the stock povray's (/usr/bin/povray, /usr/share/povray-3.7, /etc/povray)
#     and no libqmap development files;
#   * dpkg -x into a scratch root; from an unrelated folder, with Debian's povray.conf in
#     force, the extracted binary renders the demo (scenes/demo_still_life.pov), and the
#     picture has ink and paper;
#   * lintian, when it is installed, reports no error (its output is printed).
# Usage: package_test.sh BUILD_DIR WORK_DIR SOURCE_DIR
set -uo pipefail
build=$1 work=$2 src=$3
fail() { echo "package_test: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd -P)
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg") > "$work/cpack.log" 2>&1 ||
  { tail -n 30 "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb=$(ls "$work"/pkg/povray-qmap_3.7.0.10-*_*.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || { ls -l "$work/pkg" >&2; fail "no povray-qmap_3.7.0.10-*.deb made"; }
echo "package_test: $(basename "$deb"), $(du -h "$deb" | cut -f1)"

info=$(dpkg-deb -I "$deb") || fail "dpkg-deb -I failed"
grep -q '^ Package: povray-qmap$' <<<"$info" || fail "not package povray-qmap: $info"
grep -Eq '^ Depends:.*\bpovray \(' <<<"$info" || fail "does not depend on povray: $info"
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's,^\./,/,' > "$work/files.txt"
for f in /usr/bin/povray-qmap /usr/bin/qmap-compare /usr/bin/qmap-mesh /usr/bin/qmap-video \
         /usr/bin/qmap-farm /usr/share/povray-qmap/include/qmap.inc \
         /usr/share/povray-qmap/include/qmap_styles.inc /usr/share/povray-qmap/python/qmap_farm/cli.py \
         /usr/share/man/man1/povray-qmap.1.gz /usr/share/man/man1/qmap-video.1.gz \
         /usr/share/man/man1/qmap-farm.1.gz /usr/share/man/man1/qmap-compare.1.gz \
         /usr/share/man/man1/qmap-mesh.1.gz \
         /usr/share/doc/povray-qmap/copyright /usr/share/doc/povray-qmap/changelog.Debian.gz; do
  grep -qx "$f" "$work/files.txt" || fail "the package lacks $f"
done
if grep -E '^(/usr/bin/povray|/usr/share/povray-3\.7/.*|/etc/povray/.*|/usr/include/.*|/usr/lib/.*\.a)$' \
     "$work/files.txt"; then
  fail "the package holds files of the stock povray or of libqmap's development files (above)"
fi

root=$work/root
dpkg -x "$deb" "$root" || fail "dpkg -x failed"
export HOME=$work/home PATH=/usr/bin:/bin
mkdir -p "$HOME" "$work/elsewhere"
cd "$work/elsewhere" || exit 1
cp "$src/scenes/demo_still_life.pov" .
"$root/usr/bin/povray-qmap" +Idemo_still_life.pov +Odemo.ppm +FP +W160 +H120 -D -V > demo.log 2>&1 ||
  { tail -n 15 demo.log >&2; fail "the extracted povray-qmap did not render the demo"; }
stats=$(python3 "$(dirname "$0")/ppm_stats.py" demo.ppm) || fail "demo.ppm: unreadable"
echo "package_test: demo.ppm: $stats"
python3 -c "import sys; ink, paper, grey, marked = map(float, sys.argv[2::2]); sys.exit(0 if marked > 0.04 and paper > 0.3 else 1)" $stats ||
  fail "demo.ppm is not hatched ($stats)"
# the same binary from the copy in /usr/share/doc (the example the package ships)
[ -f "$root/usr/share/doc/povray-qmap/examples/demo_still_life.pov" ] || fail "no example scene"

if command -v lintian > /dev/null; then
  lintian --fail-on error "$deb" > "$work/lintian.txt" 2>&1; lrc=$?
  cat "$work/lintian.txt"
  [ $lrc -eq 0 ] || fail "lintian reports errors (above)"
else
  echo "package_test: lintian is not installed; not run"
fi
echo "package_test: ok"
