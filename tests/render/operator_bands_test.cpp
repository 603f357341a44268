// File: tests/render/operator_bands_test.cpp
// Operators per intensity band (docs/qmap-reference.md, section 5.7): with
// every point in (marks "11111111") and
//   in { color rgb <1, 0, 0> operators { <A_ALONE, A_ALONE>, <B_ALONE, A_ALONE> } }
// a diffusely lit sphere is red where I < 1/2 and shows the light L (the
// photoreal render) where I >= 1/2. Measured against the stock render of the
// same scene without the qmap, pixel by pixel, away from the band edge.
// Mutation-checked: with the pair list ignored (one pair for every band) or the
// bands swapped, a whole half of the sphere is wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

const char* kScene = R"(#version 3.7;
#ifndef (Photoreal)  // stock POV-Ray renders the photoreal twin
  #include "qmap.inc"
#end
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 angle 40 }
light_source { <-3, 3, -4> color rgb 1 }
background { color rgb <0, 1, 0> }
sphere { 0, 1
  pigment { color rgb 0.9 }
  finish { ambient 0 diffuse 0.9
#ifndef (Photoreal)
    qmap { marks { "11111111" }
           in { color rgb <1, 0, 0>
                operators { <QM_A_ALONE, QM_A_ALONE>, <QM_B_ALONE, QM_A_ALONE> } } }
#end
  }
}
)";

TEST(OperatorBands, TheOperatorsFollowTheLight) {
  const fs::path dir = fresh_dir("operator_bands", "follow_the_light");
  const fs::path scene = dir / "bands.pov";
  write_text(scene, kScene);
  RenderOptions o;
  o.extra = {"File_Gamma=1.0"};  // PNG values are the linear light: I = v / 255
  const RunResult drawn = render(config().patched, scene, dir / "bands.png", o);
  ASSERT_TRUE(drawn.ok()) << drawn.status() << "\n" << tail(drawn.out + drawn.err);
  o.extra.push_back("Declare=Photoreal=1");
  const RunResult photo = render(config().stock, scene, dir / "photo.png", o);
  ASSERT_TRUE(photo.ok()) << photo.status() << "\n" << tail(photo.out + photo.err);
  const Image a = read_image(dir / "bands.png"), p = read_image(dir / "photo.png");
  ASSERT_TRUE(a.error.empty() && p.error.empty()) << a.error << p.error;
  long dark = 0, darkRed = 0, light = 0, lightL = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      if (p.is_rgb(x, y, 0, 255, 0)) continue;  // background
      const uint8_t* q = &p.data[(static_cast<size_t>(y) * p.width + x) * p.channels];
      const double I = std::max({q[0], q[1], q[2]}) / 255.0;
      if (I < 0.45) {
        ++dark;
        darkRed += a.is_rgb(x, y, 255, 0, 0);
      } else if (I > 0.55) {
        ++light;
        lightL += a.is_rgb(x, y, q[0], q[1], q[2]);
      }
    }
  ASSERT_GT(dark, 500);
  ASSERT_GT(light, 500);
  EXPECT_GE(darkRed, 0.99 * dark) << darkRed << " of " << dark << " dark pixels are the in colour";
  EXPECT_GE(lightL, 0.99 * light) << lightL << " of " << light << " light pixels are the light L";
}

}  // namespace
}  // namespace qmap_test
