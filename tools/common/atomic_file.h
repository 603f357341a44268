// Writing a file so that readers see either the old file (or none) or the whole new one.
#pragma once

#include <string>

namespace qmap::tool {

// What went wrong in write_file_atomically; each tool words its own message.
struct AtomicWrite {
  enum class Failure {
    None,
    NamesDirectory,  // path ends in '/'
    Create,          // no temporary file could be made in dir
    Write,           // writing or closing the temporary file failed
    Exists,          // replace was false and path exists
    Move,            // the temporary file could not take path's place
  };
  Failure failure = Failure::None;
  int error_number = 0;  // errno of the failing call
  std::string dir;       // path's directory ("." for a bare name), for messages
  bool ok() const { return failure == Failure::None; }
};

// Writes content to a temporary file in path's directory, then moves it to path:
// over an existing file when `replace`, else only where no file is (link(), so a file
// that appears meanwhile is not replaced either). On failure nothing is left behind.
// Permissions follow the umask, like a newly created file.
AtomicWrite write_file_atomically(const std::string& path, const std::string& content, bool replace);

}  // namespace qmap::tool
