// File: tests/render/povray_runner.cpp
#include "povray_runner.h"

#include <cstdlib>
#include <stdexcept>

namespace qmap_test {

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::string error;
  if (!qmap::tool::write_file(file, text, error)) throw std::runtime_error(error);
}

std::string tail(const std::string& text, int max_lines) {
  size_t pos = text.size();
  for (int n = 0; n <= max_lines && pos != std::string::npos && pos > 0; ++n)
    pos = text.rfind('\n', pos - 1);
  return (pos == std::string::npos || pos == 0) ? text : text.substr(pos + 1);
}

RunResult run_process(const std::vector<std::string>& argv, const fs::path& cwd,
                      const fs::path& scratch_dir, double timeout_seconds) {
  fs::create_directories(scratch_dir);
  qmap::tool::RunOptions options;
  options.cwd = cwd;
  options.stdout_file = scratch_dir / "stdout.txt";
  options.stderr_file = scratch_dir / "stderr.txt";
  options.timeout_seconds = timeout_seconds;
  options.poll_seconds = 0.02;
  RunResult r;
  static_cast<qmap::tool::RunResult&>(r) = qmap::tool::run_program(argv, options);
  for (const auto& a : argv) r.command += (r.command.empty() ? "" : " ") + a;
  r.out = read_text(options.stdout_file);
  r.err = read_text(options.stderr_file);
  return r;
}

static fs::path from_env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return fs::path((v && *v) ? v : fallback);
}

const Config& config() {
  static const Config c = [] {
    Config k;
    k.patched = from_env("QMAP_POVRAY", QMAP_POVRAY_DEFAULT);
    k.stock = from_env("QMAP_POVRAY_STOCK", QMAP_POVRAY_STOCK_DEFAULT);
    k.include_dir = from_env("QMAP_INCLUDE_DIR", QMAP_INCLUDE_DIR_DEFAULT);
    k.examples_dir = from_env("QMAP_POV_EXAMPLES_DIR", QMAP_POV_EXAMPLES_DIR_DEFAULT);
    k.scene_dir = from_env("QMAP_RENDER_SCENE_DIR", QMAP_RENDER_SCENE_DIR_DEFAULT);
    k.work_dir = from_env("QMAP_RENDER_WORK_DIR", QMAP_RENDER_WORK_DIR_DEFAULT);
    return k;
  }();
  return c;
}

fs::path fresh_dir(const std::string& suite, const std::string& name) {
  fs::path d = config().work_dir / suite / name;
  std::error_code ec;
  fs::remove_all(d, ec);
  fs::create_directories(d);
  return d;
}

RunResult render(const fs::path& binary, const fs::path& scene, const fs::path& out_png,
                 const RenderOptions& opts) {
  const fs::path out_dir = out_png.parent_path();
  fs::create_directories(out_dir);
  auto argv_for = [&](bool quiet) {
    std::vector<std::string> a = {binary.string(),
                                  "+I" + scene.string(),
                                  "+O" + out_png.string(),
                                  "+FN",
                                  "+W" + std::to_string(opts.width),
                                  "+H" + std::to_string(opts.height),
                                  "+WT" + std::to_string(opts.threads),
                                  "-D",
                                  "-A",
                                  "-P",
                                  "+L" + config().include_dir.string()};
    for (const auto& l : opts.library_paths) a.push_back("+L" + l.string());
    if (quiet && opts.statistics) {  // -GA then +GS does not bring the statistics back
      a.push_back("-GR");
      a.push_back("-GD");
      a.push_back("-GW");
    } else if (quiet) {
      a.push_back("-GA");
    } else {  // keep warnings and fatal/parse errors, drop banner-like streams
      a.push_back("-GS");
      a.push_back("-GR");
      a.push_back("-GD");
    }
    for (const auto& e : opts.extra) a.push_back(e);
    return a;
  };
  const fs::path cwd = opts.cwd.empty() ? out_dir : opts.cwd;
  const fs::path scratch = out_dir / (out_png.stem().string() + ".log");
  std::error_code ec;
  fs::remove(out_png, ec);
  // POV-Ray gives its worker thread three seconds to start (vfe/vfesession.cpp,
  // vfeSession::Initialize), stock and patched alike; on a loaded machine (ctest -j2 on two
  // cores) it can miss them and fail with "Timed out waiting for worker thread startup"
  // before reading the scene. That run says nothing about the scene: it is run again, up to
  // twice.
  auto run = [&](bool quiet) {
    RunResult x = run_process(argv_for(quiet), cwd, scratch, opts.timeout_seconds);
    for (int again = 0; again < 2 && (x.out + x.err).find("Timed out waiting for worker thread startup") != std::string::npos;
         ++again)
      x = run_process(argv_for(quiet), cwd, scratch, opts.timeout_seconds);
    return x;
  };
  RunResult r = run(opts.quiet);
  if (opts.quiet && r.started && !r.ok() && !r.timed_out) {
    RunResult loud = run(false);
    loud.command = r.command;  // report the original command, with the loud messages
    if (loud.exited == r.exited && loud.exit_code == r.exit_code && loud.signal == r.signal)
      return loud;
  }
  return r;
}

}  // namespace qmap_test
