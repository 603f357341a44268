# File: tests/install/checks.sh
# Checks shared by install_test.sh and package_test.sh (sourced; both define fail()).
qmap_checks_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

# expect_drawn BIN SCENE OUT W H CONDITION: BIN renders SCENE into OUT (a PPM) at W x H,
# and the picture's ppm_stats.py shares (ink, paper, grey, marked) meet CONDITION, a
# Python expression over those four names.
expect_drawn() {
  local bin=$1 scene=$2 out=$3 w=$4 h=$5 condition=$6 stats
  "$bin" +I"$scene" +O"$out" +FP +W"$w" +H"$h" -D -V > "$out.log" 2>&1 ||
    { tail -n 15 "$out.log" >&2; fail "$bin did not render $scene"; }
  stats=$(python3 "$qmap_checks_dir/ppm_stats.py" "$out") || fail "$out: unreadable"
  echo "$(basename "$0" .sh): $out: $stats"
  python3 -c "import sys; ink, paper, grey, marked = map(float, sys.argv[2::2]); sys.exit(0 if ($condition) else 1)" $stats ||
    fail "$out is not hatched ($stats)"
}

# expect_conf BIN SCENE CONF: BIN refuses a write to /proc, naming CONF as the
# povray.conf in force.
expect_conf() {
  local bin=$1 scene=$2 conf=$3 out
  out=$("$bin" +I"$scene" +O/proc/refused.ppm +FP +W8 +H8 -D -V 2>&1) &&
    fail "a write to /proc/refused.ppm was permitted"
  grep -q "I/O restrictions of $conf permit writing" <<<"$out" || fail "$bin does not read $conf: $out"
}
