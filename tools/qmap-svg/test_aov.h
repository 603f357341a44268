// Synthetic AOV layers with known answers, as povray-qmap writes them (channel names of its
// AOV output): a hatched sphere seen orthographically, for the tests and bench/svg.sh.
#pragma once

#include "aov.h"

namespace qsvg {

// A unit sphere of radius 0.4 min(W, H) pixels centred in the image, lit from the upper left.
// Two slab sets with normals m1 = (1, 0.3, 0.2) and m2 = (-0.3, 1, 0.1) (normalised):
// d_s = p . m_s for the surface point p; the gap is gap_px / R (R the radius in pixels) in
// the dark half of the intensity and 1.5 times that in the bright half (a band boundary, where
// d / g jumps); the slab width is 0.3 times the dark gap. Mark expression by intensity: below
// 1/3 either set ("0111"), below 2/3 set 1 only ("0101"), above it no ink ("0000"). Ink and
// lines are coverages over samples x samples points a pixel (4 x 4 by default). line.profile:
// a ring of `profile_px` pixels centred on the outline; line.inner: a band of `inner_px` across the sphere along its
// equator (y = centre); line.boundary: none. Colours: white paper, black hatching, dark red
// lines (0.6, 0.05, 0.05). Also R, G, B, A, I, band, id (1 on the sphere), Z.
struct SphereStyle {
  double gap_px = 7;
  double profile_px = 3;
  double inner_px = 2;
  int samples = 4;  // per pixel each way: 1 is a render without anti-aliasing
};
Aov synthetic_sphere(int width, int height, const SphereStyle& style = {});

// The raster drawing's ink, 1 a pixel: ink >= 0.5 or a line's coverage >= 0.5 (the layers
// that exist of ink, line.profile, line.inner, line.boundary).
std::vector<char> raster_ink(const Aov& aov);
// Intersection over union of two masks of one size (1 when both are empty).
double iou(const std::vector<char>& a, const std::vector<char>& b);

}  // namespace qsvg
