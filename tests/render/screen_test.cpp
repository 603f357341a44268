// File: tests/render/screen_test.cpp
// Screen-stable marks (`screen_gap`, qmap-reference.md section 5.9) through the renderer.
// With screen_foreshortening off, bench/screen's receding wall, hatched with lines across its
// slant, keeps its line spacing near the target (a fraction of the image width, so the parser
// must hand the Q-map the image width) from the far end to the near one, with filter on and
// with filter off (the option needs the ray cones even then); without the option the spacing
// follows the depth. In a dolly toward the wall, a wall point's ink does not change from frame
// to frame except where its octave fades (no swimming), measured on the frames as
// bench/screen.py does. With screen_foreshortening on (the default), bench/screen's receding
// plane keeps the spacing of its lines along the depth near the target from near to far, its
// tone stays the object-space Q-map's, and the rows below the horizon stay as still as the
// object-space Q-map's in bench/aa's dolly (its flicker measure).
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

// bench/screen's scene `name` rendered with `o` into a fresh folder <group>/<tag>: its first
// frame, or with frames > 1 the frames 1 .. frames of its dolly (+KFI1 +KFFn), in order.
std::vector<Image> render_frames(const std::string& name, const std::string& group, const std::string& tag,
                                 RenderOptions o, int frames = 1) {
  const fs::path dir = fresh_dir(group, tag);
  if (frames > 1) o.extra.insert(o.extra.end(), {"+KFI1", "+KFF" + std::to_string(frames)});
  const fs::path scene = config().scene_dir / ".." / ".." / ".." / "bench" / "screen" / "scenes" / name;
  const RunResult r = render(config().patched, scene, dir / "frame.png", o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  if (frames == 1) return {read_image(dir / "frame.png")};
  std::vector<Image> all;
  for (int f = 1; f <= frames; ++f) all.push_back(read_image(dir / ("frame" + std::to_string(f) + ".png")));
  return all;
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

// A perspective camera of a w x h image as POV-Ray's CreateCameraRay makes its rays: at o,
// direction d, right r, up u.
struct Camera {
  int w, h;
  Vec o, d, r, u;
  Vec ray(double px, double py) const {  // through pixel (px, py), (0, 0) the top left pixel's centre
    return d + r * ((px + 0.5) / w - 0.5) + u * (0.5 - (py + 0.5) / h);
  }
  void project(Vec p, double* px, double* py) const {  // where the camera sees the point p
    const Vec v = p - o;
    const double along = dot(v, d) / dot(d, d);
    *px = (dot(v, r) / dot(r, r) / along + 0.5) * w - 0.5;
    *py = (0.5 - dot(v, u) / dot(u, u) / along) * h - 0.5;
  }
  // The ray cone's width at the point p (pov_patch/trace-ray-cones.patch: the RMS over the right
  // and up pixel steps of the angle to the ray, times the distance).
  double cone(Vec p) const {
    const Vec v = p - o;
    const Vec ray = v * (dot(d, d) / dot(v, d));
    const double rr = dot(ray, ray);
    double s2 = 0.0;
    for (const Vec e : {r * (1.0 / w), u * (1.0 / h)}) s2 += (dot(e, e) - dot(e, ray) * dot(e, ray) / rr) / rr;
    return std::sqrt(s2 / 2.0) * std::sqrt(dot(v, v));
  }
};

// Frame t's (0-based) camera of screen_wall.pov.
struct WallCamera : Camera {
  WallCamera(int width, int height, int t) {
    w = width, h = height;
    const double aspect = double(w) / h, tn = std::tan(M_PI / 6.0), yaw = std::atan(2.0 * tn / 3.0);
    const double k = aspect / (2.0 * tn);
    o = {0.04 * t, 0.0, 0.0};
    d = {std::sin(yaw) * k, 0.0, std::cos(yaw) * k};
    r = {std::cos(yaw) * aspect, 0.0, -std::sin(yaw) * aspect};
    u = {0.0, 1.0, 0.0};
  }
  Vec point(double px, double py) const {  // the point of the wall x = 1 under pixel (px, py)
    const Vec v = ray(px, py);
    return o + v * ((1.0 - o.x) / v.x);
  }
  // log2(2 T f / g0) at the wall point p, T = 0.02 w, for the Q-map scaled by `scale` along z.
  double lambda(Vec p, double scale) const {
    const Vec v = p - o;
    const double f = cone(p) * std::sqrt(1.0 + (v.z / v.x) * (v.z / v.x)) / scale;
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

// Ink is a linear value below 0.5; a pair changed when one side is below 0.5 - kMargin and
// the other above 0.5 + kMargin.
bool changed_ink(double va, double vb) { return std::min(va, vb) < 0.5 - kMargin && std::max(va, vb) > 0.5 + kMargin; }

// Each pixel (x, y) of frames[t + 1] from column x0 and row y0 on, followed to the place where
// frames[t] shows the same surface point (cb's point under it, projected by ca), when that lies
// in the same region: visit(p, va, vb) with frames[t] read there bilinearly and frames[t + 1]'s
// value, for the pairs of which either side is ink.
template <class Cam, class Visit>
void follow_ink(const std::vector<Image>& frames, int t, const Cam& ca, const Cam& cb, int x0, int y0, Visit visit) {
  const int w = ca.w, h = ca.h;
  for (int y = y0; y < h; ++y) {
    for (int x = x0; x < w; ++x) {
      const Vec p = cb.point(x, y);
      double ax, ay;
      ca.project(p, &ax, &ay);
      if (ax < x0 || ax > w - 1 || ay < y0 || ay > h - 1) continue;
      const double vb = value(frames[t + 1], x, y), va = bilinear(frames[t], ax, ay);
      if (vb < 0.5 || va < 0.5) visit(p, va, vb);
    }
  }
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
  RenderOptions o;
  o.width = kWidth;
  o.height = kSwimHeight;
  o.extra = {"Declare=QMS=1", "Declare=QMF=1", "Declare=Swim=" + std::to_string(swim ? 1 : 0), "File_Gamma=1.0"};
  const std::vector<Image> frames = render_frames("screen_wall.pov", "ScreenGapDolly", tag, o, kSwimFrames);
  Swimming s;
  for (int f = 0; f < kSwimFrames; ++f) {
    if (!frames[f].valid()) {
      ADD_FAILURE() << tag << ", frame " << f + 1 << ": " << frames[f].error;
      return s;
    }
  }
  const int x_first = kWidth / 6 + 4;
  for (int t = 0; t + 1 < kSwimFrames; ++t) {
    const WallCamera ca(kWidth, kSwimHeight, t), cb(kWidth, kSwimHeight, t + 1);
    const double sa = swim ? 1.0 - 0.04 * t : 1.0, sb = swim ? 1.0 - 0.04 * (t + 1) : 1.0;
    follow_ink(frames, t, ca, cb, x_first, 0, [&](Vec p, double va, double vb) {
      const bool fade = fading_between(ca.lambda(p, sa), cb.lambda(p, sb));
      const bool changed = changed_ink(va, vb);
      ++s.ink;
      s.fading += fade;
      s.changed += changed;
      s.fading_changed += changed && fade;
    });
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

// ---- screen_foreshortening on (the default): bench/screen's receding plane ----------------
// screen_plane_dolly.pov: the ground plane below a horizon on row H/3, one image row one
// depth (about 554 / r units at r rows below it at 640 x 240), the camera dollying 0.24 a
// frame along z.
constexpr int kPlaneWidth = 640, kPlaneHeight = 240;

// The frames of the plane's dolly (one: the first alone, frame.png).
std::vector<Image> render_plane(const std::string& tag, const std::vector<std::string>& declares, int frames = 1,
                                int width = kPlaneWidth, int height = kPlaneHeight) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.extra = declares;
  return render_frames("screen_plane_dolly.pov", "ScreenGapPlane", tag, o, frames);
}

// The bands of rows, r rows below the horizon: [3, 6), [6, 12), ... [96, 160).
std::vector<std::pair<int, int>> plane_bands() {
  std::vector<std::pair<int, int>> b;
  for (int r = 3; r < 96; r *= 2) b.push_back({r, r * 2});
  b.push_back({96, 160});
  return b;
}

TEST(ScreenGap, ForeshorteningPlaneKeepsTheSpacingAlongTheDepth) {
  // The lines along z alone (Sets=1), black on white: per band of rows, the median distance
  // between the centres of consecutive ink runs along each row, within 2x of the target
  // from 3 rows below the horizon (about 185 units away) to 160 (3.5 units): 50x in depth.
  // Without the option the spacing follows the depth: 6 pixels near, 2 at rows 24..48, and
  // farther the lines merge into grey (no runs).
  for (int screen : {1, 0}) {
    const Image img = render_plane("spacing" + std::to_string(screen),
                                   {"Declare=QMS=" + std::to_string(screen), "Declare=Sets=1", "Declare=Ink=1",
                                    "File_Gamma=1.0"})[0];
    ASSERT_TRUE(img.valid()) << img.error;
    const int horizon = kPlaneHeight / 3;
    std::vector<double> medians;
    for (const auto& band : plane_bands()) {
      std::vector<double> d;
      for (int y = horizon + band.first; y < horizon + band.second && y < kPlaneHeight; ++y) {
        double last = -1.0;
        int start = -1;
        for (int x = 0; x < kPlaneWidth; ++x) {
          const bool ink = img.intensity(x, y) < 128;
          if (ink && start < 0) start = x;
          if (!ink && start >= 0) {
            const double c = 0.5 * (start + x - 1);
            if (last >= 0.0) d.push_back(c - last);
            last = c, start = -1;
          }
        }
      }
      std::sort(d.begin(), d.end());
      medians.push_back(d.empty() ? 1e9 : d[d.size() / 2]);
    }
    for (size_t i = 0; i < medians.size(); ++i) {
      std::printf("screen_gap %s: rows %d..%d below the horizon: spacing %.1f pixels\n", screen ? "on" : "off",
                  plane_bands()[i].first, plane_bands()[i].second, medians[i]);
      if (screen) {
        EXPECT_GE(medians[i], kTarget / 2.0) << "band " << i;
        EXPECT_LE(medians[i], kTarget * 2.0) << "band " << i;
      }
    }
    if (!screen) {  // without the option the spacing follows the depth, and far away the lines merge
      EXPECT_GE(medians.back(), 2.5 * medians[3]);
      EXPECT_TRUE(medians[0] < kTarget / 2.0 || medians[0] > 2.0 * kTarget) << medians[0];
    }
  }
}

TEST(ScreenGap, ForeshorteningPlaneKeepsTheTone) {
  // The cross-hatch in black and white, linear output: the mean ink (1 - value) per band of
  // rows within 0.05 of the object-space Q-map's (filter on in both).
  const Image object = render_plane("tone0", {"Declare=QMS=0", "Declare=Ink=1", "File_Gamma=1.0"})[0];
  const Image screen = render_plane("tone1", {"Declare=QMS=1", "Declare=Ink=1", "File_Gamma=1.0"})[0];
  ASSERT_TRUE(object.valid() && screen.valid());
  const int horizon = kPlaneHeight / 3;
  for (const auto& band : plane_bands()) {
    double a = 0.0, b = 0.0;
    long n = 0;
    for (int y = horizon + band.first; y < horizon + band.second && y < kPlaneHeight; ++y)
      for (int x = 0; x < kPlaneWidth; ++x, ++n) a += 1.0 - value(object, x, y), b += 1.0 - value(screen, x, y);
    std::printf("rows %d..%d: ink object %.3f, screen_gap %.3f\n", band.first, band.second, a / n, b / n);
    EXPECT_NEAR(b / n, a / n, 0.05) << "rows " << band.first << ".." << band.second << " below the horizon";
  }
}

// bench/aa.sh's flicker: the mean over consecutive frame pairs of the mean absolute
// difference (RGB, 0..1) over its static region, the rows from just below the horizon to
// 0.08 H below it (bench/aa.py's regions).
double static_flicker(const std::string& tag, const std::vector<std::string>& declares) {
  const int w = 320, h = 240, frames = 4;
  const std::vector<Image> all = render_plane(tag, declares, frames, w, h);
  const int top = (h + 2) / 3 + 1, end = int(std::floor(h / 3.0 + 0.08 * h));
  double sum = 0.0;
  for (int t = 0; t + 1 < frames; ++t) {
    EXPECT_TRUE(all[t].valid() && all[t + 1].valid()) << tag << " frame " << t + 1;
    if (!all[t].valid() || !all[t + 1].valid()) return 1.0;
    double d = 0.0;
    for (int y = top; y < end; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) d += std::abs(all[t].at(x, y)[c] - all[t + 1].at(x, y)[c]) / 255.0;
    sum += d / (3.0 * w * (end - top));
  }
  return sum / (frames - 1);
}

// bench/screen.py's render_swimming_plane at a small size: the plane's dolly (0.24 a frame
// along z), the cross-hatch in black and white, linear output. Each plane pixel of frame t + 1
// (from 2 rows below the horizon) is paired with the point of frame t that shows the same
// plane point, read bilinearly; ink, changed and the margin as on the wall. A pair is in a
// fading octave when lambda = log2(2 T W / g0) (W the ray cone's width at the point: both
// sets lie in the plane) passes a fade window, and in the clamp when, not fading, some set's
// beta(q) differs, q = T / |H|, |H| = sqrt(1 + (v_k / v_y)^2) for the set of normal k.
struct PlaneCamera : Camera {
  PlaneCamera(int width, int height, int t) {
    w = width, h = height;
    const double aspect = double(w) / h, thv = std::tan(M_PI / 6.0) / aspect, tilt = std::atan(thv / 3.0);
    o = {0.0, 1.0, 0.24 * t};
    d = {0.0, -std::sin(tilt) / (2.0 * thv), std::cos(tilt) / (2.0 * thv)};
    r = {aspect, 0.0, 0.0};
    u = {0.0, std::cos(tilt), std::sin(tilt)};
  }
  Vec point(double px, double py) const {  // the plane point under pixel (px, py), below the horizon
    const Vec v = ray(px, py);
    return o + v * (-o.y / v.y);
  }
  double lambda(Vec p) const { return std::log2(2.0 * 0.02 * w * cone(p) / kWallGap); }
  double beta(Vec p, bool alongX) const {  // qmap::screenContrast(q)
    const Vec v = p - o;
    const double k = (alongX ? v.x : v.z) / v.y, q = 0.02 * w / std::sqrt(1.0 + k * k);
    if (q >= 4.0) return 1.0;
    if (q <= 2.0) return 0.0;
    const double t = (q - 2.0) / 2.0;
    return t * t * (3.0 - 2.0 * t);
  }
};

struct PlaneSwimming {
  long ink = 0, fading = 0, clamp = 0, changed = 0, excused = 0;
  double share_all() const { return ink ? double(changed) / ink : 0.0; }
  double share_not_fading() const { return ink ? double(changed - excused) / ink : 0.0; }
};

PlaneSwimming plane_swimming(bool swim) {
  const int w = 640, h = 240, frames = 8;
  const std::vector<Image> all = render_plane(
      swim ? "swim" : "stable",
      {"Declare=QMS=1", "Declare=Ink=1", "File_Gamma=1.0", "Declare=Swim=" + std::to_string(swim ? 1 : 0)}, frames, w, h);
  PlaneSwimming s;
  for (const Image& i : all)
    if (!i.valid()) {
      ADD_FAILURE() << i.error;
      return s;
    }
  const int top = (h + 2) / 3 + 2;
  for (int t = 0; t + 1 < frames; ++t) {
    const PlaneCamera ca(w, h, t), cb(w, h, t + 1);
    follow_ink(all, t, ca, cb, 0, top, [&](Vec p, double va, double vb) {
      const bool fade = fading_between(ca.lambda(p), cb.lambda(p));
      const bool clamp = !fade && (ca.beta(p, true) != cb.beta(p, true) || ca.beta(p, false) != cb.beta(p, false));
      const bool changed = changed_ink(va, vb);
      ++s.ink;
      s.fading += fade;
      s.clamp += clamp;
      s.changed += changed;
      s.excused += changed && (fade || clamp);
    });
  }
  return s;
}

TEST(ScreenGap, ForeshorteningPlaneDollyInkChangesOnlyWhereItFades) {
  // 640 x 240, 8 frames (bench/results/screen.md, 16 frames: the same): 0.007% of the ink
  // pixels change, none outside a fading octave or the clamp; the swimming control (the
  // Q-map moving with the camera along z and as far along x: lines that slide over the plane)
  // changes far more.
  const PlaneSwimming stable = plane_swimming(false), swim = plane_swimming(true);
  std::printf("plane dolly: ink %ld, fading %ld, clamp %ld, share_all %.5f, share_not_fading %.5f; swimming control: "
              "share_all %.3f, share_not_fading %.3f\n", stable.ink, stable.fading, stable.clamp, stable.share_all(),
              stable.share_not_fading(), swim.share_all(), swim.share_not_fading());
  ASSERT_GT(stable.ink, 10000);
  EXPECT_GT(stable.fading, 0);
  EXPECT_GT(stable.clamp, 0);
  EXPECT_LT(stable.share_not_fading(), 0.01) << "ink " << stable.ink << ", changed " << stable.changed;
  // the measure sees swimming: 37% of the control's ink pixels change, 7% outside the windows
  EXPECT_GT(swim.share_not_fading(), 0.04) << "ink " << swim.ink << ", changed " << swim.changed;
}

TEST(ScreenGap, ForeshorteningKeepsTheRowsBelowTheHorizonStill) {
  // bench/results/screen.md at 640 x 480: 0.0000 against the object-space Q-map's 0.0014.
  // With screen_foreshortening off the lines across the view keep the target spacing up to
  // the horizon and move with the plane: that flickers by this measure (0.017 there).
  const double object = static_flicker("flicker0", {"Declare=QMS=0"});
  const double screen = static_flicker("flicker1", {"Declare=QMS=1"});
  const double off = static_flicker("flicker2", {"Declare=QMS=1", "Declare=QMSF=0"});
  std::printf("static region flicker: object %.5f, screen_gap %.5f, screen_foreshortening off %.5f\n", object, screen,
              off);
  EXPECT_LE(screen, object);
  EXPECT_GT(off, 4.0 * object);  // the measure sees lines that move
}

}  // namespace
}  // namespace qmap_test
