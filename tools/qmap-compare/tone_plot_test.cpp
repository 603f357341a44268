#include "tone_plot.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_images.h"

namespace qcmp {
namespace {

bool near_colour(const OIIO::ImageBuf& img, int x, int y, float r, float g, float b) {
  float p[3];
  img.getpixel(x, y, p, 3);
  return std::abs(p[0] - r) < 0.05f && std::abs(p[1] - g) < 0.05f && std::abs(p[2] - b) < 0.05f;
}

std::vector<ToneBin> bands_curve() {
  return tone_curve(to_rgba(testing::bands()), to_rgba(testing::bands_halftone()), 16, 0.5);
}

TEST(TonePlot, SizeAndBackground) {
  const Plot p = plot_tone_curve(bands_curve(), 0.5, 400, 300);
  EXPECT_EQ(p.image.spec().width, 400);
  EXPECT_EQ(p.image.spec().height, 300);
  EXPECT_EQ(p.image.spec().nchannels, 3);
  EXPECT_TRUE(near_colour(p.image, 399, 299, 1, 1, 1));
}

TEST(TonePlot, MarkersSitAtTheValues) {
  const int w = 720, h = 540;
  const Plot p = plot_tone_curve(bands_curve(), 0.5, w, h);
  const PlotFrame f = plot_frame(w, h);
  // Bin 2 (centre 0.15625): luminance 0 (blue marker on the x axis), ink 1.
  const int x = f.x_of(0.15625);
  EXPECT_TRUE(near_colour(p.image, x, f.y_of(1.0) + 2, 0.85f, 0.15f, 0.1f));
  EXPECT_TRUE(near_colour(p.image, x, f.y_of(0.0) - 2, 0.1f, 0.3f, 0.85f));
  // Bin 12: luminance 1, ink 0.
  const int x12 = f.x_of(0.78125);
  EXPECT_TRUE(near_colour(p.image, x12, f.y_of(1.0) + 2, 0.1f, 0.3f, 0.85f));
  EXPECT_TRUE(near_colour(p.image, x12, f.y_of(0.0) - 2, 0.85f, 0.15f, 0.1f));
  // Nothing drawn mid-way between the two curves in bin 2.
  EXPECT_TRUE(near_colour(p.image, x + 3, f.y_of(0.4), 1, 1, 1));
}

TEST(TonePlot, AxesAreLabelledWhenTheFontIsInstalled) {
  if (!std::ifstream(kPlotFontPath)) GTEST_SKIP() << kPlotFontPath << " not installed";
  const int w = 720, h = 540;
  const Plot p = plot_tone_curve(bands_curve(), 0.5, w, h);
  EXPECT_TRUE(p.labelled);
  const PlotFrame f = plot_frame(w, h);
  // Some dark text pixels below the x axis and left of the y axis.
  auto dark_in = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        float px[3];
        p.image.getpixel(x, y, px, 3);
        if (px[0] + px[1] + px[2] < 1.5f) ++n;
      }
    return n;
  };
  EXPECT_GT(dark_in(f.left + 100, h - 40, f.right - 100, h), 50);  // x-axis title
  EXPECT_GT(dark_in(0, f.top + 100, 40, f.bottom - 100), 50);      // y-axis title
  EXPECT_GT(dark_in(f.left - 60, f.bottom - 12, f.left - 8, f.bottom + 12), 10);  // "0"
}

}  // namespace
}  // namespace qcmp
