#include "tone_curve.h"

#include <algorithm>
#include <cstdio>

namespace qcmp {

std::vector<ToneBin> tone_curve(const Rgba& ref, const Rgba& test, int bins,
                                double ink_threshold) {
  std::vector<ToneBin> curve(static_cast<std::size_t>(std::max(bins, 1)));
  const int n = static_cast<int>(curve.size());
  std::vector<double> lum_sum(n, 0.0);
  std::vector<std::size_t> ink(n, 0);
  const std::size_t pixels = std::min(ref.pixels(), test.pixels());
  for (std::size_t i = 0; i < pixels; ++i) {
    double v = intensity(ref.at(i));
    if (!(v > 0)) v = 0;  // also NaN
    if (v > 1) v = 1;
    const int bin = std::min(static_cast<int>(v * n), n - 1);
    const double y = luminance(test.at(i));
    ++curve[bin].count;
    lum_sum[bin] += y;
    if (y < ink_threshold) ++ink[bin];
  }
  for (int b = 0; b < n; ++b) {
    curve[b].lo = double(b) / n;
    curve[b].hi = double(b + 1) / n;
    if (curve[b].count > 0) {
      curve[b].mean_luminance = lum_sum[b] / double(curve[b].count);
      curve[b].ink_coverage = double(ink[b]) / double(curve[b].count);
    }
  }
  return curve;
}

std::string tone_csv(const std::vector<ToneBin>& curve) {
  std::string s = "bin,intensity_lo,intensity_hi,count,mean_test_luminance,ink_coverage\n";
  char buf[160];
  for (std::size_t b = 0; b < curve.size(); ++b) {
    const ToneBin& t = curve[b];
    if (t.count > 0)
      std::snprintf(buf, sizeof buf, "%zu,%.6g,%.6g,%zu,%.6f,%.6f\n", b, t.lo, t.hi, t.count,
                    t.mean_luminance, t.ink_coverage);
    else
      std::snprintf(buf, sizeof buf, "%zu,%.6g,%.6g,0,,\n", b, t.lo, t.hi);
    s += buf;
  }
  return s;
}

}  // namespace qcmp
