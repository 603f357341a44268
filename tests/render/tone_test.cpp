// File: tests/render/tone_test.cpp
// Tone-true marks (docs/qmap-reference.md section 5.10), measured in the picture
// (tests/render/scenes/tone_sphere.pov, rendered with File_Gamma=1.0 so that the PNG holds
// linear light):
//
//  * ToneSphere/<Style>: every ink-on-paper style of qmap_styles.inc on the tone sphere,
//    blurred over about two mark periods, against the same finish's lit colour L (the photo,
//    blurred alike), in tenths of L's luminance from 0.1 to 0.9: the drawing's tone curve is
//    monotone, spans at least 0.6, has a mean absolute error of at most 0.08, and its departure
//    from the photo (both blurred alike, so that the blur's own averaging cancels) changes by
//    at most 0.03 between adjacent hundredths (bins of at least 40 pixels): no step. Mutation: with
//    Tone=0 (the paper's Eq. 9) Cross_Hatch misses the span and the error
//    (PapersEq9MissesTheTone).
//  * MarksKeepTheirSizeOnTheImage: Cross_Hatch (the styles' default screen_gap) on spheres of
//    radius 0.1, 1, 10 and 100, the
//    camera moved with them: the spacing of the marks on the image (twice the mean run between
//    ink-paper edges along the rows of the sphere's middle) agrees within 2x. Mutation: with
//    QMap_Style_Screen_Gap = 0 (object-space marks) it does not.
//  * StyleGammaLightensTheDrawing: with QMap_Style_Tone_Gamma = 0.5 Cross_Hatch draws
//    sqrt(lum(L)) (within 0.08 per tenth), lighter than the photo.
//  * OneAndTwoThreadsAgree: Cross_Hatch with +WT1 and +WT2, the same pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "figure_render.h"
#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

fs::path tone_scene() { return config().scene_dir / "tone_sphere.pov"; }

constexpr int kW = 640, kH = 480;

Image render_tone(const fs::path& dir, const std::string& tag, const std::vector<std::string>& names,
                  int threads = 1, int w = kW, int h = kH) {
  return render_linear(tone_scene(), dir, tag, w, h, declares(names), threads);
}

double luminance(const Image& im, int x, int y) {
  const uint8_t* p = im.at(x, y);
  return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// The luminance of the sphere's pixels (not the green background of `mask_of`), box-blurred
// over a window of 2 r + 1 pixels, normalised by the sphere's share of the window.
std::vector<double> blurred(const Image& im, const Image& mask_of, int r) {
  const int W = im.width, H = im.height;
  std::vector<double> v(size_t(W) * H), m(size_t(W) * H), tv(v.size()), tm(v.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool in = !mask_of.is_rgb(x, y, 0, 255, 0);
      m[size_t(y) * W + x] = in;
      v[size_t(y) * W + x] = in ? luminance(im, x, y) : 0.0;
    }
  auto pass = [&](const std::vector<double>& a, std::vector<double>& out, bool horizontal) {
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        double s = 0.0;
        for (int d = -r; d <= r; ++d) {
          const int xx = horizontal ? x + d : x, yy = horizontal ? y : y + d;
          if (xx >= 0 && xx < W && yy >= 0 && yy < H) s += a[size_t(yy) * W + xx];
        }
        out[size_t(y) * W + x] = s;
      }
  };
  pass(v, tv, true);
  pass(tv, v, false);
  pass(m, tm, true);
  pass(tm, m, false);
  for (size_t i = 0; i < v.size(); ++i) v[i] = m[i] > 0.0 ? v[i] / m[i] : -1.0;
  return v;
}

struct ToneCurve {
  std::vector<double> drawing, photo;  // per tenth of L's luminance, 0.1 .. 0.9 (8 bins)
  double span = 0, mean_error = 0, largest_step = 0;
  bool monotone = true;
  std::string text;
};

// The blurred drawing and photo binned by the photo's own (unblurred) luminance, on sphere
// pixels whose window lies mostly on the sphere.
ToneCurve tone_curve(const Image& drawing, const Image& photo, int r) {
  const std::vector<double> bd = blurred(drawing, photo, r), bp = blurred(photo, photo, r);
  const int W = photo.width, H = photo.height;
  std::vector<double> sd(8), sp(8), fine_sum(100);
  std::vector<long> n(8), fine_n(100);
  for (int y = r; y < H - r; ++y)
    for (int x = r; x < W - r; ++x) {
      if (photo.is_rgb(x, y, 0, 255, 0)) continue;
      // the window mostly on the sphere: its four corners on it too
      bool inside = true;
      for (int dy : {-r, r})
        for (int dx : {-r, r}) inside = inside && !photo.is_rgb(x + dx, y + dy, 0, 255, 0);
      if (!inside) continue;
      const double Y = luminance(photo, x, y);
      const size_t i = size_t(y) * W + x;
      const int f = std::min(99, int(Y * 100.0));
      fine_sum[f] += bd[i] - bp[i];  // the drawing's departure from the photo, blurred alike
      fine_n[f] += 1;
      if (Y < 0.1 || Y > 0.9) continue;
      const int k = std::min(7, int((Y - 0.1) * 10.0));
      sd[k] += bd[i];
      sp[k] += bp[i];
      n[k] += 1;
    }
  ToneCurve c;
  std::ostringstream t;
  double lo = 1e9, hi = -1e9, err = 0;
  int bins = 0;
  for (int k = 0; k < 8; ++k) {
    if (n[k] < 40) continue;
    const double d = sd[k] / n[k], p = sp[k] / n[k];
    if (!c.drawing.empty() && d < c.drawing.back() - 0.01) c.monotone = false;
    c.drawing.push_back(d);
    c.photo.push_back(p);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    err += std::fabs(d - p);
    ++bins;
    t << "    L " << 0.1 + 0.1 * k << "-" << 0.2 + 0.1 * k << ": drawing " << d << ", photo " << p << " (" << n[k]
      << " px)\n";
  }
  c.span = bins ? hi - lo : 0.0;
  c.mean_error = bins ? err / bins : 1.0;
  int step_at = 0;
  for (int f = 11; f < 90; ++f)
    if (fine_n[f] >= 40 && fine_n[f - 1] >= 40) {
      const double step = std::fabs(fine_sum[f] / fine_n[f] - fine_sum[f - 1] / fine_n[f - 1]);
      if (step > c.largest_step) c.largest_step = step, step_at = f;
    }
  t << "    span " << c.span << ", mean error " << c.mean_error << ", largest step " << c.largest_step
    << " (L " << step_at / 100.0 << ", " << fine_n[step_at] << " px)"
    << (c.monotone ? "" : ", NOT monotone") << "\n";
  c.text = t.str();
  return c;
}

// The tone-true ink-on-paper styles, by name.
struct Style {
  const char* name;
};
void PrintTo(const Style& s, std::ostream* os) { *os << s.name; }
const Style kStyles[] = {
    {"Cross_Hatch"}, {"Parallel_Hatch"}, {"Half_Tone"}, {"Pen_And_Ink"}, {"Copperplate"}, {"Scribble"},
    {"Stipple"}, {"Charcoal"}, {"Line_Engraving"}, {"Tonal_Art_Map"}, {"Crackle_Stipple"},
};

// A style's index in QMap_Styles[]: its place in qmap_styles.inc's one list,
// QMap_Styles_List() (a QMap_Styles_Entry("<Name>", ...) line a style, in order); -1 and a
// failure where the name is not there.
int style_index(const std::string& name) {
  std::ifstream in(config().include_dir / "qmap_styles.inc");
  const std::regex entry(R"re(^\s*QMap_Styles_Entry\("([A-Za-z_0-9]+)")re");
  std::string line;
  int index = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, entry)) continue;
    if (m[1] == name) return index;
    ++index;
  }
  ADD_FAILURE() << "no QMap_Styles_Entry(\"" << name << "\", ...) in " << (config().include_dir / "qmap_styles.inc");
  return -1;
}

// The Declare of Cross_Hatch, the style the single-style tests draw.
std::string cross_hatch() { return "Style=" + std::to_string(style_index("Cross_Hatch")); }

// About two mark periods on the tone sphere at kW pixels: the slab styles' default screen_gap
// (0.01 of the width, 6.4 px) in their lightest bands, and the pattern styles' marks.
constexpr int kBlurRadius = 24;

ToneCurve measure(const std::string& name, bool tone) {
  const int index = style_index(name);
  if (index < 0) return ToneCurve{};
  const fs::path dir = fresh_dir("ToneSphere", name + (tone ? "" : "_eq9"));
  const Image photo = render_tone(dir, "photo", {"Style=" + std::to_string(index), "Photo=1"});
  const Image draw = render_tone(dir, "drawing", {"Style=" + std::to_string(index), tone ? "Tone=1" : "Tone=0"});
  if (!photo.valid() || !draw.valid()) return ToneCurve{};
  return tone_curve(draw, photo, kBlurRadius);
}

class ToneSphere : public ::testing::TestWithParam<Style> {};

TEST_P(ToneSphere, CarriesThePhotosTone) {
  const Style s = GetParam();
  const ToneCurve c = measure(s.name, true);
  std::cout << "[ tone ] " << s.name << "\n" << c.text << std::flush;
  ASSERT_EQ(c.drawing.size(), 8u) << "every tenth of L from 0.1 to 0.9 on the sphere\n" << c.text;
  EXPECT_TRUE(c.monotone) << c.text;
  EXPECT_GE(c.span, 0.6) << c.text;
  EXPECT_LE(c.mean_error, 0.08) << c.text;
  EXPECT_LE(c.largest_step, 0.03) << c.text;
}

INSTANTIATE_TEST_SUITE_P(Styles, ToneSphere, ::testing::ValuesIn(kStyles),
                         [](const ::testing::TestParamInfo<Style>& i) { return std::string(i.param.name); });

TEST(Tone, PapersEq9MissesTheTone) {  // the mutation: the same style without the solve
  const ToneCurve c = measure("Cross_Hatch", false);
  std::cout << "[ tone ] Cross_Hatch, tone off\n" << c.text << std::flush;
  EXPECT_TRUE(c.span < 0.6 || c.mean_error > 0.08) << c.text;
}

// The styles' curves under the paper's Eq. 9, for the table in docs/styles.md (not run by
// ctest: qmap_render_test --gtest_also_run_disabled_tests --gtest_filter='*Eq9Table').
TEST(Tone, DISABLED_PapersEq9Table) {
  for (const Style& s : kStyles) {
    const ToneCurve c = measure(s.name, false);
    std::cout << "[ tone ] " << s.name << ", tone off\n" << c.text << std::flush;
  }
}

// The mean spacing of the marks along the rows of the sphere's middle (a third of the image
// each way): the run length between ink-paper edges, doubled, in pixels; 0 without edges.
double mark_spacing(const Image& im) {
  long edges = 0, length = 0;
  for (int y = im.height / 3; y < 2 * im.height / 3; ++y) {
    bool last = luminance(im, im.width / 3, y) < 0.5;
    for (int x = im.width / 3 + 1; x < 2 * im.width / 3; ++x) {
      const bool ink = luminance(im, x, y) < 0.5;
      edges += ink != last;
      last = ink;
      ++length;
    }
  }
  return edges ? 2.0 * length / edges : 0.0;
}

std::string spacing_table(const std::vector<double>& sizes, const std::vector<double>& spacing) {
  std::ostringstream t;
  for (size_t i = 0; i < sizes.size(); ++i) t << "    radius " << sizes[i] << ": " << spacing[i] << " px\n";
  return t.str();
}

TEST(Tone, MarksKeepTheirSizeOnTheImage) {
  const fs::path dir = fresh_dir("Tone", "MarksKeepTheirSizeOnTheImage");
  const std::vector<double> sizes = {0.1, 1, 10, 100};
  for (const char* screen : {"", "0"}) {  // the styles' default, then the mutation: object space
    std::vector<double> spacing;
    for (double r : sizes) {
      std::vector<std::string> d = {cross_hatch(), "Size=" + std::to_string(r)};
      if (*screen) d.push_back(std::string("Screen_Gap=") + screen);
      const Image im = render_tone(dir, "size" + std::to_string(r) + "_" + (*screen ? "object" : "default"), d, 1, 320, 240);
      ASSERT_TRUE(im.valid());
      spacing.push_back(mark_spacing(im));
    }
    const double lo = *std::min_element(spacing.begin(), spacing.end());
    const double hi = *std::max_element(spacing.begin(), spacing.end());
    std::cout << "[ size ] Cross_Hatch, QMap_Style_Screen_Gap " << (*screen ? screen : "default") << "\n"
              << spacing_table(sizes, spacing);
    if (std::string(screen) == "0") {
      EXPECT_TRUE(lo == 0.0 || hi > 2.0 * lo) << "object-space marks should scale with the object\n"
                                              << spacing_table(sizes, spacing);
    } else {
      EXPECT_GT(lo, 3.0) << spacing_table(sizes, spacing);
      EXPECT_LE(hi, 2.0 * lo) << spacing_table(sizes, spacing);
    }
  }
}

// QMap_Style_Tone_Gamma 0.5: Cross_Hatch's target is sqrt(lum(L)): in every tenth of L the
// drawing comes within 0.08 of the photo's square root, far above the photo itself.
TEST(Tone, StyleGammaLightensTheDrawing) {
  const fs::path dir = fresh_dir("Tone", "StyleGammaLightensTheDrawing");
  const Image photo = render_tone(dir, "photo", {cross_hatch(), "Photo=1"});
  const Image draw = render_tone(dir, "drawing", {cross_hatch(), "Tone_Gamma=0.5"});
  ASSERT_TRUE(photo.valid() && draw.valid());
  const ToneCurve c = tone_curve(draw, photo, kBlurRadius);
  std::cout << "[ tone ] Cross_Hatch, QMap_Style_Tone_Gamma 0.5\n" << c.text << std::flush;
  ASSERT_EQ(c.drawing.size(), 8u) << c.text;
  for (size_t k = 0; k < c.drawing.size(); ++k) {
    EXPECT_NEAR(c.drawing[k], std::sqrt(c.photo[k]), 0.08) << "tenth " << k << "\n" << c.text;
    EXPECT_GT(c.drawing[k], c.photo[k] + 0.04) << "tenth " << k << "\n" << c.text;
  }
}

TEST(Tone, OneAndTwoThreadsAgree) {
  const fs::path dir = fresh_dir("Tone", "OneAndTwoThreadsAgree");
  const Image a = render_tone(dir, "wt1", {cross_hatch()}, 1), b = render_tone(dir, "wt2", {cross_hatch()}, 2);
  ASSERT_TRUE(a.valid() && b.valid());
  EXPECT_TRUE(diff(a, b).identical()) << diff(a, b).summary();
}

}  // namespace
}  // namespace qmap_test
