#include "process.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace qvid {

int run_program(const std::vector<std::string>& argv, const std::string& cwd,
                const std::string& log_file, std::string& error,
                const std::function<void()>& poll) {
  if (argv.empty()) {
    error = "nothing to run";
    return -1;
  }
  std::vector<char*> cargv;
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);

  int log_fd = -1;
  if (!log_file.empty()) {
    log_fd = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) {
      error = log_file + ": cannot write log (" + std::strerror(errno) + ")";
      return -1;
    }
  }
  int pipe_fd[2];  // reports a failed exec to the parent
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    if (log_fd >= 0) ::close(log_fd);
    return -1;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    ::close(pipe_fd[0]);
    ::close(pipe_fd[1]);
    if (log_fd >= 0) ::close(log_fd);
    return -1;
  }
  if (pid == 0) {
    int err = 0;
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, 0);
    if (log_fd >= 0) {
      ::dup2(log_fd, 1);
      ::dup2(log_fd, 2);
    }
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
      err = errno;
    } else {
      ::execv(cargv[0], cargv.data());
      err = errno;
    }
    ssize_t ignored = ::write(pipe_fd[1], &err, sizeof err);
    (void)ignored;
    ::_exit(127);
  }
  ::close(pipe_fd[1]);
  if (log_fd >= 0) ::close(log_fd);
  int child_err = 0;
  const ssize_t n = ::read(pipe_fd[0], &child_err, sizeof child_err);
  ::close(pipe_fd[0]);
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, poll ? WNOHANG : 0);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      error = std::string("waitpid: ") + std::strerror(errno);
      return -1;
    }
    if (w == 0) {
      poll();
      ::usleep(50000);
    }
  }
  if (n == static_cast<ssize_t>(sizeof child_err)) {
    error = argv[0] + ": cannot run (" + std::strerror(child_err) + ")";
    return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p = path;
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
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
  std::string s(buf, static_cast<size_t>(n));
  const auto slash = s.find_last_of('/');
  return slash == std::string::npos ? std::string() : s.substr(0, slash);
}

}  // namespace qvid
