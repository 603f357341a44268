# File: bench/render_phase.sh, sourced by the benchmarks that count instructions (lines.sh,
# aov.sh, tone.sh).
# render_phase_instructions CALLGRIND_OUT COMMAND [ARG ...]: runs COMMAND (a povray-qmap
# render; its output is thrown away) under valgrind --tool=callgrind and prints the
# instructions of its render phase, callgrind's inclusive count of pov::TraceTask::Run(),
# which a loaded machine does not blur; 0 when the run has none. Environment variables for
# the render are the caller's to export.
render_phase_instructions() {
  rp_cg=$1
  shift
  valgrind --tool=callgrind --callgrind-out-file="$rp_cg" "$@" >/dev/null 2>&1
  callgrind_annotate --inclusive=yes --threshold=100 "$rp_cg" 2>/dev/null | awk '
    /pov::TraceTask::Run\(\) \[/ && !t { gsub(",", "", $1); t = $1 }
    END { print (t ? t : 0) }'
}
