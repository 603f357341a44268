#include "common/testdata.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/test_dir.h"

namespace qmap::tool {
namespace {

namespace fs = std::filesystem;

TEST(TestdataMain, CreatesTheDirectoryAndReportsTheWriter) {
  const fs::path d = testing::scratch_dir() / "a" / "b";  // made by testdata_main
  std::string arg = d.string();
  char prog[] = "writer";
  char* argv[] = {prog, arg.data(), nullptr};
  std::string seen;
  EXPECT_EQ(testdata_main(2, argv, "writer",
                          [&](const std::string& dir) {
                            seen = dir;
                            return fs::is_directory(dir);
                          }),
            0);
  EXPECT_EQ(seen, d.string() + "/");
  EXPECT_EQ(testdata_main(2, argv, "writer", [](const std::string&) { return false; }), 1);
}

TEST(TestdataMain, AnyOtherCommandLineIsUsage) {
  char prog[] = "writer", a[] = "a", b[] = "b";
  char* argv[] = {prog, a, b, nullptr};
  bool called = false;
  auto write = [&](const std::string&) { return called = true; };
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(testdata_main(1, argv, "writer", write), 2);
  EXPECT_EQ(testdata_main(3, argv, "writer", write), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "usage: writer DIR\nusage: writer DIR\n");
  EXPECT_FALSE(called);
}

}  // namespace
}  // namespace qmap::tool
