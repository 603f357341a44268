#include "common/text_file.h"

#include <fstream>
#include <sstream>

namespace qmap::tool {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  // peek() first: a read error (a directory) sets badbit, and an empty file would make
  // `s << in.rdbuf()` fail for inserting nothing.
  if (in.peek() != std::ifstream::traits_type::eof()) s << in.rdbuf();
  if (in.bad() || !s) return std::nullopt;
  return s.str();
}

std::string read_text(const std::string& path) { return read_file(path).value_or(""); }

bool write_file(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    error = path + ": cannot write file";
    return false;
  }
  return true;
}

}  // namespace qmap::tool
