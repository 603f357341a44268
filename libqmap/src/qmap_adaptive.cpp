// G's general path for Q-maps whose frame M or fracture angle adapts to I
// (docs/qmap-reference.md, section 5.1.1): per band, y = A^-1 M p with the
// band's A (scale, then rotate, before the block's fixed transform items),
// and the band's fracture. This mirrors qmap.cpp's insideImages and
// coverageImages step for step (R's step, squiggled.h, is shared) (keep the two in step; the unit test
// FrameAdaptation.DarkestBandIsTheFixedQMap checks that band 0 gives the
// fixed Q-map's bits on the squiggled, fractured, filtered path).
#include "adaptive_path.h"

#include "footprint.h"
#include "slab_fold.h"
#include "squiggled.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap {

namespace {
using detail::Band;
using detail::Tables;

// A Q-map-space normal carried by a 3x3 map and normalised, as
// QMap::normalToQMapSpace normalises (zero and non-finite normals give zero).
Vec3 carriedNormal(const Mat3& map, const Vec3& n) {
    const Vec3 m = map * n;
    const double len2 = glm::dot(m, m);
    if (len2 > 1e-280 && len2 < 1e280) return m * (1.0 / std::sqrt(len2));
    if (m.x == 0.0 && m.y == 0.0 && m.z == 0.0) return m;
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) return Vec3(0.0);
    return unitNormal(m);
}

// Eq. 1 and 4 through this band's frame: y = A^-1 M p, and (when Eq. 10
// needs it) the normal by A^T after M^-T. A normal that vanishes: no Eq. 10.
Vec3 adaptedPoint(const QMap& m, const Band& b, const Vec3& p, const Vec3& n, bool allIn, bool widthAdjust,
                  Vec3& ny, bool& adjust) {
    ny = Vec3(0.0);
    adjust = widthAdjust && !allIn;  // all in: the normal is not needed
    if (adjust) {
        ny = m.normalToQMapSpace(n);  // Eq. 4
        if (b.frameAdapts) ny = carriedNormal(b.frameNormal, ny);
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;
    }
    const Vec3 y = m.toQMapSpace(p);  // Eq. 1
    return b.frameAdapts ? b.framePoint * y : y;
}

using detail::squiggled;

// What the footprint reads of the sets folded through this band's frame
// A^-1 M (SlabSets::fold): each set's gradient G_s = (A^-1 M)^T m_s and its
// length, computed as fold computes them; the rest of the fold is unused.
detail::FoldedSlabs footprintGradients(const QMap& m, const Tables& t, const Band& b) {
    const Mat3 M(m.params().objectFromQMap.inverse);
    const Mat3 L = b.frameAdapts ? b.framePoint * M : M;
    detail::FoldedSlabs f;
    for (int s = 0; s < t.slabs.count(); ++s) {
        const Vec3 G = glm::transpose(L) * t.slabs[s].normal;
        f.gradientX[s] = G.x, f.gradientY[s] = G.y, f.gradientZ[s] = G.z;
        const double length = std::sqrt(glm::dot(G, G));
        f.gradientLength[s] = length > 1e-50 && length < 1e50 ? length : HUGE_VAL;
    }
    return f;
}
}  // namespace

namespace detail {

bool adaptiveInside(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn) {
    Vec3 ny;
    bool adjust;
    const Vec3 y = adaptedPoint(m, b, p, n, allIn, t.widthAdjust, ny, adjust);  // Eq. 1, 4
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    const Vec3 z = squiggled(t, b, y, ny, adjust, change, widthChange);  // Eq. 5
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = (*b.fracture)(z, ny, images, adjust ? normals : nullptr);  // Eq. 7 at this band's angle
    if (count == 0) return false;  // blank region: out
    if (allIn) return true;        // every r is in
    for (int i = 0; i < count; ++i) {
        if (Marks::classify(b.mask, t.slabs.index(b.slabs, images[i], normals[i], adjust, widthChange))) return true;
    }
    return false;
}

double adaptiveCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                        bool filtered) {
    if (!filtered) return adaptiveInside(m, t, b, in.position, in.normal, allIn) ? 1.0 : 0.0;
    Vec3 ny;
    bool adjust;
    const Vec3 y = adaptedPoint(m, b, in.position, in.normal, allIn, t.widthAdjust, ny, adjust);  // Eq. 1, 4
    double change[SlabSets::kMaxSets];
    const double* widthChange;
    const Vec3 z = squiggled(t, b, y, ny, adjust, change, widthChange);  // Eq. 5
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = (*b.fracture)(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    const detail::FoldedSlabs folded = footprintGradients(m, t, b);
    const detail::Footprint fp(in);
    const double reach = fp.reach();
    double f[SlabSets::kMaxSets] = {-1.0, -1.0, -1.0};  // each set's extent, when needed
    auto image = [&](int i) {
        return detail::imageCoverage(t.slabs, b.slabs, images[i], normals[i], adjust, fp, reach, folded, f,
                                     b.markPolynomial, widthChange);
    };
    if (count == 1) return image(0);
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) missed *= 1.0 - image(i);
    return 1.0 - missed;
}

}  // namespace detail

Vec3 QMap::toQMapSpace(const Vec3& p, double I) const {
    Band scratch;
    const Band& b = tables_->band(I, scratch);
    const Vec3 y = toQMapSpace(p);
    return b.frameAdapts ? b.framePoint * y : y;
}

Vec3 QMap::normalToQMapSpace(const Vec3& n, double I) const {
    Band scratch;
    const Band& b = tables_->band(I, scratch);
    const Vec3 ny = normalToQMapSpace(n);
    return b.frameAdapts ? carriedNormal(b.frameNormal, ny) : ny;
}

int QMap::fracture(const Vec3& z, const Vec3& n, double I, Vec3* images, Vec3* normals) const {
    Band scratch;
    return (*tables_->band(I, scratch).fracture)(z, n, images, normals);
}

}  // namespace qmap
