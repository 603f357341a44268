#!/usr/bin/env bash
# File: fuzz/run.sh
# Fuzzes for SECONDS (default 60) in total: half on libqmap's parameter sets
# (libFuzzer, fuzz/qmap_params_fuzz.cpp, ASan + UBSan), half on povray-qmap's
# qmap block parser (fuzz/parser_fuzz.py, mutated scenes). Findings go to
# build/fuzz/*-findings/; the exit status is 1 when there is any.
#
# Usage: fuzz/run.sh [SECONDS] [--params | --parser]
# Exit 77 with --params where there is no clang++ (nothing was fuzzed).
# Environment: QMAP_BUILD_DIR [build], QMAP_POVRAY [BUILD/bin/povray-qmap],
#              CXX_FUZZ [clang++], FUZZ_SEED [time-based],
#              FUZZ_TIMEOUT [60]: libFuzzer's per-input limit, in wall-clock seconds
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${QMAP_BUILD_DIR:-$root/build}
seconds=60
which=both
for a in "$@"; do
  case "$a" in
    --params) which=params ;;
    --parser) which=parser ;;
    ''|*[!0-9]*) echo "usage: $0 [SECONDS] [--params | --parser]" >&2; exit 2 ;;
    *) seconds=$a ;;
  esac
done
out=$build/fuzz
mkdir -p "$out"
povray=${QMAP_POVRAY:-$build/bin/povray-qmap}
seed=${FUZZ_SEED:-$(date +%s)}
params_s=$seconds parser_s=$seconds
if [ "$which" = both ]; then
  params_s=$(( (seconds + 1) / 2 )); parser_s=$(( seconds / 2 ))
  if [ ! -x "$povray" ]; then
    echo "fuzz: no povray-qmap at $povray: all $seconds s go to libqmap" >&2
    params_s=$seconds; which=params
  fi
fi
status=0

if [ "$which" != parser ]; then
  # ---- libqmap: libFuzzer, libqmap's sources as the library compiles them ----
  cxx=${CXX_FUZZ:-clang++}
  if ! command -v "$cxx" > /dev/null; then
    echo "fuzz: no $cxx (Debian package clang; CXX_FUZZ names another): the libqmap fuzzer is not built" >&2
    [ "$which" = params ] && exit 77  # skipped (ctest hardening.libfuzzer)
    which=parser
  fi
fi
if [ "$which" != parser ]; then
  fuzzer=$out/qmap_params_fuzz
  # libqmap's own source list (QMAP_SOURCES in libqmap/CMakeLists.txt), never a copy of it,
  # each its own translation unit as in the library (the baseline path only: the AVX2 copy
  # of src/shade_path.cpp is the library's build option, not the fuzzer's)
  mapfile -t srcs < <(sed -n '/^set(QMAP_SOURCES/,/^)/p' "$root/libqmap/CMakeLists.txt" | grep -o 'src/[A-Za-z0-9_]*\.cpp')
  [ "${#srcs[@]}" -gt 0 ] || { echo "fuzz: no QMAP_SOURCES in libqmap/CMakeLists.txt" >&2; exit 1; }
  sources=()
  for s in "${srcs[@]}"; do sources+=("$root/libqmap/$s"); done
  # rebuilt when the source list or any source is newer than the fuzzer
  printf '%s\n' "${sources[@]}" > "$out/qmap_sources.new"
  cmp -s "$out/qmap_sources.new" "$out/qmap_sources" || { mv "$out/qmap_sources.new" "$out/qmap_sources"; rm -f "$fuzzer"; }
  rm -f "$out/qmap_sources.new"
  newest=$(find "$root/libqmap/src" "$root/libqmap/include" "$root/fuzz/qmap_params_fuzz.cpp" -newer "$fuzzer" \
             \( -name '*.cpp' -o -name '*.h' \) 2>/dev/null | head -n 1 || true)
  if [ ! -x "$fuzzer" ] || [ -n "$newest" ]; then
    echo "fuzz: building $fuzzer"
    "$cxx" -std=c++17 -O1 -g -fno-omit-frame-pointer \
      -fsanitize=fuzzer,address,undefined,float-divide-by-zero -fno-sanitize-recover=all \
      -I"$root/libqmap/include" -I"$root/libqmap/src" \
      "$root/fuzz/qmap_params_fuzz.cpp" "${sources[@]}" -o "$fuzzer"
  fi
  work=$out/params-corpus findings=$out/params-findings
  mkdir -p "$work" "$findings"
  cp -n "$root"/fuzz/corpus/params/* "$work"/ 2>/dev/null || true
  echo "fuzz: libqmap parameter sets for $params_s s (corpus $work)"
  # -timeout is wall-clock time: at 10 s a loaded machine (a build beside the run) made
  # "timeouts" of inputs that replay in 0.2 s. The harness bounds table builds by CPU time.
  if ! "$fuzzer" -max_total_time="$params_s" -timeout="${FUZZ_TIMEOUT:-60}" -rss_limit_mb=2048 -max_len=512 -seed="$seed" \
       -print_final_stats=1 -artifact_prefix="$findings/" "$work" > "$out/params.log" 2>&1; then
    status=1
    grep -E -A12 'ERROR|runtime error|qmap_params_fuzz:' "$out/params.log" | head -n 40 >&2 || true
  fi
  grep -E '^stat::number_of_executed_units|^Done' "$out/params.log" || true
fi

if [ "$which" != params ]; then
  # ---- the parser: mutated scenes through povray-qmap -----------------------
  echo "fuzz: povray-qmap qmap blocks for $parser_s s ($povray)"
  python3 "$root/fuzz/parser_fuzz.py" --povray "$povray" --seconds "$parser_s" --seed "$seed" \
    --out "$out/parser-findings" || status=1
fi
[ $status -eq 0 ] && echo "fuzz: no findings" || echo "fuzz: FINDINGS in $out/*-findings" >&2
exit $status
