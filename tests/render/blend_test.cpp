// File: tests/render/blend_test.cpp
// qmap { blend A, B, T } (docs/qmap-reference.md section 8.1; pov_patch/parser-qmap-blend.patch,
// libqmap's qmap::blend): the ends are either Q-map bit for bit, the middle is neither, two
// library styles (finishes with one Q-map) blend, and a pair that cannot be blended is a parse
// error at the blend's line naming both.
// Mutation-checked: with libqmap's blend returning its first Q-map for every T inside 0..1
// (the ends' early returns kept), every test fails: the middle equals A (0 pixels differ, in
// both tests) and no pair is refused.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

// A sphere whose finish holds ITEM (a qmap block), after the two Q-maps A and B: A and B
// differ in nearly every item (M, R, N, G's sets, gaps and widths, marks, K's colours).
std::string scene(const std::string& item) {
  std::ostringstream s;
  s << "#version 3.7;\n"                                                             // 1
    << "global_settings { assumed_gamma 1.0 }\n"                                     // 2
    << "camera { location <0, 0, -4> look_at <0, 0, 0> }\n"                          // 3
    << "light_source { <3, 4, -5> color rgb 1 }\n"                                   // 4
    << "#declare A = qmap { scale 0.1 gap 1 gap_base 1.5 gap_bands 3 width 0.2\n"    // 5
    << "  squiggle { amplitude 0.2 wavelength 3 }\n"                                 // 6
    << "  marks { \"01111111\", \"00111111\", \"00000001\" }\n"                      // 7
    << "  in { color rgb <0.1, 0, 0.3> } out { color rgb 1 } }\n"                    // 8
    << "#declare B = qmap { scale 0.07 rotate z * 20 fracture { angle 25 period 4 }\n" // 9
    << "  slab_set { normal y } slab_set { normal <1, 1, 0> gap 1.5 } width 0.35\n"  // 10
    << "  marks { \"0111\" } in { color rgbt <0, 0.3, 0, 0.4> operators 3, 1 }\n"    // 11
    << "  out { color rgb <1, 0.9, 0.7> } }\n"                                       // 12
    << "sphere { 0, 1.2 pigment { color rgb 1 } finish { diffuse 0.8\n"              // 13
    << "  " << item << " } }\n";                                                     // 14
  return s.str();
}

Image render_item(const fs::path& dir, const std::string& tag, const std::string& item, RunResult* result = nullptr) {
  write_text(dir / (tag + ".pov"), scene(item));
  RenderOptions o;
  o.width = o.height = 96;
  const RunResult r = render(config().patched, dir / (tag + ".pov"), dir / (tag + ".png"), o);
  if (result) *result = r;
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n" << tail(r.out + r.err, 8);
  return read_image(dir / (tag + ".png"));
}

TEST(Blend, EndsAreEitherQMapBitForBit) {
  const fs::path dir = fresh_dir("Blend", "EndsAreEitherQMapBitForBit");
  const Image a = render_item(dir, "a", "qmap { A }"), b = render_item(dir, "b", "qmap { B }");
  const Image t0 = render_item(dir, "t0", "qmap { blend A, B, 0 }");
  const Image t1 = render_item(dir, "t1", "qmap { blend A, B, 1 }");
  const Image mid = render_item(dir, "mid", "qmap { blend A, B, 0.3 }");
  const Image nested = render_item(dir, "nested", "qmap { blend qmap { A }, qmap { B scale 1 }, 1 }");
  ASSERT_TRUE(a.valid() && b.valid() && t0.valid() && t1.valid() && mid.valid() && nested.valid());
  EXPECT_TRUE(diff(a, t0).identical()) << "T = 0 is not A: " << diff(a, t0).summary();
  EXPECT_TRUE(diff(b, t1).identical()) << "T = 1 is not B: " << diff(b, t1).summary();
  EXPECT_TRUE(diff(b, nested).identical()) << "nested blocks: " << diff(b, nested).summary();
  EXPECT_GT(diff(a, mid).differing_pixels, 500) << "T = 0.3 is A";
  EXPECT_GT(diff(b, mid).differing_pixels, 500) << "T = 0.3 is B";
}

// Two library styles, each a finish macro with one Q-map (qmap_styles.inc), blend at any T;
// at T = 0 the block is the first style's Q-map.
TEST(Blend, TwoLibraryStyles) {
  const fs::path dir = fresh_dir("Blend", "TwoLibraryStyles");
  const std::string styles = "#include \"qmap_styles.inc\"\n";
  auto item = [&](const std::string& t) {
    return "qmap { blend QMap_Cross_Hatch(0.3, rgb 0, 0.05), QMap_Pen_And_Ink(rgb <0.2, 0, 0>, rgb 1, 0.08), " + t + " }";
  };
  for (const char* t : {"0", "0.5", "1"}) {
    write_text(dir / (std::string("t") + t + ".pov"), styles + scene(item(t)));
    RenderOptions o;
    o.width = o.height = 64;
    const RunResult r = render(config().patched, dir / (std::string("t") + t + ".pov"), dir / (std::string("t") + t + ".png"), o);
    EXPECT_TRUE(r.ok()) << "T = " << t << ": " << r.status() << "\n" << tail(r.out + r.err, 8);
  }
  const Image a = read_image(dir / "t0.png"), m = read_image(dir / "t0.5.png"), b = read_image(dir / "t1.png");
  ASSERT_TRUE(a.valid() && m.valid() && b.valid());
  EXPECT_GT(diff(a, m).differing_pixels, 100);
  EXPECT_GT(diff(b, m).differing_pixels, 100);
}

// A pair that cannot be blended: the error is at the blend's line (14) and names both.
TEST(Blend, AnUnblendablePairNamesBoth) {
  const fs::path dir = fresh_dir("Blend", "AnUnblendablePairNamesBoth");
  struct Case { const char* name; const char* declares; const char* item; std::vector<std::string> words; };
  const Case cases[] = {
      {"colour_maps", "#declare Pen = qmap { out { color_map { [0 rgb 0] [1 rgb 1] } } }\n"
                      "#declare Ink = qmap { out { color_map { [0 rgb 0] [0.5 rgb 0.5] [1 rgb 1] } } }\n",
       "qmap { blend Pen, Ink, 0.5 }", {"'Pen'", "'Ink'", "2 and 3 entries"}},
      {"t_range", "", "qmap { blend A, B, 1.5 }", {"'A'", "'B'", "0..1", "1.5"}},
      {"cancelling_normals", "#declare Up = qmap { slab_set { normal z } marks { \"01\" } }\n"
                             "#declare Down = qmap { slab_set { normal -z } marks { \"01\" } }\n",
       "qmap { blend Up, Down, 0.5 }", {"'Up'", "'Down'", "normals cancel"}},
      {"two_qmaps", "", "qmap { blend finish { qmap { A } qmap { B } }, B, 0.5 }",
       {"finish of line 14", "2 Q-maps"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::string text = scene(c.item);
    // the declarations go before the sphere, on line 13, so the blend stays on line 14
    const size_t at = text.find("sphere {");
    text.replace(at, 0, std::regex_replace(std::string(c.declares), std::regex("\n"), " "));
    const fs::path file = dir / (std::string(c.name) + ".pov");
    write_text(file, text);
    RenderOptions o;
    o.width = 8;
    o.height = 6;
    o.quiet = false;
    o.timeout_seconds = 60;
    const RunResult r = render(config().patched, file, dir / (std::string(c.name) + ".png"), o);
    ASSERT_TRUE(r.exited) << r.status();
    EXPECT_NE(r.exit_code, 0) << c.item << " was accepted";
    const std::string m = std::regex_replace(r.out + r.err, std::regex(R"(\s+)"), " ");
    EXPECT_NE(m.find("line 14: Parse Error: qmap: blend"), std::string::npos) << tail(r.out + r.err, 8);
    for (const std::string& w : c.words) EXPECT_NE(m.find(w), std::string::npos) << w << "\n" << tail(r.out + r.err, 8);
  }
}

}  // namespace
}  // namespace qmap_test
