// Eq. 8-13: slab sets.
#include <qmap/slab_set.h>

#include "fastmath.h"
#include "format.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace qmap {

bool inSlab(double d, double g, double w) {
    const double e = d - g * std::floor(d / g);  // Eq. 12
    return e < 0.5 * w || e > g - 0.5 * w;       // Eq. 11 (centred slabs)
}

// |n x m| = sin of the angle = sqrt(1 - (n . m)^2) for unit n and m.
double adjustedWidth(double w, const Vec3& n, const Vec3& m) {
    const double c = glm::dot(n, m);
    const double s2 = 1.0 - c * c;
    return w * std::sqrt(s2 > 0.0 ? s2 : 0.0);  // Eq. 10
}

SlabSets::SlabSets(const QMapParams& p) {
    std::vector<SlabSetParams> sets = p.slabSets;
    if (sets.empty()) {  // the three major planes: xy, yz, zx
        sets.resize(3);
        sets[0].normal = Vec3(0.0, 0.0, 1.0);
        sets[1].normal = Vec3(1.0, 0.0, 0.0);
        sets[2].normal = Vec3(0.0, 1.0, 0.0);
    }
    count_ = static_cast<int>(sets.size() < kMaxSets ? sets.size() : kMaxSets);
    for (int s = 0; s < count_; ++s) {
        const SlabSetParams& q = sets[s];
        SlabSet& set = sets_[s];
        set.normal = glm::normalize(q.normal);
        set.origin = q.origin;
        set.originDotNormal = glm::dot(q.origin, set.normal);
        const Adaptive gap{q.gap.value_or(p.gap.value), q.gapBase.value_or(p.gap.base),
                           q.gapBands.value_or(p.gap.bands)};
        const Adaptive width{q.width.value_or(p.width.value), q.widthBase.value_or(p.width.base),
                             q.widthBands.value_or(p.width.bands)};
        set.gap = AdaptiveTable(gap, AdaptiveTable::Sign::Up);        // Eq. 8
        set.width = AdaptiveTable(width, AdaptiveTable::Sign::Down);  // Eq. 9
    }
}

SlabSets::Adapted SlabSets::adapt(double I) const {
    Adapted a{};
    for (int s = 0; s < count_; ++s) {
        a.g[s] = sets_[s].gap.at(I);
        a.invG[s] = 1.0 / a.g[s];
        a.w[s] = sets_[s].width.at(I);
    }
    return a;
}

unsigned SlabSets::index(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust) const {
    unsigned r = 0;
    for (int s = 0; s < count_; ++s) {
        const Vec3& m = sets_[s].normal;
        const double halfW = 0.5 * (adjust ? adjustedWidth(a.w[s], n, m) : a.w[s]);  // Eq. 10
        const double d = glm::dot(x, m) - sets_[s].originDotNormal;                  // Eq. 13
        const double e = d - a.g[s] * detail::fastFloor(d * a.invG[s]);                   // Eq. 12
        const bool in = (e < halfW) | (e > a.g[s] - halfW);                          // Eq. 11
        r |= static_cast<unsigned>(in) << s;                                          // Eq. 14
    }
    return r;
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
