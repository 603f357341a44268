#!/usr/bin/env bash
# File: scripts/sanitize.sh
# Sanitizer runs, one command. Default (about 3 min cold, 1 min with ccache):
#   --asan         libqmap + its unit tests + the fuzz corpus replay under
#                  ASan + UBSan (what CI runs as ctest hardening.asan_ubsan_unit)
#   --tsan         libqmap's threaded tests (Stack.*, *Thread*) under TSan
# Options that build POV-Ray itself with a sanitizer (a full POV-Ray build,
# 15-20 min on 2 cores, in a directory of its own):
#   --asan-render  povray-qmap and the render tests (tests/render) under ASan +
#                  UBSan, then the render suite (ctest -LE slow) and the fuzz
#                  parser corpus with that binary
#   --tsan-render  povray-qmap under TSan rendering tests/render/scenes/threads_stack.pov
#                  (every stage, a stack, a cut-away) with +WT2; fails on a race
#                  report whose stack passes through libqmap or the qmap hook, not on
#                  POV-Ray's own races or TSan's exit 66 (scripts/tsan-verdict.sh)
#   --all          all four
# Usage: scripts/sanitize.sh [--asan] [--tsan] [--asan-render] [--tsan-render] [--all]
# Environment: QMAP_BUILD_DIR [build] (the main build: its patched POV-Ray tree
#   is copied for the render options), SANITIZE_DIR [BUILD/sanitize], JOBS [2].
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
out=${SANITIZE_DIR:-$build/sanitize}
jobs=${JOBS:-2}
cxx=${CXX:-c++}
want=()
for a in "$@"; do
  case "$a" in
    --asan|--tsan|--asan-render|--tsan-render) want+=("${a#--}") ;;
    --all) want=(asan tsan asan-render tsan-render) ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option $a (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#want[@]} -gt 0 ] || want=(asan tsan)
mkdir -p "$out"
log() { echo "sanitize: $*"; }
t0=$(date +%s)

libqmap_under() {  # SANITIZE DIR [gtest filter]
  local filter=()
  [ -n "${3:-}" ] && filter=("-DFILTER=$3")
  cmake -DSRC="$root/tests/hardening/sanitize" -DBIN="$2" -DSANITIZE="$1" -DGENERATOR=Ninja \
        -DCXX="$(command -v "$cxx")" -DROOT="$root" -DJOBS="$jobs" "${filter[@]}" \
        -P "$root/tests/hardening/sanitize_test.cmake"
}

# A sanitizer build of povray-qmap: the main build's patched tree (sources,
# prebuild output; no objects) configured as scripts/build-povray.sh does, with
# -fsanitize added, linked with a libqmap built with the same sanitizer.
pov_under() {  # SANITIZE DIR -> DIR/bin/povray-qmap
  local san=$1 dir=$2 tree
  tree=$(find "$build" -maxdepth 1 -type d -name 'povray-3.7*' | sort | tail -n 1)
  if [ -z "$tree" ] || [ ! -f "$tree/configure" ]; then
    log "no patched POV-Ray tree in $build: building povray-qmap first"
    cmake -S "$root" -B "$build" -G Ninja >/dev/null
    cmake --build "$build" --target povray-qmap
    tree=$(find "$build" -maxdepth 1 -type d -name 'povray-3.7*' | sort | tail -n 1)
  fi
  # libqmap with the same sanitizer, staged like cmake/povray.cmake stages it
  cmake -S "$root/tests/hardening/sanitize" -B "$dir/libqmap-build" -G Ninja -DCMAKE_CXX_COMPILER="$(command -v "$cxx")" \
        -DQMAP_SANITIZE="$san" >/dev/null
  cmake --build "$dir/libqmap-build" --target qmap -j "$jobs" >/dev/null
  rm -rf "$dir/stage"  # a fresh stage: nothing left from an earlier layout
  cmake --install "$dir/libqmap-build" --component qmap --prefix "$dir/stage" >/dev/null
  local pcdir  # lib/<triplet>/pkgconfig on Debian (libqmap/CMakeLists.txt)
  pcdir=$(dirname "$(find "$dir/stage"/lib* -path '*/pkgconfig/qmap.pc' | head -n 1)")
  local src=$dir/$(basename "$tree")
  mkdir -p "$src"
  # sources and generated build files, no objects (tar: rsync is not installed everywhere)
  tar -C "$tree" --exclude='*.o' --exclude='*.a' --exclude='./unix/povray' --exclude=config.status \
      --exclude=config.log --exclude='.qmap-*.log' --exclude='.pc' --exclude='.pc-qmap' -cf - . | tar -C "$src" -xf -
  local flags="-fsanitize=$san -fno-omit-frame-pointer -g -O1"
  [ "$san" != thread ] && flags="$flags -fsanitize=float-cast-overflow"
  local cc=gcc cxxc=g++
  command -v ccache >/dev/null && { cc="ccache gcc"; cxxc="ccache g++"; }
  # the compiled-in library path as the main build's (cmake/povray.cmake): the include
  # files, then the scene meshes, so that mesh scenes render without +L
  local libpath="$root/include_files:$build/scenes/meshes"
  local sig
  sig=$(printf '%s\n' "$san" "$flags" "$pcdir" "$libpath" | sha1sum | cut -c1-40)
  if [ ! -f "$src/config.status" ] || [ "$(cat "$src/.sanitize.sig" 2>/dev/null)" != "$sig" ]; then
    log "configuring $src ($san)"
    (cd "$src" && PKG_CONFIG_PATH="$pcdir" ./configure \
      --build=x86_64-linux-gnu --prefix=/usr --sysconfdir=/etc --localstatedir=/var \
      --disable-silent-rules --disable-maintainer-mode --disable-optimiz --disable-strip \
      --with-boost-thread=boost_thread \
      --with-qmap="$dir/stage" --with-qmap-library-path="$libpath" \
      "COMPILED_BY=povray-qmap ($san)" "CC=$cc" "CXX=$cxxc" \
      "CPPFLAGS=-Wdate-time" "CXXFLAGS=$flags" "CFLAGS=$flags" "LDFLAGS=-fsanitize=$san" \
      > "$dir/configure.log" 2>&1) || { tail -n 30 "$dir/configure.log" >&2; exit 1; }
    echo "$sig" > "$src/.sanitize.sig"
  fi
  log "make -j$jobs in $src (a full POV-Ray build the first time: 15-20 min)"
  (cd "$src" && CCACHE_BASEDIR="$dir" make -j"$jobs" > "$dir/make.log" 2>&1) ||
    { grep -E -B2 -A8 'error|Error' "$dir/make.log" | tail -n 40 >&2; exit 1; }
  mkdir -p "$dir/bin"
  install -m 755 "$src/unix/povray" "$dir/bin/povray-qmap"
}

status=0
for w in "${want[@]}"; do
  case $w in
    asan)
      log "libqmap under ASan + UBSan"
      libqmap_under address,undefined "$out/asan-ubsan" || status=1 ;;
    tsan)
      log "libqmap's threaded tests under TSan"
      libqmap_under thread "$out/tsan" '*Thread*:Stack.*:*Threads*' || status=1 ;;
    asan-render)
      d=$out/asan-render
      pov_under address,undefined "$d"
      log "render tests with $d/bin/povray-qmap"
      # the main build's scene meshes (scenes/CMakeLists.txt), for the mesh figures' tests
      cmake -S "$root/tests/render" -B "$d/render-tests" -G Ninja -DCMAKE_CXX_COMPILER="$(command -v "$cxx")" \
            -DQMAP_POVRAY_EXECUTABLE="$d/bin/povray-qmap" -DQMAP_SCENE_MESH_DIR="$build/scenes/meshes" \
            "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer -g" >/dev/null
      cmake --build "$d/render-tests" -j "$jobs" >/dev/null
      # libqmap's sanitizer build aborts on its own undefined behaviour
      # (-fno-sanitize-recover=all). POV-Ray 3.7.0.10 has some of its own
      # (parse.cpp's Post_Process casts every compound object, light sources
      # too, to CSG): UBSan reports it on stderr and goes on, and
      # parser_fuzz.py counts a report only when it has a libqmap frame. ASan
      # errors stop the process (and fail its test) whoever makes them, but
      # for one of POV-Ray's own at every exit: vfe.cpp deletes its
      # UnixShelloutProcessing through a shared_ptr<ShelloutProcessing> whose
      # destructor is not virtual (new-delete-type-mismatch), so that check is off.
      export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:new_delete_type_mismatch=0
      export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=0
      (cd "$d/render-tests" && QMAP_POVRAY="$d/bin/povray-qmap" ctest --output-on-failure -LE slow -j1) || status=1
      python3 "$root/fuzz/parser_fuzz.py" --povray "$d/bin/povray-qmap" --timeout 120 \
        --replay "$root/fuzz/corpus/parser" "$root/tests/hardening/scenes" || status=1 ;;
    tsan-render)
      d=$out/tsan-render
      pov_under thread "$d"
      log "threads_stack.pov with +WT2 under TSan"
      mkdir -p "$d/run"
      rep=$d/run/tsan
      rm -f "$rep".*
      rm -f "$d/run/threads_stack.png"
      rc=0
      (cd "$d/run" && HOME="$build/povray-home" TSAN_OPTIONS="log_path=$rep second_deadlock_stack=1 history_size=4" \
        "$d/bin/povray-qmap" +I"$root/tests/render/scenes/threads_stack.pov" +O"$d/run/threads_stack.png" \
        +W320 +H240 +WT2 -D -V +L"$root/include_files" > "$d/run/render.log" 2>&1) || rc=$?
      # judged by the races attributed to libqmap: POV-Ray's own make it exit 66 (TSan's code)
      "$root/scripts/tsan-verdict.sh" "$rep" "$rc" "$d/run/threads_stack.png" ||
        { tail -n 20 "$d/run/render.log" >&2; status=1; } ;;
  esac
done
log "done in $(( $(date +%s) - t0 )) s: $([ $status -eq 0 ] && echo clean || echo FAILURES)"
exit $status
