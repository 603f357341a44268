// G's general path for Q-maps whose frame M or fracture angle adapts to I
// (docs/qmap-reference.md, section 5.1.1): general_path.h's instances with
// Adapts, that is y = A^-1 M p with the band's A (scale, then rotate, before
// the block's fixed transform items), the normal by A^T after M^-T, and the
// band's fracture. In its own translation unit, outside the unity build, so
// that the code of the fixed Q-maps is compiled as it was (adaptive_path.h).
// The unit test FrameAdaptation.DarkestBandIsTheFixedQMap checks that band 0
// gives the fixed Q-map's bits on the squiggled, fractured, filtered path.
#include "adaptive_path.h"

#include "general_path.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap::detail {

namespace {
// The sets folded through a band's frame A^-1 M (or, for screen_gap's
// octaves, through R^T M: the frame without its scale), for coverageImages
// and screenImages.
struct BandFold {
    const QMap& m;
    const Tables& t;
    const Band& b;
    bool withoutScale = false;
};

// What the footprint reads of them (SlabSets::fold): each set's gradient
// G_s = (A^-1 M)^T m_s and its length, as fold computes them; the
// rest of the fold is unused. Found by general_path.h through BandFold.
FoldedSlabs foldedOf(const BandFold& fold) {
    const Mat3 M(fold.m.params().objectFromQMap.inverse);
    const Band& b = fold.b;
    const Mat3 L = b.frameAdapts ? (fold.withoutScale ? b.frameRotation : b.framePoint) * M : M;
    FoldedSlabs f;
    for (int s = 0; s < fold.t.slabs.count(); ++s) foldGradient(f, s, L, fold.t.slabs[s].normal);
    return f;
}
}  // namespace

QMAP_FLATTEN bool adaptiveInside(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn) {
    return insideImages<false, true>(m, t, b, p, n, allIn, 0.0, nullptr);
}

QMAP_FLATTEN double adaptiveCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn) {
    return coverageImages<false, true>(m, t, b, in, allIn, BandFold{m, t, b}, 0.0);
}

QMAP_FLATTEN double adaptiveScreenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn) {
    return screenImages<true>(m, t, b, in, allIn, BandFold{m, t, b, false}, BandFold{m, t, b, true});
}

}  // namespace qmap::detail

namespace qmap {

using detail::Band;

Vec3 QMap::toQMapSpace(const Vec3& p, double I) const {
    Band scratch;
    return detail::frameOf<true>(*this, tables_->band(I, scratch), p);
}

Vec3 QMap::normalToQMapSpace(const Vec3& n, double I) const {
    Band scratch;
    return detail::normalFrameOf<true>(*this, tables_->band(I, scratch), n);
}

int QMap::fracture(const Vec3& z, const Vec3& n, double I, Vec3* images, Vec3* normals) const {
    Band scratch;
    return (*tables_->band(I, scratch).fracture)(z, n, images, normals);
}

}  // namespace qmap
