// Tone-true marks (ToneParams; docs/qmap-reference.md section 5.10): the
// target in-share of a point, and Eq. 9 solved for it.
#pragma once

#include <qmap/colour.h>
#include <qmap/fracture.h>
#include <qmap/marks.h>
#include <qmap/params.h>

#include <array>
#include <vector>

namespace qmap::detail {

// Rec. 709 luminance of linear rgb.
inline double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

// The target of a Q-map in tone mode, compiled.
class ToneTarget {
public:
    ToneTarget() = default;
    explicit ToneTarget(const ToneParams& p);

    // The in-share s in [0, 1] at intensity I for the light L (straight rgb)
    // when the in case gives luminance lumIn and the out case lumOut:
    // the curve's share at I, or s solving (1 - s) lumOut + s lumIn =
    // lum(L)^gamma, clamped to [0, 1] (solid ink or bare paper beyond what
    // the two reach); 0 where the two cases are alike.
    double share(double I, const Rgb& light, double lumIn, double lumOut) const;
    // The curve's share at I (linear between its points, constant beyond).
    double curveAt(double I) const;

private:
    double gamma_ = 1.0;
    std::vector<std::array<double, 2>> curve_;
};

// How a fracture (Eq. 7) covers space: share[n] is the fraction of its
// periodic cube whose points have n images (n = 0: the blank cracks), from
// a fixed set of sample points, so the same tables give the same shares.
struct ImageCounts {
    const Fracture* fracture = nullptr;
    std::vector<double> share;
    ImageCounts() = default;
    explicit ImageCounts(const Fracture& f);
    // The in-share x of one image whose images combine to S on average,
    // sum_n share[n] (1 - (1 - x)^n) = S (filter on: 1 - prod (1 - P_i));
    // 1 where S is beyond the reach of the cracks (1 - share[0]).
    double perImage(double S) const;
};

// Eq. 9 solved for the tone: the factor k >= 0 on the sets' duties u_s
// (w_s / g_s after Eq. 10, s < slabSets) for which the mark polynomial a
// (Marks::polynomial) at c_s = min(1, k u_s), with the binary textures'
// coverages c_s = fixed[s] for slabSets <= s < sets, equals the share S.
// Where S lies beyond the reach of k (the mark's own range), the nearer
// end: 0 or the k that fills every set. A mark expression that is monotone
// in each set (every style's) has one k; for the others the root found in
// the bracket is one of several. 1 when no set can change (no slab set, or
// every duty 0).
double widthFactor(const double* a, const double* u, int slabSets, const double* fixed, int sets, double S);

}  // namespace qmap::detail
