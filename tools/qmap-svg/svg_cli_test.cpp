// qmap-svg run as a program on synthetic AOV layers written here (test_aov.h: a hatched sphere
// with profile and inner lines, 320x240), its SVG read back and rasterised by rsvg-convert.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iostream>

#include "svg_test_support.h"

using namespace qsvg;
using namespace qsvg::test;

namespace {

constexpr int kW = 320, kH = 240;

fs::path work() { return work_dir(QMAP_SVG_WORK_DIR); }

// The layers (made once: 16 samples a pixel take a while)
const Aov& sphere() {
  static const Aov a = synthetic_sphere(kW, kH);
  return a;
}

fs::path write_sphere(const fs::path& dir, const Aov& aov = sphere(),
                      const std::string& name = "sphere.exr") {
  std::string error;
  const fs::path p = dir / name;
  EXPECT_TRUE(write_aov(p.string(), aov, error)) << error;
  return p;
}

ToolRun svg(std::vector<std::string> args, const fs::path& dir) {
  args.insert(args.begin(), QMAP_SVG_EXE);
  return run(args, dir);
}

// The drawing at the render's size: 1 mm a pixel, no margin.
const std::vector<std::string> kImageSheet = {"--paper", std::to_string(kW) + "x" + std::to_string(kH) + "mm",
                                              "--margin", "0"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(Sphere, RasterisedMatchesTheRasterInk) {
  const fs::path d = work(), in = write_sphere(d);
  const ToolRun r = svg(with({in.string(), "-o", (d / "s.svg").string(), "--stats"}, kImageSheet), d);
  ASSERT_EQ(r.status, 0) << r.output;
  std::cout << r.output;
  const auto drawn = rasterise(d / "s.svg", kW, kH, d, d / "s.png");
  const double v = iou(drawn, raster_ink(sphere()));
  std::cout << "IoU " << v << "\n";
  RecordProperty("iou", std::to_string(v));
  EXPECT_GE(v, 0.8);
  // the hatching alone against the ink alone, and the lines alone against the lines
  const ToolRun h = svg(with({in.string(), "-o", (d / "h.svg").string(), "--no-lines"}, kImageSheet), d);
  ASSERT_EQ(h.status, 0) << h.output;
  Aov only_ink = sphere();
  for (const char* l : {"line.profile", "line.inner", "line.boundary"}) only_ink.channels.erase(l);
  const double vh = iou(rasterise(d / "h.svg", kW, kH, d, d / "h.png"), raster_ink(only_ink));
  std::cout << "IoU hatching " << vh << "\n";
  EXPECT_GE(vh, 0.8);
  const ToolRun l = svg(with({in.string(), "-o", (d / "l.svg").string(), "--no-hatching"}, kImageSheet), d);
  ASSERT_EQ(l.status, 0) << l.output;
  Aov only_lines = sphere();
  only_lines.channels.erase("ink");
  const double vl = iou(rasterise(d / "l.svg", kW, kH, d, d / "l.png"), raster_ink(only_lines));
  std::cout << "IoU lines " << vl << "\n";
  EXPECT_GE(vl, 0.8);
}

TEST(Sphere, RasterisedMatchesAnAliasedRender) {
  // one sample a pixel, as povray-qmap renders without +A: slabs 1.2 px, lines 1.4 and 1 px
  SphereStyle style;
  style.gap_px = 4;
  style.samples = 1;
  style.profile_px = 1.4;
  style.inner_px = 1;
  const Aov aliased = synthetic_sphere(kW, kH, style);
  const fs::path d = work(), in = write_sphere(d, aliased);
  const ToolRun r = svg(with({in.string(), "-o", (d / "s.svg").string()}, kImageSheet), d);
  ASSERT_EQ(r.status, 0) << r.output;
  const double v = iou(rasterise(d / "s.svg", kW, kH, d, d / "s.png"), raster_ink(aliased));
  std::cout << "IoU " << v << "\n";
  EXPECT_GE(v, 0.8);
}

TEST(Sphere, EveryPolylineLiesOnVisibleInk) {
  const fs::path d = work(), in = write_sphere(d);
  ASSERT_EQ(svg(with({in.string(), "-o", (d / "s.svg").string()}, kImageSheet), d).status, 0);
  const SvgFile f = parse_svg(qmap::tool::read_text(d / "s.svg"));
  ASSERT_GT(f.strokes.size(), 50u);
  const auto ink = raster_ink(sphere());
  std::size_t points = 0, off = 0;
  for (const Stroke& s : f.strokes)
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      std::vector<Point> check = {s.points[i]};
      if (i) check.push_back({(s.points[i].x + s.points[i - 1].x) / 2, (s.points[i].y + s.points[i - 1].y) / 2});
      for (const Point& p : check) {
        ++points;
        if (!on_ink(ink, kW, kH, p)) {
          if (++off < 10) ADD_FAILURE() << "off the ink: " << p.x << "," << p.y;
        }
      }
    }
  EXPECT_EQ(off, 0u) << "of " << points << " points and segment middles";
  // and none on the background: the sphere's outside has no layer but its profile line
  for (const Stroke& s : f.strokes)
    for (const Point& p : s.points)
      EXPECT_LT(std::hypot(p.x - kW / 2.0, p.y - kH / 2.0), 0.4 * kH + 2.5) << p.x << "," << p.y;
}

TEST(Sphere, OrderingCutsPenUpTravel) {
  const fs::path d = work(), in = write_sphere(d);
  const ToolRun a = svg({in.string(), "-o", (d / "ordered.svg").string(), "--stats"}, d);
  const ToolRun b = svg({in.string(), "-o", (d / "unordered.svg").string(), "--no-order"}, d);
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  std::cout << a.output;
  const SvgFile fa = parse_svg(qmap::tool::read_text(d / "ordered.svg")),
                fb = parse_svg(qmap::tool::read_text(d / "unordered.svg"));
  const double ta = travel(fa), tb = travel(fb);
  std::cout << "pen-up travel (mm, on A4): unordered " << tb << " (" << fb.strokes.size()
            << " strokes), ordered " << ta << " (" << fa.strokes.size() << " strokes)\n";
  EXPECT_LT(ta, 0.7 * tb);
  EXPECT_LE(fa.strokes.size(), fb.strokes.size());
  double la = 0, lb = 0;  // the same drawing: the same length of line, within the joins
  for (const Stroke& s : fa.strokes) la += s.length();
  for (const Stroke& s : fb.strokes) lb += s.length();
  EXPECT_NEAR(la, lb, 0.02 * lb);
}

TEST(Sphere, SheetLayersAndPenWidth) {
  const fs::path d = work(), in = write_sphere(d);
  ASSERT_EQ(svg({in.string(), "--paper", "a3", "--margin", "20"}, d).status, 0);  // in.svg beside it
  const SvgFile f = parse_svg(qmap::tool::read_text(d / "sphere.svg"));
  EXPECT_EQ(f.width_mm, 420);  // landscape, as the image
  EXPECT_EQ(f.height_mm, 297);
  for (const Stroke& s : f.strokes)
    for (const Point& p : s.points) {
      EXPECT_GE(p.x, 20 - 1e-3);
      EXPECT_LE(p.x, 400 + 1e-3);
      EXPECT_GE(p.y, 20 - 1e-3);
      EXPECT_LE(p.y, 277 + 1e-3);
    }
  ASSERT_EQ(f.layer_labels.size(), 2u);
  EXPECT_EQ(f.layer_labels[0].substr(0, 2), "1 ");
  EXPECT_NE(f.layer_labels[0].find("profile inner"), std::string::npos) << f.layer_labels[0];
  EXPECT_NE(f.layer_labels[1].find("hatching"), std::string::npos) << f.layer_labels[1];
  ASSERT_EQ(svg({in.string(), "-o", (d / "pens.svg").string(), "--color", "all=#000000",
                 "--color", "profile=#0000ff", "--pen-width", "0.3"}, d).status, 0);
  const std::string text = qmap::tool::read_text(d / "pens.svg");
  const SvgFile g = parse_svg(text);
  ASSERT_EQ(g.layer_strokes, (std::vector<std::string>{"#0000ff", "#000000"}));
  EXPECT_NE(text.find("stroke-width=\"0.3\">"), std::string::npos);
  for (const Stroke& s : g.strokes) EXPECT_EQ(s.width, 0) << "a stroke of its own width";
  // one width for all: no stroke is split where its slab's width changes
  EXPECT_LT(g.strokes.size(), f.strokes.size());
}

TEST(Errors, MissingOrBadLayersAreNamed) {
  const fs::path d = work();
  struct Case {
    const char* name;
    std::function<void(Aov&)> spoil;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"no_ink", [](Aov& a) { a.channels.erase("ink"); },
       "bad.exr: no 'ink' layer (povray-qmap writes it with its AOV output)"},
      {"no_d1", [](Aov& a) { a.channels.erase("d1"); }, "bad.exr: no 'd1' layer"},
      {"no_gap2", [](Aov& a) { a.channels.erase("gap2"); },
       "bad.exr: no 'gap2' layer (needed with 'd2')"},
      {"no_profile", [](Aov& a) { a.channels.erase("line.profile"); }, "bad.exr: no 'line.profile' layer"},
      {"bad_ink", [](Aov& a) { a.channels["ink"][a.index(5, 7)] = 2; },
       "bad.exr: layer 'ink' is malformed: 2 at pixel (5, 7) is outside 0..1"},
      {"bad_gap", [](Aov& a) { a.channels["gap1"][a.index(160, 120)] = -1; },
       "bad.exr: layer 'gap1' is malformed: -1 at pixel (160, 120)"},
  };
  for (const Case& c : cases) {
    Aov a = sphere();
    c.spoil(a);
    write_sphere(d, a, "bad.exr");
    const ToolRun r = svg({(d / "bad.exr").string(), "-o", (d / "out.svg").string()}, d);
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("qmap-svg: " + (d / c.message).string()), std::string::npos)
        << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(d / "out.svg")) << c.name;
  }
  // --no-lines does without the line layers
  Aov a = sphere();
  a.channels.erase("line.inner");
  write_sphere(d, a, "bad.exr");
  EXPECT_EQ(svg({(d / "bad.exr").string(), "-o", (d / "out.svg").string(), "--no-lines"}, d).status, 0);
  // an image without layers, an unreadable file, a missing one
  OIIO::ImageBuf png(OIIO::ImageSpec(8, 8, 3, OIIO::TypeDesc::UINT8));
  ASSERT_TRUE(png.write((d / "plain.png").string()));
  ToolRun r = svg({(d / "plain.png").string(), "-o", (d / "p.svg").string()}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("plain.png: no 'ink' layer"), std::string::npos) << r.output;
  std::ofstream(d / "junk.exr") << "not an image";
  r = svg({(d / "junk.exr").string()}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("qmap-svg: " + (d / "junk.exr").string() + ": cannot read image ("),
            std::string::npos) << r.output;
  r = svg({(d / "missing.exr").string()}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("qmap-svg: " + (d / "missing.exr").string() + ": cannot read image ("),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "p.svg"));
  EXPECT_FALSE(fs::exists(d / "junk.svg"));
  for (const auto& e : fs::directory_iterator(d))  // a failed run leaves nothing behind
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Errors, NeverReplacesAnOutputWithoutForce) {
  const fs::path d = work(), in = write_sphere(d);
  std::ofstream(d / "out.svg") << "mine";
  ToolRun r = svg({in.string(), "-o", (d / "out.svg").string()}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("qmap-svg: " + (d / "out.svg").string() +
                          ": already exists (use --force to replace it)"),
            std::string::npos) << r.output;
  EXPECT_EQ(qmap::tool::read_text(d / "out.svg"), "mine");
  r = svg({in.string(), "-o", (d / "out.svg").string(), "--force"}, d);
  EXPECT_EQ(r.status, 0) << r.output;
  // a directory, a folder that does not exist
  r = svg({in.string(), "-o", d.string(), "--force"}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("qmap-svg: " + d.string() + ": is a directory"), std::string::npos) << r.output;
  r = svg({in.string(), "-o", (d / "no" / "x.svg").string()}, d);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("qmap-svg: " + (d / "no" / "x.svg").string() + ": cannot create a file in "),
            std::string::npos) << r.output;
  EXPECT_EQ(qmap::tool::read_text(d / "out.svg").substr(0, 5), "<?xml");
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Errors, UsageAndVersion) {
  const fs::path d = work();
  ToolRun r = svg({}, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "qmap-svg: no input file (an OpenEXR of povray-qmap's AOV layers)\n"
                      "Try 'qmap-svg --help'.\n");
  r = svg({"a.exr", "--paper", "b5"}, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("qmap-svg: --paper needs a4, a3, a5, letter or WxHmm"), std::string::npos);
  r = svg({"--version"}, d);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, std::string("qmap-svg (povray-qmap) ") + QMAP_PROJECT_VERSION + "\n");
  r = svg({"--help"}, d);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.rfind("usage: qmap-svg INPUT.exr", 0), 0u) << r.output;
}
