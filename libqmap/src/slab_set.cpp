// Eq. 8-13: slab sets (SlabSets::index on the shading path is in
// shade_path.cpp).
#include <qmap/slab_set.h>

#include <qmap/marks.h>

#include "fastmath.h"
#include "format.h"
#include "slab_kernel.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace qmap {

bool inSlab(double d, double g, double w) {
    return detail::slabInBits(detail::slabResidue(d, g, 1.0 / g), g, 0.5 * w) != 0;  // Eq. 11, 12
}

double warpedWidthChange(const Mat3& J, const Vec3& m, const Vec3& n) {
    const Vec3 g = m + glm::transpose(J) * m;  // (I + J)^T m: the slab's normal pulled back through R
    return glm::length(glm::cross(g, n)) - glm::length(glm::cross(m, n));
}

double adjustedWidth(double w, const Vec3& n, const Vec3& m) {
    return w * detail::slabSine(glm::dot(n, m));  // Eq. 10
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


detail::FoldedSlabs SlabSets::fold(const Mat4& qmapFromObject, const Mat3& objectFromQMap) const {
    detail::FoldedSlabs f;
    const Mat3 L(qmapFromObject);
    const Vec3 t(qmapFromObject[3]);
    for (int s = 0; s < count_; ++s) {
        const Vec3& m = sets_[s].normal;
        detail::foldGradient(f, s, L, m);
        const Vec3 N = objectFromQMap * m;
        f.offset[s] = glm::dot(t, m) - originDotNormal_[s];
        f.objectNormalX[s] = N.x, f.objectNormalY[s] = N.y, f.objectNormalZ[s] = N.z;
    }
    f.normalMetric = objectFromQMap * glm::transpose(objectFromQMap);
    return f;
}

double slabCoverage(double d, double g, double w, double f) {
    const double invG = 1.0 / g;
    return detail::filteredSlab(detail::slabResidue(d, g, invG), g, invG, 0.5 * w, f);  // Eq. 11, 12, filtered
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
