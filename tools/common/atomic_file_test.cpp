#include "common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/test_dir.h"
#include "common/text_file.h"

namespace qmap::tool {
namespace {

namespace fs = std::filesystem;

using testing::scratch_dir;

// Nothing but the file itself is left in the directory.
int entries(const fs::path& d) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

TEST(AtomicFile, ReplacesOnlyWhenAsked) {
  const fs::path d = scratch_dir();
  const std::string f = (d / "out.txt").string();
  EXPECT_TRUE(write_file_atomically(f, "first", false).ok());
  EXPECT_EQ(read_text(f), "first");
  const AtomicWrite kept = write_file_atomically(f, "second", false);
  EXPECT_EQ(kept.failure, AtomicWrite::Failure::Exists);
  EXPECT_EQ(read_text(f), "first");
  EXPECT_TRUE(write_file_atomically(f, "third", true).ok());
  EXPECT_EQ(read_text(f), "third");
  EXPECT_EQ(entries(d), 1) << "no temporary file left behind";
}

TEST(AtomicFile, FailuresSayWhatAndWhere) {
  const fs::path d = scratch_dir();
  const AtomicWrite dir = write_file_atomically((d / "sub/").string(), "x", true);
  EXPECT_EQ(dir.failure, AtomicWrite::Failure::NamesDirectory);
  const AtomicWrite missing = write_file_atomically((d / "no/such/f.txt").string(), "x", true);
  EXPECT_EQ(missing.failure, AtomicWrite::Failure::Create);
  EXPECT_NE(missing.error_number, 0);
  EXPECT_EQ(missing.dir, (d / "no/such/").string());
  EXPECT_EQ(entries(d), 0);
}

}  // namespace
}  // namespace qmap::tool
