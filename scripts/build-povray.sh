#!/usr/bin/env bash
# File: scripts/build-povray.sh
# Builds povray-qmap: Debian's povray 3.7.0.10 source with the patch series
# pov_patch/series applied, linked with libqmap.
#
# Usage: scripts/build-povray.sh BUILD_DIR QMAP_PREFIX [LIBRARY_DIR...]
#   BUILD_DIR    work directory; gets povray-<version>/ (the source tree, built
#                in place) and bin/povray-qmap (the result)
#   QMAP_PREFIX  an installed libqmap (QMAP_PREFIX/lib*/pkgconfig/qmap.pc)
#   LIBRARY_DIR  more directories for the compiled-in library path, after the
#                include files (the superbuild gives <build>/scenes/meshes, the
#                meshes it makes for the scenes); absolute, without ':'
#
# Environment (optional):
#   POVRAY_JOBS  parallel make jobs [$(nproc)]
#   POVRAY_DSC   a local povray_*.dsc to unpack instead of `apt-get source povray`
#
# Incremental by design; a second run redoes only what changed:
#   * the source is fetched and prepared once (as debian/rules does: ax_*.m4
#     symlinks to /usr/share/aclocal, libraries -> libraries.donotuse);
#   * the patches are applied with quilt (QUILT_PC=.pc-qmap, apart from
#     Debian's .pc). When the series or a patch changes, only the patches from
#     the first changed one on are popped and pushed again, and every file
#     whose content came back the same gets its old mtime back, so make
#     rebuilds only what really changed;
#   * unix/prebuild.sh runs again only when configure.ac, prebuild.sh or the
#     list of source files changed; configure only when its inputs changed;
#   * make (with ccache) relinks when QMAP_PREFIX/lib*/libqmap.a changes.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR QMAP_PREFIX [LIBRARY_DIR...]" >&2
  exit 2
fi

root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$1"
build=$(cd "$1" && pwd)
prefix=$(cd "$2" && pwd)
patches="$root/pov_patch"
include_dir="$root/include_files"
# the compiled-in library path: the include files, then any LIBRARY_DIR
# (pov_patch/unix-qmap-library-path.patch: ':'-separated)
library_path=$include_dir
for d in "${@:3}"; do
  case $d in
    *:*) echo "build-povray: error: a library directory cannot contain ':': $d" >&2; exit 2 ;;
    /*) library_path="$library_path:$d" ;;
    *) echo "build-povray: error: a library directory must be absolute: $d" >&2; exit 2 ;;
  esac
done
jobs=${POVRAY_JOBS:-$(nproc)}
start=$(date +%s)

log() { echo "build-povray: $*"; }
die() { echo "build-povray: error: $*" >&2; exit 1; }
sig() { sha1sum | cut -c1-40; }

[ -f "$patches/series" ] || die "no patch series at $patches/series"
pcdir=$(dirname "$(find "$prefix"/lib* -path '*/pkgconfig/qmap.pc' 2>/dev/null | sort | head -n 1)")
[ -f "$pcdir/qmap.pc" ] || die "no libqmap at $prefix (no lib*/pkgconfig/qmap.pc)"

# ---------------------------------------------------------------------------
# 1. Source: Debian's povray source package, fetched and unpacked once.
# ---------------------------------------------------------------------------
src=$(find "$build" -maxdepth 1 -type d -name 'povray-3.7*' | sort | tail -n 1)
if [ -z "$src" ]; then
  fetch="$build/.povray-fetch"
  rm -rf "$fetch"
  mkdir -p "$fetch"
  if [ -n "${POVRAY_DSC:-}" ]; then
    log "unpacking $POVRAY_DSC"
    (cd "$fetch" && dpkg-source -x "$POVRAY_DSC" >/dev/null)
  else
    log "fetching the source with apt-get source povray"
    chmod 777 "$fetch"   # lets apt's _apt user write the download (sandboxed)
    (cd "$fetch" && apt-get source -qq povray >/dev/null) || die "apt-get source povray failed (deb-src entries: scripts/setup.sh)"
  fi
  chmod 755 "$fetch"
  tree=$(find "$fetch" -maxdepth 1 -type d -name 'povray-3.7*' | head -n 1)
  [ -n "$tree" ] || die "apt-get source povray gave no povray-3.7* tree"
  mv "$tree" "$build/"
  src="$build/$(basename "$tree")"
fi
cd "$src"

# ---------------------------------------------------------------------------
# 2. debian/rules' configure preparation (once).
# ---------------------------------------------------------------------------
if [ ! -f .qmap-prepared ]; then
  log "preparing the tree as debian/rules does"
  (cd unix/config && for ax in *.m4; do
     if [ ! -h "$ax" ] && [ -f "/usr/share/aclocal/$ax" ]; then
       mv "$ax" "$ax.dist"; ln -s "/usr/share/aclocal/$ax" "$ax"
     fi
   done)
  if [ -d libraries ] && [ ! -d libraries.donotuse ]; then mv libraries libraries.donotuse; fi
  touch .qmap-prepared
fi

# ---------------------------------------------------------------------------
# 3. The patch series, applied with quilt. .qmap-patches is the copy of
#    pov_patch that is applied now (quilt pops with the patches it pushed).
# ---------------------------------------------------------------------------
export QUILT_PC=.pc-qmap QUILT_PATCHES=.qmap-patches
q() { quilt --quiltrc=/dev/null "$@"; }
series_of() { [ -f "$1/series" ] && sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$1/series" | awk '{print $1}' || true; }

mapfile -t new < <(series_of "$patches")
mapfile -t applied < <([ -d "$QUILT_PC" ] && q applied 2>/dev/null || true)
for p in "${new[@]}"; do [ -f "$patches/$p" ] || die "series names $p, which is not in $patches"; done

# first position where the applied stack and the wanted series differ
keep=0
while [ $keep -lt ${#applied[@]} ] && [ $keep -lt ${#new[@]} ] &&
      [ "${applied[$keep]}" = "${new[$keep]}" ] &&
      cmp -s "$QUILT_PATCHES/${applied[$keep]}" "$patches/${new[$keep]}"; do
  keep=$((keep + 1))
done

if [ $keep -lt ${#applied[@]} ] || [ $keep -lt ${#new[@]} ]; then
  snapshot=$(mktemp)
  if [ $keep -lt ${#applied[@]} ]; then
    # remember content and mtime of every file the popped patches touch
    for ((i = keep; i < ${#applied[@]}; i++)); do q files "${applied[$i]}"; done | sort -u |
      while read -r f; do
        [ -f "$f" ] && printf '%s %s %s\n' "$(sha1sum < "$f" | cut -c1-40)" "$(stat -c %Y "$f")" "$f"
      done > "$snapshot"
    if [ $keep -eq 0 ]; then
      log "popping all ${#applied[@]} patches"
      q pop -a -f -q >/dev/null
    else
      log "popping down to ${applied[$((keep - 1))]}"
      q pop -f -q "${applied[$((keep - 1))]}" >/dev/null
    fi
  fi
  rm -rf "$QUILT_PATCHES"
  cp -a "$patches" "$QUILT_PATCHES"
  if [ $keep -lt ${#new[@]} ]; then
    log "pushing ${new[*]:$keep}"
    q push -a -q --fuzz=0 >/dev/null || die "a patch does not apply (quilt push failed)"
  fi
  # unchanged content -> old mtime, so make does not rebuild it
  restored=0
  while read -r sum mtime f; do
    if [ -f "$f" ] && [ "$(sha1sum < "$f" | cut -c1-40)" = "$sum" ]; then
      touch -m -d "@$mtime" "$f"; restored=$((restored + 1))
    fi
  done < "$snapshot"
  [ -s "$snapshot" ] && log "kept the mtime of $restored unchanged file(s)"
  rm -f "$snapshot"
else
  log "patch series up to date (${#new[@]} patches)"
fi

# ---------------------------------------------------------------------------
# 4. unix/prebuild.sh (writes configure and the Makefile.am files; the source
#    lists come from `find`), only when its inputs changed.
# ---------------------------------------------------------------------------
prebuild_sig=$( { cat unix/configure.ac unix/prebuild.sh
                  find source vfe \( -name '*.cpp' -o -name '*.h' \) |
                    grep -v '^source/jversion\.h$' | LC_ALL=C sort; } | sig)  # jversion.h: written by configure
if [ ! -f configure ] || [ "$(cat .qmap-prebuild.sig 2>/dev/null)" != "$prebuild_sig" ]; then
  log "running unix/prebuild.sh"
  (cd unix && ./prebuild.sh > ../.qmap-prebuild.log 2>&1) ||
    { tail -n 20 .qmap-prebuild.log >&2; die "unix/prebuild.sh failed (see $src/.qmap-prebuild.log)"; }
  echo "$prebuild_sig" > .qmap-prebuild.sig
  rm -f .qmap-configure.sig
fi

# ---------------------------------------------------------------------------
# 5. configure: Debian's flags (as debian/rules passes them) minus -g,
#    with dependency tracking left on; only when its inputs changed.
# ---------------------------------------------------------------------------
export PKG_CONFIG_PATH="$pcdir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
if command -v ccache >/dev/null; then cc="ccache gcc"; cxx="ccache g++"; else cc=gcc; cxx=g++; fi
configure_args=(
  --build=x86_64-linux-gnu --prefix=/usr --sysconfdir=/etc --localstatedir=/var
  --disable-silent-rules --disable-maintainer-mode --disable-optimiz --disable-strip
  --with-boost-thread=boost_thread
  --with-qmap="$prefix" --with-qmap-library-path="$library_path"
  "COMPILED_BY=povray-qmap (Debian povray 3.7.0.10 + Q-mapping)"
  "CC=$cc" "CXX=$cxx"
  "CPPFLAGS=-Wdate-time -D_FORTIFY_SOURCE=2"
  "CXXFLAGS=-O2 -fstack-protector-strong -Wformat -Werror=format-security -O3"
  "LDFLAGS=-Wl,-z,relro -Wl,-z,now"
)
configure_sig=$( { printf '%s\n' "${configure_args[@]}" "$prebuild_sig"
                   pkg-config --cflags --libs qmap; } | sig)
if [ ! -f config.status ] || [ "$(cat .qmap-configure.sig 2>/dev/null)" != "$configure_sig" ]; then
  log "running configure"
  ./configure "${configure_args[@]}" > .qmap-configure.log 2>&1 ||
    { tail -n 30 .qmap-configure.log >&2; die "configure failed (see $src/.qmap-configure.log)"; }
  # POV_QMAP_LIBRARY_PATH is a -D of the vfe directory, not in config.h:
  # rebuild the file that uses it.
  rm -f vfe/unix/unixoptions.o
  echo "$configure_sig" > .qmap-configure.sig
fi

# ---------------------------------------------------------------------------
# 6. make, and the result.
# ---------------------------------------------------------------------------
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$build}"
log "make -j$jobs"
make -j"$jobs" > .qmap-make.log 2>&1 ||
  { grep -E -B2 -A8 'error|Error' .qmap-make.log | tail -n 60 >&2; die "make failed (see $src/.qmap-make.log)"; }

mkdir -p "$build/bin"
if ! cmp -s unix/povray "$build/bin/povray-qmap"; then
  install -m 755 unix/povray "$build/bin/povray-qmap"
  log "installed $build/bin/povray-qmap"
else
  log "$build/bin/povray-qmap is up to date"
fi
log "done in $(( $(date +%s) - start )) s"
