// Synthetic images with known answers, shared by the unit tests and the
// generator of the CLI tests' files.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <functional>

namespace qcmp::testing {

// A float image whose pixel (x, y) is set by fill(x, y, channels).
OIIO::ImageBuf make_image(int w, int h, int nc, const std::function<void(int, int, float*)>& fill);

OIIO::ImageBuf constant(int w, int h, float r, float g, float b);

// 64x32 RGB, 16 vertical bands 4 pixels wide. Band b has R = (16b + 8)/255
// (exact in 8 bits, and inside tone bin b of 16), G = R/2 rounded to 8 bits,
// B = 0, so the intensity max(R,G,B) is R.
constexpr int kBandWidth = 64, kBandHeight = 32;
OIIO::ImageBuf bands();
int band_of_x(int x);

// The bands thresholded at band 8: black below, white from band 8 on.
OIIO::ImageBuf bands_halftone();

}  // namespace qcmp::testing
