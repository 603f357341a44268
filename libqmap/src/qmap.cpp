// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14), and its
// compositing block (Fig. 12).
#include <qmap/qmap.h>

#include "adaptive_path.h"
#include "footprint.h"
#include "general_path.h"
#include "screen.h"
#include "slab_fold.h"
#include "squiggled.h"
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

using detail::bendsSlabs;
using detail::coverageImages;
using detail::generalImages;
using detail::insideImages;
using detail::widthChanges;

// Screen-stable marks (qmap/screen.h): each set's octave from its
// footprint extent f_s = W |H_s| (screen_foreshortening off) or its
// tangential extent W |G_t| (on) (detail::Footprint, G_s of the fold: R's
// and N's own derivatives are left out, as for the filter), its extent for
// the filter (0 with filter off: point tests) and, with foreshortening and
// the filter, its crowding for the frequency clamp.
// The reference gap is the set's own unadapted gap g0 (its slab_set gap, or
// the block's), so every band's gap keeps its ratio to it (Eq. 8).
void screenSets(const QMapParams& p, const SlabSets& sets, const detail::FoldedSlabs& folded, const ShadeInput& in,
                ScreenOctave* octave, double* f, bool phase = false) {
    const int count = sets.count();
    const double W = in.footprint;
    const bool footprint = W > 0.0 && std::isfinite(W);
    const double target = p.screenGap * p.imageWidth;  // T, pixels
    for (int s = 0; s < count; ++s) {
        f[s] = 0.0;
        octave[s] = ScreenOctave{};
    }
    if (!footprint) return;  // octave 0, no fade: the object-space marks
    const detail::Footprint fp(in);
    // The octave follows the whole pixel (a supersample's cone is a share of it).
    const double P = in.pixelFootprint;
    const double pixel = P > 0.0 && std::isfinite(P) ? target * (P / W) : target;
    for (int s = 0; s < count; ++s) {
        const double gx = folded.gradientX[s], gy = folded.gradientY[s], gz = folded.gradientZ[s];
        const double extent = fp.extent(gx, gy, gz);
        const double g0 = sets[s].gap.value();
        if (p.screenForeshortening) {
            const double tangential = fp.tangentialExtent(gx, gy, gz);
            octave[s] = detail::octaveOf(2.0 * pixel * tangential / g0, phase);  // 2 T f_t / g0
            if (p.filter && extent > 0.0) octave[s].crowding = target * tangential / (g0 * extent);  // q / g_s
        } else {
            octave[s] = detail::octaveOf(2.0 * pixel * extent / g0, phase);  // 2 T f / g0
        }
        f[s] = p.filter ? extent : 0.0;
    }
}

// G with screen-stable marks for a plain Q-map (no squiggle, no fracture): the sets folded
// into object space, as detail::foldedCoverage evaluates them (d_s = p . G_s
// + offset_s; Eq. 10's cosine from n . N_s and |n_q|^2). False when the
// normal's Q-map length leaves the normal range: the general path then.
bool screenFolded(const QMapParams& p, const Tables& t, const Band& b, const ShadeInput& in,
                  const detail::FoldedSlabs& f, double* P) {
    const Vec3& n = in.normal;
    double inv = 0.0;
    if (t.widthAdjust) {
        const Vec3 q = f.normalMetric * n;
        const double nq2 = n.x * q.x + n.y * q.y + n.z * q.z;  // |n_q|^2
        if (!(nq2 > 1e-280 && nq2 < 1e280)) return false;
        inv = 1.0 / nq2;
    }
    const int sets = t.slabs.count();
    ScreenOctave octave[SlabSets::kMaxSets];
    double fs[SlabSets::kMaxSets];
    screenSets(p, t.slabs, f, in, octave, fs);
    const SlabSets::Adapted& a = b.slabs;
    const Vec3& x = in.position;
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int s = 0; s < sets; ++s) {
        double w = a.w[s];
        if (t.widthAdjust) {
            const double cosine = n.x * f.objectNormalX[s] + n.y * f.objectNormalY[s] + n.z * f.objectNormalZ[s];
            w = a.w[s] * std::sqrt(detail::positive(1.0 - cosine * cosine * inv));  // Eq. 10
        }
        const double d = x.x * f.gradientX[s] + x.y * f.gradientY[s] + x.z * f.gradientZ[s] + f.offset[s];  // Eq. 1, 13
        c[s] = detail::screenSlab(d, a.g[s], w, octave[s], fs[s]);  // Eq. 11, 12 in the octave
    }
    const double v = Marks::evaluate(b.markPolynomial, c);  // Eq. 14
    *P = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
    return true;
}

// G with screen-stable marks (Eq. 1, 4, 5, 7, 10-14): M, R and N as on the
// general path, then each image's sets in their octaves, combined by the
// mark's polynomial (the sets independent, as filter on does; with filter
// off every c_s is 0 or 1 and the polynomial is the mark itself).
QMAP_NOINLINE double screenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                      const detail::FoldedSlabs& folded) {
    const QMapParams& p = m.params();
    double folded1;
    if (t.plain && !allIn && screenFolded(p, t, b, in, folded, &folded1)) return folded1;
    bool adjust;
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count =
        generalImages<false>(m, t, b, m.toQMapSpace(in.position), in.normal, allIn, adjust, change, widthChange, images, normals);
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    const int sets = t.slabs.count();
    ScreenOctave octave[SlabSets::kMaxSets];
    double f[SlabSets::kMaxSets];
    screenSets(p, t.slabs, folded, in, octave, f);
    const SlabSets::Adapted& a = b.slabs;
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) {
        const Vec3& x = images[i];
        const Vec3& n = normals[i];
        double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
        for (int s = 0; s < sets; ++s) {
            const SlabSet& set = t.slabs[s];
            const Vec3& ms = set.normal;
            double w = a.w[s];
            if (adjust) {
                const double cosine = n.x * ms.x + n.y * ms.y + n.z * ms.z;               // n . m
                double sine = std::sqrt(detail::positive(1.0 - cosine * cosine));         // |n x m|
                if (widthChange) sine = detail::positive(sine + widthChange[s]);          // through R
                w = a.w[s] * sine;                                                        // Eq. 10
            }
            const double d = (x.x * ms.x + x.y * ms.y + x.z * ms.z) - set.originDotNormal;  // Eq. 13
            c[s] = detail::screenSlab(d, a.g[s], w, octave[s], f[s]);  // Eq. 11, 12 in the octave
        }
        double P = Marks::evaluate(b.markPolynomial, c);  // Eq. 14
        P = P > 0.0 ? (P < 1.0 ? P : 1.0) : 0.0;
        missed *= 1.0 - P;
    }
    return 1.0 - missed;
}

// The instances with binary textures, out of line: the slab-only instances
// stay inlined in QMap::inside and QMap::coverage.
QMAP_NOINLINE bool insideWithPatterns(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n,
                                      bool allIn, double I, void* context) {
    return insideImages<true, false>(m, t, b, p, n, allIn, I, context);
}
QMAP_NOINLINE double coverageWithPatterns(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in,
                                          bool allIn, const detail::FoldedSlabs& folded, double I, bool filtered) {
    if (!filtered) return insideImages<true, false>(m, t, b, in.position, in.normal, allIn, I, in.context) ? 1.0 : 0.0;
    return coverageImages<true, false>(m, t, b, in, allIn, folded, I);
}
}  // namespace

bool QMap::screenOctaves(const ShadeInput& in, ScreenOctave* perSet) const {
    if (!(params_.screenGap > 0.0)) return false;
    double f[SlabSets::kMaxSets];
    screenSets(params_, tables_->slabs, folded_, in, perSet, f, true);
    return true;
}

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
    if (!t.patterns.empty()) return insideWithPatterns(*this, t, b, p, n, allIn, I, nullptr);
    return insideImages<false, false>(*this, t, b, p, n, allIn, I, nullptr);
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
    if (params_.screenGap > 0.0) return screenCoverage(*this, t, b, in, allIn, folded_);  // screen-stable marks
    const double W = in.footprint;
    const bool filtered = params_.filter && W > 0.0 && std::isfinite(W);
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, in.position, in.normal, t.widthAdjust, mask,
                                          b.markPolynomial, filtered ? &in : nullptr, &P))
        return P;
    if (QMAP_ADAPTS(t.adaptive))  // M or N adapts to I (qmap_adaptive.cpp)
        return filtered ? detail::adaptiveCoverage(*this, t, b, in, allIn)
                        : (detail::adaptiveInside(*this, t, b, in.position, in.normal, allIn) ? 1.0 : 0.0);
    if (!t.patterns.empty()) return coverageWithPatterns(*this, t, b, in, allIn, folded_, I, filtered);
    if (!filtered) return insideImages<false, false>(*this, t, b, in.position, in.normal, allIn, I, nullptr) ? 1.0 : 0.0;
    return coverageImages<false, false>(*this, t, b, in, allIn, folded_, I);
}

bool QMap::usesFootprint() const { return (params_.filter || params_.screenGap > 0.0) && !caseIndependent_; }

std::size_t QMap::tableBytes() const {
    const detail::Tables& t = *tables_;
    return sizeof(Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes() + t.adapt.bytes();
}

}  // namespace qmap
