// For the unit tests of tools/common: a fresh scratch directory per test, under the build tree.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace qmap::tool::testing {

// QMAP_TOOL_TEST_WORK_DIR/<suite>.<test>, emptied.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path d = std::filesystem::path(QMAP_TOOL_TEST_WORK_DIR) /
                                  (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace qmap::tool::testing
