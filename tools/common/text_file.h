// Whole files to and from strings, byte for byte (no newline translation).
#pragma once

#include <optional>
#include <string>

namespace qmap::tool {

// The file's contents; nothing when it cannot be opened or read (a directory, say).
std::optional<std::string> read_file(const std::string& path);

// The file's contents, or "" when it cannot be read (a log that may not have been written).
std::string read_text(const std::string& path);

// Replaces the file's contents with `text`. On failure `error` is "PATH: cannot write file".
bool write_file(const std::string& path, const std::string& text, std::string& error);

}  // namespace qmap::tool
