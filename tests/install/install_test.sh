#!/usr/bin/env bash
# File: tests/install/install_test.sh
# `cmake --install` puts everything under a prefix, and the installed tree is relocatable:
# install into a scratch prefix, move the prefix, then from an unrelated folder, with a
# HOME that has no povray.conf (Debian's system file in force) and a PATH without the build:
#   * the moved povray-qmap renders a scene that #includes "qmap.inc" and a file that exists
#     only in the installed include directory (so the checkout's include_files, the build
#     tree's fallback, cannot have served it), and the picture is hatched: ink and paper;
#   * it renders a scene that #includes a mesh the build made for the scenes (nefertiti.inc),
#     installed beside the include files;
#   * the moved povray-qmap reads the tree's own povray.conf (PREFIX/etc/povray-qmap/3.7): a
#     refused write names it as the file in force;
#   * every tool answers --version with the project version;
#   * qmap-video finds povray-qmap beside itself and the styles in ../share, renders a frame;
#     QMAP_POVRAY overrides it (a bad one is named in the error); a lone copy finds
#     povray-qmap on PATH;
#   * qmap-farm finds its package in ../share/povray-qmap/python;
#   * every man page formats without a warning.
# Usage: install_test.sh BUILD_DIR WORK_DIR VERSION
set -uo pipefail
build=$1 work=$2 version=$3
fail() { echo "install_test: $*" >&2; exit 1; }
. "$(dirname "$0")/checks.sh"
rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd -P)
cmake --install "$build" --prefix "$work/first" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "cmake --install failed"; }

p=$work/first
lib=lib/$(gcc -print-multiarch)  # libqmap's multi-arch directory (libqmap/CMakeLists.txt)
for f in bin/povray-qmap bin/qmap-compare bin/qmap-mesh bin/qmap-video bin/qmap-svg bin/qmap-farm \
         share/povray-qmap/include/qmap.inc share/povray-qmap/include/qmap_styles.inc \
         share/povray-qmap/include/qmap_objects.inc share/povray-qmap/include/qmap_image.inc \
         share/povray-qmap/include/bunny.inc share/povray-qmap/include/head.inc \
         share/povray-qmap/include/nefertiti.inc share/povray-qmap/include/skull_voxels.inc \
         share/povray-qmap/python/qmap_farm/cli.py share/povray-qmap/python/qmap_farm/task.sh \
         share/povray-qmap/python/qmap_farm/_version.py \
         share/man/man1/povray-qmap.1.gz share/man/man1/qmap-compare.1.gz \
         share/man/man1/qmap-mesh.1.gz share/man/man1/qmap-video.1.gz share/man/man1/qmap-svg.1.gz \
         share/man/man1/qmap-farm.1.gz \
         share/doc/povray-qmap/README.md share/doc/povray-qmap/docs/qmap-reference.md \
         share/doc/povray-qmap/docs/styles.md share/doc/povray-qmap/tools/README.md \
         share/doc/povray-qmap/tools/qmap-farm/README.md \
         share/doc/povray-qmap/examples/demo_still_life.pov \
         share/doc/povray-qmap/examples/fig08_slab_sets.pov share/doc/povray-qmap/examples/fig03_face.ini \
         share/doc/povray-qmap/examples/gallery/contact_sheet.pov \
         include/qmap/qmap.h "$lib/libqmap.a" "$lib/pkgconfig/qmap.pc" etc/povray-qmap/3.7/povray.conf; do
  [ -e "$p/$f" ] || fail "cmake --install did not install $f"
done
[ ! -e "$p/bin/qmap_farm" ] || fail "bin/qmap_farm: the package belongs in share/povray-qmap/python"
for t in povray-qmap qmap-compare qmap-mesh qmap-video qmap-svg qmap-farm; do
  [ -x "$p/bin/$t" ] || fail "bin/$t is not executable"
done

# move it: nothing may still point at the first prefix
mkdir -p "$work/moved"
mv "$work/first" "$work/moved/prefix"
p=$work/moved/prefix
echo '#declare Install_Marker = 0.214;  // linear: 0.5 in the sRGB file' > "$p/share/povray-qmap/include/install_marker.inc"

export HOME=$work/home                      # no ~/.povray: /etc/povray/3.7/povray.conf rules
mkdir -p "$HOME" "$work/elsewhere"
cd "$work/elsewhere" || exit 1
export PATH=/usr/bin:/bin
unset QMAP_POVRAY QMAP_INCLUDE_DIR
cat > hatched.pov <<'POV'
#version 3.7;
#include "qmap.inc"
#include "install_marker.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 angle 50 }
light_source { <-3, 4, -5> color rgb 1 }
background { color rgb Install_Marker }
sphere { 0, 1
  pigment { color rgb 1 }
  finish { diffuse 0.8
    qmap { scale 0.08 filter off
      gap 1 gap_base 2 gap_bands 3 width 0.25
      marks { "01111111", "00000001" }
      in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1 operators QM_A_ALONE, QM_A_ALONE } } } }
POV
expect_drawn "$p/bin/povray-qmap" hatched.pov hatched.ppm 96 96 'ink > 0.05 and paper > 0.05 and grey > 0.2'
# the moved tree's own povray.conf is the one in force (not Debian's /etc/povray/3.7)
expect_conf "$p/bin/povray-qmap" hatched.pov "$p/etc/povray-qmap/3.7/povray.conf"

# the scenes' meshes, installed beside the include files, are on the same library path
cat > mesh.pov <<'POV'
#version 3.7;
#include "nefertiti.inc"
camera { location <0, 0, 8> look_at 0 angle 45 }
light_source { <3, 4, 8> color rgb 1 }
background { color rgb 0 }
object { Nefertiti pigment { color rgb 1 } }
POV
"$p/bin/povray-qmap" +Imesh.pov +Omesh.ppm +FP +W48 +H48 -D -V > mesh.log 2>&1 ||
  { tail -n 15 mesh.log >&2; fail "the moved povray-qmap did not find nefertiti.inc in share/povray-qmap/include"; }

# every installed example renders from this unrelated folder by the command line its header
# gives (at 48 x 36, two frames of an animation), into this folder, and the examples' folder
# is left as it was
ex=$p/share/doc/povray-qmap/examples
before=$(cd "$ex" && find . | sort)
n=0
for scene in "$ex"/*.pov "$ex"/*.ini "$ex"/gallery/*.pov; do
  name=$(basename "$scene"); stem=${name%.*}
  case $name in *.ini) cmd=$(grep -m1 '^;   e.g. the installed copy: povray-qmap ' "$scene") ;;
                *) cmd=$(grep -m1 '^// From any folder, the installed copy: povray-qmap ' "$scene") ;; esac
  [ -n "$cmd" ] || fail "$name: its header gives no command line for the installed copy"
  args=$(sed -e 's|^.*installed copy: povray-qmap ||' -e "s|/usr/share/doc/povray-qmap/examples|$ex|g" \
             -e 's/+W[0-9]*/+W48/; s/+H[0-9]*/+H36/' <<<"$cmd")
  [[ $name == *.pov && $args != *+W48* ]] && args="$args +W48 +H36"
  [[ $name == *.ini ]] && args="$args +W48 +H36 +KFI1 +KFF2"
  out=$stem  # the picture's name, or an animation's frames' (the .ini's Output_File_Name)
  [[ $name == *.ini ]] && out=$(sed -n 's/^Output_File_Name=//p' "$scene")
  rm -f "$out"*.png
  # shellcheck disable=SC2086  # the header's options, word by word
  "$p/bin/povray-qmap" $args -D -V > "example-$stem.log" 2>&1 ||
    { tail -n 15 "example-$stem.log" >&2; fail "example $name did not render by its header's command: povray-qmap $args"; }
  ls "$out"*.png > /dev/null 2>&1 || fail "example $name wrote no $out*.png into the working folder"
  n=$((n + 1))
done
[ "$n" -ge 25 ] || fail "only $n examples are installed"
[ "$(cd "$ex" && find . | sort)" = "$before" ] || fail "rendering the examples wrote into $ex"
echo "install_test: $n installed examples rendered from $(pwd)"

for t in qmap-compare qmap-mesh qmap-video qmap-svg qmap-farm; do
  out=$("$p/bin/$t" --version 2>&1) || fail "$t --version failed: $out"
  [ "$out" = "$t (povray-qmap) $version" ] || fail "$t --version says '$out', expected '$t (povray-qmap) $version'"
done
out=$("$p/bin/povray-qmap" --version 2>&1) || true
grep -q "^povray-qmap $version (libqmap $version): Q-mapping on POV-Ray 3.7.0.10" <<<"$out" ||
  fail "povray-qmap --version does not give the versions: $out"
gxx=$(g++ -dumpfullversion)
grep -q "Compiler version: *g++ $gxx" <<<"$out" || fail "povray-qmap --version does not name the compiler (g++ $gxx): $out"

# qmap-video: povray-qmap beside itself, the styles from ../share
"$p/bin/qmap-video" hatched.ppm -o video --style QMap_F_Half_Tone --size 48x48 --quiet \
  > video.log 2>&1 || { cat video.log >&2; fail "the moved qmap-video failed"; }
[ -s video/frame_0001.png ] || fail "qmap-video wrote no video/frame_0001.png"
out=$(QMAP_POVRAY=/nonexistent/povray-qmap "$p/bin/qmap-video" hatched.ppm -o video2 \
      --style QMap_F_Half_Tone --quiet 2>&1) && fail "QMAP_POVRAY=/nonexistent was accepted"
grep -q 'QMAP_POVRAY=/nonexistent/povray-qmap' <<<"$out" || fail "a bad QMAP_POVRAY is not named: $out"
mkdir -p lone && cp "$p/bin/qmap-video" lone/
PATH="$p/bin:/usr/bin:/bin" QMAP_INCLUDE_DIR="$p/share/povray-qmap/include" \
  lone/qmap-video hatched.ppm -o video3 --style QMap_F_Half_Tone --size 32x32 --quiet \
  > video3.log 2>&1 || { cat video3.log >&2; fail "a lone qmap-video did not find povray-qmap on PATH"; }
[ -s video3/frame_0001.png ] || fail "the lone qmap-video wrote no frame"

# qmap-farm: its package from ../share/povray-qmap/python
"$p/bin/qmap-farm" --help > farm.log 2>&1 || { cat farm.log >&2; fail "the moved qmap-farm --help failed"; }
grep -q "contact-sheet" farm.log || fail "qmap-farm --help: $(cat farm.log)"

if command -v man > /dev/null; then
  for m in "$p"/share/man/man1/*.1.gz; do
    warn=$(MANWIDTH=80 man --warnings -l "$m" 2>&1 > /dev/null)
    [ -z "$warn" ] || fail "$(basename "$m"): $warn"
  done
fi
echo "install_test: installed, moved to $p, rendered, tools found: ok"
