// Drawing the tone curve as an image with labelled axes (OpenImageIO only).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <string>
#include <vector>

#include "tone_curve.h"

namespace qcmp {

// DejaVu Sans from Debian's fonts-dejavu-core; tried first by full path,
// then by name through OpenImageIO's font search.
extern const char* const kPlotFontPath;

struct Plot {
  OIIO::ImageBuf image;   // RGB float, white background
  bool labelled = false;  // false when no font could be loaded (curves only)
};

// x: reference intensity in [0,1]; y in [0,1]: mean test luminance (blue,
// squares) and ink coverage (red squares) at bin centres, joined
// across non-empty bins; the grey diagonal is the identity tone curve.
Plot plot_tone_curve(const std::vector<ToneBin>& curve, double ink_threshold = kDefaultInkThreshold,
                     int width = 720, int height = 540);

// Pixel geometry of the plot area, shared with the tests.
struct PlotFrame {
  int left, top, right, bottom;  // inclusive pixel bounds of the axes box
  int x_of(double v) const { return left + static_cast<int>((right - left) * v + 0.5); }
  int y_of(double v) const { return bottom - static_cast<int>((bottom - top) * v + 0.5); }
};
PlotFrame plot_frame(int width, int height);

}  // namespace qcmp
