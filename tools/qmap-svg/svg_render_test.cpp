// qmap-svg on real renders: povray-qmap writes the AOV layers (+QAV FILE.exr, the reference
// manual's AOV section) of the demo still life, a mesh scene and an isosurface scene; their
// SVG, rasterised by rsvg-convert at the render's size, matches the raster ink. Each test
// skips while the povray-qmap it runs (the build's, or $QMAP_SVG_POVRAY) has no AOV output.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "svg_test_support.h"

using namespace qsvg;
using namespace qsvg::test;

namespace {

constexpr int kW = 320, kH = 240;

struct Rendered {
  bool supported = false;
  fs::path dir, aov;
};

// The povray-qmap to run: $QMAP_SVG_POVRAY, else the build's.
std::string povray() {
  const char* p = std::getenv("QMAP_SVG_POVRAY");
  return p && *p ? p : QMAP_POVRAY;
}

// Renders scenes/NAME at kW x kH, one sample a pixel, with its AOV layers.
Rendered render(const std::string& scene) {
  Rendered r;
  r.dir = work_dir(QMAP_SVG_RENDER_WORK_DIR);
  r.aov = r.dir / "layers.exr";
  const ToolRun run_ = run({povray(), "+I" + std::string(QMAP_SCENE_DIR) + "/" + scene,
                            "+O" + (r.dir / "render.png").string(), "+W" + std::to_string(kW),
                            "+H" + std::to_string(kH), "-D", "-GA", "+L" QMAP_INCLUDE_DIR,
                            "+QAV" + r.aov.string()},
                           r.dir);
  if (run_.output.find("Failed to parse command-line option") != std::string::npos ||
      (run_.status == 0 && !fs::exists(r.aov)))
    return r;  // no +QAV in this povray-qmap
  EXPECT_EQ(run_.status, 0) << run_.output;
  EXPECT_TRUE(fs::exists(r.aov)) << run_.output;
  r.supported = fs::exists(r.aov);
  return r;
}

void expect_drawing_matches(const std::string& scene) {
  const Rendered r = render(scene);
  if (!r.supported) GTEST_SKIP() << "povray-qmap (" << povray() << ") writes no AOV layers (+QAV)";
  Aov aov;
  std::string error;
  ASSERT_TRUE(read_aov(r.aov.string(), aov, error)) << error;
  const std::string sheet = std::to_string(kW) + "x" + std::to_string(kH) + "mm";
  const ToolRun a = run({QMAP_SVG_EXE, r.aov.string(), "-o", (r.dir / "s.svg").string(), "--paper",
                         sheet, "--margin", "0", "--stats"},
                        r.dir);
  ASSERT_EQ(a.status, 0) << a.output;
  std::cout << a.output;
  const auto ink = raster_ink(aov);
  const double v = iou(rasterise(r.dir / "s.svg", kW, kH, r.dir, r.dir / "s.png"), ink);
  std::cout << scene << ": IoU " << v << "\n";
  ::testing::Test::RecordProperty("iou", std::to_string(v));
  EXPECT_GE(v, 0.8);

  // every polyline lies on visible ink
  const SvgFile f = parse_svg(qmap::tool::read_text(r.dir / "s.svg"));
  EXPECT_GT(f.strokes.size(), 20u);
  std::size_t off = 0, points = 0;
  for (const Stroke& s : f.strokes)
    for (const Point& p : s.points) {
      ++points;
      if (!on_ink(ink, kW, kH, p) && ++off <= 5) ADD_FAILURE() << "off the ink: " << p.x << "," << p.y;
    }
  EXPECT_EQ(off, 0u) << "of " << points;

  // ordering: at least 30% less pen-up travel than the strokes as traced
  const ToolRun b = run({QMAP_SVG_EXE, r.aov.string(), "-o", (r.dir / "unordered.svg").string(),
                         "--paper", sheet, "--margin", "0", "--no-order"},
                        r.dir);
  ASSERT_EQ(b.status, 0) << b.output;
  const SvgFile u = parse_svg(qmap::tool::read_text(r.dir / "unordered.svg"));
  std::cout << scene << ": " << u.strokes.size() << " strokes as traced, " << f.strokes.size()
            << " written; pen-up travel " << travel(u) << " -> " << travel(f) << " px\n";
  EXPECT_LT(travel(f), 0.7 * travel(u));
}

}  // namespace

TEST(Render, DemoStillLife) { expect_drawing_matches("demo_still_life.pov"); }
TEST(Render, MeshBunny) { expect_drawing_matches("fig14_bunny_mesh.pov"); }
TEST(Render, IsosurfaceSciVis) { expect_drawing_matches("fig02_scivis_isosurface.pov"); }
