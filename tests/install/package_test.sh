#!/usr/bin/env bash
# File: tests/install/package_test.sh
# The Debian packages, from the built tree: `cpack -G DEB` over the install rules
# (cmake/QMapPackage.cmake), then
#   * dpkg-deb -I / -c for each of povray-qmap, povray-qmap-tools and libqmap-dev: its
#     dependencies, its files (povray-qmap: /usr/bin/povray-qmap, the include files on its
#     default library path, the conffile /etc/povray-qmap/3.7/povray.conf, povray-qmap(1);
#     the tools package: the four tools and their man pages; libqmap-dev: headers, libqmap.a,
#     CMake package, qmap.pc), each with copyright and changelog.Debian.gz, no file in two
#     packages and nothing of the stock povray's (/usr/bin/povray, /usr/share/povray-3.7,
#     /etc/povray);
#   * dpkg -x of all three into a scratch root; from an unrelated folder the extracted binary
#     renders the demo (scenes/demo_still_life.pov) and the picture has ink and paper; it
#     reads the root's own povray.conf (a refused write names it as the file in force) and
#     refuses writes into its directory, as into /etc/povray/3.7; the
#     extracted tools answer --version; a libqmap program builds with libqmap-dev's qmap.pc
#     (pkg-config) and runs.
# lintian runs in lintian_test.sh (ctest install.lintian), dpkg -i in dpkg_test.sh.
# Usage: package_test.sh BUILD_DIR WORK_DIR SOURCE_DIR
set -uo pipefail
build=$1 work=$2 src=$3
fail() { echo "package_test: $*" >&2; exit 1; }
. "$(dirname "$0")/checks.sh"
rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd -P)
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg") > "$work/cpack.log" 2>&1 ||
  { tail -n 30 "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
deb() { ls "$work"/pkg/"$1"_3.7.0.10-*_amd64.deb 2>/dev/null | head -n 1; }
main=$(deb povray-qmap) tools=$(deb povray-qmap-tools) dev=$(deb libqmap-dev)
for d in "$main" "$tools" "$dev"; do
  [ -n "$d" ] || { ls -l "$work/pkg" >&2; fail "cpack did not make the three packages"; }
  echo "package_test: $(basename "$d"), $(du -h "$d" | cut -f1)"
done
version=$(dpkg-deb -f "$main" Version)

field() { dpkg-deb -f "$1" "$2"; }
grep -Eq '(^|, )povray \(>= 1:3\.7\.0\.10\)' <<<"$(field "$main" Depends)" ||
  fail "povray-qmap does not depend on povray: $(field "$main" Depends)"
grep -q 'libpng16-16' <<<"$(field "$main" Depends)" ||
  fail "povray-qmap's Depends lack its shared libraries (dpkg-shlibdeps): $(field "$main" Depends)"
grep -Fq "povray-qmap (= $version)" <<<"$(field "$tools" Depends)" ||
  fail "povray-qmap-tools does not depend on povray-qmap (= $version): $(field "$tools" Depends)"
grep -q 'python3' <<<"$(field "$tools" Depends)" || fail "povray-qmap-tools does not depend on python3"
grep -q 'libglm-dev' <<<"$(field "$dev" Depends)" || fail "libqmap-dev does not depend on libglm-dev"
[ "$(field "$main" Section)" = graphics ] && [ "$(field "$dev" Section)" = libdevel ] ||
  fail "sections: povray-qmap $(field "$main" Section), libqmap-dev $(field "$dev" Section)"
conffiles=$(dpkg-deb --ctrl-tarfile "$main" | tar -xO ./conffiles) || fail "povray-qmap has no conffiles"
[ "$conffiles" = /etc/povray-qmap/3.7/povray.conf ] || fail "povray-qmap's conffiles: '$conffiles'"

files() { dpkg-deb -c "$1" | awk '$1 !~ /^d/ {print $6}' | sed 's,^\./,/,'; }
files "$main" > "$work/main.txt"; files "$tools" > "$work/tools.txt"; files "$dev" > "$work/dev.txt"
has() {  # has LIST FILE...
  local list=$1; shift
  for f in "$@"; do grep -qx "$f" "$work/$list.txt" || fail "the $list package lacks $f"; done
}
has main /usr/bin/povray-qmap /usr/share/povray-qmap/include/qmap.inc \
  /usr/share/povray-qmap/include/qmap_styles.inc /usr/share/povray-qmap/include/qmap_objects.inc \
  /usr/share/povray-qmap/include/qmap_image.inc /etc/povray-qmap/3.7/povray.conf \
  /usr/share/man/man1/povray-qmap.1.gz /usr/share/doc/povray-qmap/examples/demo_still_life.pov \
  /usr/share/doc/povray-qmap/docs/qmap-reference.md \
  /usr/share/doc/povray-qmap/copyright /usr/share/doc/povray-qmap/changelog.Debian.gz
has tools /usr/bin/qmap-compare /usr/bin/qmap-mesh /usr/bin/qmap-video /usr/bin/qmap-svg /usr/bin/qmap-farm \
  /usr/share/povray-qmap/python/qmap_farm/cli.py /usr/share/povray-qmap/python/qmap_farm/task.sh \
  /usr/share/man/man1/qmap-compare.1.gz /usr/share/man/man1/qmap-mesh.1.gz \
  /usr/share/man/man1/qmap-video.1.gz /usr/share/man/man1/qmap-svg.1.gz /usr/share/man/man1/qmap-farm.1.gz \
  /usr/share/doc/povray-qmap-tools/copyright /usr/share/doc/povray-qmap-tools/changelog.Debian.gz
lib=/usr/lib/$(gcc -print-multiarch)  # libqmap-dev's multi-arch directory
has dev /usr/include/qmap/qmap.h $lib/libqmap.a $lib/pkgconfig/qmap.pc \
  $lib/cmake/qmap/qmapConfig.cmake $lib/cmake/qmap/qmapTargets.cmake \
  /usr/share/doc/libqmap-dev/copyright /usr/share/doc/libqmap-dev/changelog.Debian.gz
grep -E '^/usr/(bin|share/man)/' "$work/main.txt" | grep -v povray-qmap &&
  fail "povray-qmap holds a tool or its man page (above)"
grep -E '^/usr/(include|lib)/' "$work/main.txt" "$work/tools.txt" &&
  fail "libqmap's development files are outside libqmap-dev (above)"
dups=$(sort "$work/main.txt" "$work/tools.txt" "$work/dev.txt" | uniq -d)
[ -z "$dups" ] || fail "files in two packages: $dups"
if cat "$work"/{main,tools,dev}.txt |
   grep -E '^(/usr/bin/povray|/usr/share/povray-3\.7/.*|/etc/povray/.*|/usr/share/doc/povray/.*)$'; then
  fail "the packages hold files of the stock povray (above)"
fi

root=$work/root
for d in "$main" "$tools" "$dev"; do dpkg -x "$d" "$root" || fail "dpkg -x $(basename "$d") failed"; done
export HOME=$work/home PATH=/usr/bin:/bin
mkdir -p "$HOME" "$work/elsewhere"
cd "$work/elsewhere" || exit 1
cp "$src/scenes/demo_still_life.pov" .
expect_drawn "$root/usr/bin/povray-qmap" demo_still_life.pov demo.ppm 160 120 'marked > 0.04 and paper > 0.3'
# its povray.conf is the root's etc/povray-qmap/3.7/povray.conf, not Debian's
expect_conf "$root/usr/bin/povray-qmap" demo_still_life.pov "$root/etc/povray-qmap/3.7/povray.conf"
# ... and a scene may not write beside it, though it is below /tmp (read+write*)
out=$("$root/usr/bin/povray-qmap" +Idemo_still_life.pov +O"$root/etc/povray-qmap/3.7/x.ppm" +FP +W8 +H8 -D -V 2>&1) &&
  fail "a write into $root/etc/povray-qmap/3.7 was permitted"
grep -q "configuration directories (/etc/povray/3.7, $root/etc/povray-qmap/3.7," <<<"$out" ||
  fail "a write into $root/etc/povray-qmap/3.7 is not refused as one into a configuration directory: $out"
[ ! -e "$root/etc/povray-qmap/3.7/x.ppm" ] || fail "the refused write left $root/etc/povray-qmap/3.7/x.ppm"
for t in qmap-compare qmap-mesh qmap-video qmap-svg qmap-farm; do
  "$root/usr/bin/$t" --version > /dev/null 2>&1 || fail "the extracted $t --version failed"
done
# libqmap-dev: a program built with `pkg-config qmap` from the extracted root runs
export PKG_CONFIG_PATH=$root$lib/pkgconfig
flags=$(pkg-config --cflags --libs qmap) || fail "pkg-config qmap failed with libqmap-dev's qmap.pc"
grep -q -- "-I$root/usr/" <<<"$flags" || fail "qmap.pc does not point into the root: $flags"
g++ -std=c++17 "$src/libqmap/tests/consumer/main.cpp" -o consumer $flags > consumer.log 2>&1 ||
  { tail -n 20 consumer.log >&2; fail "a libqmap consumer does not build against libqmap-dev"; }
./consumer > consumer.out 2>&1 || fail "the libqmap consumer failed: $(cat consumer.out)"
echo "package_test: ok"
