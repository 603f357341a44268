#include "test_images.h"

#include <cmath>
#include <vector>

namespace qcmp::testing {

OIIO::ImageBuf make_image(int w, int h, int nc, const std::function<void(int, int, float*)>& fill) {
  OIIO::ImageSpec spec(w, h, nc, OIIO::TypeDesc::FLOAT);
  if (nc == 2 || nc == 4) spec.alpha_channel = nc - 1;
  OIIO::ImageBuf buf(spec);
  std::vector<float> px(static_cast<std::size_t>(w) * h * nc);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) fill(x, y, &px[(static_cast<std::size_t>(y) * w + x) * nc]);
  buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, px.data());
  return buf;
}

OIIO::ImageBuf constant(int w, int h, float r, float g, float b) {
  return make_image(w, h, 3, [=](int, int, float* p) {
    p[0] = r;
    p[1] = g;
    p[2] = b;
  });
}

int band_of_x(int x) { return x / 4; }

OIIO::ImageBuf bands() {
  return make_image(kBandWidth, kBandHeight, 3, [](int x, int, float* p) {
    const int level = 16 * band_of_x(x) + 8;
    p[0] = level / 255.0f;
    p[1] = std::round(level / 2.0f) / 255.0f;
    p[2] = 0;
  });
}

OIIO::ImageBuf bands_halftone() {
  return make_image(kBandWidth, kBandHeight, 3, [](int x, int, float* p) {
    p[0] = p[1] = p[2] = band_of_x(x) < 8 ? 0.0f : 1.0f;
  });
}

}  // namespace qcmp::testing
