// File: tests/render/aov_test.cpp
// AOV output (issue 32; docs/qmap-reference.md, section 16): QMap_AOV_File / +QAV writes a
// multi-layer OpenEXR file beside the image. scenes/aov.pov: a cross-hatched sphere (black
// ink on white paper, a red profile line) over a plain grey box, on blue. The tests:
//
//  * AovsDoNotChangeThePixels: the image with +QAV is the image without it, pixel for
//    pixel, with filtered and binary marks, a stack of two, a mirror, +A and two threads.
//  * LayersAreThereWithSaneValues: every layer of the contract is in the file, and no
//    other; R, G, B are the image's pixels (File_Gamma=1); L is the photographic render
//    (the scene without its Q-maps) and I its max(r, g, b); where ink > 0.5 the image is
//    dark and where ink < 0.5 light (away from the line); where line.profile > 0.5 the
//    pixel is the line's red; id numbers the box 1, the sphere 2 and the background 0; Z
//    is the distance to the sphere (4 at its centre) and inf on the background; band is
//    Eq. 8's band of I on the sphere and -1 elsewhere; d, gap, width are NaN off the sphere.
//  * SlabLayersReproduceBinaryMarks: with binary marks, a sphere pixel is ink exactly
//    where one of d1, d2 lies in its slab (Eq. 11-13, the recorded gap and width), and
//    d3, gap3, width3 are NaN (two slab sets).
//  * StackInkCombinesTheQMaps: with two Q-maps, qmap1.ink and qmap2.ink are there (no
//    qmap3.ink) and ink = 1 - (1 - qmap1.ink)(1 - qmap2.ink).
//  * MirrorShowsTheSphereButTheLayersAreTheBox's: the mirror box reflects the hatched
//    sphere, yet its pixels' layers are the box's own hit (id 1, no ink, no Q-map).
//  * SameLayersOnThreadsAndBlockSizes: +WT1 +BS8, +WT2 +BS64 and +WT2 +BS16 write the same
//    layers, bit for bit.
//  * AntialiasingRecordsTheCentreSample: with +A0.0 +AM1 +R2 every layer but R, G, B, A is
//    the one-sample render's (the centre sample), and R, G, B are the antialiased image.
//  * BadValuesAreErrors: a name without .exr, an empty name and a folder that does not
//    exist stop the render before it starts with an error naming the option and the file.
//  * RefusedPathIsAnError: a file where povray.conf does not permit writing is refused with
//    the I/O restrictions' message, and nothing is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int W = 160, H = 120;

// A whole OpenEXR file, by channel name.
struct Exr {
  int width = 0, height = 0;
  std::vector<std::string> names;
  std::map<std::string, std::vector<float>> layer;
  std::string error;
  bool valid() const { return error.empty() && width > 0; }
  bool has(const std::string& n) const { return layer.count(n) != 0; }
  float at(const std::string& n, int x, int y) const { return layer.at(n)[size_t(y) * width + x]; }
};

Exr read_exr(const fs::path& file) {
  const FloatImage img = read_float_image(file);
  Exr e;
  e.width = img.width;
  e.height = img.height;
  e.error = img.error;
  if (!img.valid()) return e;
  e.names = img.names;
  for (int c = 0; c < img.channels; ++c) {
    std::vector<float>& v = e.layer[img.names[c]];
    v.resize(size_t(img.width) * img.height);
    for (size_t p = 0; p < v.size(); ++p) v[p] = img.data[p * img.channels + c];
  }
  return e;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

// The contract's layers (docs/qmap-reference.md section 16) for a stack of `qmaps`.
std::set<std::string> contract_layers(int qmaps) {
  std::set<std::string> s = {"R", "G", "B", "A", "L.R", "L.G", "L.B", "I", "ink", "line.profile", "line.inner",
                             "line.boundary", "band", "id", "Z", "d1", "d2", "d3", "gap1", "gap2", "gap3",
                             "width1", "width2", "width3"};
  for (int i = 1; i <= qmaps; ++i) s.insert("qmap" + std::to_string(i) + ".ink");
  return s;
}

class Aov : public ::testing::Test {
 protected:
  void SetUp() override { dir = fresh_dir("Aov", ::testing::UnitTest::GetInstance()->current_test_info()->name()); }

  // dir/<tag>.png from scenes/aov.pov with the declares and options; with aov, dir/<tag>.exr too.
  RunResult run(const std::string& tag, const std::vector<std::string>& extra, bool aov, int threads = 1) const {
    RenderOptions o;
    o.width = W;
    o.height = H;
    o.threads = threads;
    o.extra = extra;
    o.extra.push_back("File_Gamma=1.0");
    if (aov) o.extra.push_back("+QAV" + (dir / (tag + ".exr")).string());
    return render(config().patched, config().scene_dir / "aov.pov", dir / (tag + ".png"), o);
  }
  Image image(const std::string& tag, const std::vector<std::string>& extra, bool aov, int threads = 1) const {
    const RunResult r = run(tag, extra, aov, threads);
    EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
    return read_image(dir / (tag + ".png"));
  }
  Exr layers(const std::string& tag, const std::vector<std::string>& extra, int threads = 1) const {
    image(tag, extra, true, threads);
    return read_exr(dir / (tag + ".exr"));
  }

  fs::path dir;
};

TEST_F(Aov, AovsDoNotChangeThePixels) {
  const std::vector<std::vector<std::string>> variants = {
      {}, {"Declare=Filter=0"}, {"Declare=Stack=2"}, {"Declare=Mirror=1"}, {"+A0.0", "+AM1", "+R2"}, {"+AM2", "+A0.1"}};
  int n = 0;
  for (const auto& v : variants) {
    const std::string tag = "v" + std::to_string(n++);
    for (int threads : {1, 2}) {
      const Image off = image(tag + "_off_t" + std::to_string(threads), v, false, threads);
      const Image on = image(tag + "_on_t" + std::to_string(threads), v, true, threads);
      ASSERT_TRUE(off.valid() && on.valid()) << tag << ": " << off.error << on.error;
      const ImageDiff d = diff(off, on);
      EXPECT_TRUE(d.identical()) << tag << " threads " << threads << ": " << d.summary();
      EXPECT_TRUE(fs::exists(dir / (tag + "_on_t" + std::to_string(threads) + ".exr")));
    }
  }
}

TEST_F(Aov, LayersAreThereWithSaneValues) {
  const Exr e = layers("aov", {});
  ASSERT_TRUE(e.valid()) << e.error;
  ASSERT_EQ(e.width, W);
  ASSERT_EQ(e.height, H);
  const std::set<std::string> names(e.names.begin(), e.names.end());
  EXPECT_EQ(names, contract_layers(1));
  const Image img = read_image(dir / "aov.png");
  ASSERT_TRUE(img.valid()) << img.error;
  const Image photo = image("photo", {"Declare=Photo=1"}, false);
  ASSERT_TRUE(photo.valid()) << photo.error;

  long sphere = 0, inkDark = 0, inkPixels = 0, paperLight = 0, paperPixels = 0, profile = 0, profileRed = 0;
  long colourOff = 0, lOff = 0, iOff = 0, box = 0, background = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t* p = img.at(x, y);
      for (int c = 0; c < 3; ++c)  // R, G, B: the image's own pixels (linear, File_Gamma=1)
        colourOff += std::fabs(std::clamp(e.at(std::string(1, "RGB"[c]), x, y), 0.0f, 1.0f) * 255.0f - p[c]) > 1.01f;
      const float id = e.at("id", x, y), Z = e.at("Z", x, y);
      const float band = e.at("band", x, y), ink = e.at("ink", x, y), prof = e.at("line.profile", x, y);
      const float L[3] = {e.at("L.R", x, y), e.at("L.G", x, y), e.at("L.B", x, y)};
      iOff += std::fabs(e.at("I", x, y) - std::clamp(std::max({L[0], L[1], L[2]}), 0.0f, 1.0f)) > 1e-6f;
      if (id == 0.0f) {  // the background
        ++background;
        EXPECT_TRUE(std::isinf(Z) && Z > 0) << x << "," << y;
        EXPECT_EQ(band, -1.0f);
        EXPECT_TRUE(std::isnan(e.at("d1", x, y)) && std::isnan(e.at("gap1", x, y)));
        EXPECT_EQ(ink, 0.0f);
        continue;
      }
      if (id == 1.0f) {  // the box: no Q-map
        ++box;
        EXPECT_EQ(band, -1.0f);
        EXPECT_EQ(ink, 0.0f);
        EXPECT_TRUE(std::isnan(e.at("d1", x, y)));
        continue;
      }
      ASSERT_EQ(id, 2.0f) << x << "," << y;  // the sphere
      ++sphere;
      EXPECT_GE(Z, 4.0f - 1e-3f);
      EXPECT_LE(Z, 5.0f + 1e-3f);
      EXPECT_TRUE(band == 0.0f || band == 1.0f || band == 2.0f) << band;
      EXPECT_EQ(band, std::min(std::floor(3.0f * e.at("I", x, y)), 2.0f));
      EXPECT_GT(e.at("gap1", x, y), 0.0f);
      EXPECT_TRUE(std::isfinite(e.at("d1", x, y)) && std::isfinite(e.at("d2", x, y)));
      const uint8_t* q = photo.at(x, y);
      for (int c = 0; c < 3; ++c) lOff += std::fabs(std::clamp(L[c], 0.0f, 1.0f) * 255.0f - q[c]) > 1.01f;
      const int lum = (p[0] + p[1] + p[2]) / 3;
      if (prof > 0.5f) {
        ++profile;
        profileRed += p[0] > 150 && p[1] < 100 && p[2] < 100;
      } else if (prof == 0.0f && ink > 0.5f) {
        ++inkPixels;
        inkDark += lum < 128;
      } else if (prof == 0.0f && ink < 0.5f) {
        ++paperPixels;
        paperLight += lum >= 128;
      }
    }
  const int centre = int(e.at("Z", W / 2, H / 2) * 1000.0f + 0.5f);
  EXPECT_EQ(centre, 4000) << "Z at the sphere's centre";
  EXPECT_EQ(colourOff, 0) << "R, G, B differ from the image";
  EXPECT_EQ(iOff, 0) << "I is not max(L.R, L.G, L.B)";
  EXPECT_EQ(lOff, 0) << "L differs from the photographic render";
  EXPECT_GT(sphere, 2000);
  EXPECT_GT(box, 300);
  EXPECT_GT(background, 5000);
  EXPECT_GT(inkPixels, 300);
  EXPECT_GT(paperPixels, 300);
  EXPECT_GE(inkDark, 0.97 * inkPixels) << inkDark << " of " << inkPixels << " ink pixels are dark";
  EXPECT_GE(paperLight, 0.97 * paperPixels) << paperLight << " of " << paperPixels << " paper pixels are light";
  EXPECT_GT(profile, 100);
  EXPECT_GE(profileRed, 0.97 * profile) << profileRed << " of " << profile << " profile pixels are red";
}

TEST_F(Aov, SlabLayersReproduceBinaryMarks) {
  const Exr e = layers("binary", {"Declare=Filter=0"});
  ASSERT_TRUE(e.valid()) << e.error;
  long n = 0, agree = 0, inked = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (e.at("id", x, y) != 2.0f) continue;
      EXPECT_TRUE(std::isnan(e.at("d3", x, y)) && std::isnan(e.at("gap3", x, y)) && std::isnan(e.at("width3", x, y)));
      const float ink = e.at("ink", x, y);
      ASSERT_TRUE(ink == 0.0f || ink == 1.0f) << ink;
      bool in = false, edge = false;
      for (int s = 1; s <= 2; ++s) {
        const double d = e.at("d" + std::to_string(s), x, y), g = e.at("gap" + std::to_string(s), x, y);
        const double w = e.at("width" + std::to_string(s), x, y);
        const double r = d - g * std::floor(d / g);                 // Eq. 12
        in = in || r < w / 2 || r > g - w / 2;                     // Eq. 11 (centred slabs)
        edge = edge || std::fabs(r - w / 2) < 1e-4 * g || std::fabs(g - w / 2 - r) < 1e-4 * g;  // float precision
      }
      if (edge) continue;
      ++n;
      agree += in == (ink == 1.0f);
      inked += ink == 1.0f;
    }
  EXPECT_GT(n, 2000);
  EXPECT_GT(inked, 300);
  EXPECT_EQ(agree, n) << n - agree << " of " << n << " sphere pixels disagree with their slabs";
}

TEST_F(Aov, StackInkCombinesTheQMaps) {
  const Exr e = layers("stack", {"Declare=Stack=2"});
  ASSERT_TRUE(e.valid()) << e.error;
  const std::set<std::string> names(e.names.begin(), e.names.end());
  EXPECT_EQ(names, contract_layers(2));
  long second = 0, off = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = e.at("qmap1.ink", x, y), b = e.at("qmap2.ink", x, y);
      off += std::fabs(e.at("ink", x, y) - (1.0f - (1.0f - a) * (1.0f - b))) > 1e-6f;
      second += b > 0.5f && a < 0.5f;
    }
  EXPECT_EQ(off, 0);
  EXPECT_GT(second, 50) << "the second Q-map's own ink";
}

TEST_F(Aov, MirrorShowsTheSphereButTheLayersAreTheBoxs) {
  const Exr plain = layers("plain", {});
  const Exr mirror = layers("mirror", {"Declare=Mirror=1"});
  ASSERT_TRUE(plain.valid() && mirror.valid()) << plain.error << mirror.error;
  long box = 0, changed = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (mirror.at("id", x, y) != 1.0f) continue;
      ++box;
      EXPECT_EQ(mirror.at("ink", x, y), 0.0f);
      EXPECT_EQ(mirror.at("band", x, y), -1.0f);
      EXPECT_EQ(mirror.at("line.profile", x, y), 0.0f);
      changed += std::fabs(mirror.at("R", x, y) - plain.at("R", x, y)) > 0.05f;
    }
  EXPECT_GT(box, 300);
  EXPECT_GT(changed, 50) << "the mirror shows something";
}

TEST_F(Aov, SameLayersOnThreadsAndBlockSizes) {
  const Exr a = layers("t1_bs8", {"+BS8"}, 1);
  const Exr b = layers("t2_bs64", {"+BS64"}, 2);
  const Exr c = layers("t2_bs16", {"+BS16"}, 2);
  ASSERT_TRUE(a.valid() && b.valid() && c.valid()) << a.error << b.error << c.error;
  for (const Exr* o : {&b, &c}) {
    ASSERT_EQ(a.names.size(), o->names.size());
    for (const auto& [name, v] : a.layer) {
      ASSERT_TRUE(o->has(name)) << name;
      long differ = 0;
      for (size_t p = 0; p < v.size(); ++p) differ += !same_bits(v[p], o->layer.at(name)[p]);
      EXPECT_EQ(differ, 0) << name;
    }
  }
}

TEST_F(Aov, AntialiasingRecordsTheCentreSample) {
  const Exr one = layers("one", {});
  const Exr aa = layers("aa", {"+A0.0", "+AM1", "+R2"});
  ASSERT_TRUE(one.valid() && aa.valid()) << one.error << aa.error;
  const Image img = read_image(dir / "aa.png");
  ASSERT_TRUE(img.valid());
  long colourOff = 0, smoothed = 0;
  for (const auto& [name, v] : one.layer) {
    if (name == "R" || name == "G" || name == "B" || name == "A" || name.rfind("line.", 0) == 0) continue;
    long differ = 0;
    for (size_t p = 0; p < v.size(); ++p) differ += !same_bits(v[p], aa.layer.at(name)[p]);
    EXPECT_EQ(differ, 0) << name << ": the antialiased render's centre sample differs";
  }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      colourOff += std::fabs(std::clamp(aa.at("R", x, y), 0.0f, 1.0f) * 255.0f - img.at(x, y)[0]) > 1.01f;
      smoothed += std::fabs(aa.at("R", x, y) - one.at("R", x, y)) > 0.02f;
    }
  EXPECT_EQ(colourOff, 0) << "R is not the antialiased pixel";
  EXPECT_GT(smoothed, 100) << "+A changed no pixel";
}

TEST_F(Aov, BadValuesAreErrors) {
  struct Case {
    std::string option, says;
  };
  const std::vector<Case> cases = {
      {"+QAV" + (dir / "layers.png").string(), "must end in .exr"},
      {"QMap_AOV_File=", "needs a file name ending in .exr"},
      {"+QAV" + (dir / "no-such-folder" / "layers.exr").string(), "does not exist or is not writable"},
  };
  int n = 0;
  for (const Case& c : cases) {
    RenderOptions o;
    o.width = W;
    o.height = H;
    o.extra = {c.option};
    const std::string tag = "bad" + std::to_string(n++);
    const RunResult r = render(config().patched, config().scene_dir / "aov.pov", dir / (tag + ".png"), o);
    EXPECT_TRUE(r.exited && r.exit_code != 0) << c.option << ": " << r.status();
    const std::string text = r.out + r.err;
    EXPECT_NE(text.find("QMap_AOV_File (+QAV)"), std::string::npos) << c.option << ":\n" << tail(text);
    EXPECT_NE(text.find(c.says), std::string::npos) << c.option << ":\n" << tail(text);
    EXPECT_FALSE(fs::exists(dir / (tag + ".png"))) << "rendered despite " << c.option;
  }
}

TEST_F(Aov, RefusedPathIsAnError) {
  const fs::path refused = "/var/tmp/povray-qmap-aov-refused.exr";  // povray.conf: /tmp and . only
  std::error_code ec;
  fs::remove(refused, ec);
  RenderOptions o;
  o.width = W;
  o.height = H;
  o.extra = {"+QAV" + refused.string()};
  const RunResult r = render(config().patched, config().scene_dir / "aov.pov", dir / "refused.png", o);
  EXPECT_TRUE(r.exited && r.exit_code != 0) << r.status();
  const std::string text = r.out + r.err;
  EXPECT_NE(text.find("writing '" + refused.string() + "' is not permitted"), std::string::npos) << tail(text, 20);
  EXPECT_NE(text.find("QMap_AOV_File (+QAV)"), std::string::npos) << tail(text, 20);
  EXPECT_FALSE(fs::exists(refused));
}

}  // namespace
}  // namespace qmap_test
