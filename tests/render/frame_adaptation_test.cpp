// File: tests/render/frame_adaptation_test.cpp
// M's scale and rotation adapting to I (docs/qmap-reference.md, section
// 5.1.1), measured on the picture. One panel faces an orthographic camera
// with the light behind the camera, so I is its pigment: 0.25 on the left
// half (band 0 of 2) and 0.8 on the right (band 1). One slab set, normal x:
// vertical lines where the frame is the block's own.
//  * rotate_base <0, 0, 40> rotate_bands 2: the dominant line orientation
//    (structure tensor of the pixel gradients) on the right differs from
//    the left by 40 degrees (within 1; measured 40.00).
//  * scale_base 2 scale_bands 2: the lines' spacing (the mean distance between
//    the left edges of ink runs along rows) on the right is twice the left's
//    (within 6%; measured 9.50 and 19.25 pixels, 2.03).
//  * fracture { angle 2 angle_base 15 angle_bands 2 }: the boxes turn by up to
//    2 degrees on the left and 30 on the right, and the right half's
//    gradients agree far less in orientation (structure tensor coherence).
// Mutation checks (libqmap's band_table.cpp broken, povray-qmap rebuilt):
// the rotation left out of A (rotationXYZ(rotateBase * 0)): Rotate fails
// (turned by 0.00 degrees); the scale left out (s = 1): Scale fails (9.50
// and 9.62 pixels, ratio 1.01); the block's fracture at every I (no angle
// bands): FractureAngle fails (coherence 0.826 and 0.822).
// With screen_gap (section 5.9): ScaleWithScreenGapKeepsItsRatio and
// RotateWithScreenGapTurnsTheHatch; with the octave taken through the whole
// frame (libqmap/src/shade_path.cpp's BandFold without its withoutScale), the first
// fails (ratio 1.00).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -5> look_at 0 right 4*x up 3*y }
light_source { <0, 0, -50> color rgb 1 }
background { color rgb <0, 1, 0> }
box { <-1.9, -1.4, 0>, <1.9, 1.4, 0.1>
  pigment { gradient x color_map { [0 rgb 0.25] [0.5 rgb 0.25] [0.5 rgb 0.8] [1 rgb 0.8] }
            scale <3.8, 1, 1> translate -1.9*x }
  finish { ambient 0 diffuse 1
    qmap { slab_set { normal x } gap 0.16 width 0.05 marks { "01" }
           in { color rgb 0 } out { color rgb 1 }
#ifdef (Rotate) rotate_base <0, 0, Rotate> rotate_bands 2 #end
#ifdef (Scale) scale_base Scale scale_bands 2 #end
#ifdef (Fracture) fracture { angle 2 angle_base Fracture angle_bands 2 samples 6 period 1.5 seed 4 } #end
#ifdef (Screen) screen_gap Screen #end
    } } }
)";

Image render_panel(const std::string& name, const std::string& declare, const std::string& declare2 = "") {
  const fs::path dir = fresh_dir("frame_adaptation", name);
  const fs::path scene = dir / "panel.pov";
  write_text(scene, kScene);
  RenderOptions o;
  o.width = 240;
  o.height = 180;
  o.extra = {"File_Gamma=1.0", declare};
  if (!declare2.empty()) o.extra.push_back(declare2);
  const RunResult r = render(config().patched, scene, dir / "panel.png", o);
  EXPECT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err);
  Image img = read_image(dir / "panel.png");
  EXPECT_TRUE(img.valid()) << img.error;
  return img;
}

// Ink in [0, 1] (1 = black) at a pixel.
double ink(const Image& img, int x, int y) { return 1.0 - img.intensity(x, y) / 255.0; }

// The ink's structure tensor over the rectangle (its border pixels left out):
// sums of gx^2, gy^2 and gx gy, from Scharr's 3x3 gradient (the nearly
// isotropic one: central differences alone read 40 degrees as 41.7), y up (the scene's).
struct StructureTensor {
  double jxx = 0, jyy = 0, jxy = 0;
};
StructureTensor structure_tensor(const Image& img, int x0, int x1, int y0, int y1) {
  StructureTensor j;
  auto v = [&](int x, int y) { return ink(img, x, y); };
  for (int y = y0 + 1; y < y1 - 1; ++y)
    for (int x = x0 + 1; x < x1 - 1; ++x) {
      const double gx = 3 * (v(x + 1, y - 1) - v(x - 1, y - 1)) + 10 * (v(x + 1, y) - v(x - 1, y)) +
                        3 * (v(x + 1, y + 1) - v(x - 1, y + 1));
      const double gy = 3 * (v(x - 1, y - 1) - v(x - 1, y + 1)) + 10 * (v(x, y - 1) - v(x, y + 1)) +
                        3 * (v(x + 1, y - 1) - v(x + 1, y + 1));  // y up
      j.jxx += gx * gx, j.jyy += gy * gy, j.jxy += gx * gy;
    }
  return j;
}

// The orientation, in degrees in [0, 180), of the lines' normal in the
// rectangle: half the angle of the structure tensor's (Jxx - Jyy, 2 Jxy).
double line_normal_degrees(const Image& img, int x0, int x1, int y0, int y1) {
  const StructureTensor j = structure_tensor(img, x0, x1, y0, y1);
  double a = 0.5 * std::atan2(2.0 * j.jxy, j.jxx - j.jyy) * 180.0 / M_PI;
  return a < 0 ? a + 180.0 : a;
}

// How much the pixel gradients in the rectangle agree in orientation: the
// structure tensor's coherence, (l1 - l2) / (l1 + l2) in [0, 1] (1: parallel
// lines only).
double coherence(const Image& img, int x0, int x1, int y0, int y1) {
  const StructureTensor j = structure_tensor(img, x0, x1, y0, y1);
  return std::sqrt((j.jxx - j.jyy) * (j.jxx - j.jyy) + 4 * j.jxy * j.jxy) / (j.jxx + j.jyy);
}

// The mean distance in pixels between the starts of consecutive ink runs
// along the rows of the rectangle (ink >= 1/2).
double line_spacing(const Image& img, int x0, int x1, int y0, int y1) {
  double total = 0;
  long gaps = 0;
  for (int y = y0; y < y1; ++y) {
    int last = -1;
    for (int x = x0 + 1; x < x1; ++x) {
      if (ink(img, x, y) >= 0.5 && ink(img, x - 1, y) < 0.5) {
        if (last >= 0) total += x - last, ++gaps;
        last = x;
      }
    }
  }
  return gaps ? total / gaps : 0.0;
}

// The panel's halves, away from the band edge (x = 120) and the borders.
struct Halves {
  int dark0 = 20, dark1 = 105, light0 = 135, light1 = 220, y0 = 25, y1 = 155;
};

// The lines' normal in each half (degrees) and the turn from the dark half
// to the light one, in [-90, 90]; printed.
struct Turn {
  double dark = 0, light = 0, turn = 0;
};
Turn turn_of(const Image& img, const char* what) {
  const Halves h;
  Turn t;
  t.dark = line_normal_degrees(img, h.dark0, h.dark1, h.y0, h.y1);
  t.light = line_normal_degrees(img, h.light0, h.light1, h.y0, h.y1);
  t.turn = t.light - t.dark;
  if (t.turn < -90) t.turn += 180;
  if (t.turn > 90) t.turn -= 180;
  std::printf("frame_adaptation%s: line normal %.2f (dark) and %.2f (light) degrees: turned by %.2f\n", what, t.dark,
              t.light, t.turn);
  return t;
}

// The line spacing in each half (pixels); printed.
struct Spacing {
  double dark = 0, light = 0;
};
Spacing spacing_of(const Image& img, const char* what) {
  const Halves h;
  Spacing s;
  s.dark = line_spacing(img, h.dark0, h.dark1, h.y0, h.y1);
  s.light = line_spacing(img, h.light0, h.light1, h.y0, h.y1);
  std::printf("frame_adaptation%s: line spacing %.2f (dark) and %.2f (light) pixels: ratio %.3f\n", what, s.dark,
              s.light, s.dark > 0 ? s.light / s.dark : 0.0);
  return s;
}

TEST(FrameAdaptation, RotateTurnsTheHatchWithTheLight) {
  const Image img = render_panel("rotate", "Declare=Rotate=40");
  ASSERT_TRUE(img.valid());
  const Turn t = turn_of(img, "");
  EXPECT_NEAR(t.dark, 0.0, 2.0);  // the block's own frame: vertical lines, normal x
  EXPECT_NEAR(t.turn, 40.0, 1.0);
}

TEST(FrameAdaptation, ScaleWidensTheHatchWithTheLight) {
  const Image img = render_panel("scale", "Declare=Scale=2");
  ASSERT_TRUE(img.valid());
  const Spacing s = spacing_of(img, "");
  ASSERT_GT(s.dark, 0.0);
  EXPECT_NEAR(s.dark, 0.16 * 240 / 4.0, 0.5);  // gap 0.16 of a 4-unit-wide view: 9.6 pixels
  EXPECT_NEAR(s.light / s.dark, 2.0, 0.12);
}

// With screen_gap 0.1 (24 pixels of the 240): lambda = log2(2 T f / g0) =
// log2(2 * 24 * (4 / 240) / 0.16) = 2.32, so octave 2 with its in-between
// lines in: 0.32 units, 19.2 pixels apart in the dark half. The scale band
// keeps its ratio (the octave is taken through the frame without its scale),
// so 38.4 in the light half; taken through the whole frame it would be 19.2
// there too. The rotation still turns the lines by 40 degrees.
TEST(FrameAdaptation, ScaleWithScreenGapKeepsItsRatio) {
  const Image img = render_panel("scale_screen", "Declare=Scale=2", "Declare=Screen=0.1");
  ASSERT_TRUE(img.valid());
  const Spacing s = spacing_of(img, " with screen_gap");
  ASSERT_GT(s.dark, 0.0);
  EXPECT_NEAR(s.dark, 19.2, 0.6);  // screen_gap's octave, not the object-space 9.6
  EXPECT_NEAR(s.light / s.dark, 2.0, 0.12);
}

TEST(FrameAdaptation, RotateWithScreenGapTurnsTheHatch) {
  const Image img = render_panel("rotate_screen", "Declare=Rotate=40", "Declare=Screen=0.1");
  ASSERT_TRUE(img.valid());
  const Turn t = turn_of(img, " with screen_gap");
  const Spacing s = spacing_of(img, " with screen_gap");
  EXPECT_NEAR(t.turn, 40.0, 1.0);
  EXPECT_NEAR(s.dark, 19.2, 0.6);  // the dark half's lines are the block's own, vertical
}

// The fracture's angle adapting to I: angle 2 in the dark band, 2 * 15 = 30
// degrees in the light one. The boxes' rotations break the vertical lines
// into pieces turned by up to the band's angle, so the light half's gradients
// agree far less in orientation than the dark half's.
TEST(FrameAdaptation, FractureAngleGrowsWithTheLight) {
  const Image img = render_panel("fracture", "Declare=Fracture=15");
  ASSERT_TRUE(img.valid());
  const Halves h;
  const double dark = coherence(img, h.dark0, h.dark1, h.y0, h.y1);
  const double light = coherence(img, h.light0, h.light1, h.y0, h.y1);
  std::printf("frame_adaptation: coherence %.3f (dark, 2 degrees) and %.3f (light, 30 degrees)\n", dark, light);
  EXPECT_GT(dark, 0.7);  // measured 0.826: the cracks between boxes add gradients across the lines
  EXPECT_LT(light, dark - 0.25);  // measured 0.405
}

}  // namespace
}  // namespace qmap_test

