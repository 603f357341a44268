// Writing a file so that readers see either the old file or the whole new one.
#pragma once

#include <string>

namespace qmesh {

// Writes content to a temporary file in path's directory, then renames it
// over path. On failure nothing is left behind and error says why (naming
// the file). Permissions follow the umask, like a newly created file.
bool write_file_atomically(const std::string& path, const std::string& content,
                           std::string& error);

}  // namespace qmesh
