// Render tests of qmap-video: synthetic pictures made here with OpenImageIO, Q-mapped by the
// real tool and povray-qmap, measured with OpenImageIO.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "common/process.h"
#include "common/text_file.h"

namespace fs = std::filesystem;

using qmap::tool::read_text;

namespace {

constexpr int kW = 128, kH = 96;
using Rgb = std::array<float, 3>;

struct ToolRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

// A per-test work directory, emptied first.
fs::path work_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::path(QMAP_VIDEO_WORK_DIR) / (std::string(info->test_suite_name()) +
                                                      "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs qmap-video with `args`, and `env` ("NAME=VALUE") added to the environment.
ToolRun run_video(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  qmap::tool::RunOptions options;
  options.stdout_file = options.stderr_file =
      fs::path(QMAP_VIDEO_WORK_DIR) / ("run-" + std::to_string(::getpid()) + ".log");
  options.environment = env;
  std::vector<std::string> argv = {QMAP_VIDEO_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  const qmap::tool::RunResult run = qmap::tool::run_program(argv, options);
  ToolRun r;
  r.status = run.exited ? run.exit_code : -1;
  r.output = read_text(options.stdout_file) + run.error;
  return r;
}

void write_image(const fs::path& p, const std::function<Rgb(int, int)>& colour,
                 OIIO::TypeDesc fmt = OIIO::TypeDesc::UINT8, int w = kW, int h = kH) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb c = colour(x, y);
      buf.setpixel(x, y, c.data());
    }
  ASSERT_TRUE(buf.write(p.string(), fmt)) << buf.geterror();
}

OIIO::ImageBuf read_image(const fs::path& p) {
  OIIO::ImageBuf b(p.string());
  EXPECT_TRUE(b.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << p << ": " << b.geterror();
  return b;
}

float luminance(const OIIO::ImageBuf& b, int x, int y) {
  float c[4] = {0, 0, 0, 0};
  b.getpixel(x, y, c, 4);
  return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
}

// Number of pixels differing (any channel) in columns [x0, x1).
int differing(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, int x0, int x1, float tolerance = 0.0f) {
  int n = 0;
  for (int y = 0; y < a.spec().height; ++y)
    for (int x = x0; x < x1; ++x) {
      float ca[4] = {0, 0, 0, 0}, cb[4] = {0, 0, 0, 0};
      a.getpixel(x, y, ca, 4);
      b.getpixel(x, y, cb, 4);
      if (std::fabs(ca[0] - cb[0]) > tolerance || std::fabs(ca[1] - cb[1]) > tolerance ||
          std::fabs(ca[2] - cb[2]) > tolerance)
        ++n;
    }
  return n;
}

// A picture with tones and colours on both halves: a vertical grey ramp, a coloured disc.
Rgb picture(int x, int y) {
  const float v = (y + 0.5f) / kH;
  const float dx = x - 0.3f * kW, dy = y - 0.5f * kH;
  if (dx * dx + dy * dy < 20 * 20) return {0.9f * v, 0.4f, 0.2f};
  return {v, v, v};
}

}  // namespace

// L and D are the image's colour: the photoreal style gives back the input, pixel for pixel.
TEST(QMapVideo, PhotorealReproducesTheImage) {
  const fs::path d = work_dir();
  write_image(d / "in.png", picture);
  const ToolRun r = run_video({(d / "in.png").string(), "-o", (d / "out").string(), "--style",
                           "QMap_F_Photoreal"});
  ASSERT_EQ(r.status, 0) << r.output;
  const OIIO::ImageBuf in = read_image(d / "in.png"), out = read_image(d / "out/frame_0001.png");
  ASSERT_EQ(out.spec().width, kW);
  ASSERT_EQ(out.spec().height, kH);
  EXPECT_EQ(differing(in, out, 0, kW), 0);
  EXPECT_NE(r.output.find("[1/1]"), std::string::npos) << r.output;  // progress
}

// A grey ramp, dark on the left: the ink coverage of each quarter of brightness is smaller
// than the one before.
TEST(QMapVideo, InkCoverageFallsAsBrightnessRises) {
  const fs::path d = work_dir();
  write_image(d / "ramp.png", [](int x, int) {
    const float v = float(x) / (kW - 1);
    return Rgb{v, v, v};
  });
  for (const char* style : {"QMap_F_Cross_Hatch", "QMap_F_Half_Tone"}) {
    const fs::path out = d / style;
    const ToolRun r = run_video({(d / "ramp.png").string(), "-o", out.string(), "--style", style});
    ASSERT_EQ(r.status, 0) << r.output;
    const OIIO::ImageBuf img = read_image(out / "frame_0001.png");
    std::array<double, 4> ink{}, count{};
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const int bin = std::min(3, int(4.0 * x / kW));
        count[bin] += 1;
        ink[bin] += luminance(img, x, y) < 0.5f ? 1 : 0;
      }
    std::string curve;
    for (int b = 0; b < 4; ++b) curve += " " + std::to_string(ink[b] / count[b]);
    for (int b = 0; b < 3; ++b)
      EXPECT_GT(ink[b] / count[b], ink[b + 1] / count[b + 1]) << style << ":" << curve;
    EXPECT_GT(ink[0] / count[0], 0.3) << style << ":" << curve;
    EXPECT_LT(ink[3] / count[3], 0.2) << style << ":" << curve;
  }
}

// Three identical frames give three identical outputs: a z-dependent style (squiggle) at the
// default time scale 0, a z-independent one at time scale 1.
TEST(QMapVideo, IdenticalFramesGiveIdenticalOutputs) {
  const fs::path d = work_dir();
  std::vector<std::string> inputs;
  for (int i = 1; i <= 3; ++i) {
    inputs.push_back((d / ("f" + std::to_string(i) + ".png")).string());
    write_image(inputs.back(), picture);
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"QMap_F_Pen_And_Ink", "0"}, {"QMap_F_Cross_Hatch", "1"}};
  for (const auto& [style, ts] : cases) {
    const fs::path out = d / style;
    std::vector<std::string> args = inputs;
    args.insert(args.end(), {"-o", out.string(), "--style", style, "--time-scale", ts});
    const ToolRun r = run_video(args);
    ASSERT_EQ(r.status, 0) << r.output;
    const OIIO::ImageBuf a = read_image(out / "frame_0001.png");
    for (const char* other : {"frame_0002.png", "frame_0003.png"})
      EXPECT_EQ(differing(a, read_image(out / other), 0, kW), 0) << style << " " << other;
    int dark = 0;
    for (int x = 0; x < kW; ++x) dark += luminance(a, x, kH / 2) < 0.5f;
    EXPECT_GT(dark, 0) << style << ": no marks at all";
    EXPECT_LT(dark, kW) << style << ": all ink";
  }
}

// Only the right half changes: the left half's marks stay pixel-identical (away from the
// boundary), the right half's change.
TEST(QMapVideo, UnchangedHalfKeepsItsMarks) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  write_image(d / "b.png", [](int x, int y) {
    if (x < kW / 2) return picture(x, y);
    const float v = 1.0f - (y + 0.5f) / kH;  // the ramp reversed, and a bar
    return (x > 90 && x < 110) ? Rgb{0.1f, 0.2f, 0.8f} : Rgb{v, v, v};
  });
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"QMap_F_Pen_And_Ink", "0"}, {"QMap_F_Sci_Vis", "2"}};
  for (const auto& [style, ts] : cases) {
    const fs::path out = d / style;
    const ToolRun r = run_video({(d / "a.png").string(), (d / "b.png").string(), "-o", out.string(),
                             "--style", style, "--time-scale", ts});
    ASSERT_EQ(r.status, 0) << r.output;
    const OIIO::ImageBuf f1 = read_image(out / "frame_0001.png");
    const OIIO::ImageBuf f2 = read_image(out / "frame_0002.png");
    EXPECT_EQ(differing(f1, f2, 0, kW / 2 - 2), 0) << style;
    EXPECT_GT(differing(f1, f2, kW / 2 + 2, kW), kW * kH / 20) << style;
  }
}

// The time scale is used: with a squiggled style and a large time scale, identical frames
// get different marks (z = frame * time scale moves through the texture).
TEST(QMapVideo, TimeScaleMovesThroughTheTexture) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  const ToolRun r = run_video({(d / "a.png").string(), (d / "a.png").string(), "-o",
                           (d / "out").string(), "--style", "QMap_F_Scribble", "--time-scale",
                           "10"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(differing(read_image(d / "out/frame_0001.png"), read_image(d / "out/frame_0002.png"),
                      0, kW),
            100);
}

// Any format OIIO reads is converted: a 16-bit TIFF and a grey PNG with alpha give the same
// drawing as the 8-bit PNG; --size 64x0 keeps the aspect ratio.
TEST(QMapVideo, OtherFormatsAndSize) {
  const fs::path d = work_dir();
  const auto grey = [](int x, int y) {
    const float v = float((x / 8 + y / 8) % 6) / 5;  // 0, 0.2, ... 1: exact in 8 bits
    return Rgb{v, v, v};
  };
  write_image(d / "a.png", grey);
  write_image(d / "a.tif", grey, OIIO::TypeDesc::UINT16);
  {
    OIIO::ImageBuf ga(OIIO::ImageSpec(kW, kH, 2, OIIO::TypeDesc::FLOAT));
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const float c[2] = {grey(x, y)[0], 1.0f};
        ga.setpixel(x, y, c);
      }
    ga.specmod().alpha_channel = 1;
    ASSERT_TRUE(ga.write((d / "ga.png").string(), OIIO::TypeDesc::UINT8));
  }
  const ToolRun r = run_video({(d / "a.png").string(), (d / "a.tif").string(),
                           (d / "ga.png").string(), "-o", (d / "out").string(), "--style",
                           "Cross_Hatch"});
  ASSERT_EQ(r.status, 0) << r.output;
  const OIIO::ImageBuf png = read_image(d / "out/frame_0001.png");
  // The same picture in three formats: the same drawing, within one 8-bit level (a tone-true
  // style's coverage follows L continuously, and 51/255 and 13107/65535 differ in the last bit).
  EXPECT_EQ(differing(png, read_image(d / "out/frame_0002.png"), 0, kW, 1.5f / 255), 0);
  // The grey-and-alpha PNG: POV-Ray reads its levels a little differently (0.600 against 0.631
  // of the RGB file's at the most), which a tone-true style draws as a slightly other share.
  EXPECT_EQ(differing(png, read_image(d / "out/frame_0003.png"), 0, kW, 10.5f / 255), 0);

  const ToolRun s = run_video({(d / "a.png").string(), "-o", (d / "small").string(), "--style",
                           "QMap_F_Cross_Hatch", "--size", "64x0"});
  ASSERT_EQ(s.status, 0) << s.output;
  const OIIO::ImageBuf small = read_image(d / "small/frame_0001.png");
  EXPECT_EQ(small.spec().width, 64);
  EXPECT_EQ(small.spec().height, 48);
}

TEST(QMapVideo, MissingFileIsRejected) {
  const fs::path d = work_dir();
  const ToolRun r = run_video({(d / "nope.png").string(), "-o", (d / "out").string(), "--style",
                           "QMap_F_Parallel_Hatch"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("nope.png: no such file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out/frame_0001.png"));
}

TEST(QMapVideo, UnreadableImageIsRejected) {
  const fs::path d = work_dir();
  write_image(d / "good.png", picture);
  { std::ofstream(d / "garbage.png") << "this is not a PNG file\n"; }
  const ToolRun r = run_video({(d / "good.png").string(), (d / "garbage.png").string(), "-o",
                           (d / "out").string(), "--style", "QMap_F_Parallel_Hatch"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("garbage.png: cannot read image"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out/frame_0001.png"));  // nothing rendered
  for (const auto& e : fs::directory_iterator(d / "out"))  // no temporary left behind
    ADD_FAILURE() << "left behind: " << e.path();
}

TEST(QMapVideo, UnknownStyleIsRejected) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  const ToolRun r = run_video({(d / "a.png").string(), "-o", (d / "out").string(), "--style",
                           "QMap_F_Crosshatch"});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("unknown style 'QMap_F_Crosshatch'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("QMap_F_Cross_Hatch"), std::string::npos) << r.output;  // the list
  const ToolRun u = run_video({(d / "a.png").string(), "-o", (d / "out").string()});
  EXPECT_EQ(u.status, 2) << u.output;
  EXPECT_NE(u.output.find("qmap-video: no style given (--style QMap_F_<Name>)\nTry 'qmap-video --help'.\n"),
            std::string::npos) << u.output;  // GNU style: one line, not the whole usage
  EXPECT_EQ(u.output.find("usage:"), std::string::npos) << u.output;
}

TEST(QMapVideo, ExistingOutputNeedsForce) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  fs::create_directories(d / "out");
  { std::ofstream(d / "out/frame_0002.png") << "keep me"; }
  const std::vector<std::string> args = {(d / "a.png").string(), (d / "a.png").string(), "-o",
                                         (d / "out").string(), "--style", "QMap_F_Parallel_Hatch"};
  const ToolRun r = run_video(args);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("frame_0002.png: exists"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(d / "out/frame_0002.png"), "keep me");
  EXPECT_FALSE(fs::exists(d / "out/frame_0001.png"));  // nothing written at all

  std::vector<std::string> forced = args;
  forced.push_back("--force");
  const ToolRun f = run_video(forced);
  ASSERT_EQ(f.status, 0) << f.output;
  EXPECT_EQ(read_image(d / "out/frame_0002.png").spec().width, kW);
}

TEST(QMapVideo, VideoWithoutFfmpegSaysSo) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  fs::create_directories(d / "empty-path");
  const std::vector<std::string> env = {"PATH=" + (d / "empty-path").string(), "QMAP_FFMPEG="};
  const ToolRun r = run_video({(d / "a.png").string(), "-o", (d / "out").string(), "--style",
                           "QMap_F_Parallel_Hatch", "--video", (d / "out.mp4").string()},
                          env);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("needs ffmpeg, which is not installed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out/frame_0001.png"));
  const ToolRun c = run_video({(d / "clip.mp4").string(), "-o", (d / "out").string(), "--style",
                           "QMap_F_Parallel_Hatch"}, env);
  EXPECT_EQ(c.status, 1) << c.output;  // a missing clip is reported as missing first
  { std::ofstream(d / "clip.mp4") << "x"; }
  const ToolRun c2 = run_video({(d / "clip.mp4").string(), "-o", (d / "out").string(), "--style",
                            "QMap_F_Parallel_Hatch"}, env);
  EXPECT_EQ(c2.status, 1) << c2.output;
  EXPECT_NE(c2.output.find("reading a video clip needs ffmpeg"), std::string::npos) << c2.output;
}

// A frame POV-Ray cannot render (a style that stops the parse): the error and POV-Ray's
// message are shown, nothing is written to OUTDIR, the temporary files are kept.
TEST(QMapVideo, RenderFailureIsReported) {
  const fs::path d = work_dir();
  write_image(d / "a.png", picture);
  fs::create_directories(d / "inc");
  { std::ofstream(d / "inc/qmap_styles.inc")
        << "#include \"qmap.inc\"\n#declare QMap_F_Broken = finish { qmap { gap -1 } }\n"; }
  const std::vector<std::string> env = {"QMAP_INCLUDE_DIR=" + (d / "inc").string()};
  const ToolRun r = run_video({(d / "a.png").string(), (d / "a.png").string(), "-o",
                               (d / "out").string(), "--style", "QMap_F_Broken"}, env);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("povray-qmap failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at frame 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gap must be > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out/frame_0001.png"));
}

// The ffmpeg plumbing, with a stand-in ffmpeg ($QMAP_FFMPEG) that records its arguments,
// "extracts" two frames from any clip and "writes" any clip: a clip in, frames and a clip
// out, the frame rate defaulting to 25.
TEST(QMapVideo, ClipInAndOutThroughFfmpeg) {
  const fs::path d = work_dir();
  write_image(d / "frame.png", picture);
  { std::ofstream(d / "clip.mp4") << "not really a clip"; }
  const fs::path stub = d / "ffmpeg";
  {
    std::ofstream f(stub);
    f << "#!/bin/sh\necho \"$@\" >> \"$STUB_LOG\"\nfor last; do :; done\ncase \"$last\" in\n"
         "  *f_%06d.png) d=$(dirname \"$last\"); cp \"$STUB_FRAME\" \"$d/f_000001.png\";"
         " cp \"$STUB_FRAME\" \"$d/f_000002.png\";;\n  *) echo clip > \"$last\";;\nesac\n";
  }
  fs::permissions(stub, fs::perms::owner_all);
  const std::vector<std::string> env = {"QMAP_FFMPEG=" + stub.string(),
                                        "STUB_LOG=" + (d / "stub.log").string(),
                                        "STUB_FRAME=" + (d / "frame.png").string()};
  const ToolRun r = run_video({(d / "clip.mp4").string(), "-o", (d / "out").string(), "--style",
                               "QMap_F_Cross_Hatch", "--video", (d / "out.mp4").string()},
                              env);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "out/frame_0002.png"));
  EXPECT_FALSE(fs::exists(d / "out/frame_0003.png"));
  EXPECT_EQ(read_text(d / "out.mp4"), "clip\n");
  const std::string log = read_text(d / "stub.log");
  EXPECT_NE(log.find("clip.mp4"), std::string::npos) << log;
  EXPECT_NE(log.find("-framerate 25"), std::string::npos) << log;
  EXPECT_NE(log.find("frame_%04d.png"), std::string::npos) << log;
  EXPECT_NE(log.find("libx264"), std::string::npos) << log;
  const ToolRun again = run_video({(d / "frame.png").string(), "-o", (d / "other").string(),
                                   "--style", "QMap_F_Cross_Hatch", "--video",
                                   (d / "out.mp4").string()},
                                  env);
  EXPECT_EQ(again.status, 1) << again.output;
  EXPECT_NE(again.output.find("out.mp4: exists"), std::string::npos) << again.output;
}
