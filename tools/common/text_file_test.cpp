#include "common/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/test_dir.h"

namespace qmap::tool {
namespace {

namespace fs = std::filesystem;

using testing::scratch_dir;

TEST(TextFile, RoundTripsEveryByte) {
  const fs::path d = scratch_dir();
  std::string bytes = "line\r\nnext\n";
  bytes.push_back('\0');
  bytes += "\xff\x01 end without newline";
  std::string error;
  ASSERT_TRUE(write_file(d / "f", bytes, error)) << error;
  EXPECT_EQ(read_file(d / "f"), std::optional<std::string>(bytes));
  EXPECT_EQ(read_text(d / "f"), bytes);
  ASSERT_TRUE(write_file(d / "f", "short", error));  // replaced, not appended
  EXPECT_EQ(read_text(d / "f"), "short");
}

TEST(TextFile, AnEmptyFileIsEmptyText) {
  const fs::path d = scratch_dir();
  std::string error;
  ASSERT_TRUE(write_file(d / "empty", "", error));
  EXPECT_EQ(fs::file_size(d / "empty"), 0u);
  EXPECT_EQ(read_file(d / "empty"), std::optional<std::string>(""));
}

TEST(TextFile, WhatCannotBeReadIsNothing) {
  const fs::path d = scratch_dir();
  EXPECT_FALSE(read_file(d / "missing").has_value());
  EXPECT_EQ(read_text(d / "missing"), "");
  EXPECT_FALSE(read_file(d).has_value());  // a directory
  EXPECT_EQ(read_text(d), "");
}

TEST(TextFile, AFailedWriteNamesTheFile) {
  const fs::path d = scratch_dir();
  std::string error;
  EXPECT_FALSE(write_file(d / "no/such/dir/f.txt", "x", error));
  EXPECT_EQ(error, (d / "no/such/dir/f.txt").string() + ": cannot write file");
  error.clear();
  EXPECT_FALSE(write_file(d, "x", error));  // a directory
  EXPECT_EQ(error, d.string() + ": cannot write file");
}

}  // namespace
}  // namespace qmap::tool
