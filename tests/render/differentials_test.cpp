// File: tests/render/differentials_test.cpp
// Ray differentials through refraction (issue 29, pov_patch/trace-ray-cones.patch), measured
// on scenes/lens.pov: a glass ball in front of a white wall.
//
// Footprint: the footprint the Q-map hook sees on the wall behind the ball, read from a render
// with libqmap's test hook QMAP_TEST_FOOTPRINT (docs/qmap-reference.md, "Limits": each Q-map's
// colour becomes its footprint times the variable's value; 16-bit PNG, File_Gamma 1), against
// the finite differences of neighbouring camera rays' hit points, traced here through the ball
// (Snell's law, as POV-Ray refracts) to the wall: the RMS over the right and lower neighbours
// of the offset between the hits, across the centre ray's direction there (what
// Ray::ConeWidthAt measures). Within 15% for ior 1.3 and 1.5 (the cone's fixed spread, as
// before the differentials, is off by 40% to 10 times there), and for the ball as a convex
// mirror, which shows a second wall behind the camera (reflection).
//
// Lines: the wall's boundary line (x = 0, through the middle of the ball) seen through the
// ball is as wide on the image as the same line seen directly above the ball (lines are a
// fraction of the image's width), within 30%: its width on the wall, over the lens's local
// magnification (image pixels per wall unit, from the traced rays), is the direct line's.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int kW = 320, kH = 240;
constexpr double kWall = 4.0;    // the wall's front, z = 4

struct V {
  double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V unit(V a) { return a * (1.0 / std::sqrt(dot(a, a))); }

// scenes/lens.pov's camera: at <0, 0, -6>, angle 30, right = aspect x, up = y.
V camera_ray(double px, double py) {  // through pixel (px, py), (0, 0) the top left pixel's centre
  const double aspect = double(kW) / kH, len = 0.5 * aspect / std::tan(M_PI / 12.0);
  return unit(V{aspect * ((px + 0.5) / kW - 0.5), 0.5 - (py + 0.5) / kH, len});
}
const V kEye{0, 0, -6};

// The unit sphere's hit along p + t d: the near one (entering) or the far one (leaving).
bool sphere(V p, V d, bool far, double* t) {
  const double b = dot(p, d), c = dot(p, p) - 1.0, disc = b * b - c;
  if (disc < 0) return false;
  *t = far ? -b + std::sqrt(disc) : -b - std::sqrt(disc);
  return *t > 1e-9;
}
// POV-Ray's refraction (trace.cpp, TraceRefractionRay): eta the ratio of iors, n the normal.
bool refract(V d, V n, double eta, V* out) {
  double c = -dot(d, n);
  if (c < 0) n = n * -1.0, c = -c;
  const double k = 1.0 + eta * eta * (c * c - 1.0);
  if (k < 0) return false;
  *out = unit(d * eta + n * (eta * c - std::sqrt(k)));
  return true;
}

struct Hit {
  bool ok = false, lens = false;
  V p, d;  // the wall point and the direction of the ray that hits it
};
// ior 0: the ball is a mirror, and the rays it reflects go on to the wall at z = -8.
constexpr double kMirror = 0.0, kBackWall = -8.0;
Hit trace(double px, double py, double ior, bool lens) {
  Hit h;
  V p = kEye, d = camera_ray(px, py);
  double t;
  if (lens && ior == kMirror && sphere(p, d, false, &t)) {
    p = p + d * t;
    d = unit(d - p * (2.0 * dot(d, p)));
    if (d.z >= 0) return h;
    h.p = p + d * ((kBackWall - p.z) / d.z);
    h.d = d;
    h.ok = h.lens = true;
    return h;
  }
  if (lens && sphere(p, d, false, &t)) {
    p = p + d * t;
    if (!refract(d, p, 1.0 / ior, &d) || !sphere(p, d, true, &t)) return h;
    p = p + d * t;
    if (!refract(d, p, ior, &d)) return h;
    h.lens = true;
  }
  if (d.z <= 0) return h;
  h.p = p + d * ((kWall - p.z) / d.z);
  h.d = d;
  h.ok = true;
  return h;
}
// The finite differences' footprint at pixel (px, py): RMS over the right and lower neighbours
// of the hits' offset across the centre ray's direction; 0 when a ray misses the wall.
double fd_footprint(int px, int py, double ior, bool* through_lens) {
  const Hit c = trace(px, py, ior, true), a = trace(px + 1, py, ior, true), b = trace(px, py + 1, ior, true);
  *through_lens = c.lens && a.lens && b.lens;
  if (!c.ok || !a.ok || !b.ok) return 0.0;
  double w2 = 0.0;
  for (const Hit* q : {&a, &b}) {
    const V v = q->p - c.p;
    w2 += dot(v, v) - dot(v, c.d) * dot(v, c.d);
  }
  return std::sqrt(w2 / 2.0);
}
// What the cone's fixed spread gave: the camera's spread (the RMS pixel angle) times the path
// length to the wall.
double cone_footprint(int px, int py, double ior) {
  const V d = camera_ray(px, py), r = camera_ray(px + 1, py), u = camera_ray(px, py + 1);
  const double s = std::sqrt((std::pow(std::acos(std::min(1.0, dot(d, r))), 2) +
                              std::pow(std::acos(std::min(1.0, dot(d, u))), 2)) / 2.0);
  V p = kEye, dir = d;
  double len = 0.0, t;
  if (ior == kMirror && sphere(p, dir, false, &t)) {
    p = p + dir * t, len += t;
    dir = unit(dir - p * (2.0 * dot(dir, p)));
    return s * (len + (kBackWall - p.z) / dir.z);
  }
  if (sphere(p, dir, false, &t)) {
    p = p + dir * t, len += t;
    refract(dir, p, 1.0 / ior, &dir);
    sphere(p, dir, true, &t);
    p = p + dir * t, len += t;
    refract(dir, p, ior, &dir);
  }
  len += (kWall - p.z) / dir.z;
  return s * len;
}

// The ball's disc on the image: centre (kW / 2, kH / 2), radius in pixels.
double lens_radius() {
  const double aspect = double(kW) / kH, len = 0.5 * aspect / std::tan(M_PI / 12.0);
  return std::tan(std::asin(1.0 / 6.0)) * len / aspect * kW;
}

struct Float {
  int width = 0, height = 0, channels = 0;
  std::vector<float> data;
  std::string error;
  float at(int x, int y, int c) const { return data[(size_t(y) * width + x) * channels + c]; }
};
Float read_float(const fs::path& file) {
  Float img;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    img.error = "cannot open " + file.string();
    return img;
  }
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width, img.height = spec.height, img.channels = spec.nchannels;
  img.data.resize(size_t(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.data.data())) img.error = "cannot read " + file.string();
  return img;
}

// The povray-qmap to measure (QMAP_POVRAY, or QMAP_DIFFERENTIALS_POVRAY for a mutant build).
fs::path binary() {
  const char* v = std::getenv("QMAP_DIFFERENTIALS_POVRAY");
  return v && *v ? fs::path(v) : config().patched;
}

// The footprint the hook sees, per pixel (scale * footprint in red), for ior `ior`.
Float render_footprints(double ior, const std::string& tag, double scale) {
  const fs::path dir = fresh_dir("RayDifferentials", tag);
  RenderOptions o;
  o.width = kW, o.height = kH;
  o.extra = {"Declare=Ior=" + std::to_string(ior), "File_Gamma=1.0", "+FN16"};
  if (ior == kMirror) o.extra.push_back("Declare=Mirror=1");
  const fs::path png = dir / "footprint.png";
  ::setenv("QMAP_TEST_FOOTPRINT", std::to_string(scale).c_str(), 1);
  const RunResult r = render(binary(), config().scene_dir / "lens.pov", png, o);
  ::unsetenv("QMAP_TEST_FOOTPRINT");
  EXPECT_TRUE(r.ok()) << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  Float img = read_float(png);
  EXPECT_TRUE(img.error.empty()) << img.error;
  return img;
}

// scale: QMAP_TEST_FOOTPRINT's, so that the footprints seen stay below 1 / scale.
void expect_footprints_follow_the_lens(double ior, const std::string& tag, double scale, double reach) {
  const Float img = render_footprints(ior, tag, scale);
  if (!img.error.empty() || img.width != kW || img.height != kH) return;
  const double rho = lens_radius();
  std::vector<double> ratio, cone_ratio;
  double worst = 0.0;
  int wx = -1, wy = -1;
  for (int y = 4; y < kH - 4; y += 6)
    for (int x = 4; x < kW - 4; x += 6) {
      const double r = std::hypot(x + 0.5 - kW / 2.0, y + 0.5 - kH / 2.0);
      bool lens = false;
      const double fd = fd_footprint(x, y, ior, &lens);
      const double seen = img.at(x, y, 0) / scale;
      if (fd <= 0.0 || seen <= 0.0 || img.at(x, y, 0) > 0.999) continue;
      if (r > rho + 2) {  // the wall seen directly: the camera's cone, as before
        EXPECT_NEAR(seen / fd, 1.0, 0.02) << "direct view at (" << x << ", " << y << ")";
        continue;
      }
      if (!lens || r > reach * rho) continue;  // behind the ball (or in the mirror), away from its rim
      ratio.push_back(seen / fd);
      cone_ratio.push_back(cone_footprint(x, y, ior) / fd);
      if (std::fabs(seen / fd - 1.0) > worst) worst = std::fabs(seen / fd - 1.0), wx = x, wy = y;
    }
  ASSERT_GT(ratio.size(), 100u) << "too few points behind the ball";
  std::vector<double> s = ratio, c = cone_ratio;
  std::sort(s.begin(), s.end());
  std::sort(c.begin(), c.end());
  std::printf("[ ior %.2f%s ] %zu points behind the ball: hook / finite differences median %.4f, range %.4f .. %.4f "
              "(worst at %d, %d); the cone's fixed spread would give median %.3f, range %.3f .. %.3f\n",
              ior, ior == kMirror ? ", the mirror ball" : "", s.size(), s[s.size() / 2], s.front(), s.back(), wx, wy, c[c.size() / 2], c.front(), c.back());
  for (size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(s[i], 1.0, 0.15) << "ior " << ior << ": " << i << "th of " << s.size();
}

TEST(RayDifferentials, FootprintBehindGlassIor13) { expect_footprints_follow_the_lens(1.3, "ior13", 25.0, 0.8); }
TEST(RayDifferentials, FootprintBehindGlassIor15) { expect_footprints_follow_the_lens(1.5, "ior15", 25.0, 0.8); }
// The ball as a convex mirror: the wall behind the camera seen in it, within 60% of its radius
// (beyond, the reflected rays graze the ball and leave the back wall).
TEST(RayDifferentials, FootprintInAMirrorBall) { expect_footprints_follow_the_lens(kMirror, "mirror", 1.0, 0.6); }

// ---- the line through the lens -----------------------------------------------------------

// The boundary line's width in pixels on row y: the ink (1 - red) summed over the columns
// within 40 of the middle.
double line_width(const Image& img, int y) {
  double ink = 0.0;
  for (int x = kW / 2 - 40; x < kW / 2 + 40; ++x) ink += 1.0 - img.at(x, y)[0] / 255.0;
  return ink;
}

// The lens's local magnification across the line (image pixels per wall unit along x) at
// pixel (kW / 2, y): from the traced rays one pixel to either side.
double magnification(int y, double ior) {
  const Hit a = trace(kW / 2 - 1, y, ior, true), b = trace(kW / 2, y, ior, true);
  return 1.0 / std::fabs(b.p.x - a.p.x);
}

void expect_line_width_through_the_lens(double ior, const std::string& tag) {
  const fs::path dir = fresh_dir("RayDifferentials", tag);
  RenderOptions o;
  o.width = kW, o.height = kH;
  o.extra = {"Declare=Ior=" + std::to_string(ior), "Declare=Lines=1", "Declare=Width=0.02", "File_Gamma=1.0"};
  const fs::path png = dir / "lines.png";
  const RunResult r = render(binary(), config().scene_dir / "lens.pov", png, o);
  ASSERT_TRUE(r.ok()) << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  const Image img = read_image(png);
  ASSERT_TRUE(img.valid()) << img.error;
  const double rho = lens_radius();
  // Directly: the rows above and below the ball (4 to 12 pixels from the image's edge).
  std::vector<double> direct, lens, world;
  for (int y : {4, 6, 8, 10, 12, kH - 13, kH - 11, kH - 9, kH - 7, kH - 5}) direct.push_back(line_width(img, y));
  // Through the ball: the rows within a fifth of its radius of its middle row.
  double m_sum = 0.0;
  for (int y = int(kH / 2 - 0.2 * rho); y <= int(kH / 2 + 0.2 * rho); ++y) {
    const double w = line_width(img, y), m = magnification(y, ior);
    lens.push_back(w);
    world.push_back(w / m);
    m_sum += m;
  }
  std::sort(direct.begin(), direct.end());
  std::sort(lens.begin(), lens.end());
  std::sort(world.begin(), world.end());
  const double wd = direct[direct.size() / 2], wl = lens[lens.size() / 2], m = m_sum / lens.size();
  const double m_direct = magnification(6, ior);
  std::printf("[ ior %.2f ] the line directly: %.2f px (%.5f on the wall, %.1f px a unit); through the ball: %.2f px "
              "(%.5f on the wall; the lens's magnification %.1f px a unit predicts %.2f px from the direct line's "
              "width %.5f seen there); ratio %.3f\n",
              ior, wd, wd / m_direct, m_direct, wl, world[world.size() / 2], m, wd, wd / m, wl / wd);
  EXPECT_GT(wd, 0.02 * kW * 0.7) << "the line seen directly is not 6.4 px wide";
  EXPECT_LT(wd, 0.02 * kW * 1.3) << "the line seen directly is not 6.4 px wide";
  EXPECT_NEAR(wl / wd, 1.0, 0.3) << "the line seen through the ball (" << wl << " px) against directly (" << wd
                                 << " px); in " << dir;
}

TEST(RayDifferentials, LineThroughGlassIor13) { expect_line_width_through_the_lens(1.3, "lines13"); }
TEST(RayDifferentials, LineThroughGlassIor15) { expect_line_width_through_the_lens(1.5, "lines15"); }

}  // namespace
}  // namespace qmap_test
