// Running other programs (povray-qmap, ffmpeg) and finding them.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace qvid {

// Runs argv[0] with argv (no shell), in directory `cwd` (empty: the current one), stdin
// from /dev/null, stdout and stderr appended to `log_file` (empty: inherited). Returns the
// exit status, 128 + signal for a killed child, -1 when it could not be started (`error`
// says why).
// While the child runs, `poll` (if given) is called about every 50 ms.
int run_program(const std::vector<std::string>& argv, const std::string& cwd,
                const std::string& log_file, std::string& error,
                const std::function<void()>& poll = {});

// The full path of `name` found on $PATH, or empty.
std::string find_on_path(const std::string& name);

// The directory holding the running executable (from /proc/self/exe), or empty.
std::string self_directory();

}  // namespace qvid
