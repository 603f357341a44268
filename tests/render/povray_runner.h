// File: tests/render/povray_runner.h
// Launching POV-Ray (stock or povray-qmap) from the render tests: one process
// per render, cwd and output under the build tree, exit status reported as
// POV-Ray gave it (an exit code) or as the signal that killed it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/process.h"
#include "common/text_file.h"

namespace qmap_test {

namespace fs = std::filesystem;

// How a child process ended (started, exited, exit_code, signal, timed_out, seconds; ok() and
// status(): "exit 1", "signal 11 (Segmentation fault)", "timed out after 60 s", ...), and what
// it printed.
struct RunResult : qmap::tool::RunResult {
  std::string out;      // stdout
  std::string err;      // stderr
  std::string command;  // the command line, for messages
};

// Runs argv[0] with argv, in directory cwd, with a timeout in seconds (tools/common's
// run_program: the child and what it starts are killed at the timeout).
// stdout and stderr are captured through files in scratch_dir.
RunResult run_process(const std::vector<std::string>& argv, const fs::path& cwd,
                      const fs::path& scratch_dir, double timeout_seconds);

// The two binaries under comparison and the directories the tests use. Each
// value comes from the CMake configuration (compile definitions) and can be
// overridden at run time by the environment variable named in brackets.
struct Config {
  fs::path patched;       // povray-qmap                 [QMAP_POVRAY]
  fs::path stock;         // Debian's /usr/bin/povray     [QMAP_POVRAY_STOCK]
  fs::path include_dir;   // the project's include_files  [QMAP_INCLUDE_DIR]
  fs::path examples_dir;  // POV-Ray's sample scenes      [QMAP_POV_EXAMPLES_DIR]
  fs::path scene_dir;     // tests/render/scenes          [QMAP_RENDER_SCENE_DIR]
  fs::path work_dir;      // scratch, under the build tree [QMAP_RENDER_WORK_DIR]
};
const Config& config();

// A fresh (emptied) scratch directory work_dir/<suite>/<name>.
fs::path fresh_dir(const std::string& suite, const std::string& name);

// Options of one render. Every render is single-threaded unless told
// otherwise (pov-internals.md §1: +WT1 for exact comparisons), no display,
// no antialiasing, PNG output.
struct RenderOptions {
  int width = 160;
  int height = 120;
  int threads = 1;                      // +WTn
  bool quiet = true;                    // -GA (off: -GS -GR -GD, errors stay visible)
  bool statistics = false;              // with quiet: -GR -GD -GW instead of -GA (POV-Ray's statistics kept)
  fs::path cwd;                         // default: the output's directory
  std::vector<fs::path> library_paths;  // +L..., after the project's include_files
  std::vector<std::string> extra;       // e.g. "+K0.37", "Declare=Variant=1"
  double timeout_seconds = 240.0;
};

// Renders scene into out_png with binary. On failure (any non-zero exit) in
// quiet mode the render is repeated with messages on, so that result.err says
// why.
RunResult render(const fs::path& binary, const fs::path& scene, const fs::path& out_png,
                 const RenderOptions& opts);

// Reads a whole text file ("" if it cannot be read).
using qmap::tool::read_text;
// Writes a text file, creating its directory; throws std::runtime_error when it cannot.
void write_text(const fs::path& file, const std::string& text);

// The last `max_lines` lines of a (long) POV-Ray message text.
std::string tail(const std::string& text, int max_lines = 12);

}  // namespace qmap_test
