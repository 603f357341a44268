// File: tests/render/image_compare.cpp
#include "image_compare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace qmap_test {

int Image::intensity(int x, int y) const {
  const uint8_t* p = at(x, y);
  return std::max({p[0], p[1], p[2]});
}

bool Image::is_rgb(int x, int y, int r, int g, int b) const {
  const uint8_t* p = at(x, y);
  return p[0] == r && p[1] == g && p[2] == b;
}

namespace {
// Reads every channel of `file` as `type` into img.data (img: an Image or a FloatImage),
// after seen(spec) has taken what else it needs of the file's header.
template <class Img, class Seen>
void read_whole(const std::filesystem::path& file, OIIO::TypeDesc type, Img& img, Seen&& seen) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    img.error = "cannot open " + file.string() + ": " + OIIO::geterror();
    return;
  }
  const OIIO::ImageSpec& spec = in->spec();
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  seen(spec);
  img.data.resize(size_t(img.width) * img.height * img.channels);
  if (!in->read_image(0, 0, 0, img.channels, type, img.data.data()))
    img.error = "cannot read " + file.string() + ": " + in->geterror();
  in->close();
}
}  // namespace

Image read_image(const std::filesystem::path& file) {
  Image img;
  read_whole(file, OIIO::TypeDesc::UINT8, img, [](const OIIO::ImageSpec&) {});
  if (img.error.empty() && img.channels < 3) img.error = "cannot read " + file.string() + ": not RGB";
  return img;
}

FloatImage read_float_image(const std::filesystem::path& file) {
  FloatImage img;
  read_whole(file, OIIO::TypeDesc::FLOAT, img, [&img](const OIIO::ImageSpec& spec) {
    img.names.assign(spec.channelnames.begin(), spec.channelnames.end());
    img.format = spec.format.c_str();
  });
  return img;
}

long ImageDiff::pixels_over(int threshold) const {
  long n = 0;
  for (size_t d = size_t(std::max(threshold + 1, 0)); d < histogram.size(); ++d) n += histogram[d];
  return n;
}

std::string ImageDiff::summary() const {
  if (!comparable) return "not comparable: " + why_not;
  std::ostringstream s;
  s << differing_pixels << " pixels differ, max channel difference " << max_difference;
  if (differing_pixels) s << ", first at (" << first_x << ", " << first_y << ")";
  return s.str();
}

ImageDiff diff(const Image& a, const Image& b) {
  ImageDiff d;
  if (!a.valid() || !b.valid()) {
    d.why_not = !a.valid() ? a.error : b.error;
    return d;
  }
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    std::ostringstream s;
    s << a.width << "x" << a.height << "x" << a.channels << " vs " << b.width << "x" << b.height
      << "x" << b.channels;
    d.why_not = s.str();
    return d;
  }
  d.comparable = true;
  d.histogram.assign(256, 0);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      int m = 0;
      for (int c = 0; c < a.channels; ++c) m = std::max(m, std::abs(int(p[c]) - int(q[c])));
      d.histogram[m]++;
      if (m) {
        if (!d.differing_pixels) d.first_x = x, d.first_y = y;
        d.differing_pixels++;
        d.max_difference = std::max(d.max_difference, m);
      }
    }
  return d;
}

}  // namespace qmap_test
