// Eq. 8-13: slab sets.
#include <qmap/slab_set.h>

#include <qmap/marks.h>

#include "fastmath.h"
#include "format.h"
#include "slab_fold.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace qmap {

bool inSlab(double d, double g, double w) {
    const double e = d - g * std::floor(d / g);  // Eq. 12
    return e < 0.5 * w || e > g - 0.5 * w;       // Eq. 11 (centred slabs)
}

double warpedWidthChange(const Mat3& J, const Vec3& m, const Vec3& n) {
    const Vec3 g = m + glm::transpose(J) * m;  // (I + J)^T m: the slab's normal pulled back through R
    return glm::length(glm::cross(g, n)) - glm::length(glm::cross(m, n));
}

// |n x m| = sin of the angle = sqrt(1 - (n . m)^2) for unit n and m.
double adjustedWidth(double w, const Vec3& n, const Vec3& m) {
    const double c = glm::dot(n, m);
    const double s2 = 1.0 - c * c;
    return w * std::sqrt(s2 > 0.0 ? s2 : 0.0);  // Eq. 10
}

// m / |m| for any finite non-zero m: scaled by its largest component first,
// so that |m|^2 neither underflows (normal <1e-200, 0, 0>) nor overflows
// (<1e200, 0, 0>); glm::normalize gives NaN or 0 there.
Vec3 unitNormal(const Vec3& m) {
    const double big = std::fmax(std::fabs(m.x), std::fmax(std::fabs(m.y), std::fabs(m.z)));
    if (!(big > 0.0) || !std::isfinite(big)) return Vec3(0.0, 0.0, 1.0);  // unreachable after validate()
    const Vec3 s = m / big;  // largest component +-1
    return s / std::sqrt(glm::dot(s, s));
}

SlabSets::SlabSets(const QMapParams& p) {
    std::vector<SlabSetParams> sets = p.slabSets;
    if (sets.empty() && p.patterns.empty()) {  // the three major planes: xy, yz, zx (none beside patterns)
        sets.resize(3);
        sets[0].normal = Vec3(0.0, 0.0, 1.0);
        sets[1].normal = Vec3(1.0, 0.0, 0.0);
        sets[2].normal = Vec3(0.0, 1.0, 0.0);
    }
    count_ = static_cast<int>(sets.size() < kMaxSets ? sets.size() : kMaxSets);
    for (int s = 0; s < count_; ++s) {
        const SlabSetParams& q = sets[s];
        SlabSet& set = sets_[s];
        set.normal = unitNormal(q.normal);
        set.origin = q.origin;
        set.originDotNormal = glm::dot(q.origin, set.normal);
        normalX_[s] = set.normal.x;
        normalY_[s] = set.normal.y;
        normalZ_[s] = set.normal.z;
        originDotNormal_[s] = set.originDotNormal;
        const Adaptive gap{q.gap.value_or(p.gap.value), q.gapBase.value_or(p.gap.base),
                           q.gapBands.value_or(p.gap.bands)};
        const Adaptive width{q.width.value_or(p.width.value), q.widthBase.value_or(p.width.base),
                             q.widthBands.value_or(p.width.bands)};
        set.gap = AdaptiveTable(gap, AdaptiveTable::Sign::Up);        // Eq. 8
        set.width = AdaptiveTable(width, AdaptiveTable::Sign::Down);  // Eq. 9
    }
}

SlabSets::Adapted SlabSets::adapt(double I) const {
    Adapted a{{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}};
    for (int s = 0; s < count_; ++s) {
        a.g[s] = sets_[s].gap.at(I);
        a.invG[s] = 1.0 / a.g[s];
        a.w[s] = sets_[s].width.at(I);
    }
    return a;
}

void SlabSets::halfWidths(const Adapted& a, const Vec3& n, bool adjust, const double* widthChange,
                          double* halfW) const {
    // Always kMaxSets sets (unused ones are zero normals with g = 1), so the
    // loops unroll and the compiler keeps everything in registers. The
    // arithmetic is glm::dot's and adjustedWidth's, in the same order, so the
    // results are the same bits.
    if (adjust) {
        for (int s = 0; s < kMaxSets; ++s) {
            const double c = n.x * normalX_[s] + n.y * normalY_[s] + n.z * normalZ_[s];  // n . m
            const double s2 = 1.0 - c * c;
            double sine = std::sqrt(s2 > 0.0 ? s2 : 0.0);                  // |n x m|
            if (widthChange) sine = sine + widthChange[s] > 0.0 ? sine + widthChange[s] : 0.0;  // through R
            halfW[s] = 0.5 * (a.w[s] * sine);                              // Eq. 10
        }
    } else {
        for (int s = 0; s < kMaxSets; ++s) halfW[s] = 0.5 * a.w[s];
    }
}

unsigned SlabSets::index(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust,
                         const double* widthChange) const {
#if defined(__GNUC__) && defined(__AVX2__)
    // The AVX2 copy: halfWidths, Eq. 13 and indexOf with the three sets as
    // lanes 0 to 2 (lane 3 idle, its bit dropped), the same operations.
    using detail::Double4;
    const Double4 mx = detail::lanes012(normalX_), my = detail::lanes012(normalY_), mz = detail::lanes012(normalZ_), w = detail::lanes012(a.w);
    Double4 hw = 0.5 * w;
    if (adjust) {
        const Double4 c = n.x * mx + n.y * my + n.z * mz;  // n . m
        Double4 sine = detail::sqrtLanes(detail::positive(1.0 - c * c));  // |n x m|
        if (widthChange) sine = detail::positive(sine + detail::lanes012(widthChange));  // through R
        hw = 0.5 * (w * sine);                                               // Eq. 10
    }
    const Double4 d = (x.x * mx + x.y * my + x.z * mz) - detail::lanes012(originDotNormal_);  // Eq. 13
    const Double4 g = detail::lanes012(a.g);
    const Double4 e = d - g * detail::fastFloor(d * detail::lanes012(a.invG));  // Eq. 12
    return detail::laneBits((e < hw) | (e > g - hw)) & ((1u << count_) - 1u);  // Eq. 11, 14
#else
    double halfW[kMaxSets], d[kMaxSets];
    halfWidths(a, n, adjust, widthChange, halfW);
    for (int s = 0; s < kMaxSets; ++s) d[s] = (x.x * normalX_[s] + x.y * normalY_[s] + x.z * normalZ_[s]) - originDotNormal_[s];  // Eq. 13
    return indexOf(a, d, halfW);
#endif
}

unsigned SlabSets::indexOf(const Adapted& a, const double* d, const double* halfW) const {
    unsigned r = 0;
    for (int s = 0; s < kMaxSets; ++s) {  // the bits of unused sets (g = 1) are masked off
        const double e = d[s] - a.g[s] * detail::fastFloor(d[s] * a.invG[s]);  // Eq. 12
        const bool in = (e < halfW[s]) | (e > a.g[s] - halfW[s]);               // Eq. 11
        r |= static_cast<unsigned>(in) << s;                                    // Eq. 14
    }
    return r & ((1u << count_) - 1u);
}

detail::FoldedSlabs SlabSets::fold(const Mat4& qmapFromObject, const Mat3& objectFromQMap) const {
    detail::FoldedSlabs f;
    const Mat3 L(qmapFromObject);
    const Vec3 t(qmapFromObject[3]);
    for (int s = 0; s < count_; ++s) {
        const Vec3& m = sets_[s].normal;
        const Vec3 G = glm::transpose(L) * m, N = objectFromQMap * m;
        f.gradientX[s] = G.x, f.gradientY[s] = G.y, f.gradientZ[s] = G.z;
        f.offset[s] = glm::dot(t, m) - originDotNormal_[s];
        f.objectNormalX[s] = N.x, f.objectNormalY[s] = N.y, f.objectNormalZ[s] = N.z;
        const double length = std::sqrt(glm::dot(G, G));
        f.gradientLength[s] = length > 1e-50 && length < 1e50 ? length : HUGE_VAL;
    }
    f.normalMetric = objectFromQMap * glm::transpose(objectFromQMap);
    return f;
}


double slabCoverage(double d, double g, double w, double f) {
    const double e = d - g * std::floor(d / g);  // Eq. 12
    return detail::filteredSlab(e, g, 1.0 / g, 0.5 * w, f);
}

std::size_t SlabSets::bytes() const {
    std::size_t b = 0;
    for (int s = 0; s < count_; ++s) b += sets_[s].gap.bytes() + sets_[s].width.bytes();
    return b;
}

std::string SlabSet::toString() const {
    return "SlabSet{normal " + detail::vec(normal) + ", origin " + detail::vec(origin) + ", gap " +
           gap.toString() + ", width " + width.toString() + "}";
}

std::string SlabSets::toString() const {
    std::string s = "SlabSets{";
    for (int i = 0; i < count_; ++i) s += (i ? ", " : "") + sets_[i].toString();
    return s + "}";
}

}  // namespace qmap
