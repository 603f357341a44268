// File: tests/render/figures_test.cpp
// The paper's figure scenes (scenes/fig*.pov) as pictures: each test renders a figure
// small, through the project's runner, and measures the property the figure exists to
// show. Pixel values are read with File_Gamma=1.0 (linear light), so that a grey pixel of
// a filtered mark is the fraction of the pixel that is inked. Scenes that need a second
// picture for the measurement (the photoreal render, an object mask) provide it through a
// Declare= switch that changes only the colours of one Q-map, never its texture G.
//
// Mutation checks (each done on a copy of the scenes, run with QMAP_FIGURE_SCENE_DIR
// pointing at it; the test failed as noted):
//  * Fig09: the strings put back to the old inverses ("0000", "0001", "0101", "0011",
//    "1000", "0111", "1101", "1011"): Coverage fails on 7 tiles. "0100" and "0010"
//    swapped (untrue labels, same coverage): Coverage passes, TruthTable fails on both
//    tiles. Slab width 0.47 instead of 0.45: Coverage fails on 4 tiles (the tolerance
//    catches a 2% change of c).
//  * Fig10: the ball's in and out operators swapped (in = D, out = L): off by 220; in =
//    black ink (the old ball): off by 187.
//  * Fig11: the Pen without adaptation (no gap or width bands, one mark string): the
//    crate no longer carries clearly more ink than the others.
//  * Fig01: Fade held at 0 (no drawing at any clock): lines and spread do not grow.
//  * Fig13: tint colour grey (rgb 0.4): mean (g - r) / (r + g + b) = -0.07; the tint laid
//    in every band (marks "11111111"): 1847 of 11795 changed pixels in shadow.
//  * Fig06: no squiggle in the middle panel: shift difference 0; no fracture in the right
//    panel: no blank and no dense blocks.
//  * Fig08: both spheres adjusted: the pole test fails (the two spheres' inks are equal);
//    gap_base 2.5: the line counts go 3:1 and the lines break between bands; plate width
//    0.32: the definition coverage fails; the non-integer panel's base made whole
//    (Declare=Fig08_Base=2, or 1): no line ends there and the test fails.
//  * Fig05: width 2 instead of 3 in the first Q-map: every axis fails (all the slab pixels
//    of the voxels beside the middle one come out pale, e.g. 684 of 684 along x); the black
//    Q-map's `in` made a pass-through (no black middle): every axis fails (its pixels come out
//    in the slab colour); the half-voxel move along the face normal dropped (translate
//    0.5 + Slab_Offset only): every axis fails (the faces on a voxel plane take the colour
//    of the plane's other side: no black, part of the slab pale).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <iostream>
#include <sstream>
#include <vector>

#include "figure_render.h"
#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

// Ink fraction of a grey ink-on-paper pixel (linear values): 0 paper, 1 ink.
double ink(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return 1.0 - (p[0] + p[1] + p[2]) / (3.0 * 255.0);
}

// ---- Fig. 9 --------------------------------------------------------------------------
// The paper's eight mark expressions (character r for r = In_A + 2 In_B), in the scene's
// tile order. Each has b(A and B) = 0.
const std::array<const char*, 8> kFig9Marks = {"0000", "1000", "0100", "0010",
                                               "1100", "1010", "0110", "1110"};
// The scene's layout (its header): 800x600 here is 100 pixels per unit.
constexpr int kFig9W = 800, kFig9H = 600;
constexpr double kPx = 100.0;          // pixels per unit
constexpr double kScale = 0.12;        // qmap scale: one gap in units
constexpr double kC = 0.45;            // w / g of both sets (width_adjust: |n x m| = 1)
constexpr double kWindow = 0.72;       // half-size of the measured window: 12 whole gaps
double tile_cx(int i) { return -3.0 + 2.0 * (i % 4); }
double tile_cy(int i) { return 1.9 - 2.2 * (i / 4); }

// Expected coverage: sum over r of b_r prod over sets (c or 1 - c).
double expected_coverage(const char* mark) {
  double e = 0;
  for (int r = 0; r < 4; ++r) {
    if (mark[r] != '1') continue;
    e += ((r & 1) ? kC : 1 - kC) * ((r & 2) ? kC : 1 - kC);
  }
  return e;
}

// Over a window of exactly 12 x 12 gaps, the mean of the box-filtered mark is its
// continuous mean, and for two axis-aligned sets the filtered coverages multiply exactly
// (the box is separable), so the tile mean equals the expected coverage up to the 8-bit
// rounding of each pixel (bias at most 0.5/255 = 0.002). The tolerance 0.01 leaves room for
// the filter's footprint (a box of the pixel's variance, not exactly one pixel) and
// nothing for a wrong string: the closest two expectations differ by 0.2475 - 0.2025 = 0.045.
// (Measured at 1f86773: every tile within 0.0006 of its expectation.)
TEST(figures, Fig09CoverageMatchesTruthTable) {
  const fs::path dir = fresh_dir("figures", "Fig09CoverageMatchesTruthTable");
  Image img = render_figure("fig09_mark_expressions", dir, "fig09", kFig9W, kFig9H);
  ASSERT_TRUE(img.valid());
  for (int i = 0; i < 8; ++i) {
    const int x0 = int(std::lround((tile_cx(i) - kWindow + 4.0) * kPx));
    const int y0 = int(std::lround((3.0 - (tile_cy(i) + kWindow)) * kPx));
    const int n = int(std::lround(2 * kWindow * kPx));
    double sum = 0;
    for (int y = y0; y < y0 + n; ++y)
      for (int x = x0; x < x0 + n; ++x) sum += ink(img, x, y);
    const double mean = sum / (double(n) * n);
    EXPECT_NEAR(mean, expected_coverage(kFig9Marks[i]), 0.01)
        << "tile " << i << " (\"" << kFig9Marks[i] << "\"): ink fraction over pixels [" << x0
        << ", " << x0 + n << ") x [" << y0 << ", " << y0 + n << ") of " << dir / "fig09.png";
  }
}

// The truth table itself, which the means cannot tell apart ("just A" and "just B" have
// the same coverage): each pixel whose centre lies clearly inside or clearly outside the
// slabs of both sets (more than one pixel from a slab edge, on the contract's slab
// geometry: planes through the tile centre, in where the distance to the nearest plane is
// below w/2) belongs to one class r; its mean ink must be b_r (within 0.1: filtered edge
// pixels are excluded by the margin, so the classes come out 0 or 1 to within rounding).
TEST(figures, Fig09TruthTableOfEachTile) {
  const fs::path dir = fresh_dir("figures", "Fig09TruthTableOfEachTile");
  Image img = render_figure("fig09_mark_expressions", dir, "fig09", kFig9W, kFig9H);
  ASSERT_TRUE(img.valid());
  const double half = kC / 2;               // w/2 in gaps
  const double margin = 1.0 / (kScale * kPx);  // one pixel, in gaps
  for (int i = 0; i < 8; ++i) {
    std::array<double, 4> sum{};
    std::array<long, 4> count{};
    for (int y = 0; y < kFig9H; ++y)
      for (int x = 0; x < kFig9W; ++x) {
        const double X = -4.0 + (x + 0.5) / kPx, Y = 3.0 - (y + 0.5) / kPx;
        const double qx = (X - tile_cx(i)) / kScale, qy = (Y - tile_cy(i)) / kScale;
        if (std::fabs(qx) > kWindow / kScale || std::fabs(qy) > kWindow / kScale) continue;
        const double da = std::fabs(qy - std::round(qy));  // set A: normal y
        const double db = std::fabs(qx - std::round(qx));  // set B: normal x
        auto clear = [&](double d) { return d < half - margin || d > half + margin; };
        if (!clear(da) || !clear(db)) continue;
        const int r = (da < half ? 1 : 0) + (db < half ? 2 : 0);
        sum[r] += ink(img, x, y);
        ++count[r];
      }
    for (int r = 0; r < 4; ++r) {
      ASSERT_GT(count[r], 100) << "tile " << i << " class " << r << ": too few clear pixels";
      const double b = kFig9Marks[i][r] == '1' ? 1.0 : 0.0;
      EXPECT_NEAR(sum[r] / count[r], b, 0.1)
          << "tile " << i << " (\"" << kFig9Marks[i] << "\"), class r = " << r
          << " (In_A = " << (r & 1) << ", In_B = " << (r >> 1) << ") of " << dir / "fig09.png";
    }
  }
}

// ---- Fig. 2 --------------------------------------------------------------------------
// Colour and shape cue separated: the surface's colour is the field's (the flat diffuse colour
// D, Declare=Fig02_Variant=1) wherever it is not inked, in the light and in the shade alike;
// the light (Fig02_Variant=2, whose largest channel is I) shows only through the hatching.
// Over the surface's pixels (those whose lit colour differs from D), binned by I into
// [0, 0.35), [0.35, 0.65) and [0.65, 1]: in every bin at least 10% of the pixels are
// unmarked and carry D (every channel within 3 of it), and at least 97% are D mixed with black
// ink (f = s D for some s, every channel within 6), as a filtered mark's pixel is.
// Measured: 19%, 71% and 91% of the pixels carry D (dark to light), all are D and ink.
// Mutation-checked: the out case showing the lit colour L instead of D (operators B_ALONE,
// A_ALONE): no pixel carries D in any bin, fails.
TEST(figures, Fig02UnmarkedPixelsCarryTheFieldsColour) {
  const fs::path dir = fresh_dir("figures", "Fig02UnmarkedPixelsCarryTheFieldsColour");
  constexpr int W = 320, H = 240;
  const std::string s = "fig02_scivis_isosurface";
  Image fig = render_figure(s, dir, "figure", W, H);
  Image field = render_figure(s, dir, "field", W, H, {"Declare=Fig02_Variant=1"});
  Image lit = render_figure(s, dir, "lit", W, H, {"Declare=Fig02_Variant=2"});
  ASSERT_TRUE(fig.valid() && field.valid() && lit.valid());
  std::array<long, 3> n{}, unmarked{}, mixed{};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t *f = fig.at(x, y), *d = field.at(x, y), *l = lit.at(x, y);
      int ld = 0;
      for (int c = 0; c < 3; ++c) ld = std::max(ld, std::abs(l[c] - d[c]));
      if (ld <= 4) continue;  // background, the colour key, or lit exactly as D
      const double I = lit.intensity(x, y) / 255.0;
      const int b = I < 0.35 ? 0 : I < 0.65 ? 1 : 2;
      double fd = 0, dd = 0;
      for (int c = 0; c < 3; ++c) { fd += double(f[c]) * d[c]; dd += double(d[c]) * d[c]; }
      const double k = dd > 0 ? fd / dd : 0;
      int dev = 0, res = 0;
      for (int c = 0; c < 3; ++c) {
        dev = std::max(dev, std::abs(f[c] - d[c]));
        res = std::max(res, int(std::lround(std::fabs(f[c] - k * d[c]))));
      }
      ++n[b];
      unmarked[b] += dev <= 3;
      mixed[b] += res <= 6 && k <= 1.02;
    }
  std::ostringstream t;
  for (int b = 0; b < 3; ++b)
    t << " bin " << b << ": " << n[b] << " px, " << unmarked[b] << " carry D, " << mixed[b] << " D and ink;";
  t << " (" << dir << ")";
  std::cout << "measured:" << t.str() << "\n";
  for (int b = 0; b < 3; ++b) {
    ASSERT_GE(n[b], 300) << t.str();
    EXPECT_GE(unmarked[b] * 10, n[b]) << "bin " << b << ": the unmarked pixels are not the field's colour:" << t.str();
    EXPECT_GE(mixed[b] * 100, n[b] * 97) << "bin " << b << ": pixels that are neither D nor D and ink:" << t.str();
  }
}

// ---- Fig. 10 -------------------------------------------------------------------------
// The ball: in-points show the reflected light L, out-points the diffuse colour D. With
// the same texture G the scene also renders the ball photoreal (L), flat (D) and as the
// in/out mask (in black, out white). With filtered marks a pixel is P X_in + (1 - P) X_out
// (docs/qmap-reference.md 5.8), so the figure must equal P L + (1 - P) D pixel by pixel,
// with P read from the mask; three 8-bit roundings allow 2 per channel.
TEST(figures, Fig10BallInIsLightOutIsDiffuse) {
  const fs::path dir = fresh_dir("figures", "Fig10BallInIsLightOutIsDiffuse");
  constexpr int W = 360, H = 240;
  const std::string s = "fig10_binary_textures";
  Image fig = render_figure(s, dir, "figure", W, H, {"Declare=Fig10_Ball=0"});
  Image light = render_figure(s, dir, "photoreal", W, H, {"Declare=Fig10_Ball=1"});
  Image diffuse = render_figure(s, dir, "diffuse", W, H, {"Declare=Fig10_Ball=2"});
  Image mask = render_figure(s, dir, "mask", W, H, {"Declare=Fig10_Ball=3"});
  ASSERT_TRUE(fig.valid() && light.valid() && diffuse.valid() && mask.valid());
  long ball = 0, in = 0, out = 0, bad = 0, l_differs_from_d = 0;
  int worst = 0, wx = -1, wy = -1;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t *f = fig.at(x, y), *l = light.at(x, y), *d = diffuse.at(x, y),
                    *m = mask.at(x, y);
      bool is_ball = false;  // the pixel changes with the ball's colouring
      for (int c = 0; c < 3; ++c) is_ball |= l[c] != d[c] || l[c] != m[c];
      if (!is_ball) {
        for (int c = 0; c < 3; ++c) bad += f[c] != l[c];  // nothing else changes
        continue;
      }
      ++ball;
      const double p = ink(mask, x, y);
      in += p > 0.6;  // the lines are thin: few pixels are wholly in
      out += p < 0.01;
      int dev = 0, ld = 0;
      for (int c = 0; c < 3; ++c) {
        dev = std::max(dev, int(std::lround(std::fabs(f[c] - (p * l[c] + (1 - p) * d[c])))));
        ld = std::max(ld, std::abs(l[c] - d[c]));
      }
      l_differs_from_d += ld > 20;
      if (dev > worst) { worst = dev; wx = x; wy = y; }
    }
  EXPECT_GT(ball, W * H / 15) << "the ball should cover a good part of the picture";
  EXPECT_GT(in, ball / 20) << "too few in-pixels on the ball";
  EXPECT_GT(out, ball / 20) << "too few out-pixels on the ball";
  EXPECT_GT(l_differs_from_d, ball / 4) << "L and D should differ visibly on the ball";
  EXPECT_EQ(bad, 0) << "pixels off the ball changed with the ball's colouring";
  EXPECT_LE(worst, 2) << "the ball is not P L + (1 - P) D: off by " << worst << " at (" << wx
                      << ", " << wy << ") of " << dir / "figure.png";
}

// The adaptation of each object, measured on line crossings: along every row and column of an
// object's pixels (Declare=Fig10_Variant=2 gives the ids), a crossing is a run of pixels with
// ink above 0.15 (of the figure, or of the ball's in/out mask), at most 6 long (longer runs are
// lines along the row or solid ink); its weight is its summed ink (the line's width across the
// row, in pixels, filtered edges included) and the spacing the distance between the centres of
// two successive crossings of the same object. The intensity I is that of L (Fig10_Variant=1),
// and the pixels are binned by I's band, at least 0.02 of I from a band's edge.
namespace fig10 {
constexpr int W = 720, H = 480;
struct Crossings {
  std::vector<double> weight, spacing;
};
void add_line(const std::vector<double>& ink, const std::vector<bool>& take, int n, Crossings& c) {
  double prev = -1;
  for (int i = 0; i < n;) {
    if (!take[i]) { prev = -1; ++i; continue; }
    if (ink[i] <= 0.15) { ++i; continue; }
    int j = i;
    double w = 0, m = 0;
    bool ok = true;
    for (; j < n && ink[j] > 0.15; ++j) {
      ok = ok && take[j];
      w += ink[j];
      m += ink[j] * j;
    }
    if (!ok || j - i > 6) { prev = -1; i = j; continue; }
    const double centre = m / w;
    c.weight.push_back(w);
    if (prev >= 0) c.spacing.push_back(centre - prev);
    prev = centre;
    i = j;
  }
}
// Crossings of INK (0..1 per pixel) over the pixels where TAKE holds, rows and columns.
Crossings crossings(const std::vector<double>& ink, const std::vector<bool>& take) {
  Crossings c;
  std::vector<double> li;
  std::vector<bool> lt;
  for (int y = 0; y < H; ++y) {
    li.assign(ink.begin() + size_t(y) * W, ink.begin() + size_t(y + 1) * W);
    lt.assign(take.begin() + size_t(y) * W, take.begin() + size_t(y + 1) * W);
    add_line(li, lt, W, c);
  }
  for (int x = 0; x < W; ++x) {
    li.resize(H);
    lt.resize(H);
    for (int y = 0; y < H; ++y) {
      li[y] = ink[size_t(y) * W + x];
      lt[y] = take[size_t(y) * W + x];
    }
    add_line(li, lt, H, c);
  }
  return c;
}
double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
std::vector<double> ink_of(const Image& img) {
  std::vector<double> v(size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) v[size_t(y) * W + x] = ink(img, x, y);
  return v;
}
// The pixels of the object with id colour (r, g, b) whose I lies in band K of BANDS.
std::vector<bool> band_pixels(const Image& ids, const Image& light, int r, int g, int b, int bands, int k) {
  std::vector<bool> v(size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double I = light.intensity(x, y) / 255.0, f = I * bands;
      v[size_t(y) * W + x] = ids.is_rgb(x, y, r, g, b) && int(f) == k && f - k > 0.02 * bands &&
                             k + 1 - f > 0.02 * bands;
    }
  return v;
}
struct Renders {
  Image fig, light, ids;
};
Renders render_all(const fs::path& dir) {
  const std::string s = "fig10_binary_textures";
  return {render_figure(s, dir, "figure", W, H), render_figure(s, dir, "light", W, H, {"Declare=Fig10_Variant=1"}),
          render_figure(s, dir, "ids", W, H, {"Declare=Fig10_Variant=2"})};
}
// The crossings of one object (its id colour r, g, b in `bands` light bands) in bands 1 and
// 3 of the ink m, and what they measure, for the message (printed as "measured: ...").
struct BandPair {
  Crossings dark, bright;
  std::string text;
};
BandPair band_pair(const std::vector<double>& m, const Renders& r, int red, int green, int blue, int bands,
                   const fs::path& dir) {
  BandPair p;
  p.dark = crossings(m, band_pixels(r.ids, r.light, red, green, blue, bands, 1));
  p.bright = crossings(m, band_pixels(r.ids, r.light, red, green, blue, bands, 3));
  std::ostringstream t;
  t << "band 1: " << p.dark.weight.size() << " crossings, median weight " << median_of(p.dark.weight)
    << ", spacing " << median_of(p.dark.spacing) << "; band 3: " << p.bright.weight.size() << ", "
    << median_of(p.bright.weight) << ", " << median_of(p.bright.spacing) << " (" << dir << ")";
  p.text = t.str();
  std::cout << "measured: " << p.text << "\n";
  return p;
}
}  // namespace fig10

// The ball adapts by its gap only (gap_base 1.8, gap_bands 5, width 0.3 in every band): on its
// in/out mask (Fig10_Ball=3), from band 1 to band 3 the crossings' median spacing grows by at
// least 1.8 (1.8^2 = 3.2 in Q-map space) while their median weight stays within 25%.
// Measured: spacing 8.6 -> 12.4 pixels (x 1.43), weight 1.68 -> 1.56 (x 0.93). Mutation-checked:
// gap_bands 0 (no adaptation): spacing x 1.05, fails; width_base 1.6 width_bands 5 added (the
// width adapts too): weight x 0.40, fails.
TEST(figures, Fig10BallAdaptsByGapOnly) {
  using namespace fig10;
  const fs::path dir = fresh_dir("figures", "Fig10BallAdaptsByGapOnly");
  const Renders r = render_all(dir);
  const Image mask = render_figure("fig10_binary_textures", dir, "mask", W, H, {"Declare=Fig10_Ball=3"});
  ASSERT_TRUE(r.fig.valid() && r.light.valid() && r.ids.valid() && mask.valid());
  const BandPair p = band_pair(ink_of(mask), r, 255, 0, 0, 5, dir);
  ASSERT_GE(p.dark.spacing.size(), 30u) << p.text;
  ASSERT_GE(p.bright.spacing.size(), 30u) << p.text;
  const double spacing = median_of(p.bright.spacing) / median_of(p.dark.spacing);
  const double weight = median_of(p.bright.weight) / median_of(p.dark.weight);
  EXPECT_GE(spacing, 1.25) << "the gap does not adapt: " << p.text;
  EXPECT_NEAR(weight, 1.0, 0.25) << "the width adapts: " << p.text;
}

// The figure (Venus; the vase) adapts by its width only (width_base 1.6, width_bands 6, gap 1):
// from band 1 to band 3 the crossings' median weight falls by at least 1.8 (1.6^2 = 2.56) while
// their median spacing stays within 25%. Measured: weight 2.29 -> 0.98 (x 2.32), spacing 4.13 ->
// 4.75 (x 1.15). Mutation-checked: width 0.35 without bands: weight x 0.91, fails; gap_base 1.6
// gap_bands 6 added (the gap adapts too): spacing 6.8 -> 19 (x 2.8), fails.
TEST(figures, Fig10VenusAdaptsByWidthOnly) {
  using namespace fig10;
  const fs::path dir = fresh_dir("figures", "Fig10VenusAdaptsByWidthOnly");
  const Renders r = render_all(dir);
  ASSERT_TRUE(r.fig.valid() && r.light.valid() && r.ids.valid());
  const BandPair p = band_pair(ink_of(r.fig), r, 0, 255, 0, 6, dir);
  ASSERT_GE(p.dark.spacing.size(), 30u) << p.text;
  ASSERT_GE(p.bright.spacing.size(), 30u) << p.text;
  const double spacing = median_of(p.bright.spacing) / median_of(p.dark.spacing);
  const double weight = median_of(p.dark.weight) / median_of(p.bright.weight);
  EXPECT_GE(weight, 1.8) << "the width does not adapt: " << p.text;
  EXPECT_NEAR(spacing, 1.0, 0.25) << "the gap adapts: " << p.text;
}

// The snowman's marks change by light band (marks "11111111", "01111111", "01111111",
// "00000000"; in black below I = 0.25, white up to 0.5, black above; out black up to 0.5,
// white above): the mean ink of its pixels in band 0 is above 0.9 (solid), in band 3 below 0.1
// (blank), in band 1 (white lines on black: the out share) and band 2 (black lines on white:
// the in share) between 0.15 and 0.85 with the two summing to 1 within 0.2 (the roles
// reversed). Measured: 1, 0.44, 0.55, 0 (bands 0 to 3). Mutation-checked: one mark expression
// "01111111" for every band: band 3 has ink 0.56, fails.
TEST(figures, Fig10SnowmanMarksChangeByLightBand) {
  using namespace fig10;
  const fs::path dir = fresh_dir("figures", "Fig10SnowmanMarksChangeByLightBand");
  const Renders r = render_all(dir);
  ASSERT_TRUE(r.fig.valid() && r.light.valid() && r.ids.valid());
  std::array<double, 4> mean{};
  std::array<long, 4> n{};
  std::ostringstream t;
  for (int k = 0; k < 4; ++k) {
    const std::vector<bool> take = band_pixels(r.ids, r.light, 0, 0, 255, 4, k);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (take[size_t(y) * W + x]) { mean[k] += ink(r.fig, x, y); ++n[k]; }
    mean[k] /= std::max(1L, n[k]);
    t << " band " << k << ": " << n[k] << " px, ink " << mean[k] << ";";
  }
  t << " (" << dir << ")";
  std::cout << "measured:" << t.str() << "\n";
  for (int k = 0; k < 4; ++k) ASSERT_GE(n[k], 200) << t.str();
  EXPECT_GT(mean[0], 0.9) << t.str();
  EXPECT_LT(mean[3], 0.1) << t.str();
  for (int k : {1, 2}) {
    EXPECT_GT(mean[k], 0.15) << t.str();
    EXPECT_LT(mean[k], 0.85) << t.str();
  }
  EXPECT_NEAR(mean[1] + mean[2], 1.0, 0.2) << t.str();
}

// ---- Fig. 11 -------------------------------------------------------------------------
// Darker objects get more ink ("the density of black marks indicates both shade and
// tone"). Object masks come from the flat-colour variant, tone from the photoreal variant
// (the same scene without the drawing). Measured two ways:
//  * the darkest object (by mean photoreal intensity; the dark crate) carries more ink
//    than every other object, by at least 0.05;
//  * over all object pixels binned by photoreal intensity (shade and tone together), the
//    mean ink falls strictly from bin to bin.
// The transparent bottle is left out (its intensity is that of what it refracts).
TEST(figures, Fig11DarkerObjectsGetMoreInk) {
  const fs::path dir = fresh_dir("figures", "Fig11DarkerObjectsGetMoreInk");
  constexpr int W = 400, H = 300;
  const std::string s = "fig11_still_life";
  Image fig = render_figure(s, dir, "figure", W, H);
  Image photo = render_figure(s, dir, "photoreal", W, H, {"Declare=Fig11_Variant=1"});
  Image ids = render_figure(s, dir, "mask", W, H, {"Declare=Fig11_Variant=2"});
  ASSERT_TRUE(fig.valid() && photo.valid() && ids.valid());
  struct Obj { const char* name; int r, g, b; double ink = 0, tone = 0; long n = 0; };
  std::vector<Obj> objs = {{"table", 255, 0, 0}, {"crate", 0, 255, 0},
                           {"ball", 0, 0, 255}, {"wall", 255, 255, 255}};
  constexpr int kBins = 4;  // photoreal intensity [0, .2), [.2, .4), [.4, .6), [.6, 1]
  std::array<double, kBins> bin_ink{};
  std::array<long, kBins> bin_n{};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (auto& o : objs)
        if (ids.is_rgb(x, y, o.r, o.g, o.b)) {
          const double tone = photo.intensity(x, y) / 255.0;
          o.ink += ink(fig, x, y);
          o.tone += tone;
          ++o.n;
          const int k = std::min(kBins - 1, int(tone * 5));
          bin_ink[k] += ink(fig, x, y);
          ++bin_n[k];
        }
  std::ostringstream table;
  for (auto& o : objs) {
    ASSERT_GT(o.n, 500) << o.name << ": too few pixels in " << dir / "mask.png";
    o.ink /= o.n;
    o.tone /= o.n;
    table << "  " << o.name << ": tone " << o.tone << ", ink " << o.ink << " (" << o.n
          << " px)\n";
  }
  for (int k = 0; k < kBins; ++k) {
    ASSERT_GT(bin_n[k], 200) << "tone bin " << k << " has too few pixels\n" << table.str();
    bin_ink[k] /= bin_n[k];
    table << "  tone bin " << k << ": ink " << bin_ink[k] << " (" << bin_n[k] << " px)\n";
  }
  std::sort(objs.begin(), objs.end(), [](const Obj& a, const Obj& b) { return a.tone < b.tone; });
  for (size_t i = 1; i < objs.size(); ++i)
    EXPECT_GT(objs.front().ink, objs[i].ink + 0.05)
        << objs.front().name << " is the darkest object but has not clearly more ink than "
        << objs[i].name << "\n" << table.str();
  for (int k = 1; k < kBins; ++k)
    EXPECT_GT(bin_ink[k - 1], bin_ink[k]) << "tone bin " << k - 1 << " (darker) has no more ink "
                                          << "than bin " << k << "\n" << table.str();
}

// ---- Fig. 1 --------------------------------------------------------------------------
// Ink grows with the clock: the drawing spreads over the vase from its waist while its ink
// and paper fade in over the lit colour. Measured on three frames (clock 0, 0.4, 1):
//  * the lines: the picture's high-frequency energy (sum of |discrete Laplacian| of the
//    intensity), which the smooth photoreal frame has only at its edges, must grow by at
//    least 20% from frame to frame;
//  * the spread: the number of pixels that differ from the photoreal first frame (by more
//    than 8 of 255) must grow.
TEST(figures, Fig01InkGrowsWithTheClock) {
  const fs::path dir = fresh_dir("figures", "Fig01InkGrowsWithTheClock");
  constexpr int W = 160, H = 160;
  const std::vector<double> clocks = {0.0, 0.4, 1.0};
  std::vector<Image> frames;
  for (double k : clocks) {
    std::ostringstream tag, opt;
    tag << "clock_" << k;
    opt << "+K" << k;
    frames.push_back(render_figure("fig01_style_animation", dir, tag.str(), W, H, {opt.str()}));
    ASSERT_TRUE(frames.back().valid());
  }
  std::vector<double> lines(frames.size(), 0);
  std::vector<long> changed(frames.size(), 0);
  for (size_t f = 0; f < frames.size(); ++f) {
    const Image& im = frames[f];
    for (int y = 1; y < H - 1; ++y)
      for (int x = 1; x < W - 1; ++x) {
        lines[f] += std::abs(4 * im.intensity(x, y) - im.intensity(x - 1, y) -
                             im.intensity(x + 1, y) - im.intensity(x, y - 1) -
                             im.intensity(x, y + 1)) / 255.0;
        int d = 0;
        for (int c = 0; c < 3; ++c)
          d = std::max(d, std::abs(im.at(x, y)[c] - frames[0].at(x, y)[c]));
        changed[f] += d > 8;
      }
  }
  EXPECT_EQ(changed[0], 0);
  for (size_t f = 1; f < frames.size(); ++f) {
    EXPECT_GT(lines[f], 1.2 * lines[f - 1])
        << "clock " << clocks[f] << " has not more lines than clock " << clocks[f - 1] << " ("
        << lines[f] << " vs " << lines[f - 1] << ") in " << dir;
    EXPECT_GT(changed[f], changed[f - 1]) << "clock " << clocks[f]
                                          << ": the drawing has not spread (" << changed[f]
                                          << " vs " << changed[f - 1] << " changed pixels)";
  }
}

// The front moves with the clock: with Declare=Fig01_Mask=1 the region the drawing has reached
// is drawn solid black (the Reach Q-map unchanged), and its extent -- the rows from the
// topmost to the lowest black pixel -- must grow from clock to clock (0.15, 0.3, 0.45, 0.6,
// 0.75: the front is still moving while the ink gathers, full only at 0.85) by at least 5% of
// the picture's height each step, and at 0.75 still be short of the vase's full extent (clock
// 1). Measured at 160x160: 34, 59, 83, 107 and 130 rows, 138 at clock 1. Mutation-checked: the
// Reach Q-map left out of the finish: 138 rows at every clock, fails.
TEST(figures, Fig01FrontMovesWithTheClock) {
  const fs::path dir = fresh_dir("figures", "Fig01FrontMovesWithTheClock");
  constexpr int W = 160, H = 160;
  const std::vector<double> clocks = {0.15, 0.3, 0.45, 0.6, 0.75, 1.0};
  std::vector<int> extent;
  std::ostringstream t;
  for (double k : clocks) {
    std::ostringstream tag, opt;
    tag << "mask_" << k;
    opt << "+K" << k;
    const Image im = render_figure("fig01_style_animation", dir, tag.str(), W, H, {opt.str(), "Declare=Fig01_Mask=1"});
    ASSERT_TRUE(im.valid());
    int top = H, bottom = -1;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (im.intensity(x, y) < 10) { top = std::min(top, y); bottom = std::max(bottom, y); }
    extent.push_back(bottom >= top ? bottom - top + 1 : 0);
    t << " clock " << k << ": rows " << top << ".." << bottom << ";";
  }
  t << " (" << dir << ")";
  std::cout << "measured:" << t.str() << "\n";
  for (size_t i = 1; i + 1 < clocks.size(); ++i)
    EXPECT_GE(extent[i], extent[i - 1] + H / 20) << "the front has not moved from clock " << clocks[i - 1]
                                                 << " to " << clocks[i] << ":" << t.str();
  EXPECT_LT(extent[clocks.size() - 2], extent.back()) << "the front has finished by clock 0.75:" << t.str();
}

// ---- Fig. 13 -------------------------------------------------------------------------
// The bottle's shadow is tinged green. Against the same scene with the table's tinting
// Q-map left out (Declare=Fig13_Tint=0, the same finish), the pixels that change must be
// the table's shadows -- the tint is laid only in the bands with I < 0.6 (its marks end in
// "00000000" twice), and the lit table is brighter than that -- and they must be green
// (green above red, where the untinted table is warm: red above green).
TEST(figures, Fig13ShadowIsTinted) {
  const fs::path dir = fresh_dir("figures", "Fig13ShadowIsTinted");
  constexpr int W = 240, H = 150;
  const std::string s = "fig13_colour_composition";
  Image fig = render_figure(s, dir, "figure", W, H);
  Image plain = render_figure(s, dir, "untinted", W, H, {"Declare=Fig13_Tint=0"});
  ASSERT_TRUE(fig.valid() && plain.valid());
  long changed = 0, changed_in_shadow = 0;
  double green_over_red = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t *f = fig.at(x, y), *p = plain.at(x, y);
      if (f[0] == p[0] && f[1] == p[1] && f[2] == p[2]) continue;
      ++changed;
      changed_in_shadow += plain.intensity(x, y) <= 0.6 * 255 + 2;
      // green over red: the untinted table is warm (red > green); the tinted shadow green
      green_over_red += (f[1] - f[0]) / (f[0] + f[1] + f[2] + 1.0);
    }
  ASSERT_GT(changed, W * H / 100) << "the tint changes hardly any pixel of " << dir;
  EXPECT_GE(changed_in_shadow, changed * 99 / 100)
      << "the tint should change the shadows only (" << changed_in_shadow << " of " << changed
      << " changed pixels are darker than I = 0.6 without it)";
  EXPECT_GT(green_over_red / changed, 0.05)
      << "the changed pixels are not green: mean (g - r) / (r + g + b) = " << green_over_red / changed;
}

// The shadow is tinged, not painted: at the docs size (640x400) the tint is a hatching, so
// its green varies across the shadow -- strong on the lines, little or none between them --
// where a flat fill adds the same green everywhere. Over the pixels the tint changes
// (against Declare=Fig13_Tint=0), the green shift s = (g - r) - (g0 - r0) must vary: its
// standard deviation at least 0.25 of its mean. Measured: 0.50 (mean shift 49 of 255).
// Mutation-checked: the tint's marks made "11" (a flat fill): 0.08, the test fails.
TEST(figures, Fig13ShadowIsHatchedNotFlat) {
  const fs::path dir = fresh_dir("figures", "Fig13ShadowIsHatchedNotFlat");
  constexpr int W = 640, H = 400;
  const std::string s = "fig13_colour_composition";
  Image fig = render_figure(s, dir, "figure", W, H);
  Image plain = render_figure(s, dir, "untinted", W, H, {"Declare=Fig13_Tint=0"});
  ASSERT_TRUE(fig.valid() && plain.valid());
  double sum = 0, sum2 = 0;
  long n = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t *f = fig.at(x, y), *p = plain.at(x, y);
      if (f[0] == p[0] && f[1] == p[1] && f[2] == p[2]) continue;
      const double shift = (f[1] - f[0]) - (p[1] - p[0]);
      sum += shift;
      sum2 += shift * shift;
      ++n;
    }
  ASSERT_GT(n, W * H / 100) << "the tint changes hardly any pixel of " << dir;
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  EXPECT_GT(mean, 10) << "the tint is not green: mean shift " << mean << " in " << dir;
  EXPECT_GE(sd, 0.25 * mean) << "the shadow's tint is a flat fill: green shift " << mean << " +- "
                             << sd << " over " << n << " pixels of " << dir;
}

// The two crossed "transparent white" highlight Q-maps: with Declare=Fig13_Highlight_Test=1
// the first draws its in-colour opaque red (the second passing its input), with =2 the
// second opaque blue, with =3 the bottle shows its lit colour L (I = max of L). Their marks
// are drawn where the glass is lit: each map marks at least 150 pixels at 320x200, at least
// 40 pixels are marked by both (where they cross, the highlight is whiter), at least 95% of
// the marked pixels have I >= 0.33 (the marks' bands start at 0.4; a filtered edge pixel may
// reach a little below), fewer than 2% of the glass pixels below I = 0.35 are marked, and
// the marked pixels' mean I is at least 0.05 above the glass's.
// Measured: 268 and 280 pixels marked, 111 by both, all at I >= 0.33, no dark glass marked.
// Mutation-checked: the marks made "01" in every band: 99 of 373 dark glass pixels marked,
// half the marks below I = 0.33, fail; put back to the old six bands (I >= 2/3): 38 and 41
// pixels marked, 29 by both, fail.
TEST(figures, Fig13HighlightsCrossWhereTheGlassIsLit) {
  const fs::path dir = fresh_dir("figures", "Fig13HighlightsCrossWhereTheGlassIsLit");
  constexpr int W = 320, H = 200;
  const std::string s = "fig13_colour_composition";
  Image lit = render_figure(s, dir, "lit", W, H, {"Declare=Fig13_Highlight_Test=3"});
  Image a = render_figure(s, dir, "first", W, H, {"Declare=Fig13_Highlight_Test=1"});
  Image b = render_figure(s, dir, "second", W, H, {"Declare=Fig13_Highlight_Test=2"});
  ASSERT_TRUE(lit.valid() && a.valid() && b.valid());
  long marked[2] = {0, 0}, both = 0, bright = 0, bottle = 0, dark = 0, dark_marked = 0;
  double sum_i_marked = 0, sum_i_bottle = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W / 2; ++x) {  // the bottle stands in the left half
      const uint8_t* l = lit.at(x, y);
      const bool glass = l[1] > l[0] + 15 && l[1] > l[2] + 15;  // green glass
      const double I = lit.intensity(x, y) / 255.0;
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      const bool in_a = p[0] > p[1] + 100 && p[0] > p[2] + 100;  // red
      const bool in_b = q[2] > q[0] + 100 && q[2] > q[1] + 100;  // blue
      if (glass) { ++bottle; sum_i_bottle += I; }
      if (glass && I < 0.35) { ++dark; dark_marked += in_a || in_b; }
      marked[0] += in_a;
      marked[1] += in_b;
      both += in_a && in_b;
      if (in_a || in_b) {
        sum_i_marked += I;
        bright += I >= 0.33;
      }
    }
  const long any = marked[0] + marked[1] - both;
  std::ostringstream t;
  t << "marked by the first " << marked[0] << ", the second " << marked[1] << ", both " << both
    << "; " << bright << " of " << any << " at I >= 0.33; mean I marked "
    << sum_i_marked / std::max(1L, any) << ", of the bottle's " << bottle << " pixels "
    << sum_i_bottle / std::max(1L, bottle) << "; " << dark_marked << " of " << dark
    << " dark glass pixels marked (" << dir << ")";
  EXPECT_GE(marked[0], 150) << t.str();
  EXPECT_GE(marked[1], 150) << t.str();
  ASSERT_GT(dark, 300) << t.str();
  EXPECT_LT(dark_marked * 50, dark) << t.str();
  EXPECT_GE(both, 40) << t.str();
  EXPECT_GE(bright, any * 95 / 100) << t.str();
  EXPECT_GE(sum_i_marked / std::max(1L, any), sum_i_bottle / std::max(1L, bottle) + 0.05) << t.str();
}

// ---- Fig. 6 --------------------------------------------------------------------------
// The transform stages, one panel each (the scene's header gives the layout; 720x240 is
// 100 pixels per unit, a panel's measured window is its central 160 x 160 pixels):
//  * M alone: straight lines at 45 degrees, so the picture is unchanged by a shift of
//    (+10, -10) pixels along them (mean |difference| below 0.02);
//  * M then R: the squiggle bends them (mean |difference| above 0.1), with about the same
//    ink (0.35 +- 0.05: a squiggle moves marks, it does not add them);
//  * M, R, N: the fracture leaves blank cracks (more than 3% of the 10 x 10 blocks hold no
//    ink, where the squiggled panel has none) and overlaps (blocks above 0.6 ink, which the
//    squiggled panel never reaches).
TEST(figures, Fig06TransformStages) {
  const fs::path dir = fresh_dir("figures", "Fig06TransformStages");
  constexpr int W = 720, H = 240;
  Image img = render_figure("fig06_transform_stages", dir, "fig06", W, H);
  ASSERT_TRUE(img.valid());
  struct Stats { double shift_diff = 0, coverage = 0; int blank = 0, dense = 0, blocks = 0; };
  std::array<Stats, 3> st;
  for (int i = 0; i < 3; ++i) {
    const int cx = int(std::lround((-2.4 + 2.4 * i + 3.6) * 100)), cy = int(std::lround((1.2 - 0.1) * 100));
    const int x0 = cx - 80, y0 = cy - 80;
    long n = 0;
    for (int y = y0; y < y0 + 160; ++y)
      for (int x = x0; x < x0 + 160; ++x) {
        st[i].coverage += ink(img, x, y);
        st[i].shift_diff += std::fabs(ink(img, x, y) - ink(img, x + 10, y - 10));
        ++n;
      }
    st[i].coverage /= n;
    st[i].shift_diff /= n;
    for (int by = y0; by < y0 + 160; by += 10)
      for (int bx = x0; bx < x0 + 160; bx += 10) {
        double sum = 0;
        for (int y = by; y < by + 10; ++y)
          for (int x = bx; x < bx + 10; ++x) sum += ink(img, x, y);
        st[i].blank += sum < 0.5;  // less than half a pixel of ink in 100
        st[i].dense += sum > 60;
        ++st[i].blocks;
      }
  }
  std::ostringstream t;
  for (int i = 0; i < 3; ++i)
    t << "  panel " << i << ": coverage " << st[i].coverage << ", shift difference "
      << st[i].shift_diff << ", blank blocks " << st[i].blank << ", dense blocks " << st[i].dense
      << " of " << st[i].blocks << "\n";
  EXPECT_LT(st[0].shift_diff, 0.02) << "the affine panel's lines are not straight\n" << t.str();
  EXPECT_NEAR(st[0].coverage, 0.35, 0.03) << t.str();
  EXPECT_GT(st[1].shift_diff, 0.1) << "the squiggle does not bend the lines\n" << t.str();
  EXPECT_NEAR(st[1].coverage, 0.35, 0.05) << t.str();
  EXPECT_EQ(st[1].blank, 0) << t.str();
  EXPECT_EQ(st[1].dense, 0) << t.str();
  EXPECT_GT(st[2].blank, st[2].blocks * 3 / 100) << "no blank cracks\n" << t.str();
  EXPECT_GT(st[2].dense, 0) << "no overlaps\n" << t.str();
}

// ---- Fig. 8 --------------------------------------------------------------------------
// Slab sets (1200x300: 100 pixels per unit; the scene's header gives the layout):
//  * definition: over 20 whole gaps the plate's ink is w0 / g0 = 0.3 (+- 0.01);
//  * adaptation: down the middle column of each of the four intensity bands the number of
//    lines halves from band to band (ratio 1.6 to 2.5), and every line of a brighter band
//    continues into the darker band beside it (whole-number base: no line breaks);
//  * non-integer base (gap_base 1.5): lines break between bands: of the lines of the
//    three brighter bands, at least a quarter have no ink beside them in the darker band
//    (a line end at the boundary; the contract's geometry gives one half), where the
//    whole-number panel has none;
//  * adjustment: with the sphere's normal n known on each pixel (orthographic view), Eq. 10
//    scales the slab width by |n x m|: where |n x m| < 0.5 (about the set's pole) the
//    adjusted sphere has less than 0.6 times the unadjusted sphere's ink, where it is
//    above 0.9 at least 0.8 times.
// Down the middle column of each of the four bands of the adaptation plate centred at
// X = CX: the inked rows (ink > 0.5) of each column.
std::array<std::vector<bool>, 4> band_columns(const Image& img, double cx) {
  std::array<std::vector<bool>, 4> column;
  for (int k = 0; k < 4; ++k) {
    const int x = int(std::lround((cx - 1.2 + 0.6 * k + 0.3 + 6.0) * 100));
    for (int y = int(std::lround((1.5 - 1.1) * 100)); y < int(std::lround((1.5 + 0.9) * 100)); ++y)
      column[k].push_back(ink(img, x, y) > 0.5);
  }
  return column;
}
// Lines (runs of inked rows) of BRIGHT and how many of them have no inked row beside them
// in DARK: the lines that end at the boundary between the two bands.
std::pair<int, int> line_ends(const std::vector<bool>& bright, const std::vector<bool>& dark) {
  int lines = 0, ends = 0;
  for (size_t r = 0; r < bright.size();) {
    if (!bright[r]) { ++r; continue; }
    bool continued = false;
    for (; r < bright.size() && bright[r]; ++r) continued = continued || dark[r];
    ++lines;
    ends += !continued;
  }
  return {lines, ends};
}

TEST(figures, Fig08SlabSets) {
  const fs::path dir = fresh_dir("figures", "Fig08SlabSets");
  constexpr int W = 1200, H = 300;
  Image img = render_figure("fig08_slab_sets", dir, "fig08", W, H);
  ASSERT_TRUE(img.valid());
  auto px = [](double X) { return int(std::lround((X + 6.0) * 100)); };
  auto py = [](double Y) { return int(std::lround((1.5 - Y) * 100)); };
  // definition
  double sum = 0;
  long n = 0;
  for (int y = py(1.1); y < py(-0.9); ++y)
    for (int x = px(-5.5); x < px(-3.5); ++x) { sum += ink(img, x, y); ++n; }
  EXPECT_NEAR(sum / n, 0.3, 0.01) << "definition panel of " << dir / "fig08.png";
  // adaptation
  const std::array<std::vector<bool>, 4> column = band_columns(img, -1.5);
  std::array<int, 4> lines{};
  for (int k = 0; k < 4; ++k)
    for (size_t r = 0; r < column[k].size(); ++r) lines[k] += column[k][r] && (r == 0 || !column[k][r - 1]);
  for (int k = 0; k + 1 < 4; ++k) {
    const double ratio = double(lines[k]) / std::max(1, lines[k + 1]);
    EXPECT_GE(ratio, 1.6) << "band " << k << ": " << lines[k] << " lines, band " << k + 1 << ": "
                          << lines[k + 1];
    EXPECT_LE(ratio, 2.5) << "band " << k << ": " << lines[k] << " lines, band " << k + 1 << ": "
                          << lines[k + 1];
    long bright_ink = 0, continued = 0;
    for (size_t r = 0; r < column[k].size(); ++r) {
      bright_ink += column[k + 1][r];
      continued += column[k + 1][r] && column[k][r];
    }
    EXPECT_GE(continued, bright_ink * 95 / 100) << "lines of band " << k + 1
                                                << " break at band " << k;
    EXPECT_EQ(line_ends(column[k + 1], column[k]).second, 0)
        << "b = 2: lines of band " << k + 1 << " end at band " << k << " in " << dir / "fig08.png";
  }
  // non-integer base
  const std::array<std::vector<bool>, 4> broken = band_columns(img, 1.5);
  int bright_lines = 0, ends = 0;
  std::ostringstream e;
  for (int k = 0; k + 1 < 4; ++k) {
    const auto [l, x] = line_ends(broken[k + 1], broken[k]);
    bright_lines += l;
    ends += x;
    e << " band " << k + 1 << ": " << x << " of " << l << " lines end;";
  }
  EXPECT_GE(bright_lines, 12) << e.str();
  EXPECT_GE(ends * 4, bright_lines) << "b = 1.5: too few lines break between bands:" << e.str()
                                    << " in " << dir / "fig08.png";
  // adjustment: m = (0, 1, -1) / sqrt 2
  const double m[3] = {0, std::sqrt(0.5), -std::sqrt(0.5)};
  std::array<double, 2> pole_adj{}, pole_off{}, side_adj{}, side_off{};
  const double r = 0.6, cx = 4.5, cy_adj = 0.75, cy_off = -0.65;
  for (int y = 0; y < H; ++y)
    for (int x = px(cx - r); x <= px(cx + r); ++x) {
      const double X = -6.0 + (x + 0.5) / 100, Y = 1.5 - (y + 0.5) / 100;
      for (int s = 0; s < 2; ++s) {
        const double dx = (X - cx) / r, dy = (Y - (s == 0 ? cy_adj : cy_off)) / r;
        const double rr = dx * dx + dy * dy;
        if (rr > 0.9 * 0.9) continue;  // keep off the silhouette
        const double nz = -std::sqrt(1 - rr);
        const double c[3] = {dy * m[2] - nz * m[1], nz * m[0] - dx * m[2], dx * m[1] - dy * m[0]};
        const double sin_nm = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        auto& pole = s == 0 ? pole_adj : pole_off;
        auto& side = s == 0 ? side_adj : side_off;
        if (sin_nm < 0.5) { pole[0] += ink(img, x, y); pole[1] += 1; }
        if (sin_nm > 0.9) { side[0] += ink(img, x, y); side[1] += 1; }
      }
    }
  ASSERT_GT(pole_adj[1], 300);
  ASSERT_GT(side_adj[1], 300);
  const double pa = pole_adj[0] / pole_adj[1], po = pole_off[0] / pole_off[1];
  const double sa = side_adj[0] / side_adj[1], so = side_off[0] / side_off[1];
  std::ostringstream t;
  t << "ink where |n x m| < 0.5: adjusted " << pa << ", off " << po
    << "; where > 0.9: adjusted " << sa << ", off " << so;
  EXPECT_LT(pa, 0.6 * po) << t.str();
  EXPECT_GT(sa, 0.8 * so) << t.str();
}


// ---- Fig. 3, the cartoon -----------------------------------------------------------------
// The header's "black ink lines in the shadow band" are drawn: against the same scene
// without them (Declare=Fig03_Lines=0), at least 100 pixels at 640x400 are at most half as
// bright (max channel) as without the lines. Measured: 281 (of 691 changed). The lines are
// few because little of this sunlit scene is in shadow. Mutation-checked: QMap_Toon's marks
// (lines in the band I < 1/8 only) in place of the scene's: 61 pixels (the snowman's hat),
// fails.
TEST(figures, Fig03CartoonDrawsInkLinesInTheShadow) {
  const fs::path dir = fresh_dir("figures", "Fig03CartoonDrawsInkLinesInTheShadow");
  constexpr int W = 640, H = 400;
  Image lines = render_figure("fig03_cartoon", dir, "lines", W, H);
  Image plain = render_figure("fig03_cartoon", dir, "plain", W, H, {"Declare=Fig03_Lines=0"});
  ASSERT_TRUE(lines.valid() && plain.valid());
  long black = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) black += 2 * lines.intensity(x, y) <= plain.intensity(x, y) && plain.intensity(x, y) > 0;
  EXPECT_GE(black, 100) << "no ink lines in the toon's shadow band of " << dir << ": " << black
                        << " pixels darkened by half";
}

// ---- Fig. 7 --------------------------------------------------------------------------
// At the docs size (640x480; the windows are fixed in the picture):
//  * the squiggled figure reads as scribble: in a window inside the vase (x 100-249,
//    y 200-379), the local thickness of each ink pixel (the shorter of its horizontal and
//    vertical runs of ink) has a median of at least 2 pixels, and that of each paper pixel
//    (its runs of paper: the gaps between the lines) at least 6. Measured: 4 and 10.
//  * the wall's fracture makes large blocks with blank cracks: in a window of the wall above
//    the bottle (x 300-619, y 30-124), at least 0.3% of the pixels are blank (their 5x5
//    neighbourhood all paper: wider than any of the blocks' white lines), and at least 30% of
//    the pixels have no blank pixel within 15 (inside a block). Measured: 0.8% and 54%. The
//    wood's knots are not measured.
// Mutation-checked: the figure's Q-map scale 0.04 again (dense hatching): median gap 4, fails;
// the wall's fracture removed: no blank pixel, fails; its period 6 instead of 30 (small
// blocks): 1.8% blank but no pixel 15 from a crack, fails.
namespace {
// The local thickness (min of horizontal and vertical run) of pixel (x, y) in ON.
int local_run(const std::vector<std::vector<bool>>& on, int x, int y) {
  const int H = int(on.size()), W = int(on[0].size());
  const bool v = on[y][x];
  auto run = [&](int dx, int dy) {
    int n = 1;
    for (int s : {1, -1})
      for (int xx = x + s * dx, yy = y + s * dy; xx >= 0 && xx < W && yy >= 0 && yy < H && on[yy][xx] == v;
           xx += s * dx, yy += s * dy)
        ++n;
    return n;
  };
  return std::min(run(1, 0), run(0, 1));
}
int median(std::vector<int> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

TEST(figures, Fig07ScribbleAndBlankCracks) {
  const fs::path dir = fresh_dir("figures", "Fig07ScribbleAndBlankCracks");
  constexpr int W = 640, H = 480;
  Image img = render_figure("fig07_squiggle_fracture", dir, "fig07", W, H);
  ASSERT_TRUE(img.valid());
  std::vector<std::vector<bool>> on(H, std::vector<bool>(W)), white(H, std::vector<bool>(W));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      on[y][x] = ink(img, x, y) > 0.5;
      const uint8_t* p = img.at(x, y);
      white[y][x] = std::min({p[0], p[1], p[2]}) > 240;
    }
  // the figure
  std::vector<int> lines, gaps;
  for (int y = 200; y < 380; ++y)
    for (int x = 100; x < 250; ++x) (on[y][x] ? lines : gaps).push_back(local_run(on, x, y));
  EXPECT_GE(median(lines), 2) << "the figure's lines are thin: " << dir / "fig07.png";
  EXPECT_GE(median(gaps), 6) << "the figure's lines are close (median gap " << median(gaps)
                             << " pixels): " << dir / "fig07.png";
  // the wall
  const int x0 = 300, x1 = 620, y0 = 30, y1 = 125, r = 2, R = 15;
  std::vector<std::vector<int>> sum(H + 1, std::vector<int>(W + 1, 0));  // prefix sums of blank
  long blank = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool b = x >= x0 && x < x1 && y >= y0 && y < y1;
      for (int yy = y - r; b && yy <= y + r; ++yy)
        for (int xx = x - r; b && xx <= x + r; ++xx) b = white[yy][xx];
      blank += b;
      sum[y + 1][x + 1] = sum[y][x + 1] + sum[y + 1][x] - sum[y][x] + b;
    }
  long inside = 0, n = 0;
  for (int y = y0 + R; y < y1 - R; ++y)
    for (int x = x0 + R; x < x1 - R; ++x) {
      ++n;
      inside += sum[y + R + 1][x + R + 1] - sum[y - R][x + R + 1] - sum[y + R + 1][x - R] + sum[y - R][x - R] == 0;
    }
  const long window = long(x1 - x0) * (y1 - y0);
  EXPECT_GE(blank * 1000, window * 3) << "the wall has no blank cracks: " << blank << " of " << window
                                      << " pixels blank in " << dir / "fig07.png";
  EXPECT_GE(inside * 10, n * 3) << "the wall's blocks are small: " << inside << " of " << n
                                << " pixels 15 from a crack in " << dir / "fig07.png";
}

// ---- Fig. 13, the fur ------------------------------------------------------------------
// The fur's marks are strokes, not static: at the docs size (640x400) the fur's in-marks drawn
// black on white (Declare=Fig13_Fur_Test=1) have, over the hat's pixels at least 3 pixels
// inside its outline (Fig13_Fur_Test=2, flat red), a median local thickness (the shorter of
// each ink pixel's horizontal and vertical runs, as for Fig. 7) of at least 3 pixels, and
// cover between 5% and 80% of the hat (they are drawn in its darker bands only, and brown
// shows between them). Measured: median 5 pixels, 10% of the hat inked (squiggle amplitude
// 0.8 and wavelength 1.5, the last pass's, gave 3). Mutation-checked: the slabs' width 0.2
// instead of 0.5: median 2 pixels, 4% inked, fails.
TEST(figures, Fig13FurMarksAreStrokes) {
  const fs::path dir = fresh_dir("figures", "Fig13FurMarksAreStrokes");
  constexpr int W = 640, H = 400;
  const std::string s = "fig13_colour_composition";
  Image fur = render_figure(s, dir, "fur", W, H, {"Declare=Fig13_Fur_Test=1"});
  Image hat = render_figure(s, dir, "hat", W, H, {"Declare=Fig13_Fur_Test=2"});
  ASSERT_TRUE(fur.valid() && hat.valid());
  auto red = [&](int x, int y) {
    const uint8_t* p = hat.at(x, y);
    return p[0] > 200 && p[1] < 60 && p[2] < 60;
  };
  std::vector<std::vector<bool>> on(H, std::vector<bool>(W));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) on[y][x] = ink(fur, x, y) > 0.5;
  std::vector<int> runs;
  long inside = 0, inked = 0;
  constexpr int m = 3;
  for (int y = m; y < H - m; ++y)
    for (int x = m; x < W - m; ++x) {
      bool in = true;
      for (int d = -m; d <= m && in; ++d) in = red(x + d, y) && red(x, y + d);
      if (!in) continue;
      ++inside;
      if (!on[y][x]) continue;
      ++inked;
      runs.push_back(local_run(on, x, y));
    }
  std::ostringstream t;
  t << inked << " of " << inside << " hat pixels inked, median thickness " << median(runs) << " ("
    << dir << ")";
  std::cout << "measured: " << t.str() << "\n";
  ASSERT_GT(inside, 5000) << t.str();
  EXPECT_GE(median(runs), 3) << "the fur's marks are thin: " << t.str();
  EXPECT_GE(inked * 20, inside) << "hardly any fur marks: " << t.str();
  EXPECT_LE(inked * 5, inside * 4) << "the fur is solid ink: " << t.str();
}

// ---- Fig. 14, the gallery -------------------------------------------------------------
// The pen-and-ink bottle is in view, not hidden behind the cut-away vase: drawn flat red
// (Declare=Fig14_Mask=1, everything else as it is) it covers at least 90% of the pixels it
// covers alone (Fig14_Mask=2), and at least 500 at 400x225. Measured: 1632 of 1632. Mutation-checked:
// the bottle and the vase put back where they stood (bottle <-3.2, 0, 0.9> behind the vase at
// <-2.4, 0.58, -0.8>): 307 of 1187 (26%) in view, the test fails.
TEST(figures, Fig14GalleryPenBottleInView) {
  const fs::path dir = fresh_dir("figures", "Fig14GalleryPenBottleInView");
  constexpr int W = 400, H = 225;
  Image all = render_figure("fig14_gallery", dir, "in_scene", W, H, {"Declare=Fig14_Mask=1"});
  Image alone = render_figure("fig14_gallery", dir, "alone", W, H, {"Declare=Fig14_Mask=2"});
  ASSERT_TRUE(all.valid() && alone.valid());
  auto red = [](const Image& img, int x, int y) {
    const uint8_t* p = img.at(x, y);
    return p[0] > 200 && p[1] < 60 && p[2] < 60;
  };
  long seen = 0, full = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      full += red(alone, x, y);
      seen += red(alone, x, y) && red(all, x, y);
    }
  ASSERT_GE(full, 500) << "the bottle alone covers too few pixels of " << dir;
  EXPECT_GE(seen * 10, full * 9) << "the pen-and-ink bottle is hidden: " << seen << " of "
                                 << full << " of its pixels in view in " << dir;
}

// Each panel's point, for three of the gallery's styles, with the object ids of
// Declare=Fig14_Mask=3 (pen-and-ink bottle red, cut-away vase green, toon ball blue), over each
// object's pixels whose 3x3 neighbourhood is all of it:
//  * the pen-and-ink bottle is black ink on white paper: at least 95% of its pixels are neutral
//    (channels within 16 of each other), at least 10% dark (below 64) and 10% light (above 190);
//  * the cut-away vase opens holes: against the vase made solid (Fig14_Mask=4, the same finish
//    without the Q-map), at least 15% of its pixels are kept bars (within 2: photoreal there) and
//    at least 15% holes (off by more than 20: the inside or what lies behind shows);
//  * the toon ball is flat bands: at most 6 colours (each channel in steps of 4) cover 80% of
//    its pixels;
//  * the reversed-shadow bottle (ids yellow) is white ink on black, densest in the dark: with its
//    lit colour L (Fig14_Mask=5) for I, its pixels with I < 0.3 are on average at least 0.1
//    brighter (of 255) than those with I > 0.5;
//  * the tinted-shadow bottle (ids magenta) is tinged green in its shade only: against its L, the
//    mean green shift ((g - r) / (r + g + b)) is at least 0.03 over its pixels with I < 0.5 and
//    below 0.01 in size over those with I > 0.7.
// Measured at 400x225: the bottle 1426 px, all neutral, 59% dark, 23% light; the cut-away 693
// px, 24% holes, 55% bars; the toon ball 509 px, 2 colours; the reversed bottle 0.42 in the dark
// (108 px), 0.09 in the light (177 px); the tinted bottle's shift 0.32 in the shade (460 px), 0
// in the light (513 px). Mutation-checked (each failing its own checks): the bottle in
// QMap_F_Pen_And_Ink (sepia on cream): 0 neutral; the cut-away's finish QMap_F_Photoreal: 0
// holes; the toon ball's QMap_F_Photoreal: 54 colours; the reversed bottle in
// QMap_F_Cross_Hatch: 0.12 in the dark, 0.49 in the light; the tinted bottle photoreal: shift 0.
TEST(figures, Fig14GalleryPanelsShowTheirStyles) {
  const fs::path dir = fresh_dir("figures", "Fig14GalleryPanelsShowTheirStyles");
  constexpr int W = 400, H = 225;
  Image fig = render_figure("fig14_gallery", dir, "figure", W, H);
  Image ids = render_figure("fig14_gallery", dir, "ids", W, H, {"Declare=Fig14_Mask=3"});
  Image behind = render_figure("fig14_gallery", dir, "solid", W, H, {"Declare=Fig14_Mask=4"});
  Image lit = render_figure("fig14_gallery", dir, "lit", W, H, {"Declare=Fig14_Mask=5"});
  ASSERT_TRUE(fig.valid() && ids.valid() && behind.valid() && lit.valid());
  auto inside = [&](int x, int y, int r, int g, int b) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= W || yy >= H || !ids.is_rgb(xx, yy, r, g, b)) return false;
      }
    return true;
  };
  long pen = 0, neutral = 0, dark = 0, light = 0, vase = 0, holes = 0, bars = 0, ball = 0;
  long rev_dark = 0, rev_light = 0, tint_shade = 0, tint_lit = 0;
  double rev_dark_i = 0, rev_light_i = 0, tint_shade_g = 0, tint_lit_g = 0;
  auto green = [](const uint8_t* p) { return (p[1] - p[0]) / (p[0] + p[1] + p[2] + 1.0); };
  std::map<int, long> colours;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t *f = fig.at(x, y), *b = behind.at(x, y);
      if (inside(x, y, 255, 0, 0)) {
        ++pen;
        neutral += std::max({f[0], f[1], f[2]}) - std::min({f[0], f[1], f[2]}) <= 16;
        dark += fig.intensity(x, y) < 64;
        light += std::min({f[0], f[1], f[2]}) > 190;
      } else if (inside(x, y, 0, 255, 0)) {
        ++vase;
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(f[c] - b[c]));
        bars += d <= 2;
        holes += d > 20;
      } else if (inside(x, y, 0, 0, 255)) {
        ++ball;
        ++colours[(f[0] / 4) << 16 | (f[1] / 4) << 8 | (f[2] / 4)];
      } else if (inside(x, y, 255, 255, 0)) {
        const double I = lit.intensity(x, y) / 255.0;
        if (I < 0.3) { ++rev_dark; rev_dark_i += fig.intensity(x, y) / 255.0; }
        if (I > 0.5) { ++rev_light; rev_light_i += fig.intensity(x, y) / 255.0; }
      } else if (inside(x, y, 255, 0, 255)) {
        const double I = lit.intensity(x, y) / 255.0, g = green(f) - green(lit.at(x, y));
        if (I < 0.5) { ++tint_shade; tint_shade_g += g; }
        if (I > 0.7) { ++tint_lit; tint_lit_g += g; }
      }
    }
  std::vector<long> counts;
  for (const auto& c : colours) counts.push_back(c.second);
  std::sort(counts.rbegin(), counts.rend());
  int k80 = 0;
  for (long covered = 0; k80 < int(counts.size()) && covered * 5 < ball * 4; ++k80) covered += counts[k80];
  std::ostringstream t;
  t << "pen bottle " << pen << " px: " << neutral << " neutral, " << dark << " dark, " << light
    << " light; cut-away " << vase << " px: " << holes << " holes, " << bars << " bars; toon ball " << ball
    << " px: " << k80 << " colours cover 80%; reversed bottle " << rev_dark << " dark px at "
    << rev_dark_i / std::max(1L, rev_dark) << ", " << rev_light << " light px at " << rev_light_i / std::max(1L, rev_light)
    << "; tinted bottle " << tint_shade << " shade px shift " << tint_shade_g / std::max(1L, tint_shade) << ", "
    << tint_lit << " lit px shift " << tint_lit_g / std::max(1L, tint_lit) << " (" << dir << ")";
  std::cout << "measured: " << t.str() << "\n";
  ASSERT_GE(pen, 300) << t.str();
  ASSERT_GE(vase, 200) << t.str();
  ASSERT_GE(ball, 200) << t.str();
  EXPECT_GE(neutral * 100, pen * 95) << "the pen-and-ink bottle is not black on white: " << t.str();
  EXPECT_GE(dark * 10, pen) << t.str();
  EXPECT_GE(light * 10, pen) << t.str();
  EXPECT_GE(holes * 100, vase * 15) << "the cut-away has no holes: " << t.str();
  EXPECT_GE(bars * 100, vase * 15) << "the cut-away has no bars: " << t.str();
  EXPECT_LE(k80, 6) << "the toon ball is not flat bands: " << t.str();
  ASSERT_GE(rev_dark, 50) << t.str();
  ASSERT_GE(rev_light, 50) << t.str();
  EXPECT_GE(rev_dark_i / rev_dark, rev_light_i / rev_light + 0.1) << "the reversed shadow is not pale: " << t.str();
  ASSERT_GE(tint_shade, 50) << t.str();
  ASSERT_GE(tint_lit, 30) << t.str();
  EXPECT_GE(tint_shade_g / tint_shade, 0.03) << "the shade is not tinged green: " << t.str();
  EXPECT_LT(std::fabs(tint_lit_g / tint_lit), 0.01) << "the tint reaches the light: " << t.str();
}

// The other six panels' points, with the object ids of Declare=Fig14_Mask=3 (the ink-wash
// bottle orange, the pastel bottle violet, the marble vase azure, the wooden table lime, the fur
// hat rose, the half-tone ball cyan) and the panels' lit colour L (Fig14_Mask=5: each in
// QMap_Photoreal; I is L's largest channel), over each object's pixels whose 3x3 neighbourhood
// is all of it. "Texture" is the mean largest channel difference to the right and lower
// neighbours (both inside), of 255:
//  * the ink-wash bottle is washes of its own blue, flat where lit and deeper in the dark: mean
//    warmth (r - b) / (r + g + b) at most -0.2; mean ink (1 - largest channel) where I < 0.35 at
//    least 0.15 above that where I > 0.6; steps above 64 between neighbours under 25% of the
//    pairs; the commonest colour (channels in steps of 4: the flat diffuse D) at least 20%;
//  * the pastel bottle is pale coloured chalk strokes, not black: at most 1% of its pixels below
//    64, mean saturation (max - min) / max at least 0.2, at least 90% lighter than L, and a
//    texture at least 0.02 above L's;
//  * the marble vase has pale, low-contrast veins over part of it: 20% to 75% of its pixels off L
//    (by more than 8), at least 90% of those lighter than L, by at most 0.35 on average;
//  * the wooden table is brown grain, banded: warmth at least 0.2, texture at least 0.03 above
//    L's, and the grain's lines (mostly receding, so across the rows) make steps along a row at
//    least 1.3 times those down a column;
//  * the fur hat (its pigment white) is brown strokes with dark hairs: warmth at least 0.02,
//    texture at least 0.1 above L's, at least 10% of its pixels below 64;
//  * the half-tone ball is black-and-white dots that grow in the shadow: at least half its
//    pixels below 64 or above 190, mean ink where I < 0.35 at least 0.2 above that where I > 0.6,
//    and in the light (I > 0.5) its ink pixels (below 128) in small 4-connected pieces, the
//    largest at most 40% of them (hatching's lines run across the ball).
// Measured at 400x225: the ink wash 998 px, warmth -0.44, ink 0.54 (dark, 155 px) and 0.27
// (light, 184 px), 15% hard steps, commonest colour 30%; the pastel 1520 px, 0 black,
// saturation 0.35, all lighter, texture 0.056 (L 0.021); the marble 1368 px, 54% off L, all of
// them lighter, by 0.27; the table 7737 px, warmth 0.36, texture 0.091 (L 0.013), steps 0.113
// along and 0.069 down; the fur 1099 px, warmth 0.05, texture 0.23 (L 0.022), 48% dark; the
// half-tone 375 px, 74% black or white, ink 0.77 and 0.32, in the light 71 ink px in 10
// pieces, the largest 15. Mutation-checked (each failing): all six in QMap_F_Photoreal: the
// wash's commonest colour 7%; the pastel's texture 0.026 (L 0.021) and 8% lighter; the marble
// 9% off L; the table's texture 0.012 and steps 0.006 along, 0.019 down; the fur's warmth 0,
// texture 0.022, 9% dark; the half-tone 25% black or white, 10 ink px in the light. Each in
// another style: the ink wash in QMap_F_Pen_And_Ink (warmth 0.35); the pastel in
// QMap_F_Cross_Hatch (56% black, saturation 0, 32% lighter); the marble in QMap_F_Marble (the
// library's bolder veins, width 0.3 and white: 92% off L); the table in QMap_F_Pastel (warmth
// 0.11, steps 0.059 along and 0.064 down); the fur in QMap_F_Pastel (warmth 0.012, texture
// 0.049, 0 dark); the half-tone in QMap_F_Cross_Hatch (in the light 80 ink px, one piece of 72).
TEST(figures, Fig14GalleryTexturePanelsShowTheirStyles) {
  const fs::path dir = fresh_dir("figures", "Fig14GalleryTexturePanelsShowTheirStyles");
  constexpr int W = 400, H = 225;
  Image fig = render_figure("fig14_gallery", dir, "figure", W, H);
  Image ids = render_figure("fig14_gallery", dir, "ids", W, H, {"Declare=Fig14_Mask=3"});
  Image lit = render_figure("fig14_gallery", dir, "lit", W, H, {"Declare=Fig14_Mask=5"});
  ASSERT_TRUE(fig.valid() && ids.valid() && lit.valid());
  struct Panel {
    const char* name;
    int r, g, b;
    long n = 0, hard = 0, pairs = 0, dark_n = 0, light_n = 0, black = 0, flat = 0, differ = 0;
    long lighter = 0, dark_off = 0, light_off = 0, vpairs = 0, hpairs = 0;
    double tex = 0, lit_tex = 0, dark_ink = 0, light_ink = 0, sat = 0, warm = 0, diff = 0;
    double vtex = 0, htex = 0;
    std::map<int, long> colours;
  };
  std::array<Panel, 6> panels{{{"ink-wash bottle", 255, 127, 0},
                                {"pastel bottle", 127, 0, 255},
                                {"marble vase", 0, 127, 255},
                                {"wooden table", 127, 255, 0},
                                {"fur hat", 255, 0, 127},
                                {"half-tone ball", 0, 255, 255}}};
  auto same = [&](int x, int y, const Panel& p) {
    if (x < 0 || y < 0 || x >= W || y >= H) return false;
    const uint8_t* q = ids.at(x, y);  // 0.5 comes out 127 or 128
    return std::abs(q[0] - p.r) <= 2 && std::abs(q[1] - p.g) <= 2 && std::abs(q[2] - p.b) <= 2;
  };
  auto inside = [&](int x, int y, const Panel& p) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (!same(x + dx, y + dy, p)) return false;
    return true;
  };
  auto step = [](const Image& img, int x0, int y0, int x1, int y1) {
    const uint8_t *a = img.at(x0, y0), *b = img.at(x1, y1);
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[c] - b[c]));
    return d;
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (Panel& p : panels) {
        if (!inside(x, y, p)) continue;
        const uint8_t *f = fig.at(x, y), *l = lit.at(x, y);
        const double I = lit.intensity(x, y) / 255.0, v = fig.intensity(x, y) / 255.0;
        const int mx = std::max({f[0], f[1], f[2]}), mn = std::min({f[0], f[1], f[2]});
        ++p.n;
        if (I < 0.35) { ++p.dark_n; p.dark_ink += 1 - v; }
        if (I > 0.6) { ++p.light_n; p.light_ink += 1 - v; }
        p.black += mx < 64;
        p.flat += mx < 64 || mn > 190;
        p.sat += mx > 0 ? double(mx - mn) / mx : 0;
        p.warm += (f[0] - f[2]) / (f[0] + f[1] + f[2] + 1.0);
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(f[c] - l[c]));
        if (d > 8) {
          ++p.differ;
          p.diff += d / 255.0;
          p.lighter += fig.intensity(x, y) > lit.intensity(x, y);
          p.dark_off += I < 0.35;
          p.light_off += I > 0.6;
        }
        ++p.colours[(f[0] / 4) << 16 | (f[1] / 4) << 8 | (f[2] / 4)];
        for (const auto& o : {std::array<int, 2>{1, 0}, std::array<int, 2>{0, 1}}) {
          if (!inside(x + o[0], y + o[1], p)) continue;
          const int s = step(fig, x, y, x + o[0], y + o[1]);
          ++p.pairs;
          p.tex += s / 255.0;
          p.lit_tex += step(lit, x, y, x + o[0], y + o[1]) / 255.0;
          p.hard += s > 64;
          if (o[0]) { ++p.hpairs; p.htex += s / 255.0; } else { ++p.vpairs; p.vtex += s / 255.0; }
        }
      }
  // the half-tone's marks are dots: in the ball's light (I > 0.5), the ink pixels (largest channel
  // below 128) fall into small 4-connected pieces, where hatching's lines run across the ball
  const Panel& ball = panels[5];
  std::vector<char> seen(size_t(W) * H, 0);
  long dot_ink = 0, largest = 0, pieces = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      auto ink_px = [&](int u, int v) {
        return inside(u, v, ball) && lit.intensity(u, v) > 127 && fig.intensity(u, v) < 128;
      };
      if (seen[size_t(y) * W + x] || !ink_px(x, y)) continue;
      std::vector<std::array<int, 2>> stack{{x, y}};
      seen[size_t(y) * W + x] = 1;
      long size = 0;
      while (!stack.empty()) {
        const auto [u, v] = stack.back();
        stack.pop_back();
        ++size;
        for (const auto& o : {std::array<int, 2>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int uu = u + o[0], vv = v + o[1];
          if (uu < 0 || vv < 0 || uu >= W || vv >= H || seen[size_t(vv) * W + uu] || !ink_px(uu, vv)) continue;
          seen[size_t(vv) * W + uu] = 1;
          stack.push_back({uu, vv});
        }
      }
      dot_ink += size;
      ++pieces;
      largest = std::max(largest, size);
    }
  std::ostringstream t;
  t.precision(3);
  t << "half-tone ink in the light " << dot_ink << " px in " << pieces << " pieces, largest " << largest << "; ";
  for (Panel& p : panels) {
    const double n = std::max(1L, p.n), pr = std::max(1L, p.pairs);
    t << p.name << " " << p.n << " px: texture " << p.tex / pr << " (L " << p.lit_tex / pr
      << "), hard steps " << double(p.hard) / pr << ", ink " << p.dark_ink / std::max(1L, p.dark_n)
      << " where I < 0.35 (" << p.dark_n << " px) and " << p.light_ink / std::max(1L, p.light_n)
      << " where I > 0.6 (" << p.light_n << " px), black " << p.black / n << ", black or white "
      << p.flat / n << ", saturation " << p.sat / n << ", warmth " << p.warm / n << ", off L "
      << p.differ / n << " by " << p.diff / std::max(1L, p.differ) << " (" << p.lighter << " lighter, "
      << p.dark_off << " where I < 0.35, " << p.light_off << " where I > 0.6), steps across "
      << p.vtex / std::max(1L, p.vpairs) << " down, " << p.htex / std::max(1L, p.hpairs)
      << " along, commonest colour " << std::max_element(p.colours.begin(), p.colours.end(), [](auto& a, auto& b) { return a.second < b.second; })->second / n << "; ";
  }
  t << "(" << dir << ")";
  std::cout << "measured: " << t.str() << "\n";
  for (const Panel& p : panels) ASSERT_GE(p.n, 150) << p.name << ": " << t.str();
  for (const Panel& p : panels) ASSERT_GE(p.dark_n, 50) << p.name << ": " << t.str();
  auto mean = [](double sum, long n) { return sum / std::max(1L, n); };
  auto common = [](const Panel& p) {
    long m = 0;
    for (const auto& c : p.colours) m = std::max(m, c.second);
    return double(m) / p.n;
  };
  const Panel &wash = panels[0], &pastel = panels[1], &marble = panels[2], &wood = panels[3],
              &fur = panels[4], &dots = panels[5];
  // ink wash: washes of the bottle's own blue, flat in the light, deeper in the dark
  EXPECT_LE(wash.warm / wash.n, -0.2) << "the ink wash is not the bottle's blue: " << t.str();
  EXPECT_GE(mean(wash.dark_ink, wash.dark_n), mean(wash.light_ink, wash.light_n) + 0.15)
      << "the wash does not follow the light: " << t.str();
  EXPECT_LE(wash.hard * 4, wash.pairs) << "the wash has hard ink edges: " << t.str();
  EXPECT_GE(common(wash), 0.2) << "the wash is not flat: " << t.str();
  // pastel: pale coloured chalk over the lit colour, no black, a stroke texture
  EXPECT_LE(pastel.black * 100, pastel.n) << "the pastel has black marks: " << t.str();
  EXPECT_GE(pastel.sat / pastel.n, 0.2) << "the pastel is not coloured: " << t.str();
  EXPECT_GE(pastel.lighter * 10, pastel.n * 9) << "the pastel's chalk is not pale: " << t.str();
  EXPECT_GE(mean(pastel.tex, pastel.pairs), mean(pastel.lit_tex, pastel.pairs) + 0.02)
      << "the pastel has no strokes: " << t.str();
  // marble: pale veins over part of the stone, of low contrast
  EXPECT_GE(marble.differ * 5, marble.n) << "the marble has no veins: " << t.str();
  EXPECT_LE(marble.differ * 4, marble.n * 3) << "the marble is all veins: " << t.str();
  EXPECT_GE(marble.lighter * 10, marble.differ * 9) << "the marble's veins are not pale: " << t.str();
  EXPECT_LE(mean(marble.diff, marble.differ), 0.35) << "the marble's veins are bold: " << t.str();
  // wood: brown grain, banded (the grain's lines cross a row more often than a column)
  EXPECT_GE(wood.warm / wood.n, 0.2) << "the table is not brown: " << t.str();
  EXPECT_GE(mean(wood.tex, wood.pairs), mean(wood.lit_tex, wood.pairs) + 0.03)
      << "the table has no grain: " << t.str();
  EXPECT_GE(mean(wood.htex, wood.hpairs), 1.3 * mean(wood.vtex, wood.vpairs))
      << "the table's grain is not banded: " << t.str();
  // fur: brown over the white hat, a stroke texture of dark hairs
  EXPECT_GE(fur.warm / fur.n, 0.02) << "the fur is not brown: " << t.str();
  EXPECT_GE(mean(fur.tex, fur.pairs), mean(fur.lit_tex, fur.pairs) + 0.1)
      << "the fur has no strokes: " << t.str();
  EXPECT_GE(fur.black * 10, fur.n) << "the fur has no dark hairs: " << t.str();
  // half-tone: black dots on white, larger in the shadow
  EXPECT_GE(dots.flat * 2, dots.n) << "the half-tone is not black and white: " << t.str();
  EXPECT_GE(mean(dots.dark_ink, dots.dark_n), mean(dots.light_ink, dots.light_n) + 0.2)
      << "the half-tone's dots do not grow in the shadow: " << t.str();
  ASSERT_GE(dot_ink, 20) << t.str();
  EXPECT_LE(largest * 5, dot_ink * 2) << "the half-tone's marks are not dots: " << t.str();
}

// ---- Fig. 14, the falling bottle's tinged shadow ------------------------------------------
// "The falling bottle with tinged shadow": the shadows are tinged green (a second Q-map lays
// translucent green lines over the floor's and table's shadow hatching), and the tinge falls
// with the bottle. At 320x240, against Declare=Bottle_Tint=0 at the same clock, the pixels the
// tinge changes are at least 1% of the picture and green (mean (g - r) / (r + g + b) shift at
// least 0.03), and between clocks 0.2 and 0.5 the tinged pixels move: at least 300 are tinged
// at one clock and not at the other, each way. Measured: 5062 and 4734 pixels tinged, shift
// 0.14, 888 and 560 moved. Mutation-checked: the bottle held at clock 0.2 (T = 0.2): 0 moved,
// fails; the tinge grey (rgbt <0.4, 0.4, 0.4, 0.6>): shift 0.005, fails.
TEST(figures, Fig14FallingBottleShadowIsTingedAndFalls) {
  const fs::path dir = fresh_dir("figures", "Fig14FallingBottleShadowIsTingedAndFalls");
  constexpr int W = 320, H = 240;
  const std::string s = "fig14_falling_bottle";
  std::vector<std::vector<bool>> tinged;
  std::ostringstream t;
  for (const char* k : {"0.2", "0.5"}) {
    const Image fig = render_figure(s, dir, std::string("tinged_") + k, W, H, {std::string("+K") + k});
    const Image plain = render_figure(s, dir, std::string("plain_") + k, W, H, {std::string("+K") + k, "Declare=Bottle_Tint=0"});
    ASSERT_TRUE(fig.valid() && plain.valid());
    std::vector<bool> v(size_t(W) * H);
    long n = 0;
    double green = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint8_t *f = fig.at(x, y), *p = plain.at(x, y);
        if (f[0] == p[0] && f[1] == p[1] && f[2] == p[2]) continue;
        v[size_t(y) * W + x] = true;
        ++n;
        green += (f[1] - f[0]) / (f[0] + f[1] + f[2] + 1.0) - (p[1] - p[0]) / (p[0] + p[1] + p[2] + 1.0);
      }
    t << " clock " << k << ": " << n << " pixels tinged, green shift " << green / std::max(1L, n) << ";";
    EXPECT_GE(n * 100, long(W) * H) << "hardly any tinge at clock " << k;
    EXPECT_GE(green / std::max(1L, n), 0.03) << "the tinge is not green at clock " << k;
    tinged.push_back(v);
  }
  long only_first = 0, only_second = 0;
  for (size_t i = 0; i < tinged[0].size(); ++i) {
    only_first += tinged[0][i] && !tinged[1][i];
    only_second += !tinged[0][i] && tinged[1][i];
  }
  t << " tinged at 0.2 only " << only_first << ", at 0.5 only " << only_second << " (" << dir << ")";
  std::cout << "measured:" << t.str() << "\n";
  EXPECT_GE(only_first, 300) << "the tinged shadow does not move:" << t.str();
  EXPECT_GE(only_second, 300) << "the tinged shadow does not move:" << t.str();
}

// ---- Fig. 14, the crate ----------------------------------------------------------------
// "Profile" and "inner" edges drawn differently: in the test variant the profile is pure red
// and the inner lines pure blue on a white model. Both kinds are drawn, and the profile is
// the heavier line: each line pixel's local thickness is the shorter of its horizontal and
// vertical runs of that colour, and the profile's median is at least 1.8 times the inner
// lines' (widths 0.007 and 0.0025 of the image width). Mutation-checked: with the two
// widths swapped the ratio is below 1 and the test fails.
TEST(figures, Fig14CrateProfileHeavierThanInner) {
  const fs::path dir = fresh_dir("figures", "Fig14CrateProfileHeavierThanInner");
  constexpr int W = 400, H = 300;
  Image img = render_figure("fig14_crate", dir, "crate", W, H, {"Declare=Fig14_Crate_Test=1"});
  ASSERT_TRUE(img.valid());
  // 0 none, 1 red (profile), 2 blue (inner): the dominant channel well above the others.
  auto kind = [&](int x, int y) {
    const uint8_t* p = img.at(x, y);
    if (p[0] > 200 && p[1] < 110 && p[2] < 110) return 1;
    if (p[2] > 200 && p[0] < 110 && p[1] < 110) return 2;
    return 0;
  };
  std::vector<int> k(static_cast<size_t>(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) k[static_cast<size_t>(y) * W + x] = kind(x, y);
  auto at = [&](int x, int y) { return (x < 0 || y < 0 || x >= W || y >= H) ? 0 : k[static_cast<size_t>(y) * W + x]; };
  std::vector<int> thickness[3];
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int c = at(x, y);
      if (c == 0) continue;
      int h = 1, v = 1;
      for (int d = 1; at(x - d, y) == c; ++d) ++h;
      for (int d = 1; at(x + d, y) == c; ++d) ++h;
      for (int d = 1; at(x, y - d) == c; ++d) ++v;
      for (int d = 1; at(x, y + d) == c; ++d) ++v;
      thickness[c].push_back(std::min(h, v));
    }
  ASSERT_GT(thickness[1].size(), 300u) << "no profile drawn";
  ASSERT_GT(thickness[2].size(), 150u) << "no inner lines drawn";
  auto median = [](std::vector<int> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return static_cast<double>(v[v.size() / 2]);
  };
  const double profile = median(thickness[1]), inner = median(thickness[2]);
  EXPECT_GE(profile, 1.8 * inner) << "profile " << profile << " px, inner " << inner << " px";
}


// ---- Fig. 14, the face -------------------------------------------------------------------
// "Shallow" inner edges filtered out: the head is a mesh2 with flat facets, and its inner
// lines are drawn only where two facets meet at more than the crease angle. Lines alone
// (Face_Test), as dark pixels: at 5 degrees nearly every facet edge is drawn, at 28 only the
// features (eyes, nose, lips, ears): fewer than half as many, yet clearly more than the
// profile alone (180 degrees: no inner line). Mutation-checked: with the crease angle
// ignored (every facet edge a crease) 5 and 28 degrees draw the same and the test fails.
TEST(figures, Fig14FaceFiltersShallowEdges) {
  const fs::path meshes = QMAP_SCENE_MESH_DIR_DEFAULT;  // head.inc: scenes/CMakeLists.txt
  if (meshes.empty()) GTEST_SKIP() << "no scene meshes (head.inc, the superbuild's scene-meshes) in this configuration";
  const fs::path dir = fresh_dir("figures", "Fig14FaceFiltersShallowEdges");
  auto dark = [&](int crease) {
    RenderOptions o;
    o.width = o.height = 300;
    o.library_paths = {meshes};
    o.extra = {"File_Gamma=1.0", "Declare=Face_Test=1", "Declare=Face_Crease=" + std::to_string(crease)};
    const fs::path png = dir / ("face_" + std::to_string(crease) + ".png");
    const RunResult r = render(config().patched, figure_scene("fig14_face_mesh"), png, o);
    EXPECT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err);
    const Image img = read_image(png);
    long n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) n += img.intensity(x, y) < 128;
    return n;
  };
  const long all = dark(5), features = dark(28), profile = dark(180);
  EXPECT_GT(profile, 300) << "no profile";
  EXPECT_LT(features, all / 2) << "28 degrees: " << features << " line pixels, 5 degrees: " << all;
  EXPECT_GT(features, profile + 300) << "28 degrees draws no features: " << features << " against " << profile;
}

// ---- Fig. 5 --------------------------------------------------------------------------
// The skull's voxels with slabs of each axis, checked voxel by voxel against an analytic
// re-projection: the test reads skull_2.9.inr itself, and for each pixel of an orthographic
// view along +axis (Declare=Fig05_Axis, 4 pixels per voxel) marches the voxel column under the
// pixel centre to the first voxel at or above 2.9. That voxel's index i along the axis says
// what the pixel must show: black when (i - 8) mod 16 = 0 (the slab's middle voxel), the lit
// bone colour when it is 1 or 15 (the two other voxels of the three-voxel slab), the pale veil
// otherwise. Constants as in scenes/fig05_voxel_slabs.pov and scenes/CMakeLists.txt.
namespace fig05 {
constexpr int kN = 64, kVoxelPx = 4, kGap = 16, kOffset = 8;
constexpr float kIso = 2.9f;

fs::path mesh_dir() {
  const char* v = std::getenv("QMAP_SCENE_MESH_DIR");
  return (v && *v) ? fs::path(v) : fs::path(QMAP_SCENE_MESH_DIR_DEFAULT);
}

// skull_2.9.inr: 64^3 little-endian floats after a 256-byte header (checked, not parsed).
std::vector<float> read_skull(std::string& error) {
  const fs::path f = mesh_dir() / "skull_2.9.inr";
  std::ifstream in(f, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string h = bytes.substr(0, 256);
  if (bytes.size() != 256 + 4u * kN * kN * kN || h.find("XDIM=64\nYDIM=64\nZDIM=64\n") ==
          std::string::npos || h.find("TYPE=float\nPIXSIZE=32 bits\nCPU=decm\n") == std::string::npos ||
      h.compare(252, 4, "##}\n") != 0) {
    error = f.string() + ": not the 64^3 little-endian float skull (build the scene-meshes target)";
    return {};
  }
  std::vector<float> v(size_t(kN) * kN * kN);
  std::memcpy(v.data(), bytes.data() + 256, v.size() * 4);
  return v;
}
}  // namespace fig05

TEST(figures, Fig05SlabsAreThreeVoxelsWithABlackMiddle) {
  using namespace fig05;
  if (mesh_dir().empty()) GTEST_SKIP() << "no scene meshes (skull_2.9.inr) in this configuration";
  std::string error;
  const std::vector<float> vol = read_skull(error);
  ASSERT_TRUE(error.empty()) << error;
  auto solid = [&](const int c[3]) { return vol[(size_t(c[2]) * kN + c[1]) * kN + c[0]] >= kIso; };
  const fs::path dir = fresh_dir("figures", "Fig05SlabsAreThreeVoxelsWithABlackMiddle");
  for (int axis = 0; axis < 3; ++axis) {
    const int across = (axis + 1) % 3, up = (axis + 2) % 3;  // the scene's Across and Up
    RenderOptions o;
    o.width = o.height = kN * kVoxelPx;
    o.library_paths = {mesh_dir()};
    o.extra = {"File_Gamma=1.0", "Declare=Fig05_Axis=" + std::to_string(axis + 1)};
    const std::string tag = "axis" + std::to_string(axis + 1);
    const fs::path png = dir / (tag + ".png");
    const RunResult r = render(config().patched, figure_scene("fig05_voxel_slabs"), png, o);
    ASSERT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n"
                        << tail(r.out + r.err);
    const Image img = read_image(png);
    ASSERT_TRUE(img.valid()) << png << ": " << img.error;
    // expected class 0 black, 1 slab (lit), 2 pale; counts [expected][seen], seen 3: other
    long count[3][4] = {};
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        // only the two middle pixels of each voxel across and up: far from voxel edges
        if (x % kVoxelPx == 0 || x % kVoxelPx == kVoxelPx - 1 || y % kVoxelPx == 0 || y % kVoxelPx == kVoxelPx - 1) continue;
        int c[3];
        c[across] = x / kVoxelPx;
        c[up] = kN - 1 - y / kVoxelPx;  // image rows go down, the Up axis goes up
        int i = 0;
        for (c[axis] = 0; c[axis] < kN && !solid(c); ++c[axis]) {}
        if (c[axis] == kN) continue;  // background
        i = c[axis];
        const int e = ((i - kOffset) % kGap + kGap) % kGap;
        const int expected = e == 0 ? 0 : (e == 1 || e == kGap - 1) ? 1 : 2;
        const uint8_t* p = img.at(x, y);
        const int R = p[0], G = p[1], B = p[2];
        int seen = 3;
        if (R + G + B < 10) seen = 0;
        else if (R > 20 && B < 0.5 * R && G < 0.8 * R) seen = 1;
        else if (R > 140 && B > 0.62 * R) seen = 2;
        ++count[expected][seen];
      }
    std::ostringstream t;
    for (int e = 0; e < 3; ++e) {
      t << "\n  expected " << (e == 0 ? "black" : e == 1 ? "slab" : "pale") << ":";
      for (int s = 0; s < 4; ++s) t << " " << count[e][s];
    }
    const std::string msg = tag + " of " + png.string() + " (seen black, slab, pale, other):" + t.str();
    for (int e = 0; e < 3; ++e) {
      const long total = count[e][0] + count[e][1] + count[e][2] + count[e][3];
      EXPECT_GT(total, 100) << msg;
      EXPECT_EQ(count[e][e], total) << msg;
    }
  }
}

}  // namespace
}  // namespace qmap_test
