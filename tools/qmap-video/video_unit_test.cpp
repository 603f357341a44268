// Unit tests of qmap-video's pure parts.
#include <gtest/gtest.h>

#include "common/text_file.h"
#include "frame_plan.h"
#include "video_args.h"

using namespace qvid;

namespace {
VideoParse parse(std::vector<std::string> a) { return parse_video_args(a); }
}  // namespace

TEST(Args, Minimal) {
  const VideoParse r = parse({"a.png", "b.jpg", "-o", "out", "--style", "QMap_F_Parallel_Hatch"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.options.inputs, (std::vector<std::string>{"a.png", "b.jpg"}));
  EXPECT_EQ(r.options.outdir, "out");
  EXPECT_EQ(r.options.style, "QMap_F_Parallel_Hatch");
  EXPECT_EQ(r.options.time_scale, 0);
  EXPECT_EQ(r.options.mark_scale, kDefaultMarkScale);
  EXPECT_FALSE(r.options.force);
}

TEST(Args, AllOptions) {
  const VideoParse r = parse({"--style", "Cross_Hatch", "x.png", "-o", "o", "--size", "64x0",
                              "--time-scale", "0.5", "--mark-scale", "40", "--force",
                              "--video", "c.mp4", "--fps", "12", "--threads", "2",
                              "--antialias", "--keep-temp", "--quiet"});
  ASSERT_TRUE(r.ok) << r.error;
  const VideoOptions& o = r.options;
  EXPECT_EQ(o.style, "QMap_F_Cross_Hatch");
  EXPECT_EQ(o.width, 64);
  EXPECT_EQ(o.height, 0);
  EXPECT_DOUBLE_EQ(o.time_scale, 0.5);
  EXPECT_DOUBLE_EQ(o.mark_scale, 40);
  EXPECT_TRUE(o.force && o.antialias && o.keep_temp && o.quiet);
  EXPECT_EQ(o.video, "c.mp4");
  EXPECT_DOUBLE_EQ(o.fps, 12);
  EXPECT_EQ(o.threads, 2);
}

TEST(Args, Errors) {
  EXPECT_NE(parse({"-o", "o", "--style", "Parallel_Hatch"}).error.find("no INPUT"),
            std::string::npos);
  EXPECT_NE(parse({"a.png", "--style", "Parallel_Hatch"}).error.find("-o OUTDIR"),
            std::string::npos);
  EXPECT_NE(parse({"a.png", "-o", "o"}).error.find("no style"), std::string::npos);
  EXPECT_FALSE(parse({"a.png", "-o", "o", "--style", "Bad-Name"}).ok);
  EXPECT_FALSE(parse({"a.png", "-o", "o", "--style", "Parallel_Hatch", "--size", "10"}).ok);
  EXPECT_FALSE(parse({"a.png", "-o", "o", "--style", "Parallel_Hatch", "--time-scale", "-1"}).ok);
  EXPECT_FALSE(parse({"a.png", "-o", "o", "--style", "Parallel_Hatch", "--mark-scale", "0"}).ok);
  EXPECT_FALSE(parse({"a.png", "-o", "o", "--style", "Parallel_Hatch", "--bogus"}).ok);
  EXPECT_FALSE(parse({"a.png", "-o"}).ok);
  EXPECT_TRUE(parse({"--help"}).options.help);
}

TEST(Args, Size) {
  int w = -1, h = -1;
  EXPECT_TRUE(parse_size("128x96", w, h));
  EXPECT_EQ(w, 128);
  EXPECT_EQ(h, 96);
  EXPECT_TRUE(parse_size("0x50", w, h));
  EXPECT_EQ(w, 0);
  EXPECT_FALSE(parse_size("0x0", w, h));
  EXPECT_FALSE(parse_size("x5", w, h));
  EXPECT_FALSE(parse_size("5x", w, h));
  EXPECT_FALSE(parse_size("-5x5", w, h));
  EXPECT_FALSE(parse_size("20000x5", w, h));
  EXPECT_FALSE(parse_size("5.5x5", w, h));
}

TEST(Plan, StyleNamesOfTheLibrary) {
  const std::vector<std::string> names =
      parse_style_names(qmap::tool::read_text(QMAP_VIDEO_STYLES_INC));
  // the 26 styles, then the deprecated name QMap_F_Hatch (of QMap_F_Parallel_Hatch), which
  // --style still accepts
  ASSERT_EQ(names.size(), 27u);
  EXPECT_EQ(names.front(), "QMap_F_Photoreal");
  EXPECT_EQ(names[1], "QMap_F_Cross_Hatch");
  EXPECT_EQ(names[2], "QMap_F_Parallel_Hatch");
  EXPECT_EQ(names[22], "QMap_F_Charcoal");
  EXPECT_EQ(names[25], "QMap_F_Crackle_Stipple");
  EXPECT_EQ(names.back(), "QMap_F_Hatch");
}

TEST(Plan, StyleNamesIgnoreCommentsAndOtherDeclares) {
  const auto names = parse_style_names(
      "// #declare QMap_F_Commented = 1\n#declare QMap_F_A = finish {}\n"
      "  #declare   QMap_F_B=finish{}\n#declare QMap_Styles_Count = 2;\n#declare QMap_F_A = x\n");
  EXPECT_EQ(names, (std::vector<std::string>{"QMap_F_A", "QMap_F_B"}));
}

TEST(Plan, Names) {
  EXPECT_EQ(frame_file_name(1, 3), "frame_0001.png");
  EXPECT_EQ(frame_file_name(12, 9999), "frame_0012.png");
  EXPECT_EQ(frame_file_name(12, 10000), "frame_00012.png");
  EXPECT_EQ(normalize_style("Toon"), "QMap_F_Toon");
  EXPECT_EQ(normalize_style("QMap_F_Toon"), "QMap_F_Toon");
  EXPECT_EQ(normalize_style("a b"), "");
  EXPECT_TRUE(is_clip_name("dir.v/clip.MP4"));
  EXPECT_FALSE(is_clip_name("dir.mp4/frame.png"));
  EXPECT_FALSE(is_clip_name("noext"));
}

TEST(Plan, Size) {
  int w = 0, h = 0;
  resolve_size(0, 0, 640, 480, w, h);
  EXPECT_EQ(w * 1000 + h, 640480);
  resolve_size(320, 0, 640, 480, w, h);
  EXPECT_EQ(w * 1000 + h, 320240);
  resolve_size(0, 96, 640, 480, w, h);
  EXPECT_EQ(w * 1000 + h, 128096);
  resolve_size(100, 100, 640, 480, w, h);
  EXPECT_EQ(w * 1000 + h, 100100);
}

TEST(Plan, Scene) {
  EXPECT_EQ(pov_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  const std::string s = clip_scene("QMap_F_Parallel_Hatch", 0.5, 100);
  EXPECT_NE(s.find("#include \"qmap_styles.inc\"\n#include \"qmap_image.inc\""),
            std::string::npos);
  EXPECT_NE(s.find("QMap_Image_Frame(concat(\"in_\", str(QMap_Video_Frame, -6, 0), \".png\"), "
                   "QMap_F_Parallel_Hatch,\n                 QMap_Video_Frame, 0.5, 100)"),
            std::string::npos)
      << s;
  EXPECT_EQ(input_frame_name(3), "in_000003.png");
  EXPECT_EQ(pov_render_name(1, 1), "render_.png");
  EXPECT_EQ(pov_render_name(2, 3), "render_2.png");
  EXPECT_EQ(pov_render_name(7, 120), "render_007.png");
}
