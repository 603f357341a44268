// styles_distinct: every style render must differ visibly from every other one.
//
// Usage: qmap_styles_distinct DIR MIN_PERCENT NAME...
//   DIR          directory holding style_<NAME>.png (the scenes.style.* tests render them)
//   MIN_PERCENT  two renders must differ in more than this percentage of their pixels
//   NAME...      the style names (QMap_F_<NAME>), the first one is the reference (Photoreal)
// A pixel "differs" when one of its R, G, B channels differs by more than 0.1.
// Prints, per style, its closest neighbour; exits 1 if any pair is too similar.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr float kChannelThreshold = 0.1f;

// Percentage of pixels whose R, G or B differs by more than kChannelThreshold.
double differing_percent(const std::vector<float>& a, const std::vector<float>& b, int pixels) {
  int differing = 0;
  for (int p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      if (std::fabs(a[3 * p + c] - b[3 * p + c]) > kChannelThreshold) {
        ++differing;
        break;
      }
    }
  }
  return 100.0 * differing / pixels;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DIR MIN_PERCENT NAME NAME...\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const double min_percent = std::atof(argv[2]);
  std::vector<std::string> names(argv + 3, argv + argc);

  std::vector<std::vector<float>> images;
  int width = -1, height = -1;
  for (const auto& name : names) {
    const std::string path = dir + "/style_" + name + ".png";
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
      std::fprintf(stderr, "cannot read %s: %s\n", path.c_str(), buf.geterror().c_str());
      return 2;
    }
    const OIIO::ROI roi = buf.roi();
    if (width < 0) { width = roi.width(); height = roi.height(); }
    if (roi.width() != width || roi.height() != height || buf.nchannels() < 3) {
      std::fprintf(stderr, "%s: expected %dx%d RGB\n", path.c_str(), width, height);
      return 2;
    }
    std::vector<float> rgb(static_cast<size_t>(width) * height * 3);
    buf.get_pixels(OIIO::ROI(roi.xbegin, roi.xend, roi.ybegin, roi.yend, 0, 1, 0, 3),
                   OIIO::TypeDesc::FLOAT, rgb.data());
    images.push_back(std::move(rgb));
  }

  const int pixels = width * height;
  int failures = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    double closest = 101.0;
    size_t closest_j = i;
    for (size_t j = 0; j < names.size(); ++j) {
      if (j == i) continue;
      const double d = differing_percent(images[i], images[j], pixels);
      if (d < closest) { closest = d; closest_j = j; }
      if (j > i && d <= min_percent) {
        std::printf("TOO SIMILAR: %s and %s differ in only %.2f %% of the pixels (need > %.2f)\n",
                    names[i].c_str(), names[j].c_str(), d, min_percent);
        ++failures;
      }
    }
    std::printf("%-16s vs %-16s (closest) %6.2f %% of pixels differ; vs %s %6.2f %%\n",
                names[i].c_str(), names[closest_j].c_str(), closest, names[0].c_str(),
                i == 0 ? 0.0 : differing_percent(images[i], images[0], pixels));
  }
  std::printf("%zu styles, %zu pairs, %d too similar\n", names.size(),
              names.size() * (names.size() - 1) / 2, failures);
  return failures == 0 ? 0 : 1;
}
