// File: tests/render/image_compare.h
// Reading renders with OpenImageIO and comparing them pixel by pixel. PNG bytes
// are never compared: POV-Ray writes the render date into every PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace qmap_test {

// An 8-bit image as POV-Ray wrote it (RGB or RGBA).
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> data;  // row-major, channels interleaved
  std::string error;          // why reading failed; empty on success

  bool valid() const { return error.empty() && width > 0 && height > 0; }
  const uint8_t* at(int x, int y) const { return &data[(size_t(y) * width + x) * channels]; }
  // max(r, g, b) in [0, 255]
  int intensity(int x, int y) const;
  bool is_rgb(int x, int y, int r, int g, int b) const;
};

Image read_image(const std::filesystem::path& file);

// A whole image read as 32-bit floats (a 16-bit PNG, the layers of an OpenEXR file), with
// its channels' names and the format of its samples in the file ("uint16", "float", ...).
struct FloatImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> names;
  std::string format;
  std::vector<float> data;  // row-major, channels interleaved
  std::string error;        // why reading failed; empty on success

  bool valid() const { return error.empty() && width > 0 && height > 0; }
  const float* at(int x, int y) const { return &data[(size_t(y) * width + x) * channels]; }
};

FloatImage read_float_image(const std::filesystem::path& file);

struct ImageDiff {
  bool comparable = false;    // same size and channel count, both valid
  std::string why_not;        // when !comparable
  long differing_pixels = 0;  // pixels where any channel differs
  int max_difference = 0;     // largest channel difference, 0..255
  int first_x = -1, first_y = -1;
  long pixels_over(int threshold) const;  // filled by diff(): see below
  std::vector<long> histogram;            // histogram[d] = pixels whose max channel diff is d

  bool identical() const { return comparable && differing_pixels == 0; }
  std::string summary() const;
};

// Channel-by-channel comparison of two 8-bit images (all channels, alpha too).
ImageDiff diff(const Image& a, const Image& b);

}  // namespace qmap_test
