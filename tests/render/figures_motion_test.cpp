// File: tests/render/figures_motion_test.cpp
// More figure scenes as pictures (see figures_test.cpp for the conventions): Fig. 3's face
// (stubble that stays on a turning head, hair that straightens with the light), Fig. 14's
// falling bottle (highlight marks attached to the bottle) and marble Venus (ink and paper
// swapping between dark and light), and the mesh scenes rendered from any folder without +L.
//
// Coherence between frames is measured as in coherence_test.cpp, by following surface
// points: a variant of each scene paints its moving object with its own object coordinates
// (one 8-bit channel per axis), and a pixel of one frame is paired with the pixel of the
// other frame that shows the same object point (nearest in object coordinates, within a
// pixel). Marks fixed to the object have the same ink at both pixels of a pair; marks in
// world space do not.
//
// Mutation checks (on a copy of the scenes, QMAP_FIGURE_SCENE_DIR pointing at it): see the
// comment of each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <tuple>

#include "figure_render.h"
#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

// The mesh scenes need the meshes that the superbuild makes (scenes/CMakeLists.txt); this
// directory configured on its own has none.
bool have_scene_meshes() { return !std::string(QMAP_SCENE_MESH_DIR_DEFAULT).empty(); }

// ---- following surface points between two frames ------------------------------------------
// A coordinate render (16-bit PNG, read as floats): r, g, b = (X - lo) / (hi - lo) per axis;
// black is no object.
using Coordinates = FloatImage;

Coordinates read_coordinates(const fs::path& file) {
  Coordinates c = read_float_image(file);
  if (c.valid() && (c.channels < 3 || c.format != "uint16"))
    c.error = "cannot read " + file.string() + " as 16-bit RGB: " + std::to_string(c.channels) + " channels of " +
              c.format;
  return c;
}

struct CoordinateCode {
  std::array<double, 3> lo, hi;
  bool decode(const Coordinates& img, int x, int y, std::array<double, 3>& X) const {
    const float* p = &img.data[(size_t(y) * img.width + x) * img.channels];
    if (p[0] == 0 && p[1] == 0 && p[2] == 0) return false;
    for (int c = 0; c < 3; ++c) X[c] = lo[c] + (hi[c] - lo[c]) * p[c];
    return true;
  }
};

// Renders a coordinate variant as a 16-bit PNG.
Coordinates render_coordinates(const std::string& stem, const fs::path& dir, const std::string& tag,
                               int width, int height, const std::vector<std::string>& more) {
  std::vector<std::string> extra = more;
  extra.push_back("+FN16");
  render_figure(stem, dir, tag, width, height, extra);
  Coordinates c = read_coordinates(dir / (tag + ".png"));
  EXPECT_TRUE(c.valid()) << c.error;
  return c;
}

// A pixel (bx, by) of frame B and the point (ax, ay) of frame A, in pixels (0.5 is the centre
// of pixel 0), that shows the same object point.
struct Pair { double ax, ay; int bx, by; };

// Pairs each pixel of frame B for which `want_b` holds with the point of frame A that shows
// the same object point: the pixel of A (among those for which `want_a` holds) whose object
// point is nearest, if nearer than `tolerance` (object units), moved by the sub-pixel offset
// that the coordinates of its neighbours give (least squares on the local derivative).
template <class WantA, class WantB>
std::vector<Pair> follow_points(const Coordinates& coords_a, const Coordinates& coords_b,
                                const CoordinateCode& code, double tolerance, WantA want_a,
                                WantB want_b) {
  using Key = std::tuple<long, long, long>;
  std::map<Key, std::vector<std::pair<std::array<double, 3>, std::pair<int, int>>>> grid;
  auto key = [&](const std::array<double, 3>& X) {
    return Key{long(std::floor(X[0] / tolerance)), long(std::floor(X[1] / tolerance)),
               long(std::floor(X[2] / tolerance))};
  };
  std::array<double, 3> X;
  for (int y = 0; y < coords_a.height; ++y)
    for (int x = 0; x < coords_a.width; ++x)
      if (want_a(x, y) && code.decode(coords_a, x, y, X)) grid[key(X)].push_back({X, {x, y}});
  std::vector<Pair> pairs;
  for (int y = 0; y < coords_b.height; ++y)
    for (int x = 0; x < coords_b.width; ++x) {
      if (!want_b(x, y) || !code.decode(coords_b, x, y, X)) continue;
      const Key k = key(X);
      double best = tolerance;
      int bx = -1, by = -1;
      for (long i = -1; i <= 1; ++i)
        for (long j = -1; j <= 1; ++j)
          for (long l = -1; l <= 1; ++l) {
            auto it = grid.find(Key{std::get<0>(k) + i, std::get<1>(k) + j, std::get<2>(k) + l});
            if (it == grid.end()) continue;
            for (const auto& [XA, pa] : it->second) {
              const double d = std::sqrt((XA[0] - X[0]) * (XA[0] - X[0]) +
                                         (XA[1] - X[1]) * (XA[1] - X[1]) +
                                         (XA[2] - X[2]) * (XA[2] - X[2]));
              if (d < best) { best = d; bx = pa.first; by = pa.second; }
            }
          }
      if (bx < 0) continue;
      // sub-pixel: X_B ~ X_A(q) + du dX/du + dv dX/dv, from the neighbours on the far side
      std::array<double, 3> X0, Xu, Xv;
      const int ux = bx + 1 < coords_a.width ? bx + 1 : bx - 1, vy = by + 1 < coords_a.height ? by + 1 : by - 1;
      double du = 0, dv = 0;
      if (code.decode(coords_a, bx, by, X0) && code.decode(coords_a, ux, by, Xu) &&
          code.decode(coords_a, bx, vy, Xv)) {
        double a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
        for (int c = 0; c < 3; ++c) {
          const double ju = (Xu[c] - X0[c]) * (ux - bx), jv = (Xv[c] - X0[c]) * (vy - by), r = X[c] - X0[c];
          a11 += ju * ju; a12 += ju * jv; a22 += jv * jv; r1 += ju * r; r2 += jv * r;
        }
        const double det = a11 * a22 - a12 * a12;
        if (det > 1e-18) {
          du = std::clamp((a22 * r1 - a12 * r2) / det, -1.0, 1.0);
          dv = std::clamp((a11 * r2 - a12 * r1) / det, -1.0, 1.0);
        }
      }
      pairs.push_back({bx + 0.5 + du, by + 0.5 + dv, x, y});
    }
  return pairs;
}

// Pearson correlation of two samples.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) { ma += a[i]; mb += b[i]; }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return (saa > 0 && sbb > 0) ? sab / std::sqrt(saa * sbb) : 0;
}

// ---- Fig. 3, the face ---------------------------------------------------------------------
// scenes/fig03_face.pov: Face_Test=1 is the mask (stubble: in black, out yellow; hair: in
// blue, out red), Face_Test=2 the head's object coordinates, Face_Test=3 photoreal.
const CoordinateCode kFaceCode{{-1.1, -1.4, -1.1}, {1.1, 1.4, 1.1}};
bool face_stubble(const Image& m, int x, int y) {  // (1 - P) * yellow: r = g, b = 0
  const uint8_t* p = m.at(x, y);
  return p[2] <= 2 && std::abs(p[0] - p[1]) <= 3;
}
double stubble_ink(const Image& m, int x, int y) { return 1.0 - m.at(x, y)[0] / 255.0; }
// Bilinear between pixel centres (x, y in pixels, 0.5 the centre of pixel 0).
template <class F>
double bilinear(const Image& m, double x, double y, F value) {
  const double fx = std::clamp(x - 0.5, 0.0, m.width - 1.0), fy = std::clamp(y - 0.5, 0.0, m.height - 1.0);
  const int x0 = std::min(int(fx), m.width - 2), y0 = std::min(int(fy), m.height - 2);
  const double tx = fx - x0, ty = fy - y0;
  return (1 - ty) * ((1 - tx) * value(m, x0, y0) + tx * value(m, x0 + 1, y0)) +
         ty * ((1 - tx) * value(m, x0, y0 + 1) + tx * value(m, x0 + 1, y0 + 1));
}
bool face_hair(const Image& m, int x, int y) {  // P * blue + (1 - P) * red: g = 0, r + b = 255
  const uint8_t* p = m.at(x, y);
  return p[1] <= 2 && std::abs(p[0] + p[2] - 255) <= 3;
}
double hair_ink(const Image& m, int x, int y) { return m.at(x, y)[2] / 255.0; }

// The stubble moves with the head. Two frames (clock 0.4 and 0.6: the head turns by 14
// degrees), seen through the tests' close-up of the chin (Face_Chin=1); each stubble pixel of
// the second frame is paired with the point of the first that shows the same point of the
// head, and the first frame's ink is read there (bilinear). Attached (the scene as it is), the
// ink of the two frames correlates (filtered marks about 2 pixels wide, resampled by the
// turn: above 0.5); with the stubble's Q-map left in world space (Face_Stubble_World=1, the
// negative control) it does not (below 0.2), and neither does the ink at the same pixel of
// both frames (the head really moved).
// Measured at 160x120: attached 0.674, world-space control -0.011, same pixel -0.008, over
// 8415 pairs, mean stubble ink 0.27.
// Mutation-checked: with Face_Stubble_World forced to 1 in a copy of the scene (the stubble
// attached in world space) the attached correlation is -0.011 and the test fails (and the
// same-pixel one rises to 0.41).
TEST(figures, Fig03StubbleStaysOnTheTurningHead) {
  const fs::path dir = fresh_dir("figures", "Fig03StubbleStaysOnTheTurningHead");
  constexpr int W = 160, H = 120;
  auto frame = [&](const std::string& clock, int test, int world) {
    return render_figure("fig03_face", dir,
                         "k" + clock + "_t" + std::to_string(test) + "_w" + std::to_string(world),
                         W, H,
                         {"+K" + clock, "Declare=Face_Chin=1", "Declare=Face_Test=" + std::to_string(test),
                          "Declare=Face_Stubble_World=" + std::to_string(world)});
  };
  auto coords = [&](const std::string& clock) {
    return render_coordinates("fig03_face", dir, "k" + clock + "_coordinates", W, H,
                              {"+K" + clock, "Declare=Face_Chin=1", "Declare=Face_Test=2"});
  };
  const Coordinates coords_a = coords("0.4"), coords_b = coords("0.6");
  ASSERT_TRUE(coords_a.valid() && coords_b.valid());
  const Image mask_a = frame("0.4", 1, 0), mask_b = frame("0.6", 1, 0);
  const Image world_a = frame("0.4", 1, 1), world_b = frame("0.6", 1, 1);
  for (const Image* i : {&mask_a, &mask_b, &world_a, &world_b})
    ASSERT_TRUE(i->valid());
  const double pixel = 2 * 7.5 * std::tan(5 * M_PI / 180) / W;  // object units per pixel
  const std::vector<Pair> pairs = follow_points(
      coords_a, coords_b, kFaceCode, pixel,
      [&](int x, int y) { return face_stubble(mask_a, x, y) && face_stubble(world_a, x, y); },
      [&](int x, int y) { return face_stubble(mask_b, x, y) && face_stubble(world_b, x, y); });
  ASSERT_GT(pairs.size(), 500u) << "too few stubble pixels followed from frame to frame in "
                                << dir;
  std::vector<double> a, b, wa, wb, sa, sb;
  for (const Pair& p : pairs) {
    a.push_back(bilinear(mask_a, p.ax, p.ay, stubble_ink));
    b.push_back(stubble_ink(mask_b, p.bx, p.by));
    wa.push_back(bilinear(world_a, p.ax, p.ay, stubble_ink));
    wb.push_back(stubble_ink(world_b, p.bx, p.by));
    sa.push_back(stubble_ink(mask_a, p.bx, p.by));  // the same pixel in both frames
    sb.push_back(stubble_ink(mask_b, p.bx, p.by));
  }
  double mean_ink = 0;
  for (double v : b) mean_ink += v;
  mean_ink /= b.size();
  const double attached = correlation(a, b), world = correlation(wa, wb),
               same_pixel = correlation(sa, sb);
  std::ostringstream t;
  t << "ink correlation over " << pairs.size() << " followed stubble pixels: attached "
    << attached << ", world-space control " << world << ", same pixel " << same_pixel
    << "; mean stubble ink " << mean_ink << " (" << dir << ")";
  std::cout << "[ Fig03 stubble ] " << t.str() << std::endl;
  EXPECT_GT(mean_ink, 0.1) << "no stubble drawn: " << t.str();
  EXPECT_LT(mean_ink, 0.9) << "no skin between the stubble: " << t.str();
  EXPECT_GT(attached, 0.5) << "the stubble does not stay on the skin: " << t.str();
  EXPECT_LT(world, 0.2) << "the world-space control follows the head: " << t.str();
  EXPECT_LT(same_pixel, 0.2) << "the head did not move: " << t.str();
}

// The hair's squiggle straightens with the light. The hair is rendered twice through the
// mask (Face_Test=1), as it is and with the squiggle's amplitude 0 (Face_Hair_Straight=1),
// and photoreal (Face_Test=3) for its intensity I. Binned into the scene's three amplitude
// bands of I, the mean |ink(squiggled) - ink(straight)| (the squiggle's deviation) falls
// from band to band, and in the lightest band it is below a quarter of the darkest's.
// Measured at 160x120 (clock 0.5, the amplitude 0.575 of its full size by the time factor
// below): 0.277, 0.045, 0.003 (362, 276 and 240 hair pixels); at the full amplitude it was
// 0.410, 0.077, 0.006. Mutation-checked (at the full amplitude): amplitude_bands 0 (one amplitude at every I) and amplitude_base 1 both
// give 0.410, 0.424, 0.393 and the test fails.
TEST(figures, Fig03HairStraightensWithTheLight) {
  const fs::path dir = fresh_dir("figures", "Fig03HairStraightensWithTheLight");
  constexpr int W = 160, H = 120;
  const std::string s = "fig03_face";
  const Image wavy = render_figure(s, dir, "squiggled", W, H, {"+K0.5", "Declare=Face_Test=1"});
  const Image straight = render_figure(s, dir, "straight", W, H,
                                       {"+K0.5", "Declare=Face_Test=1", "Declare=Face_Hair_Straight=1"});
  const Image photo = render_figure(s, dir, "photoreal", W, H, {"+K0.5", "Declare=Face_Test=3"});
  ASSERT_TRUE(wavy.valid() && straight.valid() && photo.valid());
  std::array<double, 3> dev{};
  std::array<long, 3> n{};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!face_hair(wavy, x, y) || !face_hair(straight, x, y)) continue;
      const double I = photo.intensity(x, y) / 255.0;
      const int k = std::min(2, int(3 * I));
      dev[k] += std::fabs(hair_ink(wavy, x, y) - hair_ink(straight, x, y));
      ++n[k];
    }
  std::ostringstream t;
  for (int k = 0; k < 3; ++k) {
    if (n[k]) dev[k] /= n[k];
    t << "  band " << k << " (I in [" << k << "/3, " << k + 1 << "/3)): " << n[k]
      << " hair pixels, mean |squiggled - straight| ink " << dev[k] << "\n";
  }
  std::cout << "[ Fig03 hair ]\n" << t.str() << std::flush;
  for (int k = 0; k < 3; ++k) ASSERT_GT(n[k], 60) << "band " << k << " has too few hair pixels\n" << t.str();
  EXPECT_GT(dev[0], 0.1) << "the hair in shadow is not wavy\n" << t.str();
  EXPECT_GT(dev[0], dev[1]) << t.str();
  EXPECT_GT(dev[1], dev[2]) << t.str();
  EXPECT_LT(dev[2], 0.25 * dev[0]) << "the lit hair is not straight\n" << t.str();
}

// And the hair straightens with time, as the paper's text says (the amplitude is scaled by
// 1 - 0.85 clock): measured as above, over the hair's pixels in the darkest third of I
// (where the squiggle is largest), the mean |ink(squiggled) - ink(straight)| at clock 0.9 is
// below 0.6 of that at clock 0.1. Measured at 160x120: 0.302 (285 pixels) at clock 0.1, 0.135
// (478 pixels) at 0.9. Mutation-checked: the amplitude without the clock's factor: 0.306 and
// 0.364, fails.
TEST(figures, Fig03HairStraightensWithTime) {
  const fs::path dir = fresh_dir("figures", "Fig03HairStraightensWithTime");
  constexpr int W = 160, H = 120;
  const std::string s = "fig03_face";
  std::array<double, 2> dev{};
  std::array<long, 2> n{};
  const std::array<const char*, 2> clocks = {"+K0.1", "+K0.9"};
  for (int i = 0; i < 2; ++i) {
    const std::string k = std::to_string(i);
    const Image wavy = render_figure(s, dir, "squiggled" + k, W, H, {clocks[i], "Declare=Face_Test=1"});
    const Image straight = render_figure(s, dir, "straight" + k, W, H,
                                         {clocks[i], "Declare=Face_Test=1", "Declare=Face_Hair_Straight=1"});
    const Image photo = render_figure(s, dir, "photoreal" + k, W, H, {clocks[i], "Declare=Face_Test=3"});
    ASSERT_TRUE(wavy.valid() && straight.valid() && photo.valid());
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!face_hair(wavy, x, y) || !face_hair(straight, x, y)) continue;
        if (photo.intensity(x, y) / 255.0 >= 1.0 / 3) continue;
        dev[i] += std::fabs(hair_ink(wavy, x, y) - hair_ink(straight, x, y));
        ++n[i];
      }
    if (n[i]) dev[i] /= n[i];
  }
  std::ostringstream t;
  t << "clock 0.1: " << n[0] << " dark hair pixels, deviation " << dev[0] << "; clock 0.9: " << n[1] << ", "
    << dev[1] << " (" << dir << ")";
  std::cout << "measured: " << t.str() << "\n";
  ASSERT_GT(n[0], 60) << t.str();
  ASSERT_GT(n[1], 60) << t.str();
  EXPECT_GT(dev[0], 0.1) << "the hair is not wavy at first: " << t.str();
  EXPECT_LT(dev[1], 0.6 * dev[0]) << "the hair does not straighten with time: " << t.str();
}

// ---- Fig. 14, the marble Venus ------------------------------------------------------------
// Ink and paper swap between dark and light: in the dark (I < 0.5) the marks are pale on the
// lit marble, in the light the lit marble on pale (scenes/fig14_venus_mesh.pov). The scene is
// rendered as it is, as its in/out mask (Venus_Test=1) and photoreal (Venus_Test=2, for I).
// Away from the band edge (I < 0.4: dark, I > 0.6: light), the intensity of the ink and of the
// paper are fitted from the filtered pixels (the marks are thinner than a pixel here); the
// ink must be at least 0.15 lighter than the paper in the dark, and at least 0.15 darker in
// the light.
// Measured at 128x160 (the veins pale, rgb <0.9, 0.89, 0.87>, thin and broken): dark (4067 px)
// ink 0.899, paper 0.195; light (1563 px) ink 0.673, paper 0.903 (with white bold veins, the
// last pass: 1.006, 0.190; 0.688, 1.001).
// Mutation-checked: one operator pair at every I (in pale, out L: no swap) gives light ink
// 0.900, paper 0.690 and fails the light region (with white veins: 1.004, 0.686); the two bands' pairs exchanged fails both
// (dark ink 0.200, paper 0.999, with white veins).
TEST(figures, Fig14VenusInkAndPaperSwap) {
  if (!have_scene_meshes()) GTEST_SKIP() << "no scene meshes (nefertiti.inc) in this configuration";
  const fs::path dir = fresh_dir("figures", "Fig14VenusInkAndPaperSwap");
  constexpr int W = 128, H = 160;
  const std::string s = "fig14_venus_mesh";
  const Image fig = render_figure(s, dir, "figure", W, H);
  const Image mask = render_figure(s, dir, "mask", W, H, {"Declare=Venus_Test=1"});
  const Image photo = render_figure(s, dir, "photoreal", W, H, {"Declare=Venus_Test=2"});
  ASSERT_TRUE(fig.valid() && mask.valid() && photo.valid());
  // Per region (dark, light), a least-squares fit of the figure's intensity v against the
  // mask's ink fraction P over the marble's pixels: v = paper + (ink - paper) P, since a
  // filtered pixel is P in + (1 - P) out (docs/qmap-reference.md 5.8).
  struct Fit { double sp = 0, sv = 0, spp = 0, spv = 0; long n = 0; double ink = 0, paper = 0; };
  std::array<Fit, 2> f;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (mask.is_rgb(x, y, 0, 255, 0)) continue;  // the background
      const uint8_t* m = mask.at(x, y);
      const double p = 1.0 - (m[0] + m[1] + m[2]) / (3.0 * 255.0);
      const double I = photo.intensity(x, y) / 255.0;
      const int region = I < 0.4 ? 0 : I > 0.6 ? 1 : -1;
      if (region < 0) continue;
      const double v = fig.intensity(x, y) / 255.0;
      Fit& r = f[region];
      r.sp += p; r.sv += v; r.spp += p * p; r.spv += p * v; ++r.n;
    }
  std::ostringstream t;
  for (int r = 0; r < 2; ++r) {
    Fit& q = f[r];
    const double det = q.n * q.spp - q.sp * q.sp;
    ASSERT_GT(q.n, 200) << (r ? "light" : "dark") << " region: too few pixels in " << dir;
    ASSERT_GT(det, 0.01 * q.n * q.n) << (r ? "light" : "dark") << " region: no marks";
    const double slope = (q.n * q.spv - q.sp * q.sv) / det;
    q.paper = (q.sv - slope * q.sp) / q.n;
    q.ink = q.paper + slope;
    t << "  " << (r ? "light" : "dark ") << " (I " << (r ? "> 0.6" : "< 0.4") << ", " << q.n
      << " px): ink " << q.ink << ", paper " << q.paper << "\n";
  }
  std::cout << "[ Fig14 Venus ]\n" << t.str() << std::flush;
  EXPECT_GT(f[0].ink, f[0].paper + 0.15) << "dark region: ink not lighter than paper\n" << t.str();
  EXPECT_LT(f[1].ink, f[1].paper - 0.15) << "light region: ink not darker than paper\n" << t.str();
}

// ---- Fig. 14, the falling bottle -----------------------------------------------------------
// The highlight marks stay on the tumbling bottle (scenes/fig14_falling_bottle.pov, through
// the camera that follows it: Bottle_Follow=1). Three frames, clock 0.30, 0.34 and 0.38 (the
// bottle turns by 11 degrees and falls 0.2 to 0.3 units from one to the next); for the two
// pairs of consecutive frames each bottle pixel of the later frame is paired with the point
// of the earlier frame that shows the same point of the glass (as for Fig. 3). The highlight
// Q-map's marks depend on the intensity band, and the highlight moves over the glass as it
// turns, so only pairs whose two points are in the same highlight band (I from the photoreal
// variant, 0.005 away from a band edge) are compared: there the marks must be the same, the
// mask ink (Bottle_Test=1) correlating above 0.5; with the Q-maps in world space
// (Bottle_World=1) below 0.2.
// Measured at 160x120: 583 and 531 pairs, mean mark ink 0.40 and 0.38, correlation attached
// 0.963 and 0.970, world-space control 0.059 and 0.037.
// Mutation-checked: the highlight Q-map attached in world space in a copy of the scene
// (Bottle_World forced to 1, or its inverse transform written unconditionally) gives 0.059
// and 0.037 and the test fails on both pairs.
TEST(figures, Fig14FallingBottleHighlightsStayOnTheGlass) {
  const fs::path dir = fresh_dir("figures", "Fig14FallingBottleHighlightsStayOnTheGlass");
  constexpr int W = 160, H = 120;
  const std::string s = "fig14_falling_bottle";
  const CoordinateCode code{{-0.5, -0.1, -0.5}, {0.5, 2.3, 0.5}};
  const std::array<std::string, 3> clocks = {"0.30", "0.34", "0.38"};
  std::array<Coordinates, 3> coords;
  std::array<Image, 3> mask, world, photo;
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::string> base = {"+K" + clocks[i], "Declare=Bottle_Follow=1"};
    auto with = [&](std::vector<std::string> more) {
      more.insert(more.begin(), base.begin(), base.end());
      return more;
    };
    coords[i] = render_coordinates(s, dir, "k" + clocks[i] + "_coordinates", W, H,
                                   with({"Declare=Bottle_Test=3"}));
    mask[i] = render_figure(s, dir, "k" + clocks[i] + "_mask", W, H, with({"Declare=Bottle_Test=1"}));
    world[i] = render_figure(s, dir, "k" + clocks[i] + "_mask_world", W, H,
                             with({"Declare=Bottle_Test=1", "Declare=Bottle_World=1"}));
    photo[i] = render_figure(s, dir, "k" + clocks[i] + "_photoreal", W, H, with({"Declare=Bottle_Test=2"}));
    ASSERT_TRUE(coords[i].valid() && mask[i].valid() && world[i].valid() && photo[i].valid());
  }
  // the highlight band of a pixel: 3 or 4 (I >= 0.6), -1 elsewhere or near a band edge
  auto band = [&](const Image& p, int x, int y) {
    const double I = p.intensity(x, y) / 255.0;
    const int k = std::min(4, int(5 * I));
    return (k >= 3 && std::fabs(5 * I - std::round(5 * I)) > 0.025) ? k : -1;
  };
  auto ink = [](const Image& m, int x, int y) { return 1.0 - m.at(x, y)[0] / 255.0; };
  const double pixel = 2 * 6.6 * std::tan(13 * M_PI / 180) / W;  // object units per pixel
  for (int i = 0; i + 1 < 3; ++i) {
    const int j = i + 1;
    const std::vector<Pair> all = follow_points(
        coords[i], coords[j], code, pixel, [&](int x, int y) { return band(photo[i], x, y) >= 0; },
        [&](int x, int y) { return band(photo[j], x, y) >= 0; });
    std::vector<double> a, b, wa, wb;
    for (const Pair& p : all) {
      const int ax = std::clamp(int(p.ax), 0, W - 1), ay = std::clamp(int(p.ay), 0, H - 1);
      if (band(photo[i], ax, ay) != band(photo[j], p.bx, p.by)) continue;
      a.push_back(bilinear(mask[i], p.ax, p.ay, ink));
      b.push_back(ink(mask[j], p.bx, p.by));
      wa.push_back(bilinear(world[i], p.ax, p.ay, ink));
      wb.push_back(ink(world[j], p.bx, p.by));
    }
    double mean_ink = 0;
    for (double v : b) mean_ink += v;
    mean_ink /= std::max<size_t>(1, b.size());
    const double attached = correlation(a, b), swimming = correlation(wa, wb);
    std::ostringstream t;
    t << "clock " << clocks[i] << " -> " << clocks[j] << ": " << b.size()
      << " followed highlight pixels in the same band, mean mark ink " << mean_ink
      << "; ink correlation attached " << attached << ", world-space control " << swimming
      << " (" << dir << ")";
    std::cout << "[ Fig14 bottle ] " << t.str() << std::endl;
    ASSERT_GT(b.size(), 200u) << t.str();
    EXPECT_GT(mean_ink, 0.1) << "no highlight marks: " << t.str();
    EXPECT_LT(mean_ink, 0.9) << "no glass between the highlight marks: " << t.str();
    EXPECT_GT(attached, 0.5) << "the highlight marks swim over the glass: " << t.str();
    EXPECT_LT(swimming, 0.2) << "the world-space control follows the bottle: " << t.str();
  }
}

// ---- mesh scenes from any folder ------------------------------------------------------------
// The meshes that the build makes for the scenes (scenes/CMakeLists.txt) are on povray-qmap's
// compiled-in library path (pov_patch/unix-qmap-library-path.patch), so each mesh scene
// renders with +I alone: from an unrelated working folder, with a HOME of its own (Debian's
// system povray.conf alone, restricted I/O: the mesh folder must be readable too), with no
// +L. Mutation-checked: a povray-qmap without the mesh folder on its path (built before
// that patch, run through QMAP_POVRAY) fails at the first scene, with the scene's #error
// ("fig05_voxel_slabs.pov: no skull_voxels.inc on the library path; ...").
TEST(figures, MeshScenesRenderFromAnyFolderWithoutL) {
  if (!have_scene_meshes()) GTEST_SKIP() << "no scene meshes in this configuration";
  const fs::path dir = fresh_dir("figures", "MeshScenesRenderFromAnyFolderWithoutL");
  const fs::path home = dir / "home", cwd = dir / "elsewhere";
  fs::create_directories(home);
  fs::create_directories(cwd);
  for (const std::string stem : {"fig05_voxel_slabs", "fig14_bunny_mesh", "fig14_face_mesh",
                                 "fig14_venus_mesh"}) {
    const fs::path png = cwd / (stem + ".png");
    qmap::tool::RunOptions o;
    o.cwd = cwd.string();
    o.stdout_file = (dir / (stem + ".out")).string();
    o.stderr_file = (dir / (stem + ".err")).string();
    o.environment = {"HOME=" + home.string()};
    o.timeout_seconds = 240;
    const std::vector<std::string> argv = {config().patched.string(), "+I" + figure_scene(stem).string(),
                                           "+O" + png.string(), "+W48", "+H36", "-D", "-GA"};
    const qmap::tool::RunResult r = qmap::tool::run_program(argv, o);
    std::string command;
    for (const auto& a : argv) command += a + " ";
    ASSERT_TRUE(r.ok()) << stem << ": " << r.status() << "\n  (in " << cwd << ", HOME=" << home
                        << ") " << command << "\n" << tail(read_text(o.stderr_file));
    const Image img = read_image(png);
    ASSERT_TRUE(img.valid()) << png << ": " << img.error;
    long differs = 0;  // something is drawn: pixels unlike the corner (the background)
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(img.at(x, y)[c] - img.at(0, 0)[c]));
        differs += d > 10;
      }
    EXPECT_GT(differs, img.width * img.height / 20) << stem << ": nothing drawn in " << png;
  }
}

}  // namespace
}  // namespace qmap_test
