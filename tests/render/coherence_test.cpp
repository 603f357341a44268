// File: tests/render/coherence_test.cpp
// Frame-to-frame coherence (qmap-block.md "Where it goes": the Q-map is fixed
// to the object). Moving object, light and camera together by one transform
// must leave the picture unchanged, marks included; the same motion with the
// texture left in world space (transform written before the texture, the usual
// POV-Ray rule) must change it -- the negative control that shows the test can
// fail.
#include <gtest/gtest.h>

#include <sstream>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int kWidth = 240, kHeight = 180;

Image render_coherence(const fs::path& binary, const fs::path& dir, const std::string& tag,
                       int move, int attach, int plain) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.extra = {"Declare=Move=" + std::to_string(move), "Declare=Attach=" + std::to_string(attach),
             "Declare=Plain=" + std::to_string(plain)};
  const fs::path png = dir / (tag + ".png");
  RunResult r = render(binary, config().scene_dir / "coherence.pov", png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n"
                      << tail(r.out + r.err);
  return read_image(png);
}

TEST(Coherence, MarksMoveWithTheObject) {
  const fs::path dir = fresh_dir("Coherence", "MarksMoveWithTheObject");
  // Shading alone (stock, no qmap): the motion is exact up to float noise.
  Image plain_still = render_coherence(config().stock, dir, "stock_plain_still", 0, 1, 1);
  Image plain_moved = render_coherence(config().stock, dir, "stock_plain_moved", 1, 1, 1);
  const ImageDiff shading = diff(plain_still, plain_moved);
  ASSERT_TRUE(shading.comparable) << shading.summary();

  Image still = render_coherence(config().patched, dir, "still", 0, 1, 0);
  Image still_world = render_coherence(config().patched, dir, "still_world_texture", 0, 0, 0);
  Image moved = render_coherence(config().patched, dir, "moved", 1, 1, 0);
  Image moved_world = render_coherence(config().patched, dir, "moved_world_texture", 1, 0, 0);

  // Control: without motion the two ways of writing the texture are the same scene.
  const ImageDiff control = diff(still, still_world);
  EXPECT_TRUE(control.identical()) << "unmoved scenes differ: " << control.summary();

  // The hatch is really there (ink and paper both present).
  long ink = 0, paper = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      ink += still.is_rgb(x, y, 0, 0, 0);
      paper += still.is_rgb(x, y, 255, 255, 255);
    }
  EXPECT_GT(ink, kWidth * kHeight / 50) << "no hatching in " << dir / "still.png";
  EXPECT_GT(paper, kWidth * kHeight / 50) << "no paper in " << dir / "still.png";

  // Attached: unchanged but for float noise. A binary mark can flip where a pixel centre
  // lies on a slab edge to within rounding, so a handful of pixels may differ fully.
  const long total = long(kWidth) * kHeight;
  const long noise_allowance = std::max(3L, total / 1000);  // 0.1 %
  const ImageDiff attached = diff(still, moved);
  ASSERT_TRUE(attached.comparable) << attached.summary();
  EXPECT_LE(attached.pixels_over(2), noise_allowance)
      << "moving object, light and camera together moved the marks: " << attached.summary()
      << " (shading alone, stock: " << shading.summary() << ")\n  in " << dir;

  // Not attached: the marks swim over the surface, so the picture changes a lot.
  const ImageDiff swimming = diff(still, moved_world);
  ASSERT_TRUE(swimming.comparable) << swimming.summary();
  EXPECT_GE(swimming.pixels_over(2), total * 3 / 100)
      << "a world-space texture should not follow the object: " << swimming.summary();

  std::cout << "[ coherence ] shading (stock): " << shading.summary()
            << "\n[ coherence ] attached: " << attached.summary()
            << "\n[ coherence ] world-space texture: " << swimming.summary() << std::endl;
}

}  // namespace
}  // namespace qmap_test
