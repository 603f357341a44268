#include "tone_curve.h"

#include <gtest/gtest.h>

#include <sstream>

#include "test_images.h"

namespace qcmp {
namespace {

TEST(ToneCurve, LuminanceAndIntensity) {
  const float white[3] = {1, 1, 1}, green[3] = {0, 1, 0}, mix[3] = {0.2f, 0.9f, 0.4f};
  EXPECT_NEAR(luminance(white), 1.0, 1e-12);
  EXPECT_NEAR(luminance(green), 0.7152, 1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(intensity(mix)), 0.9f);
}

TEST(ToneCurve, BandsAgainstTheirHalftone) {
  const Rgba ref = to_rgba(testing::bands());
  const Rgba test = to_rgba(testing::bands_halftone());
  const auto curve = tone_curve(ref, test, 16, 0.5);
  ASSERT_EQ(curve.size(), 16u);
  for (int b = 0; b < 16; ++b) {
    SCOPED_TRACE(b);
    EXPECT_DOUBLE_EQ(curve[b].lo, b / 16.0);
    EXPECT_DOUBLE_EQ(curve[b].hi, (b + 1) / 16.0);
    EXPECT_EQ(curve[b].count, 4u * 32u);
    EXPECT_NEAR(curve[b].mean_luminance, b < 8 ? 0.0 : 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(curve[b].ink_coverage, b < 8 ? 1.0 : 0.0);
  }
}

TEST(ToneCurve, FewerBinsMergeAndEmptyBinsStayEmpty) {
  const Rgba ref = to_rgba(testing::bands());
  const auto four = tone_curve(ref, to_rgba(testing::bands_halftone()), 4, 0.5);
  ASSERT_EQ(four.size(), 4u);
  for (const ToneBin& b : four) EXPECT_EQ(b.count, 512u);

  const Rgba grey = to_rgba(testing::constant(4, 4, 0.3f, 0.3f, 0.3f));
  const auto curve = tone_curve(grey, grey, 16, 0.5);
  std::size_t total = 0;
  for (const ToneBin& b : curve) total += b.count;
  EXPECT_EQ(total, 16u);
  EXPECT_EQ(curve[4].count, 16u);  // 0.3 * 16 = 4.8
  EXPECT_NEAR(curve[4].mean_luminance, 0.3, 1e-6);
  EXPECT_EQ(curve[4].ink_coverage, 1.0);
  EXPECT_EQ(curve[0].count, 0u);
}

TEST(ToneCurve, InkThresholdAndPartialCoverage) {
  // Reference all mid-grey; the test is half black, half 0.6 grey.
  const Rgba ref = to_rgba(testing::constant(4, 2, 0.5f, 0.5f, 0.5f));
  const Rgba test = to_rgba(testing::make_image(4, 2, 3, [](int x, int, float* p) {
    p[0] = p[1] = p[2] = x < 2 ? 0.0f : 0.6f;
  }));
  EXPECT_DOUBLE_EQ(tone_curve(ref, test, 16, 0.5)[8].ink_coverage, 0.5);
  EXPECT_DOUBLE_EQ(tone_curve(ref, test, 16, 0.7)[8].ink_coverage, 1.0);
  EXPECT_NEAR(tone_curve(ref, test, 16, 0.5)[8].mean_luminance, 0.3, 1e-6);
}

TEST(ToneCurve, OutOfRangeIntensitiesAreClamped) {
  const Rgba ref = to_rgba(testing::make_image(3, 1, 3, [](int x, int, float* p) {
    p[0] = p[1] = p[2] = x == 0 ? -0.5f : (x == 1 ? 1.0f : 7.0f);
  }));
  const auto curve = tone_curve(ref, ref, 16, 0.5);
  EXPECT_EQ(curve[0].count, 1u);
  EXPECT_EQ(curve[15].count, 2u);  // 1.0 itself belongs to the last bin
}

TEST(ToneCurve, Csv) {
  const Rgba ref = to_rgba(testing::bands());
  const std::string csv = tone_csv(tone_curve(ref, to_rgba(testing::bands_halftone()), 16, 0.5));
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "bin,intensity_lo,intensity_hi,count,mean_test_luminance,ink_coverage");
  std::getline(in, line);
  EXPECT_EQ(line, "0,0,0.0625,128,0.000000,1.000000");
  int rows = 1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 16);
  EXPECT_NE(csv.find("\n15,0.9375,1,128,1.000000,0.000000\n"), std::string::npos);

  const Rgba grey = to_rgba(testing::constant(1, 1, 0.3f, 0.3f, 0.3f));
  EXPECT_NE(tone_csv(tone_curve(grey, grey, 2, 0.5)).find("\n1,0.5,1,0,,\n"), std::string::npos);
}

}  // namespace
}  // namespace qcmp
