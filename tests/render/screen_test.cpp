// File: tests/render/screen_test.cpp
// Screen-stable marks (`screen_gap`, qmap-reference.md section 5.9) through the renderer:
// bench/screen's receding wall, hatched with vertical lines, keeps its line spacing near
// the target (a fraction of the image width, so the parser must hand the Q-map the image
// width) from the far end to the near one, with filter on and with filter off (the option
// needs the ray cones even then); without the option the spacing follows the depth. In a
// dolly toward the wall, a wall point's ink does not change from frame to frame except where
// its octave fades (no swimming), measured on the frames as bench/screen.py does.
#include <gtest/gtest.h>

#include <cstdlib>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The dashes of a line style's Q-map with screen_gap (scenes/lines_screen.pov): the
// block's profile line, per column the first row from the top that is not the
// grey background, ink if that row or one of the 3 below it is dark (< 64). The
// median distance, in columns, between the starts of consecutive ink runs from
// column 150 (about 10 units away) to the right edge (0.9 units).
double dash_period(bool antialias) {
  const std::string tag = std::string("lines") + (antialias ? "a" : "");
  const fs::path dir = fresh_dir("ScreenGap", tag);
  RenderOptions o;
  o.width = kWidth;
  o.height = 160;
  o.extra = {"Declare=QMS=1", "File_Gamma=1.0"};
  if (antialias) o.extra.insert(o.extra.end(), {"+A0.0", "+AM1", "+R3", "-J"});  // 3 x 3 cones of a third
  const fs::path png = dir / "out.png";
  const RunResult r = render(config().patched, config().scene_dir / "lines_screen.pov", png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  const Image img = read_image(png);
  if (!img.valid()) {
    ADD_FAILURE() << tag << ": " << img.error;
    return 0.0;
  }
  std::vector<int> starts;
  bool before = false;
  for (int x = 150; x < img.width; ++x) {
    int y = 0;
    while (y < img.height && std::abs(img.intensity(x, y) - 128) < 40) ++y;  // the background
    bool ink = false;
    for (int k = 0; k < 4 && y + k < img.height; ++k) ink = ink || img.intensity(x, y + k) < 64;
    if (ink && !before) starts.push_back(x);
    before = ink;
  }
  std::vector<double> d;
  for (size_t i = 1; i < starts.size(); ++i) d.push_back(starts[i] - starts[i - 1]);
  EXPECT_GE(d.size(), 8u) << tag << ": too few dashes";
  if (d.empty()) return 0.0;
  std::sort(d.begin(), d.end());
  return d[d.size() / 2];
}

TEST(ScreenGap, LineDashesKeepTheirPixelsOctave) {
  // The line style's Q-map takes the whole pixel's footprint too: with +AM1
  // +R3 each supersample's cone is a third of the pixel, and without the
  // correction the dashes were two to three times as fine.
  const double plain = dash_period(false), supersampled = dash_period(true);
  EXPECT_GE(plain, 0.5 * 0.03 * kWidth) << "the dashes' period, no antialiasing";
  EXPECT_LE(plain, 2.0 * 0.03 * kWidth);
  EXPECT_GE(supersampled, 0.75 * plain) << "with +AM1 +R3: " << supersampled << " against " << plain;
  EXPECT_LE(supersampled, 1.33 * plain) << "with +AM1 +R3: " << supersampled << " against " << plain;
}

TEST(ScreenGap, WithoutItTheSpacingFollowsTheDepth) {
  const std::vector<double> s = spacings(0, 1);
  ASSERT_FALSE(s.empty());
  // far bands: lines below a pixel apart merge into grey (one long run or none); near: wide
  EXPECT_GT(s.back(), 1.5 * kTarget);
  EXPECT_TRUE(s.front() < kTarget / 2.0 || s.front() > 2.0 * kTarget) << s.front();
}

// ---- no swimming: a dolly toward the wall -------------------------------------------------
// bench/screen.py's render_swimming at a small size: the wall dolly of screen_wall.pov
// (0.04 a frame toward the wall), kSwimFrames frames of kWidth x kSwimHeight. Each wall pixel
// of frame t + 1 is paired with the point of frame t that shows the same wall point (the two
// cameras of the scene) and frame t is read there bilinearly. Ink is a linear value below 0.5
// (halfway between the hatch, rgb 0, and the paper, rgb 1); a pair counts when either side is
// ink, and it changed when one side is below 0.5 - kMargin and the other above 0.5 + kMargin
// (a line edge's sub-pixel motion and the bilinear reading of its 1-pixel ramp move a pixel
// by less). It fades when the wall point's lambda = log2(2 T f / g0) passes through a fade
// window [k + 0.375, k + 0.625] between the frames (qmap-reference.md section 5.9; f is the
// ray cone's width projected on the wall, along the set's gradient).
constexpr int kSwimHeight = 16, kSwimFrames = 8;
constexpr double kMargin = 0.15, kWallGap = 0.05;

struct Vec {
  double x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(Vec a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Frame t's (0-based) camera of screen_wall.pov.
struct WallCamera {
  int w, h;
  Vec o, d, r, u;
  WallCamera(int width, int height, int t) : w(width), h(height) {
    const double aspect = double(w) / h, tn = std::tan(M_PI / 6.0), yaw = std::atan(2.0 * tn / 3.0);
    const double k = aspect / (2.0 * tn);
    o = {0.04 * t, 0.0, 0.0};
    d = {std::sin(yaw) * k, 0.0, std::cos(yaw) * k};
    r = {std::cos(yaw) * aspect, 0.0, -std::sin(yaw) * aspect};
    u = {0.0, 1.0, 0.0};
  }
  Vec wall(double px, double py) const {  // the point of the wall x = 1 under pixel (px, py)
    const Vec ray = d + r * ((px + 0.5) / w - 0.5) + u * (0.5 - (py + 0.5) / h);
    return o + ray * ((1.0 - o.x) / ray.x);
  }
  void project(Vec p, double* px, double* py) const {
    const Vec v = p - o;
    const double along = dot(v, d) / dot(d, d);
    *px = (dot(v, r) / dot(r, r) / along + 0.5) * w - 0.5;
    *py = (0.5 - dot(v, u) / dot(u, u) / along) * h - 0.5;
  }
  // log2(2 T f / g0) at the wall point p, T = 0.02 w, for the Q-map scaled by `scale` along z.
  double lambda(Vec p, double scale) const {
    const Vec v = p - o;
    const Vec ray = v * (dot(d, d) / dot(v, d));
    const double rr = dot(ray, ray);
    double s2 = 0.0;
    for (const Vec e : {r * (1.0 / w), u * (1.0 / h)}) s2 += (dot(e, e) - dot(e, ray) * dot(e, ray) / rr) / rr;
    const double cone = std::sqrt(s2 / 2.0) * std::sqrt(dot(v, v));
    const double f = cone * std::sqrt(1.0 + (v.z / v.x) * (v.z / v.x)) / scale;
    return std::log2(2.0 * 0.02 * w * f / kWallGap);
  }
};

bool fading_between(double la, double lb) {
  const double lo = std::min(la, lb), hi = std::max(la, lb);
  return std::floor(hi - 0.375) >= std::ceil(lo - 0.625);
}

double value(const Image& img, int x, int y) { return img.at(x, y)[0] / 255.0; }
double bilinear(const Image& img, double x, double y) {
  const int i = int(x), j = int(y), i1 = std::min(i + 1, img.width - 1), j1 = std::min(j + 1, img.height - 1);
  const double fx = x - i, fy = y - j;
  return (1 - fy) * ((1 - fx) * value(img, i, j) + fx * value(img, i1, j)) +
         fy * ((1 - fx) * value(img, i, j1) + fx * value(img, i1, j1));
}

struct Swimming {
  long ink = 0, fading = 0, changed = 0, fading_changed = 0;
  double share_all() const { return ink ? double(changed) / ink : 0.0; }
  double share_not_fading() const { return ink ? double(changed - fading_changed) / ink : 0.0; }
  double fading_share() const { return ink ? double(fading) / ink : 0.0; }
};

// The dolly with screen_gap 0.02 (filter on); swim: the swimming control (Declare=Swim=1, the
// Q-map scaled along z by the camera's distance, 1 - 0.04 t, so that the lines stay put on the
// image and slide over the wall).
Swimming dolly_swimming(bool swim) {
  const std::string tag = swim ? "swim" : "stable";
  const fs::path dir = fresh_dir("ScreenGapDolly", tag);
  RenderOptions o;
  o.width = kWidth;
  o.height = kSwimHeight;
  o.extra = {"Declare=QMS=1", "Declare=QMF=1", "Declare=Swim=" + std::to_string(swim ? 1 : 0), "+KFI1",
             "+KFF" + std::to_string(kSwimFrames), "File_Gamma=1.0"};
  const fs::path scene = config().scene_dir / ".." / ".." / ".." / "bench" / "screen" / "scenes" / "screen_wall.pov";
  const RunResult r = render(config().patched, scene, dir / "frame.png", o);
  Swimming s;
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  std::vector<Image> frames;
  for (int f = 1; f <= kSwimFrames; ++f) {
    frames.push_back(read_image(dir / ("frame" + std::to_string(f) + ".png")));
    if (!frames.back().valid()) {
      ADD_FAILURE() << tag << ", frame " << f << ": " << frames.back().error;
      return s;
    }
  }
  const int x_first = kWidth / 6 + 4;
  for (int t = 0; t + 1 < kSwimFrames; ++t) {
    const WallCamera ca(kWidth, kSwimHeight, t), cb(kWidth, kSwimHeight, t + 1);
    const double sa = swim ? 1.0 - 0.04 * t : 1.0, sb = swim ? 1.0 - 0.04 * (t + 1) : 1.0;
    for (int y = 0; y < kSwimHeight; ++y) {
      for (int x = x_first; x < kWidth; ++x) {
        const Vec p = cb.wall(x, y);
        double ax, ay;
        ca.project(p, &ax, &ay);
        if (ax < x_first || ax > kWidth - 1 || ay < 0 || ay > kSwimHeight - 1) continue;
        const double vb = value(frames[t + 1], x, y), va = bilinear(frames[t], ax, ay);
        if (!(vb < 0.5 || va < 0.5)) continue;
        const bool fade = fading_between(ca.lambda(p, sa), cb.lambda(p, sb));
        const bool changed = std::min(va, vb) < 0.5 - kMargin && std::max(va, vb) > 0.5 + kMargin;
        ++s.ink;
        s.fading += fade;
        s.changed += changed;
        s.fading_changed += changed && fade;
      }
    }
  }
  return s;
}

TEST(ScreenGap, DollyInkChangesOnlyWhereTheOctaveFades) {
  // bench/results/screen.md (640 x 240, 16 frames): none of the ink pixels change outside a
  // fading octave (1.0% inside one); the swimming control changes 43% outside one.
  const Swimming stable = dolly_swimming(false), swim = dolly_swimming(true);
  std::printf("screen_gap dolly: ink %ld, fading %.3f, share_all %.5f, share_not_fading %.5f; swimming control: "
              "share_all %.3f, share_not_fading %.3f\n", stable.ink, stable.fading_share(), stable.share_all(),
              stable.share_not_fading(), swim.share_all(), swim.share_not_fading());
  ASSERT_GT(stable.ink, 10000);
  // the fade windows hold some of the ink, not all of it, and some of it changes there
  EXPECT_GT(stable.fading_share(), 0.1);
  EXPECT_LT(stable.fading_share(), 0.6);
  EXPECT_GT(stable.fading_changed, 0);
  EXPECT_LT(stable.share_not_fading(), 0.01)
      << "ink " << stable.ink << ", changed " << stable.changed << ", of them fading " << stable.fading_changed;
  // the measure sees swimming: lines held on the image slide over the wall
  EXPECT_GT(swim.share_not_fading(), 0.2) << "ink " << swim.ink << ", changed " << swim.changed;
}

}  // namespace
}  // namespace qmap_test
