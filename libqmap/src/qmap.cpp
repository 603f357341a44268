// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14), and its
// compositing block (Fig. 12).
#include <qmap/qmap.h>

#include "adaptive_path.h"
#include "footprint.h"
#include "general_path.h"
#include "screen.h"
#include "slab_fold.h"
#include "slab_kernel.h"
#include "squiggled.h"
#include "tables.h"
#include "tone.h"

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

QMap::QMap(const QMapParams& params, void* sampleContext)
    : params_(checked(params)), tables_(std::make_shared<const detail::Tables>(params_, sampleContext)) {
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

// Eq. 4: the inverse transpose of M is the transpose of M^-1's linear part
// (a zero or non-finite normal gives zero: no Eq. 10).
Vec3 QMap::normalToQMapSpace(const Vec3& n) const { return detail::carriedNormal(normalToQMap_, n); }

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
using detail::insideImages;
using detail::screenImages;
using detail::screenSets;
using detail::widthChanges;

// G with screen-stable marks for a plain Q-map (no squiggle, no fracture): the sets folded
// into object space, as detail::foldedCoverage evaluates them (d_s = p . G_s
// + offset_s; Eq. 10's cosine from n . N_s and |n_q|^2). False when the
// normal's Q-map length leaves the normal range: the general path then.
bool screenFolded(const QMapParams& p, const Tables& t, const Band& b, const ShadeInput& in,
                  const detail::FoldedSlabs& f, double* P) {
    detail::FoldedFrame frame(f, in.position, in.normal);  // Eq. 1, 4, 13
    if (t.widthAdjust && !frame.valid()) return false;
    const int sets = t.slabs.count();
    ScreenOctave octave[SlabSets::kMaxSets];
    double fs[SlabSets::kMaxSets];
    screenSets<false>(p, t.slabs, f, f, in, octave, fs);
    const SlabSets::Adapted& a = b.slabs;
    detail::SlabLanes l;
    detail::slabBits<detail::SlabOut::Distances>(frame, a, detail::slabWidths(frame, a, t.widthAdjust), &l);  // Eq. 10, 13
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int s = 0; s < sets; ++s) c[s] = detail::screenSlab(l.d[s], a.g[s], l.w[s], octave[s], fs[s]);  // Eq. 11, 12 in the octave
    *P = detail::clamp01(Marks::evaluate(b.markPolynomial, c));  // Eq. 14
    return true;
}

// G with screen-stable marks (general_path.h's screenImages; the plain
// Q-maps' sets folded into object space where they can be, and the adaptive
// frames' in qmap_adaptive.cpp).
QMAP_NOINLINE double screenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                                    const detail::FoldedSlabs& folded) {
    if (QMAP_ADAPTS(t.adaptive)) return detail::adaptiveScreenCoverage(m, t, b, in, allIn);  // M or N adapts to I
    double folded1;
    if (t.plain && !allIn && screenFolded(m.params(), t, b, in, folded, &folded1)) return folded1;
    return screenImages<false>(m, t, b, in, allIn, folded, folded);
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
    screenSets<false>(params_, tables_->slabs, folded_, folded_, in, perSet, f, true);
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
// With `band`, that band's values in place of I's (tone-true marks).
double QMap::coverage(const ShadeInput& in, double I, const detail::Band* band) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = band ? *band : t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;
    if (mask == 0) return 0.0;                        // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return 1.0;  // one image, and every r is in
    if (params_.screenGap > 0.0) return screenCoverage(*this, t, b, in, allIn, folded_);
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

// Tone-true marks (ToneParams): I's band with every slab set's width scaled
// by the one factor that gives the in-share S (Eq. 9 solved for the tone,
// after Eq. 10: each set's duty is w |n x m| / g at this point's normal).
// R's bending of the slabs enters each duty as it enters Eq. 10 (the slab is
// w |((I + J_R)^T m) x n| wide where the planes are |(I + J_R)^T m| closer);
// N's rotations are left out, as the footprint leaves them out (section
// 5.8). A binary texture's value is read through its own distribution
// (PatternSlot::distribution), so its threshold is its share, scaled by the
// same factor. Through a fracture the share of one image is solved from how
// the fracture covers space (detail::ImageCounts), so that the cracks and
// the overlaps keep the mean.
void QMap::toneBand(detail::Band& b, const Vec3& p, const Vec3& n, double I, double S) const {
    const detail::Tables& t = *tables_;
    const int slabSets = t.slabs.count();
    const int sets = t.marks.sets();
    double u[SlabSets::kMaxSets] = {}, fixed[SlabSets::kMaxSets] = {};
    Vec3 nq(0.0);
    if (t.widthAdjust && slabSets > 0) nq = t.frameAdapts ? normalToQMapSpace(n, I) : normalToQMapSpace(n);
    const bool adjust = t.widthAdjust && (nq.x != 0.0 || nq.y != 0.0 || nq.z != 0.0);
    double change[SlabSets::kMaxSets] = {};  // Eq. 10 through R: the bent slabs' width factors
    if (adjust && bendsSlabs(t, b, true)) {
        const Vec3 y = t.frameAdapts ? toQMapSpace(p, I) : toQMapSpace(p);
        widthChanges(t, t.squiggle.jacobian(y, b.amplitude, b.wavelength), nq, change);
    }
    for (int s = 0; s < slabSets; ++s) {
        const double duty = b.slabs.w[s] * b.slabs.invG[s];
        if (!adjust) {
            u[s] = duty;
            continue;
        }
        u[s] = duty * detail::bentSine(detail::slabSine(glm::dot(nq, t.slabs[s].normal)), change[s]);  // Eq. 10
    }
    for (int j = slabSets; j < sets; ++j) u[j] = detail::clamp01(t.patterns[j - slabSets].threshold.at(I));
    // N: the images of a point combine as 1 - prod (1 - P_i), and the cracks have none.
    const detail::ImageCounts* counts = b.fracture ? t.imageCountsOf(b.fracture) : nullptr;
    if (counts) S = counts->perImage(S);
    const double k = detail::widthFactor(b.markPolynomial, u, sets, fixed, sets, S);
    for (int s = 0; s < slabSets; ++s) b.slabs.w[s] *= k;
    b.thresholdScale = k;
}

double QMap::toneCoverage(const ShadeInput& in, double I, double S) const {
    Band scratch;
    Band b = tables_->band(I, scratch);
    toneBand(b, in.position, in.normal, I, S);
    return coverage(in, I, &b);
}

double QMap::toneShare(double I, const Rgb& light, const Colour& yIn, const Colour& yOut) const {
    using detail::luminance;
    return tables_->tone.share(I, light, luminance(yIn.r, yIn.g, yIn.b), luminance(yOut.r, yOut.g, yOut.b));
}

Channels QMap::toneComposite(const ShadeInput& in, double I, const Channels& previous, const Colour& L,
                             const Colour& D) const {
    const Channels pin = in_->apply(I, previous, L, D), pout = out_->apply(I, previous, L, D);
    if (caseIndependent_) return pout;
    const double P = toneCoverage(in, I, toneShare(I, in.light, pin.y, pout.y));
    if (P >= 1.0) return pin;
    if (P <= 0.0) return pout;
    return Channels{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
}

bool QMap::usesFootprint() const { return (params_.filter || params_.screenGap > 0.0) && !caseIndependent_; }

std::size_t QMap::tableBytes() const {
    const detail::Tables& t = *tables_;
    return sizeof(Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes() + t.adapt.bytes();
}

}  // namespace qmap
