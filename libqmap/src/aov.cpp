// AOVs of a camera ray's hit (qmap/aov.h): Stack::shade recorded, the first
// Q-map's slab sets at the point, and the lines' coverage per kind.
#include <qmap/aov.h>

#include <qmap/adaptation.h>
#include <qmap/stack.h>

#include "tables.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace qmap {

namespace detail {
thread_local AovSample* aovTarget = nullptr;

void aovRecordLines(const double* coverage) {
    AovSample* s = aovTarget;
    if (s == nullptr || !s->linesArmed) return;
    for (int k = 0; k < 3; ++k) s->lines[k] = coverage[k];
}
}  // namespace detail

void AovSample::clear() {  // per pixel: only what says whether the rest was written
    shaded = false;
    linesArmed = false;
    lines[0] = lines[1] = lines[2] = 0.0;
}

namespace {
// R and N (Eq. 5, 7) for the slab AOVs: the first image of the squiggled
// point and its unit normal; false where N gives the point no image.
bool aovWarp(const QMap& m, const Vec3& y, const Vec3& nq, double I, Vec3& x, Vec3& n) {
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    if (m.fracture(m.squiggle(y, I), nq, I, images, normals) == 0) return false;
    x = images[0];
    const double len = glm::length(normals[0]);
    n = len > 0.0 ? normals[0] / len : nq;
    return true;
}
}  // namespace

// The slab sets of this Q-map at the point (qmap/aov.h): the steps of the
// general path, M (Eq. 1, 4, with A where the frame adapts), R (Eq. 5) and N
// (Eq. 7, its first image), then each set's d (Eq. 13) and, from I's band,
// g (Eq. 8) and w (Eq. 9) times Eq. 10's |n x m| (through R's bending) and,
// for tone-true marks, the factor that reaches the share S (section 5.10).
int QMap::aovSlabs(const ShadeInput& in, double I, double widthScale, double* d, double* g, double* w) const {
    const detail::Tables& t = *tables_;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int s = 0; s < 3; ++s) d[s] = g[s] = w[s] = nan;
    const int sets = t.slabs.count();
    const double gapBands = params_.slabSets.empty() || !params_.slabSets[0].gapBands
                                ? params_.gap.bands
                                : *params_.slabSets[0].gapBands;
    // Eq. 8's band, as qmap::band computes it: min(floor(n I), n - 1), 0 for n = 0
    const double Ic = I > 0.0 ? (I < 1.0 ? I : 1.0) : 0.0;
    const int k = sets > 0 && gapBands > 0.0 ? static_cast<int>(std::min(std::floor(gapBands * Ic), gapBands - 1.0)) : 0;
    if (sets == 0) return k;
    detail::Band scratch;
    const detail::Band& b = t.band(I, scratch);
    // Eq. 1, 4 (with A where the frame adapts); R and N where there are
    const Vec3 y = t.frameAdapts ? toQMapSpace(in.position, I) : toQMapSpace(in.position);
    const bool plain = t.plain && !t.adaptive;
    const Vec3 nq = (plain && !t.widthAdjust) ? Vec3(0.0)  // Eq. 10 off: the normal is not read
                    : t.frameAdapts ? normalToQMapSpace(in.normal, I) : normalToQMapSpace(in.normal);
    Vec3 x = y, n = nq;  // the point and its normal after R and N's first image
    bool found = true;
    double change[SlabSets::kMaxSets] = {};
    bool bends = false;
    if (!plain) {
        found = aovWarp(*this, y, nq, I, x, n);                                     // Eq. 5, 7
        bends = t.widthAdjust && widthChange(y, nq, I, change);
    }
    ScreenOctave octave[SlabSets::kMaxSets];
    const bool screen = screenOctaves(in, octave);
    for (int s = 0; s < sets; ++s) {
        const SlabSet& set = t.slabs[s];
        if (found) d[s] = glm::dot(x, set.normal) - set.originDotNormal;              // Eq. 13
        const double scale = screen ? octave[s].scale : 1.0;                         // screen_gap's octave
        g[s] = b.slabs.g[s] * scale;                                                  // Eq. 8
        double width = b.slabs.w[s] * scale * widthScale;                             // Eq. 9 (tone: times k)
        if (t.widthAdjust) {                                                          // Eq. 10
            const double c = glm::dot(n, set.normal);
            const double sine = std::sqrt(std::max(0.0, 1.0 - c * c));                // |n x m|
            width *= bends ? std::max(0.0, sine + change[s]) : sine;                  // through R
        }
        w[s] = width;
    }
    return k;
}

// Fig. 12 for one point as Stack::shadeTone computes it (the baseline path,
// which gives the same bits as every path), with each Q-map's coverage kept.
ShadeResult Stack::shadeRecorded(const ShadeInput& in) const {
    AovSample& s = *in.aov;
    if (s.shaded) {  // not the hit's first shading (a texture_map's next sub-texture): unrecorded
        ShadeInput plain = in;
        plain.aov = nullptr;
        return shade(plain);
    }
    s.shaded = true;
    s.light = in.light;
    const double I = intensity(in.light);
    s.intensity = I;
    s.qmaps = static_cast<int>(maps_.size());
    s.linesArmed = lines_ != nullptr;  // this hit's lines come next (LineStyle::composite)
    for (double& c : s.lines) c = 0.0;
    for (double& c : s.ink) c = 0.0;
    s.stackInk = 0.0;
    if (maps_.empty()) {
        s.band = -1;
        for (int k = 0; k < 3; ++k) s.d[k] = s.gap[k] = s.width[k] = kAovNaN;
        return premultiply(in.light, 1.0);
    }
    const QMapParams& first = maps_.front().params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p{L, D};
    double paper = 1.0;  // prod_i (1 - c_i)
    double firstScale = 1.0;  // the first Q-map's tone factor k on its widths
    for (std::size_t i = 0; i < maps_.size(); ++i) {
        const QMap& m = maps_[i];
        double P = 0.0;
        if (m.tone()) {  // QMap::toneComposite, step by step
            const Channels pin = m.composite(1.0, I, p, L, D), pout = m.composite(0.0, I, p, L, D);
            if (m.caseIndependent()) {
                p = pout;
            } else {
                const double S = m.toneShare(I, in.light, pin.y, pout.y);
                P = m.toneCoverage(in, I, S, i == 0 ? &firstScale : nullptr);
                p = P >= 1.0 ? pin : P <= 0.0 ? pout : Channels{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
            }
        } else {
            P = m.caseIndependent() ? 0.0 : m.coverage(in, I);
            p = m.composite(P, I, p, L, D);
        }
        const double c = P < 0.0 ? 0.0 : P > 1.0 ? 1.0 : P;
        if (i < static_cast<std::size_t>(kAovMaxQMaps)) s.ink[i] = c;
        paper *= 1.0 - c;
    }
    s.stackInk = 1.0 - paper;
    s.band = maps_.front().aovSlabs(in, I, firstScale, s.d, s.gap, s.width);
    return p.y;
}

}  // namespace qmap
