// qmap-compare-testdata DIR: writes the synthetic images the CLI tests compare.
#include <OpenImageIO/imagebuf.h>

#include <iostream>
#include <string>

#include "common/testdata.h"
#include "common/text_file.h"
#include "test_images.h"

namespace {

using namespace qcmp::testing;

bool write_images(const std::string& d) {
  bool ok = true;
  auto save = [&](const OIIO::ImageBuf& img, const std::string& name) {
    if (!img.write(d + name, OIIO::TypeDesc::UINT8)) {
      std::cerr << name << ": " << img.geterror() << "\n";
      ok = false;
    }
  };
  const OIIO::ImageBuf ref = bands();
  save(ref, "ref.png");
  save(ref, "same.png");
  save(ref, "same.tif");
  // One channel of one pixel off by 1/255.
  save(make_image(kBandWidth, kBandHeight, 3,
                  [&](int x, int y, float* p) {
                    ref.getpixel(x, y, p, 3);
                    if (x == 5 && y == 7) p[1] += 1.0f / 255.0f;
                  }),
       "small.png");
  // The left quarter of the columns (bands 0-3) brightened by 128/255 in R.
  save(make_image(kBandWidth, kBandHeight, 3,
                  [&](int x, int y, float* p) {
                    ref.getpixel(x, y, p, 3);
                    if (x < kBandWidth / 4) p[0] += 128.0f / 255.0f;
                  }),
       "big.png");
  save(bands_halftone(), "halftone.png");
  // The same grey ramp as one channel and as RGB.
  auto grey = [](int x) { return static_cast<float>(x * 4) / 255.0f; };
  save(make_image(kBandWidth, kBandHeight, 1, [&](int x, int, float* p) { p[0] = grey(x); }),
       "grey1.png");
  save(make_image(kBandWidth, kBandHeight, 3,
                  [&](int x, int, float* p) { p[0] = p[1] = p[2] = grey(x); }),
       "grey3.png");
  // The reference with an opaque alpha, and with a transparent top row.
  save(make_image(kBandWidth, kBandHeight, 4,
                  [&](int x, int y, float* p) {
                    ref.getpixel(x, y, p, 3);
                    p[3] = 1.0f;
                  }),
       "opaque_rgba.png");
  save(make_image(kBandWidth, kBandHeight, 4,
                  [&](int x, int y, float* p) {
                    ref.getpixel(x, y, p, 3);
                    p[3] = y == 0 ? 0.0f : 1.0f;
                  }),
       "holey_rgba.tif");
  save(constant(32, 32, 0.5f, 0.5f, 0.5f), "small_size.png");
  // The moire measure (--lowfreq): a beat of two line screens, a fine grating and their
  // flat mean, 128x96.
  save(line_screen_moire(128, 96), "moire.png");
  save(fine_grating(128, 96), "fine.png");
  save(qcmp::testing::grey(128, 96, [](int, int) { return 0.25; }), "flat.png");
  std::string error;
  if (!qmap::tool::write_file(d + "not_image.png", "this is not a PNG file\n", error)) {
    std::cerr << error << "\n";
    ok = false;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  return qmap::tool::testdata_main(argc, argv, "qmap-compare-testdata", write_images);
}
