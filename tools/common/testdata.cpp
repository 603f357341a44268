#include "common/testdata.h"

#include <filesystem>
#include <iostream>

namespace qmap::tool {

int testdata_main(int argc, char** argv, const char* program,
                  const std::function<bool(const std::string& dir)>& write) {
  if (argc != 2) {
    std::cerr << "usage: " << program << " DIR\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(argv[1], ec);
  return write(std::string(argv[1]) + "/") ? 0 : 1;
}

}  // namespace qmap::tool
