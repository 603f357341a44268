// File: tests/render/povray_runner.cpp
#include "povray_runner.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace qmap_test {

std::string RunResult::status() const {
  std::ostringstream s;
  if (!started)
    s << "could not start";
  else if (timed_out)
    s << "timed out after " << seconds << " s";
  else if (exited)
    s << "exit " << exit_code;
  else
    s << "signal " << signal << " (" << strsignal(signal) << ")";
  return s.str();
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
}

std::string tail(const std::string& text, int max_lines) {
  size_t pos = text.size();
  for (int n = 0; n <= max_lines && pos != std::string::npos && pos > 0; ++n)
    pos = text.rfind('\n', pos - 1);
  return (pos == std::string::npos || pos == 0) ? text : text.substr(pos + 1);
}

RunResult run_process(const std::vector<std::string>& argv, const fs::path& cwd,
                      const fs::path& scratch_dir, double timeout_seconds) {
  RunResult r;
  for (const auto& a : argv) r.command += (r.command.empty() ? "" : " ") + a;
  fs::create_directories(scratch_dir);
  const fs::path out_file = scratch_dir / "stdout.txt", err_file = scratch_dir / "stderr.txt";

  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);

  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {  // child
    setpgid(0, 0);
    int o = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int n = open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || n < 0 || dup2(n, 0) < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(127);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  r.started = true;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w == pid) break;
    if (w < 0) { r.started = false; return r; }
    if (r.seconds > timeout_seconds) {
      r.timed_out = true;
      kill(-pid, SIGKILL);  // the child's own process group (setpgid above)
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!r.timed_out) {
    if (WIFEXITED(status)) {
      r.exited = true;
      r.exit_code = WEXITSTATUS(status);
      if (r.exit_code == 127 || r.exit_code == 126) r.started = fs::exists(argv[0]);
    } else if (WIFSIGNALED(status)) {
      r.signal = WTERMSIG(status);
    }
  }
  r.out = read_text(out_file);
  r.err = read_text(err_file);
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
    if (quiet) {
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
  RunResult r = run_process(argv_for(opts.quiet), cwd, scratch, opts.timeout_seconds);
  if (opts.quiet && r.started && !r.ok() && !r.timed_out) {
    RunResult loud = run_process(argv_for(false), cwd, scratch, opts.timeout_seconds);
    loud.command = r.command;  // report the original command, with the loud messages
    if (loud.exited == r.exited && loud.exit_code == r.exit_code && loud.signal == r.signal)
      return loud;
  }
  return r;
}

}  // namespace qmap_test
