// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14), and its
// compositing block (Fig. 12).
#include <qmap/qmap.h>

#include "adaptive_path.h"
#include "footprint.h"
#include "slab_fold.h"
#include "tables.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap {

namespace {
const QMapParams& checked(const QMapParams& p) {
    std::vector<Problem> problems = validate(p);
    if (!problems.empty()) throw InvalidParams(std::move(problems));
    return p;
}
}  // namespace

QMap::QMap(const QMapParams& params)
    : params_(checked(params)), tables_(std::make_shared<const detail::Tables>(params_)) {
    in_ = &tables_->in;
    out_ = &tables_->out;
    caseIndependent_ = tables_->caseIndependent;
    cacheFrame();
}

void QMap::transform(const Transform& t) {
    params_.objectFromQMap = params_.objectFromQMap.followedBy(t);
    cacheFrame();
}

void QMap::cacheFrame() {
    qmapFromObject_ = params_.objectFromQMap.inverse;
    normalToQMap_ = glm::transpose(Mat3(params_.objectFromQMap.forward));
    folded_ = tables_->slabs.fold(qmapFromObject_, Mat3(params_.objectFromQMap.forward));
}

// Eq. 1: y = M p.
Vec3 QMap::toQMapSpace(const Vec3& p) const {
    return Vec3(qmapFromObject_ * glm::dvec4(p, 1.0));
}

// Eq. 4: the inverse transpose of M is the transpose of M^-1's linear part.
// A zero normal stays zero, and so does a non-finite one (no Eq. 10). A
// normal so short or long that |m|^2 leaves the normal double range takes
// the scaled path (1 / sqrt(len2) would be Inf or 0 there).
Vec3 QMap::normalToQMapSpace(const Vec3& n) const {
    const Vec3 m = normalToQMap_ * n;
    const double len2 = glm::dot(m, m);
    if (len2 > 1e-280 && len2 < 1e280) return m * (1.0 / std::sqrt(len2));
    if (m.x == 0.0 && m.y == 0.0 && m.z == 0.0) return m;
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) return Vec3(0.0);
    return unitNormal(m);  // |m|^2 under- or overflowed
}

Vec3 QMap::squiggle(const Vec3& y, double I) const { return tables_->squiggle(y, I); }

int QMap::fracture(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    return tables_->fracture(z, n, images, normals);
}

bool QMap::markAt(const Vec3& x, const Vec3& n, double I, const double* widthChange) const {
    const detail::Tables& t = *tables_;
    const SlabSets::Adapted a = t.slabs.adapt(I);
    return Marks::classify(t.marks.select(I), t.slabs.index(a, x, n, t.widthAdjust, widthChange));
}

namespace {
using detail::Band;
using detail::Tables;

// Eq. 10 through R (warpedWidthChange): each set's change of its width
// factor at y, the point before R, with unit normal n; null when R does not
// bend the slabs here (no squiggle, a = 0 in this band, or no Eq. 10).
bool bendsSlabs(const Tables& t, const Band& b, bool adjust) {
    return adjust && !t.squiggle.identity() && b.amplitude != 0.0;
}
const double* widthChanges(const Tables& t, const Mat3& J, const Vec3& n, double* change) {
    for (int s = 0; s < t.slabs.count(); ++s) change[s] = warpedWidthChange(J, t.slabs[s].normal, n);
    return change;
}

// z = R(y) (Eq. 5), and where R bends the slabs the change of each set's
// Eq. 10 factor (widthChange null elsewhere).
Vec3 squiggled(const Tables& t, const Band& b, const Vec3& y, const Vec3& n, bool adjust, double* change,
               const double*& widthChange) {
    widthChange = nullptr;
    if (!bendsSlabs(t, b, adjust)) return t.squiggle.apply(y, b.amplitude, b.wavelength);
    Mat3 J;
    const Vec3 z = t.squiggle.applyWithJacobian(y, b.amplitude, b.wavelength, J);
    widthChange = widthChanges(t, J, n, change);
    return z;
}

// G on the general path (Eq. 1, 4, 5, 7, 10-14): M, R and N, then the sets
// of each image; the band's early outs are taken.
bool insideImages(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn) {
    Vec3 ny(0.0);
    bool adjust = t.widthAdjust && !allIn;  // all in: the normal is not needed
    if (adjust) {
        ny = m.normalToQMapSpace(n);                          // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    const Vec3 z = squiggled(t, b, m.toQMapSpace(p), ny, adjust, change, widthChange);  // Eq. 1, 5

    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = t.fracture(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return false;                // blank region: out
    if (allIn) return true;                      // every r is in

    for (int i = 0; i < count; ++i) {            // in if any image is in
        if (Marks::classify(b.mask, t.slabs.index(b.slabs, images[i], normals[i], adjust, widthChange))) return true;
    }
    return false;
}

// The same, filtered (detail::imageCoverage for each image).
double coverageImages(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                      const detail::FoldedSlabs& folded) {
    Vec3 ny(0.0);
    bool adjust = t.widthAdjust && !allIn;
    if (adjust) {
        ny = m.normalToQMapSpace(in.normal);                 // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    const Vec3 z = squiggled(t, b, m.toQMapSpace(in.position), ny, adjust, change, widthChange);  // Eq. 1, 5
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = t.fracture(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    const SlabSets::Adapted& a = b.slabs;
    const double* mark = b.markPolynomial;
    const detail::Footprint fp(in);
    const double reach = fp.reach();
    double f[SlabSets::kMaxSets] = {-1.0, -1.0, -1.0};  // each set's extent, when needed
    auto image = [&](int i) {
        return detail::imageCoverage(t.slabs, a, images[i], normals[i], adjust, fp, reach, folded, f, mark,
                                     widthChange);
    };
    if (count == 1) return image(0);
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) missed *= 1.0 - image(i);
    return 1.0 - missed;
}
}  // namespace

bool QMap::widthChange(const Vec3& y, const Vec3& n, double I, double* change) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = t.band(I, scratch);
    if (!bendsSlabs(t, b, t.widthAdjust)) return false;
    widthChanges(t, t.squiggle.jacobian(y, b.amplitude, b.wavelength), n, change);
    return true;
}

bool QMap::inside(const Vec3& p, const Vec3& n, double I) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;              // Eq. 14: the entry of H for I
    if (mask == 0) return false;               // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return true;  // one image, and every r is in
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, p, n, t.widthAdjust, mask, b.markPolynomial,
                                          nullptr, &P))
        return P != 0.0;
    if (QMAP_ADAPTS(t.adaptive)) return detail::adaptiveInside(*this, t, b, p, n, allIn);  // M or N adapts to I
    return insideImages(*this, t, b, p, n, allIn);
}

// G averaged over the footprint (see detail::Footprint for each set's extent).
double QMap::coverage(const ShadeInput& in, double I) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;
    if (mask == 0) return 0.0;                        // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return 1.0;  // one image, and every r is in
    const double W = in.footprint;
    const bool filtered = params_.filter && W > 0.0 && std::isfinite(W);
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, in.position, in.normal, t.widthAdjust, mask,
                                          b.markPolynomial, filtered ? &in : nullptr, &P))
        return P;
    const bool adaptive = QMAP_ADAPTS(t.adaptive);  // M or N adapts to I (qmap_adaptive.cpp)
    if (!filtered) return (adaptive ? detail::adaptiveInside(*this, t, b, in.position, in.normal, allIn)
                                    : insideImages(*this, t, b, in.position, in.normal, allIn)) ? 1.0 : 0.0;
    return adaptive ? detail::adaptiveCoverage(*this, t, b, in, allIn, true) : coverageImages(*this, t, b, in, allIn, folded_);
}

bool QMap::usesFootprint() const { return params_.filter && !caseIndependent_; }

std::size_t QMap::tableBytes() const {
    const detail::Tables& t = *tables_;
    return sizeof(Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes() + t.adapt.bytes();
}

}  // namespace qmap
