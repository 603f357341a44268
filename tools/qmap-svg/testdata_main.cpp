// qmap-svg-testdata DIR [WxH]: writes DIR/sphere.exr, the synthetic AOV layers of
// test_aov.h (default 320x240), for the tests and bench/svg.sh.
// qmap-svg-testdata --iou RASTER AOV.exr: prints the intersection over union of RASTER's ink
// (alpha >= 0.5, as rsvg-convert rasterises an SVG) and the AOV's raster ink (raster_ink),
// and the two pixel counts.
#include <OpenImageIO/imagebuf.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "test_aov.h"

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--iou") {
    qsvg::Aov aov;
    std::string error;
    if (!qsvg::read_aov(argv[3], aov, error)) {
      std::cerr << "qmap-svg-testdata: " << error << "\n";
      return 1;
    }
    OIIO::ImageBuf img(argv[2]);
    if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT) || img.spec().width != aov.width ||
        img.spec().height != aov.height) {
      std::cerr << "qmap-svg-testdata: " << argv[2] << ": unreadable or not " << aov.width << "x"
                << aov.height << "\n";
      return 1;
    }
    const int nch = img.spec().nchannels;
    std::vector<char> drawn(static_cast<std::size_t>(aov.width) * aov.height);
    std::size_t n_drawn = 0, n_ink = 0;
    for (int y = 0; y < aov.height; ++y)
      for (int x = 0; x < aov.width; ++x) {
        float px[4] = {0, 0, 0, 1};
        img.getpixel(x, y, px, 4);
        drawn[aov.index(x, y)] = (nch == 4 ? px[3] : 1 - px[0]) >= 0.5f;
        n_drawn += drawn[aov.index(x, y)];
      }
    const auto ink = qsvg::raster_ink(aov);
    for (char c : ink) n_ink += c;
    std::printf("IoU %.4f (drawn %zu px, raster ink %zu px)\n", qsvg::iou(drawn, ink), n_drawn, n_ink);
    return 0;
  }
  int w = 320, h = 240;
  if (argc == 3 && std::sscanf(argv[2], "%dx%d", &w, &h) != 2) argc = 0;
  if ((argc != 2 && argc != 3) || w < 8 || h < 8) {
    std::cerr << "usage: qmap-svg-testdata DIR [WxH]\n       qmap-svg-testdata --iou RASTER AOV.exr\n";
    return 2;
  }
  const std::string path = std::string(argv[1]) + "/sphere.exr";
  std::string error;
  if (!qsvg::write_aov(path, qsvg::synthetic_sphere(w, h), error)) {
    std::cerr << "qmap-svg-testdata: " << error << "\n";
    return 1;
  }
  return 0;
}
