// The tone curve of a test image against a reference: how dark the test is,
// and how much ink it lays down, as a function of the reference's intensity.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "image_stats.h"

namespace qcmp {

constexpr int kDefaultBins = 16;
constexpr double kDefaultInkThreshold = 0.5;

// Rec. 709 luma weights on the stored values (no linearisation).
inline double luminance(const float* rgb) {
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}
// Reference intensity: max of R, G, B.
inline double intensity(const float* rgb) {
  const float m = rgb[0] > rgb[1] ? rgb[0] : rgb[1];
  return m > rgb[2] ? m : rgb[2];
}

struct ToneBin {
  double lo = 0, hi = 0;       // reference intensity range [lo, hi) ([lo, 1] for the last)
  std::size_t count = 0;       // pixels whose reference intensity falls in the bin
  double mean_luminance = 0;   // mean test luminance over those pixels
  double ink_coverage = 0;     // fraction of them whose test luminance < ink threshold
};

// bins equal-width bins over [0,1]; intensities outside are clamped into the
// first or last bin.
std::vector<ToneBin> tone_curve(const Rgba& ref, const Rgba& test, int bins,
                                double ink_threshold);

// Header plus one row per bin; empty bins leave the mean and coverage empty.
std::string tone_csv(const std::vector<ToneBin>& curve);

}  // namespace qcmp
