#include "compare_args.h"

#include <gtest/gtest.h>

namespace qcmp {
namespace {

TEST(CompareArgs, Defaults) {
  const auto r = parse_compare_args({"a.png", "b.png"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.options.reference, "a.png");
  EXPECT_EQ(r.options.test, "b.png");
  EXPECT_FALSE(r.options.have_threshold);
  EXPECT_EQ(r.options.threshold, 0.0);
  EXPECT_EQ(r.options.bins, 16);
  EXPECT_EQ(r.options.ink_threshold, 0.5);
  EXPECT_TRUE(r.options.diff.empty());
}

TEST(CompareArgs, AllOptions) {
  const auto r = parse_compare_args({"--diff", "d.exr", "a.png", "--tone", "t.csv", "--plot",
                                     "p.png", "--fail", "3/255", "b.tif", "--bins", "8",
                                     "--ink-threshold", "0.25", "--diff-gain", "10"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.options.diff, "d.exr");
  EXPECT_EQ(r.options.tone, "t.csv");
  EXPECT_EQ(r.options.plot, "p.png");
  EXPECT_TRUE(r.options.have_threshold);
  EXPECT_DOUBLE_EQ(r.options.threshold, 3.0 / 255);
  EXPECT_EQ(r.options.bins, 8);
  EXPECT_EQ(r.options.ink_threshold, 0.25);
  EXPECT_EQ(r.options.diff_gain, 10.0);
  EXPECT_EQ(r.options.test, "b.tif");
}

TEST(CompareArgs, Errors) {
  auto err = [](std::vector<std::string> a) { return parse_compare_args(a).error; };
  EXPECT_EQ(err({"a.png"}), "expected two images, REFERENCE and TEST (got 1)");
  EXPECT_EQ(err({"a.png", "b.png", "c.png"}), "expected two images, REFERENCE and TEST (got 3)");
  EXPECT_NE(err({"a.png", "b.png", "--fail"}), "");
  EXPECT_NE(err({"a.png", "b.png", "--fail", "-1"}), "");
  EXPECT_NE(err({"a.png", "b.png", "--bins", "0"}), "");
  EXPECT_NE(err({"a.png", "b.png", "--bins", "3.5"}), "");
  EXPECT_EQ(err({"a.png", "b.png", "--what"}), "unknown option --what");
  EXPECT_TRUE(parse_compare_args({"--help"}).options.help);
}

}  // namespace
}  // namespace qcmp
