// File: tests/render/pattern_test.cpp
// Binary textures from POV-Ray patterns (docs/qmap-reference.md, section 15), measured in
// the picture (tests/render/scenes/pattern.pov):
//
//  * ToneFollowsTheThresholdCurve: on the tone sphere, a uniform dither function (the
//    engraving screen, a triangle wave) thresholded at t(I) = 0.9 * 0.75^k inks, in each
//    intensity band k, a fraction of the pixels within 0.05 of t(I). I comes from the same
//    sphere rendered without the qmap (File_Gamma=1.0).
//  * StrokesNest: the stroke texture of QMap_Tonal_Art_Map (qmap_strokes.png) on a square
//    lit to one intensity per render, from light to dark: every ink pixel of a lighter
//    tone is ink in every darker one, each darker band adds strokes, and the coverage is
//    the style's 1 - (k + 1) / 7. With filter on, no pixel gets lighter as the tone darkens.
//  * MarksMoveWithTheObject: coherence_test.cpp's method with two patterns (crackle and the
//    strokes) through squiggle and fracture: moving object, light and camera together
//    leaves the picture unchanged; a world-space texture does not follow.
//  * OneAndTwoThreadsAgree: the three pattern styles of qmap_styles.inc, +WT1 and +WT2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "figure_render.h"
#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

fs::path pattern_scene() { return config().scene_dir / "pattern.pov"; }

Image render_pattern(const fs::path& dir, const std::string& tag, int w, int h,
                     const std::vector<std::string>& names, int threads = 1) {
  return render_linear(pattern_scene(), dir, tag, w, h, declares(names), threads);
}

TEST(Pattern, ToneFollowsTheThresholdCurve) {
  const fs::path dir = fresh_dir("Pattern", "ToneFollowsTheThresholdCurve");
  const int W = 480, H = 360;
  const Image tone = render_pattern(dir, "tone", W, H, {"Variant=0"});
  const Image ink = render_pattern(dir, "dither", W, H, {"Variant=1"});
  ASSERT_TRUE(tone.valid() && ink.valid());
  const int bands = 6;
  long in[bands] = {}, all[bands] = {};
  long grey = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (tone.is_rgb(x, y, 0, 255, 0)) continue;  // background
      const double I = tone.intensity(x, y) / 255.0;
      const int k = std::min(int(std::floor(bands * I)), bands - 1);
      // Away from the band edges, where 8-bit rounding could move a pixel to a neighbour.
      if (std::fabs(bands * I - std::round(bands * I)) * 255.0 / bands < 1.5 && I < 0.999) continue;
      const bool black = ink.is_rgb(x, y, 0, 0, 0), white = ink.is_rgb(x, y, 255, 255, 255);
      grey += !black && !white;
      in[k] += black;
      all[k] += 1;
    }
  EXPECT_EQ(grey, 0) << "filter off gives binary marks";
  int checked = 0;
  std::ostringstream table;
  for (int k = 0; k < bands; ++k) {
    const double t = 0.9 * std::pow(0.75, k);
    if (all[k] < 400) continue;  // a band the sphere hardly shows
    ++checked;
    const double coverage = double(in[k]) / all[k];
    table << "  band " << k << ": t " << t << ", coverage " << coverage << " (" << all[k] << " px)\n";
    EXPECT_NEAR(coverage, t, 0.05) << "band " << k << " in " << dir;
  }
  EXPECT_GE(checked, 4) << table.str();
  std::cout << "[ pattern tone ]\n" << table.str();
}

TEST(Pattern, StrokesNest) {
  const fs::path dir = fresh_dir("Pattern", "StrokesNest");
  const int W = 256, H = 256, bands = 6;
  for (int filter = 0; filter <= 1; ++filter) {
    std::vector<Image> frames;  // lightest first
    for (int k = bands - 1; k >= 0; --k) {
      std::ostringstream level;
      level << (k + 0.5) / bands;
      frames.push_back(render_pattern(dir, "f" + std::to_string(filter) + "_band" + std::to_string(k), W, H,
                                      {"Variant=2", "Level=" + level.str(), "Filter=" + std::to_string(filter)}));
      ASSERT_TRUE(frames.back().valid());
    }
    std::ostringstream table;
    long previous = -1;
    for (size_t f = 0; f < frames.size(); ++f) {
      const int k = bands - 1 - int(f);
      long ink = 0, lost = 0;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const int v = frames[f].at(x, y)[0];
          ink += filter ? 255 - v : (v == 0 ? 255 : 0);
          if (f == 0) continue;
          const int lighter = frames[f - 1].at(x, y)[0];
          if (filter ? v > lighter + 1 : (lighter == 0 && v != 0)) ++lost;
        }
      const double coverage = double(ink) / (255.0 * W * H);
      table << "  filter " << filter << " band " << k << ": coverage " << coverage << " (1 - (k + 1) / 7 = "
            << 1.0 - (k + 1) / 7.0 << "), lost " << lost << "\n";
      EXPECT_EQ(lost, 0) << "band " << k << " loses ink of band " << k + 1 << " (filter " << filter << ")";
      EXPECT_GT(ink, previous) << "band " << k << " adds no strokes (filter " << filter << ")";
      EXPECT_NEAR(coverage, 1.0 - (k + 1) / 7.0, 0.05) << "band " << k << " (filter " << filter << ")";
      previous = ink;
    }
    std::cout << "[ pattern strokes ]\n" << table.str();
  }
}

TEST(Pattern, MarksMoveWithTheObject) {
  const fs::path dir = fresh_dir("Pattern", "MarksMoveWithTheObject");
  const int W = 240, H = 180;
  const Image still = render_pattern(dir, "still", W, H, {"Variant=3", "Move=0", "Attach=1"});
  const Image moved = render_pattern(dir, "moved", W, H, {"Variant=3", "Move=1", "Attach=1"});
  const Image world = render_pattern(dir, "moved_world", W, H, {"Variant=3", "Move=1", "Attach=0"});
  long ink = 0, paper = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      ink += still.is_rgb(x, y, 0, 0, 0);
      paper += still.is_rgb(x, y, 255, 255, 255);
    }
  EXPECT_GT(ink, W * H / 50);
  EXPECT_GT(paper, W * H / 50);
  const long total = long(W) * H;
  const ImageDiff attached = diff(still, moved);
  ASSERT_TRUE(attached.comparable) << attached.summary();
  EXPECT_LE(attached.pixels_over(2), std::max(3L, total / 1000)) << attached.summary() << " in " << dir;
  const ImageDiff swimming = diff(still, world);
  EXPECT_GE(swimming.pixels_over(2), total * 3 / 100) << swimming.summary();
  std::cout << "[ pattern coherence ] attached: " << attached.summary()
            << "\n[ pattern coherence ] world-space texture: " << swimming.summary() << std::endl;
}

TEST(Pattern, OneAndTwoThreadsAgree) {
  const fs::path dir = fresh_dir("Pattern", "OneAndTwoThreadsAgree");
  const Image one = render_pattern(dir, "wt1", 390, 130, {"Variant=4"}, 1);
  const Image two = render_pattern(dir, "wt2", 390, 130, {"Variant=4"}, 2);
  const ImageDiff d = diff(one, two);
  EXPECT_TRUE(d.identical()) << "+WT1 vs +WT2: " << d.summary() << " in " << dir;
  long dark = 0;
  for (int y = 0; y < one.height; ++y)
    for (int x = 0; x < one.width; ++x) dark += one.intensity(x, y) < 100;
  EXPECT_GT(dark, long(one.width) * one.height / 20) << "no marks in " << dir;
}

}  // namespace
}  // namespace qmap_test
