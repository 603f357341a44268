// File: tests/render/parse_errors_test.cpp
// qmap-block.md "Errors": every invalid value is a parse error in POV-Ray's
// usual form -- file, line, a sentence naming the keyword -- never a crash, a
// hang or a silent clamp.
//
// Table-driven: each case is one small scene with the bad item on a known line
// (kBadLine), followed on the same line by another token so that the reported
// line does not depend on how far the parser has looked ahead. Each case has a
// "good twin": the same scene with a valid (usually boundary) value, which must
// render. The twin proves the syntax itself is accepted, so the error really is
// about the value and not, say, an unknown keyword.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int kBadLine = 11;    // the line holding the case's item
constexpr int kCloseLine = 12;  // the qmap block's closing brace

struct ErrorCase {
  const char* name;
  const char* bad;      // the line with the invalid value
  const char* good;     // the same line with a valid value
  const char* keyword;  // the message must name it (case-insensitive substring)
  bool at_block_end;    // the error may name the closing brace's line instead
};

std::ostream& operator<<(std::ostream& os, const ErrorCase& c) { return os << c.name; }

const ErrorCase kCases[] = {
    // gap <= 0
    {"gap_zero", "gap 0 width 0.1", "gap 1 width 0.1", "gap", false},
    {"gap_negative", "gap -0.5 width 0.1", "gap 0.5 width 0.1", "gap", false},
    {"slab_set_gap_zero", "slab_set { normal z gap 0 } marks { \"01\" }",
     "slab_set { normal z gap 1 } marks { \"01\" }", "gap", false},
    // width < 0 (0 is valid)
    {"width_negative", "width -0.1 gap 1", "width 0 gap 1", "width", false},
    {"slab_set_width_negative", "slab_set { normal x width -1 } marks { \"01\" }",
     "slab_set { normal x width 0 } marks { \"01\" }", "width", false},
    // wavelength <= 0
    {"wavelength_zero", "squiggle { amplitude 0.1 wavelength 0 }",
     "squiggle { amplitude 0.1 wavelength 0.5 }", "wavelength", false},
    {"wavelength_negative", "squiggle { amplitude 0.1 wavelength -2 }",
     "squiggle { amplitude 0.1 wavelength 2 }", "wavelength", false},
    // amplitude < 0 (0 is valid: no squiggle)
    {"amplitude_negative", "squiggle { amplitude -0.1 }", "squiggle { amplitude 0 }", "amplitude",
     false},
    // bands < 0 or not whole
    {"gap_bands_negative", "gap_bands -1 gap 1", "gap_bands 0 gap 1", "gap_bands", false},
    {"gap_bands_fraction", "gap_bands 2.5 gap 1", "gap_bands 2 gap 1", "gap_bands", false},
    {"width_bands_negative", "width_bands -3 gap 1", "width_bands 3 gap 1", "width_bands", false},
    {"width_bands_fraction", "width_bands 0.5 gap 1", "width_bands 1 gap 1", "width_bands",
     false},
    {"amplitude_bands_negative", "squiggle { amplitude 0.1 amplitude_bands -1 }",
     "squiggle { amplitude 0.1 amplitude_bands 1 }", "amplitude_bands", false},
    // base <= 0
    {"gap_base_zero", "gap_base 0 gap 1", "gap_base 0.5 gap 1", "gap_base", false},
    {"width_base_negative", "width_base -2 gap 1", "width_base 2 gap 1", "width_base", false},
    // samples outside 1..64 or not whole
    {"noise_samples_zero", "squiggle { amplitude 0.1 amplitude_noise { samples 0 } }",
     "squiggle { amplitude 0.1 amplitude_noise { samples 1 } }", "samples", false},
    {"noise_samples_65", "squiggle { amplitude 0.1 wavelength_noise { samples 65 } }",
     "squiggle { amplitude 0.1 wavelength_noise { samples 64 } }", "samples", false},
    {"noise_samples_fraction", "squiggle { amplitude 0.1 amplitude_noise { samples 2.5 } }",
     "squiggle { amplitude 0.1 amplitude_noise { samples 2 } }", "samples", false},
    {"fracture_samples_zero", "fracture { angle 10 samples 0 }",
     "fracture { angle 10 samples 1 }", "samples", false},
    {"fracture_samples_65", "fracture { angle 10 samples 65 }",
     "fracture { angle 10 samples 64 }", "samples", false},
    // period <= 0
    {"noise_period_zero", "squiggle { amplitude 0.1 amplitude_noise { period 0 } }",
     "squiggle { amplitude 0.1 amplitude_noise { period 0.5 } }", "period", false},
    {"fracture_period_negative", "fracture { angle 10 period -4 }",
     "fracture { angle 10 period 4 }", "period", false},
    // angle outside 0..180
    {"angle_negative", "fracture { angle -1 }", "fracture { angle 0 }", "angle", false},
    {"angle_over_180", "fracture { angle 180.5 }", "fracture { angle 180 }", "angle", false},
    // opacities outside 0..1
    {"light_opacity_over", "light_opacity 1.5 gap 1", "light_opacity 1 gap 1", "light_opacity",
     false},
    {"diffuse_opacity_negative", "diffuse_opacity -0.1 gap 1", "diffuse_opacity 0 gap 1",
     "diffuse_opacity", false},
    // screen_gap outside 0..1 (0 is valid: off)
    {"screen_gap_over", "screen_gap 1.5 gap 1", "screen_gap 1 gap 1", "screen_gap", false},
    {"screen_gap_negative", "screen_gap -0.02 gap 1", "screen_gap 0 gap 1", "screen_gap", false},
    // tone-true marks (section 5.10): tone_gamma > 0; tone_curve points in 0..1, I rising, the
    // shares monotone, [I, share] points only; in and out of different luminance
    {"tone_gamma_zero", "tone_gamma 0 gap 1", "tone_gamma 1.5 gap 1", "tone_gamma", false},
    {"tone_curve_share_over", "tone_curve { [0, 1] [1, 1.5] }", "tone_curve { [0, 1] [1, 0.5] }",
     "tone_curve point 2", false},
    {"tone_curve_not_monotone", "tone_curve { [0, 1] [0.5, 0.2] [1, 0.4] }",
     "tone_curve { [0, 1] [0.5, 0.4] [1, 0.2] }", "monotone", false},
    {"tone_curve_i_not_rising", "tone_curve { [0.5, 1] [0.5, 0] }", "tone_curve { [0.4, 1] [0.5, 0] }",
     "greater than the previous", false},
    {"tone_curve_unknown_form", "tone_curve { gamma 2 }", "tone_curve { [0, 0.8] }", "tone_curve",
     false},
    {"tone_same_luminance", "tone in { color rgb 0.5 } out { color rgb 0.5 }",
     "tone in { color rgb 0.2 } out { color rgb 0.5 }", "tone", true},
    // mark expressions: wrong length or alphabet, empty marks
    // a misspelt item: the nearest keyword, in the block and in each section (parser-qmap-unknown-item.patch)
    {"unknown_item_block", "gab 1", "gap 1", "'gab' is not an item of qmap (did you mean 'gap'?)", false},
    {"unknown_item_lists_the_items", "banana 1", "gap 1", "'banana' is not an item of qmap; its items are: gap, gap_base",
     false},
    {"unknown_item_squiggle", "squiggle { amplitud 0.1 }", "squiggle { amplitude 0.1 }",
     "'amplitud' is not an item of squiggle (did you mean 'amplitude'?)", false},
    {"unknown_item_noise", "squiggle { amplitude 0.1 amplitude_noise { sample 4 } }",
     "squiggle { amplitude 0.1 amplitude_noise { samples 4 } }", "(did you mean 'samples'?)", false},
    {"unknown_item_fracture", "fracture { angel 10 }", "fracture { angle 10 }",
     "'angel' is not an item of fracture (did you mean 'angle'?)", false},
    {"unknown_item_slab_set", "slab_set { orgin <0, 1, 0> } marks { \"01\" }",
     "slab_set { origin <0, 1, 0> } marks { \"01\" }", "'orgin' is not an item of slab_set (did you mean 'origin'?)", false},
    {"unknown_item_in", "in { color rgb 0 operator 1, 1 }", "in { color rgb 0 operators 1, 1 }",
     "'operator' is not an item of in (did you mean 'operators'?)", false},
    {"marks_wrong_length", "marks { \"0111\" } gap 1", "marks { \"01111111\" } gap 1", "mark",
     true},
    {"marks_wrong_length_two_sets",
     "slab_set { normal x } slab_set { normal y } marks { \"01111111\" }",
     "slab_set { normal x } slab_set { normal y } marks { \"0111\" }", "mark", true},
    // without marks of its own, a block over two sets gets the two-set cross-hatch "0111"
    {"marks_default_follows_slab_sets",
     "slab_set { normal x } slab_set { normal y } marks { \"01111111\" }",
     "slab_set { normal x } slab_set { normal y }", "mark", true},
    {"marks_length_after_slab_sets", "marks { \"0111\" } slab_set { normal z } gap 1",
     "marks { \"01\" } slab_set { normal z } gap 1", "mark", true},
    {"operator_band_over_13", "in { operators { <1, 1>, <2, 14> } } gap 1",
     "in { operators { <1, 1>, <2, 13> } } gap 1", "operators", false},
    {"marks_alphabet", "marks { \"01x11111\" } gap 1", "marks { \"01111111\" } gap 1", "mark",
     false},
    {"marks_alphabet_second", "marks { \"01111111\", \"0000000 \" } gap 1",
     "marks { \"01111111\", \"00000001\" } gap 1", "mark", false},
    {"marks_empty", "marks { } gap 1", "marks { \"00000001\" } gap 1", "mark", false},
    // operator outside 0..13 or not whole
    {"operator_14", "in { operators 14, 1 } gap 1", "in { operators 13, 1 } gap 1", "operator",
     false},
    {"operator_negative", "out { operators 1, -1 } gap 1", "out { operators 1, 0 } gap 1",
     "operator", false},
    {"operator_fraction", "in { operators 1.5, 2 } gap 1", "in { operators 1, 2 } gap 1",
     "operator", false},
    // more than three slab sets
    {"four_slab_sets",
     "slab_set { normal x } slab_set { normal y } slab_set { normal z } slab_set { normal <1,1,0> }",
     "slab_set { normal x } slab_set { normal y } slab_set { normal z }", "slab", false},
    // a zero slab normal
    {"zero_slab_normal", "slab_set { normal <0, 0, 0> } marks { \"01\" }",
     "slab_set { normal <0, 0, 1> } marks { \"01\" }", "normal", false},
    // binary textures (pattern { }, reference section 15): a threshold out of range, a
    // pattern that cannot be evaluated at a point, two patterns, a foreign item, a fourth set
    {"pattern_threshold_over_one", "pattern { granite threshold 1.5 }",
     "pattern { granite threshold 1 }", "threshold", false},
    {"pattern_threshold_negative", "pattern { bozo scale 0.2 threshold -0.25 }",
     "pattern { bozo scale 0.2 threshold 0 }", "threshold", false},
    {"pattern_threshold_base_zero", "pattern { wood threshold 0.5 threshold_base 0 }",
     "pattern { wood threshold 0.5 threshold_base 0.5 }", "threshold_base", false},
    {"pattern_threshold_bands_fraction", "pattern { crackle threshold_bands 1.5 threshold 0.4 }",
     "pattern { crackle threshold_bands 2 threshold 0.4 }", "threshold_bands", false},
    {"pattern_slope", "pattern { slope y threshold 0.5 }", "pattern { gradient y threshold 0.5 }",
     "slope", false},
    {"pattern_image_map", "pattern { image_map { png \"qmap_strokes.png\" } }",
     "pattern { image_pattern { png \"qmap_strokes.png\" } }", "image_map", false},
    {"pattern_missing", "pattern { threshold 0.5 }", "pattern { agate threshold 0.5 }",
     "pattern", false},
    {"pattern_two_patterns", "pattern { bozo threshold 0.5 granite }",
     "pattern { bozo threshold 0.5 turbulence 0.3 }", "one pattern", false},
    {"pattern_foreign_item", "pattern { bozo threshold 0.5 gap 1 }",
     "pattern { bozo threshold 0.5 } gap 1", "gap", false},
    {"pattern_fourth_set", "slab_set { normal x } slab_set { normal y } slab_set { normal z } pattern { bozo }",
     "slab_set { normal x } slab_set { normal y } pattern { bozo }", "pattern", false},
    // the adaptive frame (section 5.1.1): bases > 0 (scale) or finite, bands whole >= 0
    {"scale_base_zero_component", "scale_base <1, 0, 1> scale_bands 2",
     "scale_base <1, 0.5, 1> scale_bands 2", "scale_base", false},
    {"scale_base_negative", "scale_base -2 scale_bands 2", "scale_base 2 scale_bands 2",
     "scale_base", false},
    {"scale_bands_fraction", "scale_bands 1.5 scale_base 2", "scale_bands 2 scale_base 2",
     "scale_bands", false},
    {"rotate_bands_negative", "rotate_bands -2 rotate_base z*30", "rotate_bands 2 rotate_base z*30",
     "rotate_bands", false},
    {"scale_adapted_to_zero", "scale_base 1e-200 scale_bands 3 gap 1",
     "scale_base 1e-100 scale_bands 3 gap 1", "scale_bands", true},
    // the fracture's adaptive angle: base > 0, 0..16 bands, every band's angle in 0..180,
    // angle_bands * samples^3 <= 64^3
    {"angle_base_zero", "fracture { angle 10 angle_base 0 angle_bands 2 }",
     "fracture { angle 10 angle_base 0.5 angle_bands 2 }", "angle_base", false},
    {"angle_bands_17", "fracture { angle 10 angle_base 1.1 angle_bands 17 }",
     "fracture { angle 10 angle_base 1.1 angle_bands 16 }", "angle_bands", false},
    {"angle_adapted_over_180", "fracture { angle 100 angle_base 2 angle_bands 2 }",
     "fracture { angle 90 angle_base 2 angle_bands 2 }", "angle_bands", true},
    {"angle_bands_boxes", "fracture { angle 10 samples 26 angle_base 1.1 angle_bands 16 }",
     "fracture { angle 10 samples 25 angle_base 1.1 angle_bands 16 }", "angle_bands", true},
    // the adaptive frame and angle have their own path: no pattern with them
    {"angle_bands_with_pattern", "fracture { angle 10 angle_base 2 angle_bands 2 } pattern { bozo }",
     "fracture { angle 10 } pattern { bozo }", "pattern", true},
    {"screen_gap_with_pattern", "screen_gap 0.02 pattern { bozo }", "screen_gap 0 pattern { bozo }",
     "screen_gap", true},
};

std::string scene_text(const ErrorCase& c, const char* line) {
  std::ostringstream s;
  s << "// qmap parse-error case " << c.name << " (generated by parse_errors_test.cpp)\n"  // 1
    << "#version 3.7;\n"                                                                  // 2
    << "global_settings { assumed_gamma 1.0 }\n"                                          // 3
    << "camera { location <0, 0, -4> look_at <0, 0, 0> }\n"                               // 4
    << "light_source { <3, 4, -5> color rgb 1 }\n"                                        // 5
    << "sphere { <0, 0, 0>, 1\n"                                                          // 6
    << "  pigment { color rgb 1 }\n"                                                      // 7
    << "  finish { diffuse 0.8\n"                                                         // 8
    << "    qmap {\n"                                                                     // 9
    << "      scale 0.5\n"                                                                // 10
    << "      " << line << "\n"                                                           // 11
    << "    }\n"                                                                          // 12
    << "  }\n"                                                                            // 13
    << "}\n";                                                                             // 14
  return s.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

RenderOptions tiny() {
  RenderOptions o;
  o.width = 8;
  o.height = 6;
  o.quiet = false;  // parse errors are on POV-Ray's message streams, which -GA silences
  o.timeout_seconds = 60;
  return o;
}

// The exit status with which POV-Ray reports a parse error, learnt from stock POV-Ray and
// an ordinary (non-qmap) parse error, rendered in `dir` (each test has its own directory:
// ctest runs the cases in parallel processes).
int stock_parse_error_status(const fs::path& dir) {
  const fs::path scene = dir / "stock_error.pov";
  write_text(scene, "#version 3.7;\nsphere { 0, 1 pigment { color rgb 1 }\n"
                    "  finish { diffuse Undeclared_Thing } }\n");
  RunResult r = render(config().stock, scene, dir / "stock_error.png", tiny());
  return (r.exited && r.exit_code != 0) ? r.exit_code : -1;
}

class ParseErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParseErrors, GoodTwinRenders) {
  const ErrorCase& c = GetParam();
  const fs::path dir = fresh_dir("ParseErrors", std::string(c.name) + "_good");
  const fs::path scene = dir / (std::string("good_") + c.name + ".pov");
  write_text(scene, scene_text(c, c.good));
  RunResult r = render(config().patched, scene, dir / "o.png", tiny());
  EXPECT_TRUE(r.ok()) << "valid line `" << c.good << "` does not render: " << r.status() << "\n"
                      << tail(r.out + r.err, 8);
}

TEST_P(ParseErrors, BadValueIsAParseErrorOnItsLine) {
  const ErrorCase& c = GetParam();
  const fs::path dir = fresh_dir("ParseErrors", c.name);
  const int parse_error_status = stock_parse_error_status(dir);
  ASSERT_NE(parse_error_status, -1) << "could not learn stock POV-Ray's parse-error status";

  const std::string file = std::string("bad_") + c.name + ".pov";
  const fs::path scene = dir / file;
  write_text(scene, scene_text(c, c.bad));
  RenderOptions o = tiny();
  o.cwd = dir;  // and a relative scene name, so the message shows just the file name
  RunResult r = render(config().patched, file, dir / "o.png", o);
  const std::string messages = r.out + r.err;

  ASSERT_TRUE(r.started) << r.command;
  ASSERT_FALSE(r.ok()) << "`" << c.bad << "` is accepted: no error at all (a silent clamp?)";
  ASSERT_FALSE(r.timed_out) << "`" << c.bad << "` hangs the parser";
  ASSERT_TRUE(r.exited) << "`" << c.bad << "` kills povray-qmap: " << r.status() << "\n"
                        << tail(messages, 8);
  EXPECT_EQ(r.exit_code, parse_error_status)
      << "`" << c.bad << "`: expected POV-Ray's parse-error exit status " << parse_error_status
      << ", got " << r.status() << "\n" << tail(messages, 8);

  // POV-Ray's form: "File '<file>' line <n>: Parse Error: <sentence>" (the sentence wraps
  // at 80 columns; take it up to "Fatal error in parser" or a blank line).
  static const std::regex kError(R"(File\s+'[^']*'\s+line\s+\d+:\s+Parse\s+Error:[\s\S]*?(?=\nFatal|\n\n|$))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(messages, m, kError))
      << "`" << c.bad << "` gives no parse error\n" << tail(messages, 8);
  // Undo POV-Ray's line wrapping ("\n " between words).
  const std::string error = std::regex_replace(m.str(), std::regex(R"(\s+)"), " ");

  EXPECT_NE(error.find(file), std::string::npos) << "message does not name the file: " << error;
  const std::string on_line = "line " + std::to_string(kBadLine) + ":";
  const std::string on_close = "line " + std::to_string(kCloseLine) + ":";
  const bool right_line = error.find(on_line) != std::string::npos ||
                          (c.at_block_end && error.find(on_close) != std::string::npos);
  EXPECT_TRUE(right_line) << "`" << c.bad << "` is on line " << kBadLine
                          << (c.at_block_end ? " (or the closing brace, line 12)" : "")
                          << ", but the message says: " << error;
  const std::string sentence = error.substr(error.find("Parse Error:"));  // after the file name
  EXPECT_NE(lower(sentence).find(c.keyword), std::string::npos)
      << "message does not name `" << c.keyword << "`: " << error;
}

INSTANTIATE_TEST_SUITE_P(Contract, ParseErrors, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& i) {
                           return std::string(i.param.name);
                         });


// A povray-qmap keyword used as a name is a parse error that says so: where a name is
// expected (#declare, #local, a macro parameter), the message names the word as a keyword of
// povray-qmap and the capital-letter remedy; the same names capitalised are fine.
TEST(ReservedWords, AKeywordUsedAsANameSaysSo) {
  struct Use { const char* name; const char* bad; const char* good; const char* word; };
  const Use uses[] = {
      {"declare_gap", "#declare gap = 1;", "#declare Gap = 1;", "gap"},
      {"local_marks", "#local marks = 2;", "#local Marks = 2;", "marks"},
      {"macro_parameter_in", "#macro M(in) #end", "#macro M(In) #end", "in"},
      {"declare_lines", "#declare lines = 3;", "#declare Lines = 3;", "lines"},
  };
  for (const Use& u : uses) {
    SCOPED_TRACE(u.name);
    const fs::path dir = fresh_dir("ReservedWords", u.name);
    const std::string tail_text = "\nsphere { 0, 1 pigment { color rgb 1 } }\n";
    write_text(dir / "bad.pov", std::string("#version 3.7;\n") + u.bad + tail_text);
    write_text(dir / "good.pov", std::string("#version 3.7;\n") + u.good + tail_text);
    RunResult good = render(config().patched, dir / "good.pov", dir / "good.png", tiny());
    EXPECT_TRUE(good.ok()) << u.good << ": " << good.status() << "\n" << tail(good.out + good.err, 8);
    RunResult bad = render(config().patched, dir / "bad.pov", dir / "bad.png", tiny());
    ASSERT_TRUE(bad.exited) << bad.status();
    EXPECT_NE(bad.exit_code, 0) << u.bad << " was accepted";
    const std::string messages = std::regex_replace(bad.out + bad.err, std::regex(R"(\s+)"), " ");
    EXPECT_NE(messages.find(std::string("'") + u.word + "' is a keyword of povray-qmap"), std::string::npos)
        << u.bad << ": no hint\n" << tail(bad.out + bad.err, 8);
    EXPECT_NE(messages.find("capital letter"), std::string::npos) << u.bad;
  }
}

}  // namespace
}  // namespace qmap_test
