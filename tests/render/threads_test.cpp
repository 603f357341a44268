// File: tests/render/threads_test.cpp
// libqmap evaluation is shared read-only by the render threads and its random
// tables come from a seeded generator (qmap-block.md "Interpretation"), so an
// image must not depend on the thread count: +WT1 and +WT2 give the same pixels
// for a scene that uses every stage of the pipeline and a stack of two qmaps.
#include <gtest/gtest.h>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

TEST(Threads, OneAndTwoThreadsAgree) {
  const fs::path dir = fresh_dir("Threads", "OneAndTwoThreadsAgree");
  const fs::path scene = config().scene_dir / "threads_stack.pov";
  auto render_with = [&](const fs::path& binary, int threads, const std::string& tag,
                         bool plain) {
    RenderOptions o;
    o.width = 240;
    o.height = 180;
    o.threads = threads;
    if (plain) o.extra.push_back("Declare=Plain=1");
    const fs::path png = dir / (tag + ".png");
    RunResult r = render(binary, scene, png, o);
    EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n"
                        << tail(r.out + r.err);
    return read_image(png);
  };
  Image plain = render_with(config().stock, 1, "stock_plain", true);
  Image one = render_with(config().patched, 1, "patched_wt1", false);
  Image two = render_with(config().patched, 2, "patched_wt2", false);
  const ImageDiff threads = diff(one, two);
  EXPECT_TRUE(threads.identical()) << "+WT1 vs +WT2: " << threads.summary() << "\n  in " << dir;
  // The qmaps are really at work (otherwise identity proves nothing about them).
  const ImageDiff styled = diff(plain, one);
  ASSERT_TRUE(styled.comparable) << styled.summary();
  EXPECT_GT(styled.differing_pixels, long(one.width) * one.height / 10)
      << "the Q-mapped scene looks like the plain one: " << styled.summary();
}

}  // namespace
}  // namespace qmap_test
