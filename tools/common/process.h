// Running other programs (povray-qmap, ffmpeg, POV-Ray in the render tests) and finding them.
// fork and exec, never a shell: arguments reach the program exactly as given.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace qmap::tool {

struct RunOptions {
  std::string cwd;                       // directory the program runs in; "": the current one
  std::string stdout_file;               // where its stdout goes; "": inherited
  std::string stderr_file;               // where its stderr goes; "": inherited. The same path as
                                         // stdout_file: one file, both streams in the order written
  bool append = false;                   // append to those files; else they are emptied first
  std::vector<std::string> environment;  // "NAME=VALUE" entries that replace or add to the
                                         // inherited environment ("NAME=": set, empty)
  double timeout_seconds = 0;  // > 0: the program runs in a process group of its own, which
                               // is killed (SIGKILL) as a whole once it has run this long
  std::function<void()> poll;  // if given, called about every poll_seconds while it runs
  double poll_seconds = 0.05;  // also how often the timeout is checked
};

// How a program run ended.
struct RunResult {
  bool started = false;  // the program was executed (fork and exec worked)
  bool exited = false;   // it ended normally; exit_code is valid
  int exit_code = -1;
  int signal = 0;          // the signal that ended it, 0 if none
  bool timed_out = false;  // killed after RunOptions::timeout_seconds
  double seconds = 0;      // wall time from start to end
  std::string error;       // why it did not start, e.g. "/x/povray: cannot run (No such file
                           // or directory)"; "" when it started

  bool ok() const { return exited && exit_code == 0; }
  // The exit code, 128 + the signal that ended it, or -1 when it did not start (or timed out).
  int status_code() const;
  // "exit 1", "signal 11 (Segmentation fault)", "timed out after 60 s", "could not start (...)".
  std::string status() const;
};

// Runs argv[0] (a path: $PATH is not searched) with the arguments argv, stdin from /dev/null.
RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options = {});

// The full path of the executable `name` found on $PATH, or "".
std::string find_on_path(const std::string& name);

// The directory holding the running executable (from /proc/self/exe), or "".
std::string self_directory();

}  // namespace qmap::tool
