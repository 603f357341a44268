// File: tests/render/qmap_inc_test.cpp
// include_files/qmap.inc: its constants are the contract's (qmap-block.md,
// operator table and mark rule), its include guard restores the caller's
// #version, QMap_Photoreal reproduces stock, the macros build working Q-maps
// and stop with #error on invalid arguments; the deprecated QMap_Hatch is
// QMap_Cross_Hatch_Block with a warning, and qmap_styles.inc's deprecated
// QMap_F_Hatch / QMap_Hatch_Lines are its parallel-hatch style, QMap_Engraving its
// QMap_Copperplate (the macros warn once). include_files/qmap_image.inc: its guard, that
// qmap.inc still provides it, and its argument checks.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

RenderOptions tiny() {
  RenderOptions o;
  o.width = 8;
  o.height = 6;
  o.quiet = false;
  o.timeout_seconds = 60;
  return o;
}

const char* kSceneHead =
    "#version 3.6;\n"
    "global_settings { assumed_gamma 1.0 }\n"
    "camera { location <0, 0, -4> look_at <0, 0, 0> }\n"
    "light_source { <3, 4, -5> color rgb 1 }\n";

TEST(QMapInc, ConstantsMatchTheContract) {
  const fs::path dir = fresh_dir("QMapInc", "ConstantsMatchTheContract");
  std::ostringstream s;
  s << kSceneHead << "#include \"qmap.inc\"\n#include \"qmap.inc\"  // guarded: harmless twice\n"
    << "#if (version != 3.6) #error \"qmap.inc did not restore the caller's #version\" #end\n";
  const char* ops[] = {"QM_CLEAR",    "QM_A_ALONE",  "QM_B_ALONE",  "QM_A_OVER_B", "QM_B_OVER_A",
                       "QM_A_IN_B",   "QM_B_IN_A",   "QM_A_OUT_B",  "QM_B_OUT_A",  "QM_A_ATOP_B",
                       "QM_B_ATOP_A", "QM_A_XOR_B",  "QM_A_PLUS_B", "QM_A_REPL_B"};
  for (int i = 0; i < 14; ++i)
    s << "#if (" << ops[i] << " != " << i << ") #error \"" << ops[i] << " is not " << i
      << "\" #end\n";
  const std::pair<const char*, const char*> marks[] = {
      {"QM_MARK_HALFTONE", "00000001"}, {"QM_MARK_CROSS_HATCH", "01111111"},
      {"QM_MARK_SET0", "01010101"},     {"QM_MARK_SET1", "00110011"},
      {"QM_MARK_SET2", "00001111"},     {"QM_MARK2_AND", "0001"},
      {"QM_MARK2_OR", "0111"},          {"QM_MARK2_XOR", "0110"}};
  for (const auto& [name, value] : marks)
    s << "#if (strcmp(" << name << ", \"" << value << "\") != 0) #error \"" << name << " is not "
      << value << "\" #end\n";
  // Every constant is usable where the contract puts it.
  s << "sphere { 0, 1 pigment { color rgb 1 } finish {\n"
    << "  qmap { QMap_Photoreal }\n"
    << "  qmap { marks { QM_MARK_CROSS_HATCH, QM_MARK_SET0, QM_MARK_HALFTONE }\n"
    << "         in { operators QM_A_OVER_B, QM_A_REPL_B } out { operators QM_CLEAR, QM_A_PLUS_B } }\n"
    << "  qmap { slab_set { normal x } slab_set { normal y } marks { QM_MARK2_XOR } }\n"
    << "} }\n";
  write_text(dir / "constants.pov", s.str());
  RenderOptions o = tiny();
  o.extra = {"Declare=View_POV_Include_Stack=1", "+GD"};
  RunResult r = render(config().patched, dir / "constants.pov", dir / "o.png", o);
  EXPECT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err, 10);
  EXPECT_NE((r.out + r.err).find("including qmap.inc"), std::string::npos)
      << "no View_POV_Include_Stack trace line";
}

Image render_style(const fs::path& binary, const fs::path& dir, int style) {
  RenderOptions o;
  o.extra = {"Declare=Style=" + std::to_string(style)};
  const fs::path png = dir / ("style" + std::to_string(style) + ".png");
  RunResult r = render(binary, config().scene_dir / "hatch_sphere.pov", png, o);
  EXPECT_TRUE(r.ok()) << "style " << style << ": " << r.status() << "\n" << tail(r.out + r.err);
  return read_image(png);
}

TEST(QMapInc, PhotorealIsStock) {
  const fs::path dir = fresh_dir("QMapInc", "PhotorealIsStock");
  const ImageDiff d = diff(render_style(config().stock, dir, 0),
                           render_style(config().patched, dir, 2));
  EXPECT_TRUE(d.identical()) << "qmap { QMap_Photoreal } vs stock: " << d.summary();
}

TEST(QMapInc, BlendEndsAreItsStyles) {
  const fs::path dir = fresh_dir("QMapInc", "BlendEndsAreItsStyles");
  Image t0 = render_style(config().patched, dir, 3), a = render_style(config().patched, dir, 4);
  Image t1 = render_style(config().patched, dir, 5), b = render_style(config().patched, dir, 6);
  EXPECT_TRUE(diff(t0, a).identical()) << "QMap_Blend at T = 0 vs style A: " << diff(t0, a).summary();
  EXPECT_TRUE(diff(t1, b).identical()) << "QMap_Blend at T = 1 vs style B: " << diff(t1, b).summary();
  EXPECT_GT(diff(a, b).differing_pixels, 1000) << "styles A and B should look different";
}

TEST(QMapInc, HatchDeclaredAndModified) {
  const fs::path dir = fresh_dir("QMapInc", "HatchDeclaredAndModified");
  Image img = render_style(config().patched, dir, 7);
  ASSERT_TRUE(img.valid()) << img.error;
  long ink = 0, paper = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      ink += img.is_rgb(x, y, 0, 0, 0);
      paper += img.is_rgb(x, y, 255, 255, 255);
    }
  EXPECT_GT(ink, 200) << "QMap_Cross_Hatch_Block drew no ink";
  EXPECT_GT(paper, 200) << "QMap_Cross_Hatch_Block left no paper";
}

TEST(QMapInc, DeprecatedHatchIsCrossHatchBlock) {
  const fs::path dir = fresh_dir("QMapInc", "DeprecatedHatchIsCrossHatchBlock");
  RenderOptions o;
  o.quiet = false;
  o.extra = {"Declare=Style=8"};
  RunResult r = render(config().patched, config().scene_dir / "hatch_sphere.pov",
                       dir / "style8.png", o);
  ASSERT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err);
  // POV-Ray wraps long messages: compare with the white space collapsed
  const std::string messages = std::regex_replace(r.out + r.err, std::regex("\\s+"), " ");
  EXPECT_NE(messages.find("Parse Warning: QMap_Hatch is deprecated: use QMap_Cross_Hatch_Block"),
            std::string::npos)
      << "no deprecation warning:\n" << tail(r.out + r.err);
  const ImageDiff d = diff(read_image(dir / "style8.png"),
                           render_style(config().patched, dir, 7));
  EXPECT_TRUE(d.identical()) << "QMap_Hatch vs QMap_Cross_Hatch_Block: " << d.summary();
}

struct MacroMisuse {
  const char* name;
  const char* call;
  const char* parameter;  // the #error message must name it
  const char* got;        // ... and say "got <the values as written>" ("" if it has none)
};

// Renders dir/misuse.pov, which must stop with a parse error (the macro's
// #error) whose message names the bad parameter and the scene's line that called the macro.
void expect_misuse_error(const fs::path& dir, const MacroMisuse& c) {
  RunResult r = render(config().patched, dir / "misuse.pov", dir / "o.png", tiny());
  const std::string messages = r.out + r.err;
  ASSERT_TRUE(r.exited) << r.status();
  EXPECT_NE(r.exit_code, 0) << c.call << " was accepted";
  const size_t at = messages.find("Parse Error:");
  ASSERT_NE(at, std::string::npos) << c.call << ": no parse error\n" << tail(messages, 8);
  const std::string error = messages.substr(at, messages.find("Fatal", at) - at);
  EXPECT_TRUE(std::regex_search(error, std::regex(std::string("\\b") + c.parameter + "\\b")))
      << c.call << ": the error does not name " << c.parameter << ": " << error;
  // The values as the scene wrote them (QMap_Str): "got -0.01", not "got -0.010000".
  if (*c.got) {
    const std::string flat_error = std::regex_replace(error, std::regex(R"(\s+)"), "");
    const std::string want = std::regex_replace(std::string("got ") + c.got, std::regex(R"(\s+)"), "");
    const std::string quoted = std::regex_replace(want, std::regex(R"([.+*?^$()\[\]{}|\\-])"), "\\$&");
    EXPECT_TRUE(std::regex_search(flat_error, std::regex(quoted + "(?![0-9.e])")))
        << c.call << ": the error does not say '" << "got " << c.got << "': " << error;
  }
  // ... and the scene's own line that called the macro (the #error is in the include file).
  std::istringstream scene(read_text(dir / "misuse.pov"));
  std::string line;
  int number = 0, call_line = 0;
  while (std::getline(scene, line) && !call_line)
    if (++number, line.find(c.call) != std::string::npos) call_line = number;
  // POV-Ray wraps its messages at 80 columns, also inside a word: compare without whitespace.
  const std::string flat = std::regex_replace(error, std::regex(R"(\s+)"), "");
  const std::string site = "misuse.pov'line" + std::to_string(call_line) + ")";
  EXPECT_NE(flat.find(site), std::string::npos) << c.call << ": the error does not name the caller's line "
                                                << call_line << ": " << flat;
}

TEST(QMapInc, MacrosRejectBadArguments) {
  const MacroMisuse cases[] = {
      {"cross_hatch_density_zero", "QMap_Cross_Hatch_Block(0, rgb 0)", "Density", "0"},
      {"cross_hatch_density_over", "QMap_Cross_Hatch_Block(1.5, rgb 0)", "Density", "1.5"},
      {"cross_hatch_density_2e2", "QMap_Cross_Hatch_Block(2e2, rgb 0)", "Density", "200"},
      {"hatch_density_zero", "QMap_Hatch(0, rgb 0)", "Density", "0"},
      {"hatch_density_over", "QMap_Hatch(1.5, rgb 0)", "Density", "1.5"},
      {"blend_t_negative", "QMap_Blend(1, 0.1, rgb 0, 2, 0.2, rgb 1, -0.1)", "T", "-0.1"},
      {"blend_t_over", "QMap_Blend(1, 0.1, rgb 0, 2, 0.2, rgb 1, 1.01)", "T", "1.01"},
      {"blend_gap_zero", "QMap_Blend(0, 0.1, rgb 0, 2, 0.2, rgb 1, 0.5)", "A_Gap", "0 and 2"},
      {"blend_width_negative", "QMap_Blend(1, 0.1, rgb 0, 2, -0.2, rgb 1, 0.5)", "B_Width", "0.1 and -0.2"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = fresh_dir("QMapInc", std::string("misuse_") + c.name);
    std::ostringstream s;
    s << kSceneHead << "#include \"qmap.inc\"\n"
      << "sphere { 0, 1 pigment { color rgb 1 } finish { " << c.call << " } }\n";
    write_text(dir / "misuse.pov", s.str());
    expect_misuse_error(dir, c);
  }
}

// qmap_styles.inc's old names of the parallel-hatch style draw exactly what the new ones do;
// the macro warns.
TEST(QMapStylesInc, DeprecatedHatchNamesAreParallelHatch) {
  const fs::path dir = fresh_dir("QMapStylesInc", "DeprecatedHatchNamesAreParallelHatch");
  const std::pair<const char*, const char*> pairs[] = {
      {"finish { QMap_F_Hatch }", "finish { QMap_F_Parallel_Hatch }"},
      {"QMap_Hatch_Lines(0.3, rgb <0.3, 0, 0>, 0.04)",
       "QMap_Parallel_Hatch(0.3, rgb <0.3, 0, 0>, 0.04)"}};
  int n = 0;
  for (const auto& [old_name, new_name] : pairs) {
    SCOPED_TRACE(old_name);
    Image img[2];
    std::string messages;
    for (int k = 0; k < 2; ++k) {
      const std::string stem = "s" + std::to_string(n) + (k ? "_new" : "_old");
      write_text(dir / (stem + ".pov"),
                 std::string(kSceneHead) + "#include \"qmap_styles.inc\"\n"
                     "background { color rgb <0, 1, 0> }\n"
                     "sphere { 0, 1.2 pigment { color rgb <1, 0.6, 0.3> } " +
                     (k ? new_name : old_name) + " }\n");
      RenderOptions o;
      o.quiet = false;
      o.width = 480;  // lines 0.04 units apart resolved (4.5 px): a tone-true style's finer ones
      o.height = 360; // would filter to their grey at 160 across
      RunResult r = render(config().patched, dir / (stem + ".pov"), dir / (stem + ".png"), o);
      ASSERT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err);
      if (!k) messages = std::regex_replace(r.out + r.err, std::regex("\\s+"), " ");
      img[k] = read_image(dir / (stem + ".png"));
    }
    const ImageDiff d = diff(img[0], img[1]);
    EXPECT_TRUE(d.identical()) << old_name << " vs " << new_name << ": " << d.summary();
    // on the sphere (not the green background): white paper, and lines (filtered over the
    // pixel, so often only tinted)
    long sphere = 0, paper = 0;
    for (int y = 0; y < img[1].height; ++y)
      for (int x = 0; x < img[1].width; ++x) {
        if (img[1].is_rgb(x, y, 0, 255, 0)) continue;
        ++sphere;
        const uint8_t* c = img[1].at(x, y);  // near-white: a tone-true style's filtered lines
        paper += c[0] >= 220 && c[1] >= 220 && c[2] >= 220;  // leave few pixels quite white
      }
    EXPECT_GT(sphere, 27000) << "no sphere";
    EXPECT_GT(sphere - paper, sphere / 10)
        << new_name << " drew too few lines: " << sphere - paper << " of " << sphere;
    EXPECT_GT(paper, sphere / 10)
        << new_name << " left too little paper: " << paper << " of " << sphere;
    if (n == 1)
      EXPECT_NE(messages.find("Parse Warning: QMap_Hatch_Lines is deprecated: use "
                              "QMap_Parallel_Hatch"),
                std::string::npos)
          << "no deprecation warning";
    ++n;
  }
}

// qmap_styles.inc's deprecated macros, each used on two spheres, draw exactly what their new
// names do and warn once in the parse, however often they are used; the new names do not
// warn. QMap_Engraving is the copperplate style's macro before it took the name of its
// identifier QMap_F_Copperplate.
TEST(QMapStylesInc, DeprecatedMacrosWarnOnceAndDrawTheirNewNames) {
  const fs::path dir = fresh_dir("QMapStylesInc", "DeprecatedMacrosWarnOnceAndDrawTheirNewNames");
  struct Case {
    const char* old_name;
    const char* new_name;
    const char* arguments;
  };
  const Case cases[] = {
      {"QMap_Engraving", "QMap_Copperplate", "(rgb <0.12, 0.07, 0.04>, rgb <0.95, 0.9, 0.78>, 0.045)"},
      {"QMap_Hatch_Lines", "QMap_Parallel_Hatch", "(0.3, rgb <0.3, 0, 0>, 0.04)"}};
  auto scene = [](const std::string& finish) {
    return std::string(kSceneHead) + "#include \"qmap_styles.inc\"\n"
           "background { color rgb <0, 1, 0> }\n"
           "sphere { <-1.1, 0, 0>, 1 pigment { color rgb <1, 0.6, 0.3> } " + finish + " }\n"
           "sphere { <1.1, 0, 0>, 1 pigment { color rgb <1, 0.6, 0.3> } " + finish + " }\n";
  };
  RenderOptions o;
  o.quiet = false;
  o.width = 320;
  o.height = 240;
  auto draw = [&](const std::string& stem, const std::string& finish, std::string& messages) {
    write_text(dir / (stem + ".pov"), scene(finish));
    const RunResult r = render(config().patched, dir / (stem + ".pov"), dir / (stem + ".png"), o);
    EXPECT_TRUE(r.ok()) << stem << ": " << r.status() << "\n" << tail(r.out + r.err);
    // POV-Ray wraps long messages: compare with the white space collapsed
    messages = std::regex_replace(r.out + r.err, std::regex("\\s+"), " ");
    return read_image(dir / (stem + ".png"));
  };
  std::string photo_messages;
  const Image photo = draw("photoreal", "finish { QMap_F_Photoreal }", photo_messages);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.old_name);
    std::string old_messages, new_messages;
    const Image old_img = draw(c.old_name, c.old_name + std::string(c.arguments), old_messages);
    const Image new_img = draw(c.new_name, c.new_name + std::string(c.arguments), new_messages);
    ASSERT_TRUE(old_img.valid() && new_img.valid()) << old_img.error << new_img.error;
    const ImageDiff d = diff(old_img, new_img);
    EXPECT_TRUE(d.identical()) << c.old_name << " vs " << c.new_name << ": " << d.summary();
    EXPECT_GT(diff(new_img, photo).differing_pixels, 5000) << c.new_name << " drew nothing";
    const std::string warning = std::string("Parse Warning: ") + c.old_name +
                                " is deprecated: use " + c.new_name + ", the same style";
    size_t warnings = 0;
    for (size_t at = old_messages.find(warning); at != std::string::npos;
         at = old_messages.find(warning, at + 1))
      ++warnings;
    EXPECT_EQ(warnings, 1u) << "the deprecation warning, for two uses:\n" << old_messages;
    EXPECT_EQ(new_messages.find("deprecated"), std::string::npos) << c.new_name << " warns";
  }
}

// A 32x24 binary PPM: the left half black, the right half white.
void write_half_dark_ppm(const fs::path& file) {
  std::string ppm = "P6\n32 24\n255\n";
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) ppm.append(3, x < 16 ? '\0' : '\xff');
  write_text(file, ppm);
}

const char* kImageFinish =
    "#declare Ink = finish { qmap { QMap_Cross_Hatch_Block(0.3, rgb 0) scale 0.05 } }\n"
    "QMap_Image(\"half.ppm\", Ink)\n";

TEST(QMapImageInc, GuardAndTrace) {
  const fs::path dir = fresh_dir("QMapImageInc", "GuardAndTrace");
  std::ostringstream s;
  s << "#version 3.6;\n#include \"qmap_image.inc\"\n"
    << "#include \"qmap_image.inc\"  // guarded: harmless twice\n"
    << "#if (version != 3.6) #error \"qmap_image.inc did not restore the caller's #version\" #end\n"
    << "#ifdef (QM_A_ALONE) #error \"qmap_image.inc should not need qmap.inc\" #end\n"
    << kSceneHead << "sphere { 0, 1 pigment { color rgb 1 } }\n";
  write_text(dir / "guard.pov", s.str());
  RenderOptions o = tiny();
  o.extra = {"Declare=View_POV_Include_Stack=1", "+GD"};
  RunResult r = render(config().patched, dir / "guard.pov", dir / "o.png", o);
  EXPECT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err, 10);
  EXPECT_NE((r.out + r.err).find("including qmap_image.inc"), std::string::npos)
      << "no View_POV_Include_Stack trace line";
}

// qmap.inc includes qmap_image.inc, so a scene that includes only qmap.inc (written when
// the macros lived there) draws the same picture as one that includes qmap_image.inc.
TEST(QMapImageInc, QMapIncStillProvidesQMapImage) {
  const fs::path dir = fresh_dir("QMapImageInc", "QMapIncStillProvidesQMapImage");
  write_half_dark_ppm(dir / "half.ppm");
  write_text(dir / "old.pov", std::string("#version 3.7;\n#include \"qmap.inc\"\n") + kImageFinish);
  write_text(dir / "new.pov", std::string("#version 3.7;\n#include \"qmap_image.inc\"\n"
                                          "#include \"qmap.inc\"\n") + kImageFinish);
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.extra = {"File_Gamma=1.0"};
  RunResult r_old = render(config().patched, dir / "old.pov", dir / "old.png", o);
  ASSERT_TRUE(r_old.ok()) << r_old.status() << "\n" << tail(r_old.out + r_old.err);
  RunResult r_new = render(config().patched, dir / "new.pov", dir / "new.png", o);
  ASSERT_TRUE(r_new.ok()) << r_new.status() << "\n" << tail(r_new.out + r_new.err);
  const Image img = read_image(dir / "new.png");
  ASSERT_TRUE(img.valid()) << img.error;
  const ImageDiff d = diff(read_image(dir / "old.png"), img);
  EXPECT_TRUE(d.identical()) << "only qmap.inc vs qmap_image.inc: " << d.summary();
  // The picture is the image, drawn: dense hatching (gap 1) on its black half, sparse lines
  // (gap 8, the same line width) on its white half.
  long ink_left = 0, ink_right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      (x < img.width / 2 ? ink_left : ink_right) += img.intensity(x, y) < 128;
  const long half = long(img.width / 2) * img.height;
  EXPECT_GT(ink_left, half / 5) << "the black half has too little ink";
  EXPECT_GT(ink_left, 2 * ink_right) << "the white half is not lighter than the black half";
  EXPECT_GT(half - ink_right, half / 2) << "the white half shows too little paper";
}

TEST(QMapImageInc, MacrosRejectBadArguments) {
  const MacroMisuse cases[] = {
      {"frame_negative", "QMap_Image_Frame(\"a.png\", F, -1, 0, 100)", "Frame", "-1"},
      {"time_scale_negative", "QMap_Image_Frame(\"a.png\", F, 0, -0.5, 100)", "Time_Scale", "-0.5"},
      {"mark_scale_zero", "QMap_Image_Frame(\"a.png\", F, 0, 0, 0)", "Mark_Scale", "0"},
      {"no_extension", "QMap_Image(\"photo\", F)", "File", ""},
      {"unknown_type", "QMap_Image(\"photo.xyz\", F)", "File", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = fresh_dir("QMapImageInc", std::string("misuse_") + c.name);
    std::ostringstream s;
    s << "#version 3.7;\n#include \"qmap_image.inc\"\n#declare F = finish { diffuse 1 }\n"
      << c.call << "\n";
    write_text(dir / "misuse.pov", s.str());
    expect_misuse_error(dir, c);
  }
}


// qmap_styles.inc's line styles draw the lines they promise, on a white sphere lit from the
// upper left, over a white background (pixels darker than 100 of 255, or red ones):
// QMap_Lines_Ink draws a profile; QMap_Lines_Heavy draws at least 1.8 times as much ink;
// QMap_Lines_Shadow draws more in the shadowed lower right than in the lit upper left;
// QMap_Lines_Dashed draws red dashes, fewer pixels than the same lines undashed.
// Mutation-checked: without Lines_Shadow's width_base (208 against 208) or Lines_Dashed's
// qmap (192 against 192) the test fails.
TEST(QMapStylesInc, LineStylesDrawTheirLines) {
  const fs::path dir = fresh_dir("QMapStylesInc", "LineStylesDrawTheirLines");
  struct Count { long ink = 0, lit = 0, shadow = 0, red = 0; };
  auto draw = [&](const std::string& name, const std::string& lines) {
    std::ostringstream s;
    s << "#version 3.7;\n#include \"qmap_styles.inc\"\n"
      << "global_settings { assumed_gamma 1.0 }\n"
      << "camera { location <0, 0, -4> look_at 0 angle 40 }\n"
      << "light_source { <-6, 6, -4> color rgb 1 }\nbackground { color rgb 1 }\n"
      << "sphere { 0, 1 pigment { color rgb 1 } finish { ambient 0.45 diffuse 0.55 " << lines << " } }\n";
    write_text(dir / (name + ".pov"), s.str());
    RenderOptions o;
    o.width = o.height = 160;
    const RunResult r = render(config().patched, dir / (name + ".pov"), dir / (name + ".png"), o);
    EXPECT_TRUE(r.ok()) << name << ": " << r.status() << "\n" << tail(r.out + r.err);
    const Image img = read_image(dir / (name + ".png"));
    Count c;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const uint8_t* p = img.at(x, y);
        const bool red = p[0] > 100 && p[1] < 60 && p[2] < 60;
        if (img.intensity(x, y) < 100 || red) {
          ++c.ink;
          (x + y < img.width ? c.lit : c.shadow) += 1;
          c.red += red;
        }
      }
    return c;
  };
  const Count ink = draw("ink", "QMap_Lines_Ink()"), heavy = draw("heavy", "QMap_Lines_Heavy()");
  const Count shadow = draw("shadow", "QMap_Lines_Shadow(0.008, rgb 0)");
  const Count dashed = draw("dashed", "QMap_Lines_Dashed(0.15, rgb <0.6, 0, 0>)");
  const Count solid = draw("solid", "lines { profile { width 0.005 color rgb <0.6, 0, 0> } boundary off }");
  // the profile's dark pixels (measured 2026-12-24: 148; the stencil at every pixel 156, the
  // same scene at 16 samples a pixel 141)
  EXPECT_GT(ink.ink, 120) << "QMap_Lines_Ink drew no profile";
  EXPECT_GE(heavy.ink, 1.8 * ink.ink) << heavy.ink << " against " << ink.ink;
  EXPECT_GE(shadow.shadow, 1.5 * shadow.lit) << "shadow " << shadow.shadow << ", lit " << shadow.lit;
  EXPECT_GT(dashed.red, 50) << "no dashes";
  EXPECT_LT(dashed.red, 0.8 * solid.red) << dashed.red << " dashed against " << solid.red << " solid";
}

TEST(QMapStylesInc, LineStylesRejectBadWidths) {
  const MacroMisuse cases[] = {
      {"lines_profile_negative", "QMap_Lines(-0.01, 0.002, rgb 0)", "Profile_Width", "-0.01"},
      {"lines_inner_over", "QMap_Lines(0.004, 0.2, rgb 0)", "Inner_Width", "0.2"},
      {"lines_shadow_over", "QMap_Lines_Shadow(0.5, rgb 0)", "Width", "0.5"},
      {"lines_dashed_zero", "QMap_Lines_Dashed(0, rgb 0)", "Scale", "0"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = fresh_dir("QMapStylesInc", std::string("misuse_") + c.name);
    std::ostringstream s;
    s << kSceneHead << "#include \"qmap_styles.inc\"\n"
      << "sphere { 0, 1 pigment { color rgb 1 } finish { " << c.call << " } }\n";
    write_text(dir / "misuse.pov", s.str());
    expect_misuse_error(dir, c);
  }
}

}  // namespace
}  // namespace qmap_test
