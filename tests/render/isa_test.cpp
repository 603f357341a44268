// File: tests/render/isa_test.cpp
// libqmap's two paths (include/qmap/isa.h): forced by QMAP_ISA, baseline
// x86-64 and the AVX2 path (libqmap/src/shade_path.cpp compiled with -mavx2) render the same pixels, for a scene that uses
// every stage of the pipeline and a stack of two qmaps, and for screen-stable
// marks (bench/screen's receding plane, screen_foreshortening on and off); and
// a bad QMAP_ISA is named on stderr while the render goes on.
#include <gtest/gtest.h>

#include "image_compare.h"
#include "povray_runner.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace qmap_test {
namespace {

bool cpu_has_avx2() {
  std::ifstream in("/proc/cpuinfo");
  std::string word;
  while (in >> word)
    if (word == "avx2") return true;
  return false;
}

class Isa : public ::testing::Test {
protected:
  void TearDown() override { unsetenv("QMAP_ISA"); }
  RunResult render_with(const fs::path& dir, const std::string& isa, const std::string& tag, bool plain = false,
                        const fs::path& scene = config().scene_dir / "threads_stack.pov",
                        const std::vector<std::string>& extra = {}) {
    setenv("QMAP_ISA", isa.c_str(), 1);  // the child inherits it
    RenderOptions o;
    o.width = 240;
    o.height = 180;
    o.threads = 2;
    o.quiet = false;  // keep stderr: libqmap's message
    if (plain) o.extra.push_back("Declare=Plain=1");
    o.extra.insert(o.extra.end(), extra.begin(), extra.end());
    RunResult r = render(config().patched, scene, dir / (tag + ".png"), o);
    EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
    return r;
  }
};

TEST_F(Isa, BaselineAndAvx2PathsRenderTheSamePixels) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2";
  const fs::path dir = fresh_dir("Isa", "BaselineAndAvx2PathsRenderTheSamePixels");
  render_with(dir, "baseline", "baseline");
  const RunResult avx2 = render_with(dir, "avx2", "avx2");
  EXPECT_EQ((avx2.out + avx2.err).find("libqmap: QMAP_ISA"), std::string::npos) << "the AVX2 path was refused";
  render_with(dir, "baseline", "plain", true);
  const Image a = read_image(dir / "baseline.png"), b = read_image(dir / "avx2.png"), p = read_image(dir / "plain.png");
  const ImageDiff paths = diff(a, b);
  EXPECT_TRUE(paths.identical()) << "baseline vs avx2: " << paths.summary() << "\n  in " << dir;
  const ImageDiff styled = diff(p, a);  // the qmaps are at work (else identity proves nothing)
  ASSERT_TRUE(styled.comparable) << styled.summary();
  EXPECT_GT(styled.differing_pixels, long(a.width) * a.height / 10) << styled.summary();
}

TEST_F(Isa, ScreenStableMarksRenderTheSameOnBothPaths) {
  // screen_gap's own path (octaves, fades, the clamp of crowded lines) in both copies
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2";
  const fs::path dir = fresh_dir("Isa", "ScreenStableMarksRenderTheSameOnBothPaths");
  const fs::path plane = config().scene_dir / ".." / ".." / ".." / "bench" / "screen" / "scenes" / "screen_plane_dolly.pov";
  for (const char* foreshortening : {"1", "0"}) {
    const std::vector<std::string> extra = {"Declare=QMSF=" + std::string(foreshortening)};
    const std::string tag = std::string("f") + foreshortening;
    render_with(dir, "baseline", tag + "baseline", false, plane, extra);
    render_with(dir, "avx2", tag + "avx2", false, plane, extra);
    const ImageDiff d = diff(read_image(dir / (tag + "baseline.png")), read_image(dir / (tag + "avx2.png")));
    EXPECT_TRUE(d.identical()) << "screen_foreshortening " << foreshortening << ": " << d.summary() << "\n  in " << dir;
  }
}

TEST_F(Isa, ABadValueIsNamedAndTheRenderGoesOn) {
  const fs::path dir = fresh_dir("Isa", "ABadValueIsNamedAndTheRenderGoesOn");
  const RunResult r = render_with(dir, "avx512", "bad");
  const std::string text = r.out + r.err;
  EXPECT_NE(text.find("libqmap: QMAP_ISA=avx512 is not one of auto, baseline, avx2; using "), std::string::npos)
      << tail(text);
  EXPECT_TRUE(fs::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace qmap_test
