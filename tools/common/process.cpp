#include "common/process.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

namespace qmap::tool {
namespace {

// What the child reports through the exec pipe when it cannot run the program.
struct ChildFailure {
  int stage;  // kChdir or kExec
  int error;  // errno
};
constexpr int kChdir = 1, kExec = 2;

class Fd {  // closes on every way out
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

bool open_output(const std::string& path, bool append, Fd& fd, std::string& error) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC);
  fd.reset(::open(path.c_str(), flags, 0644));
  if (fd.get() >= 0) return true;
  error = path + ": cannot write log (" + std::strerror(errno) + ")";
  return false;
}

// The inherited environment with `changes` ("NAME=VALUE") replacing or adding variables.
std::vector<std::string> changed_environment(const std::vector<std::string>& changes) {
  auto name_of = [](const std::string& entry) { return entry.substr(0, entry.find('=')); };
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const std::string& c : changes) replaced = replaced || name_of(c) == name_of(entry);
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), changes.begin(), changes.end());
  return env;
}

}  // namespace

int RunResult::status_code() const {
  if (exited) return exit_code;
  if (started && !timed_out && signal != 0) return 128 + signal;
  return -1;
}

std::string RunResult::status() const {
  std::ostringstream s;
  if (!started)
    s << "could not start" << (error.empty() ? "" : " (" + error + ")");
  else if (timed_out)
    s << "timed out after " << seconds << " s";
  else if (exited)
    s << "exit " << exit_code;
  else
    s << "signal " << signal << " (" << strsignal(signal) << ")";
  return s.str();
}

RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options) {
  RunResult r;
  if (argv.empty()) {
    r.error = "nothing to run";
    return r;
  }
  std::vector<char*> cargv;  // built before fork: the child only calls async-signal-safe code
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const std::vector<std::string> env = changed_environment(options.environment);
  std::vector<char*> cenv;
  for (const std::string& e : env) cenv.push_back(const_cast<char*>(e.c_str()));
  cenv.push_back(nullptr);

  Fd in(::open("/dev/null", O_RDONLY | O_CLOEXEC)), out, err;
  if (in.get() < 0) {
    r.error = std::string("/dev/null: ") + std::strerror(errno);
    return r;
  }
  if (!options.stdout_file.empty() &&
      !open_output(options.stdout_file, options.append, out, r.error))
    return r;
  if (!options.stderr_file.empty() && options.stderr_file != options.stdout_file &&
      !open_output(options.stderr_file, options.append, err, r.error))
    return r;
  const int err_fd = options.stderr_file.empty()                  ? -1
                     : options.stderr_file == options.stdout_file ? out.get()
                                                                  : err.get();
  int pipe_fd[2];  // reports a failed chdir or exec to the parent; closed by a good exec
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0) {
    r.error = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  Fd report_read(pipe_fd[0]), report_write(pipe_fd[1]);
  const bool own_group = options.timeout_seconds > 0;

  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.error = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  if (pid == 0) {  // the child
    if (own_group) ::setpgid(0, 0);
    ::dup2(in.get(), 0);
    if (out.get() >= 0) ::dup2(out.get(), 1);
    if (err_fd >= 0) ::dup2(err_fd, 2);
    ChildFailure failure{kExec, 0};
    if (!options.cwd.empty() && ::chdir(options.cwd.c_str()) != 0) {
      failure = {kChdir, errno};
    } else {
      ::execve(cargv[0], cargv.data(), cenv.data());
      failure.error = errno;
    }
    ssize_t ignored = ::write(report_write.get(), &failure, sizeof failure);
    (void)ignored;
    ::_exit(127);
  }
  if (own_group) ::setpgid(pid, pid);  // also here: the child may not have got to it yet
  report_write.reset();
  in.reset();
  out.reset();
  err.reset();

  ChildFailure failure{0, 0};
  ssize_t n;
  do n = ::read(report_read.get(), &failure, sizeof failure);
  while (n < 0 && errno == EINTR);
  r.started = n != static_cast<ssize_t>(sizeof failure);
  if (!r.started)
    r.error = failure.stage == kChdir
                  ? options.cwd + ": cannot run " + argv[0] + " in it (" +
                        std::strerror(failure.error) + ")"
                  : argv[0] + ": cannot run (" + std::strerror(failure.error) + ")";

  const bool polling = options.poll || own_group;
  const auto interval = std::chrono::duration<double>(options.poll_seconds);
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, polling ? WNOHANG : 0);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w == pid) break;
    if (w < 0) {
      if (errno == EINTR) continue;
      r.started = false;
      r.error = std::string("waitpid: ") + std::strerror(errno);
      return r;
    }
    if (own_group && r.seconds > options.timeout_seconds) {
      ::kill(-pid, SIGKILL);  // the program and everything it started
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      r.timed_out = true;
      return r;
    }
    if (options.poll) options.poll();
    std::this_thread::sleep_for(interval);
  }
  if (!r.started) return r;
  if (WIFEXITED(status)) {
    r.exited = true;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  return r;
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  const std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::string dir = p.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string full = dir + "/" + name;
    struct stat st;
    if (::stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(full.c_str(), X_OK) == 0)
      return full;
    start = end + 1;
  }
  return "";
}

std::string self_directory() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string s(buf, static_cast<std::size_t>(n));
  const auto slash = s.find_last_of('/');
  return slash == std::string::npos ? std::string() : s.substr(0, slash);
}

}  // namespace qmap::tool
