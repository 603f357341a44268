// File: tests/render/screen_test.cpp
// Screen-stable marks (`screen_gap`, qmap-reference.md section 5.9) through the renderer:
// bench/screen's receding wall, hatched with vertical lines, keeps its line spacing near
// the target (a fraction of the image width, so the parser must hand the Q-map the image
// width) from the far end to the near one, with filter on and with filter off (the option
// needs the ray cones even then); without the option the spacing follows the depth.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int kWidth = 640, kHeight = 32, kBand = 40;
constexpr double kTarget = 0.02 * kWidth;  // the scene's screen_gap 0.02: 12.8 pixels

// The median distance between the centres of consecutive ink runs (value < 128)
// along the middle row, per band of kBand columns from 4 columns right of the
// vanishing point (column W/6) to the right edge.
std::vector<double> spacings(int screen, int filter, bool antialias = false) {
  const std::string tag = "s" + std::to_string(screen) + "f" + std::to_string(filter) + (antialias ? "a" : "");
  const fs::path dir = fresh_dir("ScreenGap", tag);
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.extra = {"Declare=QMS=" + std::to_string(screen), "Declare=QMF=" + std::to_string(filter)};
  if (antialias) o.extra.insert(o.extra.end(), {"+A0.0", "+AM1", "+R3", "-J"});  // every pixel: 3 x 3 cones of a third
  const fs::path png = dir / "out.png";
  const fs::path scene = config().scene_dir / ".." / ".." / ".." / "bench" / "screen" / "scenes" / "screen_wall.pov";
  const RunResult r = render(config().patched, scene, png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  const Image img = read_image(png);
  std::vector<double> out;
  if (!img.valid()) {
    ADD_FAILURE() << tag << ": " << img.error;
    return out;
  }
  std::vector<double> centres;
  int start = -1;
  for (int x = 0; x < kWidth; ++x) {
    const bool ink = img.intensity(x, kHeight / 2) < 128;
    if (ink && start < 0) start = x;
    if (!ink && start >= 0) centres.push_back(0.5 * (start + x - 1)), start = -1;
  }
  for (int x0 = kWidth / 6 + 4; x0 + kBand <= kWidth; x0 += kBand) {
    std::vector<double> d;
    for (size_t i = 1; i < centres.size(); ++i)
      if (centres[i - 1] >= x0 && centres[i] < x0 + kBand) d.push_back(centres[i] - centres[i - 1]);
    std::sort(d.begin(), d.end());
    out.push_back(d.empty() ? 1e9 : d[d.size() / 2]);  // no two lines: farther apart than the band
  }
  return out;
}

TEST(ScreenGap, SpacingStaysNearTheTargetFromFarToNear) {
  for (int filter : {1, 0}) {
    const std::vector<double> s = spacings(1, filter);
    ASSERT_FALSE(s.empty());
    for (size_t i = 0; i < s.size(); ++i) {
      EXPECT_GE(s[i], kTarget / 2.0) << "filter " << filter << ", band " << i;
      EXPECT_LE(s[i], kTarget * 2.0) << "filter " << filter << ", band " << i;
    }
  }
}

TEST(ScreenGap, SupersamplesKeepTheirPixelsOctave) {
  // +AM1 +R3: each supersample's cone is a third of the pixel, but the octave
  // follows the whole pixel (Ray::ConeScale, ShadeInput::pixelFootprint).
  const std::vector<double> s = spacings(1, 1, true);
  ASSERT_FALSE(s.empty());
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_GE(s[i], kTarget / 2.0) << "band " << i;
    EXPECT_LE(s[i], kTarget * 2.0) << "band " << i;
  }
}

TEST(ScreenGap, WithoutItTheSpacingFollowsTheDepth) {
  const std::vector<double> s = spacings(0, 1);
  ASSERT_FALSE(s.empty());
  // far bands: lines below a pixel apart merge into grey (one long run or none); near: wide
  EXPECT_GT(s.back(), 1.5 * kTarget);
  EXPECT_TRUE(s.front() < kTarget / 2.0 || s.front() > 2.0 * kTarget) << s.front();
}

}  // namespace
}  // namespace qmap_test
