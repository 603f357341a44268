// Tone-true marks: the target share and Eq. 9 solved for it.
#include "tone.h"
#include <qmap/detail/clamp.h>

#include "hash.h"
#include "tables.h"

#include <algorithm>

#include <cmath>
#include <cstdint>

namespace qmap::detail {

ToneTarget::ToneTarget(const ToneParams& p) : gamma_(p.gamma), curve_(p.curve) {}

namespace {
// Jitter for the fixed sample points below: the project's hash (hash.h) of consecutive states
// from a seed, uniform in [0, 1).
class Jitter {
public:
    explicit Jitter(std::uint64_t seed) : state_(seed) {}
    double next() {
        const double u = uniform01(splitmix64(state_));
        state_ += 0x9E3779B97F4A7C15ull;
        return u;
    }
private:
    std::uint64_t state_;
};
}  // namespace

double ToneTarget::curveAt(double I) const {
    const std::size_t n = curve_.size();
    if (n == 0) return 0.0;
    if (!(I > curve_[0][0])) return curve_[0][1];  // NaN: the first point
    for (std::size_t i = 1; i < n; ++i) {
        if (I <= curve_[i][0]) {
            const double x0 = curve_[i - 1][0], x1 = curve_[i][0];
            const double f = (I - x0) / (x1 - x0);  // x1 > x0: validate()
            return curve_[i - 1][1] + f * (curve_[i][1] - curve_[i - 1][1]);
        }
    }
    return curve_[n - 1][1];
}

double ToneTarget::share(double I, const Rgb& light, double lumIn, double lumOut) const {
    if (!curve_.empty()) return curveAt(I);
    const double y = luminance(light.r, light.g, light.b);
    double target = detail::clamp01(y);  // NaN -> 0
    if (gamma_ != 1.0 && target > 0.0) target = std::pow(target, gamma_);
    const double span = lumOut - lumIn;
    if (!(std::fabs(span) > 1e-9)) return 0.0;  // the cases look alike: no share carries a tone
    const double s = (lumOut - target) / span;
    return detail::clamp01(s);
}

ImageCounts::ImageCounts(const Fracture& f) : fracture(&f), share(Fracture::kMaxImages + 1, 0.0) {
    // 8^3 jittered points (a fixed hash) over the cube of edge D_N = N_N h.
    const double D = f.boxEdge() * f.samples();
    const int k = 8;
    Vec3 images[Fracture::kMaxImages];
    Jitter jitter(0x9E3779B97F4A7C15ull);
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
            for (int l = 0; l < k; ++l) {
                const double x = i + jitter.next(), y = j + jitter.next(), zz = l + jitter.next();
                const Vec3 z(x * D / k, y * D / k, zz * D / k);
                share[static_cast<std::size_t>(f(z, Vec3(0.0, 0.0, 1.0), images, nullptr))] += 1.0;
            }
    for (double& s : share) s /= static_cast<double>(k * k * k);
}

double ImageCounts::perImage(double S) const {
    auto mean = [&](double x) {
        double m = 0.0, miss = 1.0;  // miss = (1 - x)^n
        for (std::size_t n = 0; n < share.size(); ++n, miss *= 1.0 - x) m += share[n] * (1.0 - miss);
        return m;
    };
    if (!(S > 0.0)) return 0.0;
    if (S >= mean(1.0)) return 1.0;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {  // mean is increasing in x
        const double mid = 0.5 * (lo + hi);
        (mean(mid) < S ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// The pattern's values at a fixed lattice of jittered points over a cube of edge 16 in Q-map
// space (its own modifiers apply on top), sorted. Values that are all alike (an evaluator that
// cannot be read here, such as a renderer's without its thread) leave it empty: v as it is.
void PatternSlot::sampleDistribution(void* context) {
    distribution.clear();
    Jitter jitter(0xD1B54A32D192ED03ull);
    const int k = 16;  // 16^3 = kToneSamples cells of edge 1
    std::vector<double> v;
    v.reserve(kToneSamples);
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
            for (int l = 0; l < k; ++l) {
                const double px = i + jitter.next(), py = j + jitter.next(), pz = l + jitter.next();
                const double x = pattern->value(Vec3(px, py, pz), context);
                if (std::isfinite(x)) v.push_back(x);
            }
    std::sort(v.begin(), v.end());
    if (v.size() < 2 || v.front() == v.back()) return;
    distribution = std::move(v);
}

double PatternSlot::share(double v) const {
    // (below + half of the equal ones) / n: a value inside a run of equal samples falls mid-run
    const auto lo = std::lower_bound(distribution.begin(), distribution.end(), v);
    const auto hi = std::upper_bound(lo, distribution.end(), v);
    const double below = static_cast<double>(lo - distribution.begin());
    const double equal = static_cast<double>(hi - lo);
    return (below + 0.5 * equal) / static_cast<double>(distribution.size());
}

namespace {

// The mark polynomial (Marks::evaluate) and its partial derivatives.
double value(const double* a, const double* c) { return Marks::evaluate(a, c); }
void gradient(const double* a, const double* c, double* d) {
    d[0] = (a[1] + a[3] * c[1]) + c[2] * (a[5] + a[7] * c[1]);
    d[1] = (a[2] + a[3] * c[0]) + c[2] * (a[6] + a[7] * c[0]);
    d[2] = (a[4] + a[5] * c[0]) + c[1] * (a[6] + a[7] * c[0]);
}

void coverages(double k, const double* u, int slabSets, const double* fixed, int sets, double* c) {
    for (int s = 0; s < 3; ++s) {
        if (s < slabSets) {
            const double v = k * u[s];
            c[s] = v < 1.0 ? v : 1.0;
        } else {
            c[s] = s < sets ? fixed[s] : 0.0;
        }
    }
}

}  // namespace

double widthFactor(const double* a, const double* u, int slabSets, const double* fixed, int sets, double S) {
    double umin = 0.0, umax = 0.0;
    for (int s = 0; s < slabSets; ++s) {
        if (u[s] > 0.0 && (umin == 0.0 || u[s] < umin)) umin = u[s];
        if (u[s] > umax) umax = u[s];
    }
    if (!(umax > 0.0) || !std::isfinite(umax)) return 1.0;  // no set to widen
    if (umin < 1e-12 * umax) umin = 1e-12 * umax;           // k stays finite
    double c[3] = {0.0, 0.0, 0.0};
    for (int s = slabSets; s < 3; ++s) c[s] = s < sets ? fixed[s] : 0.0;
    const double flo = value(a, c);                                     // k = 0
    for (int s = 0; s < slabSets; ++s) c[s] = u[s] > 0.0 ? 1.0 : 0.0;  // k = 1 / min u: every set full
    const double fhi = value(a, c);
    const bool rising = fhi >= flo;
    double lo = 0.0, hi = 1.0 / umin;
    if (rising ? S <= flo : S >= flo) return lo;
    if (rising ? S >= fhi : S <= fhi) return hi;
    // Below the first set to fill (k = 1 / max u), with every set's duty scaled (no fixed
    // coverage), the share is the cubic P(k) = b0 + b1 k + b2 k^2 + b3 k^3 of Eq. 14's
    // polynomial: Newton's method on it, kept in the bracket.
    if (sets == slabSets) {
        const double u0 = u[0], u1 = slabSets > 1 ? u[1] : 0.0, u2 = slabSets > 2 ? u[2] : 0.0;
        const double b0 = a[0], b1 = a[1] * u0 + a[2] * u1 + a[4] * u2;
        const double b2 = a[3] * u0 * u1 + a[5] * u0 * u2 + a[6] * u1 * u2, b3 = a[7] * u0 * u1 * u2;
        auto cubic = [&](double k) { return b0 + k * (b1 + k * (b2 + k * b3)); };
        const double first = 1.0 / umax, pfirst = cubic(first);
        if (rising ? S <= pfirst : S >= pfirst) {
            double l = 0.0, h = first;
            // the guess: the root of the quadratic b0 + b1 k + b2 k^2 = S nearest 0 (the linear one
            // where there is none), so that Newton's method needs a step or two
            double k = b1 != 0.0 ? (S - b0) / b1 : 0.5 * h;
            const double disc = b1 * b1 + 4.0 * b2 * (S - b0);
            if (b2 != 0.0 && disc >= 0.0) {
                const double den = b1 + std::sqrt(disc);  // 0: no root there (the guess below, as a 1/0 gave)
                k = den != 0.0 ? 2.0 * (S - b0) / den : 0.5 * h;
            }
            if (!(k > l && k < h)) k = 0.5 * h;
            for (int i = 0; i < 40; ++i) {
                const double f = cubic(k) - S;
                if (std::fabs(f) < 1e-6) break;  // far below a visible tone
                if ((f < 0.0) == rising) l = k; else h = k;
                const double slope = b1 + k * (2.0 * b2 + 3.0 * k * b3);
                double next = slope != 0.0 ? k - f / slope : 0.5 * (l + h);
                if (!(next > l && next < h)) next = 0.5 * (l + h);
                if (h - l <= 1e-12 * h) break;
                k = next;
            }
            return k;
        }
        lo = first;  // some set is full at the root
    }
    // Past it (or with fixed coverages): Newton's method on the piecewise polynomial, kept in
    // the bracket [lo, hi] by bisection.
    double k = 0.5 * (lo + hi);
    for (int i = 0; i < 60; ++i) {
        coverages(k, u, slabSets, fixed, sets, c);
        const double f = value(a, c) - S;
        if (std::fabs(f) < 1e-9) break;
        if ((f < 0.0) == rising) lo = k; else hi = k;
        double d[3];
        gradient(a, c, d);
        double slope = 0.0;
        for (int s = 0; s < slabSets; ++s)
            if (k * u[s] < 1.0) slope += u[s] * d[s];
        double next = slope != 0.0 ? k - f / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (hi - lo <= 1e-12 * hi) break;
        k = next;
    }
    return k;
}

}  // namespace qmap::detail
