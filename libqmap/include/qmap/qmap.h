// libqmap: Q-mapping (P. Hall, "Nonphotorealistic Rendering by Q-mapping",
// Computer Graphics Forum 18(1), 1999) as a renderer-independent library.
//
// Data path for one shading point, per Q-map of a stack:
//   point -> M (affine, Eq. 1, 4) -> R (squiggle, Eq. 5, 6) -> N (fracture, Eq. 7)
//         -> slabs (Eq. 8-13) -> marks (Eq. 14) -> composite (Eq. 3, Fig. 12)
//
// A QMap is built once from its QMapParams (at parse time); its precomputed
// tables are immutable and shared between copies, so copying a QMap (and a
// Stack, qmap/stack.h) is cheap. Evaluation is const, re-entrant,
// allocation-free and deterministic.
#pragma once

#include <qmap/detail/clamp.h>
#include <qmap/colour.h>
#include <qmap/composite.h>
#include <qmap/detail/folded_slabs.h>
#include <qmap/params.h>
#include <qmap/screen.h>
#include <qmap/transform.h>
#include <qmap/validate.h>
#include <qmap/vec.h>

#include <cstddef>
#include <memory>

namespace qmap {

struct AovSample;  // qmap/aov.h

namespace detail {
struct Tables;
struct Band;
// AOVs (qmap/aov.h): LineStyle::composite hands each kind's coverage (profile,
// inner, boundary) to the calling thread's AovSample, when it has one whose
// lines are armed.
void aovRecordLines(const double* coverage);
}

// What the renderer knows about one shading point.
struct ShadeInput {
    Vec3 position;          // object-space point p (before M)
    Vec3 normal;            // unperturbed geometric normal, same space (any length > 0)
    Rgb light;              // L: the light leaving the point toward the eye (not premultiplied)
    Rgb diffuse;            // D: the top layer's pigment colour (not premultiplied)
    double diffuseOpacity;  // the pigment's own opacity, 1 - filter - transmit
    // The pixel's footprint, for `filter on`: the width of the ray's cone at
    // the point, measured across the ray (same space as position), and the
    // ray's direction (any length > 0). footprint = 0: a point sample.
    Vec3 direction{0.0, 0.0, 0.0};
    double footprint = 0.0;
    // The whole pixel's width at the point, for screen_gap's octaves, when
    // the ray's cone stands for a share of the pixel (a supersample of
    // antialiasing method 1); 0: the same as footprint.
    double pixelFootprint = 0.0;
    // The renderer's own state for this point's thread, handed to pattern
    // evaluators (PatternEvaluator::value); null when it has none.
    void* context = nullptr;
    // AOVs (qmap/aov.h): the sample that Stack::shade records this point
    // into, for a camera ray's own hit when the renderer writes AOVs; null
    // (the default) records nothing.
    AovSample* aov = nullptr;
};

// The point's new colour: premultiplied, alpha = opacity. With alpha = 1 the
// renderer uses rgb directly; with alpha < 1 it composites what lies behind
// (cut-away: result + (1 - alpha) * behind).
using ShadeResult = Colour;

class QMap {
public:
    // throws InvalidParams. sampleContext: handed to the patterns' evaluators
    // (PatternEvaluator::value) while the Q-map is built, when tone-true
    // marks sample a pattern's distribution; null when the caller has none.
    explicit QMap(const QMapParams& params, void* sampleContext = nullptr);

    const QMapParams& params() const { return params_; }

    // Composes an object/texture transform onto this Q-map's frame:
    // objectFromQMap <- t * objectFromQMap (POV-Ray's Compose_Transforms order).
    void transform(const Transform& t);

    // Steps of the data path, exposed for tests and other renderers.
    // I is the intensity in [0,1] (Eq. 8, 9 use it for adaptation).
    Vec3 toQMapSpace(const Vec3& p) const;          // Eq. 1: y = M p
    Vec3 normalToQMapSpace(const Vec3& n) const;    // Eq. 4: inverse transpose, normalised
    Vec3 squiggle(const Vec3& y, double I) const;   // Eq. 5
    // Eq. 7: writes up to kMaxImages images of z (and of its normal, unless
    // normals is null) and returns how many; both arrays need kMaxImages room.
    static constexpr int kMaxImages = 27;
    int fracture(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;
    // The same steps at intensity I, with M's adaptive
    // part A (QMapParams::frameAdaptation: y = A^-1 M p, the normal carried
    // by A^T after Eq. 4 and normalised) and the fracture at I's angle
    // (FractureParams::angleBands). Without adaptation they equal the steps
    // above.
    Vec3 toQMapSpace(const Vec3& p, double I) const;
    Vec3 normalToQMapSpace(const Vec3& n, double I) const;
    int fracture(const Vec3& z, const Vec3& n, double I, Vec3* images, Vec3* normals) const;
    // Eq. 10 through R (warpedWidthChange): each slab set's change of its
    // width factor at y, a Q-map-space point before R, with unit normal n;
    // false (nothing written) where R does not bend the slabs.
    bool widthChange(const Vec3& y, const Vec3& n, double I, double* change) const;
    // Eq. 10-14: mark status of one Q-map-space point with its unit normal
    // (and R's width changes at its point before R, when it has them).
    bool markAt(const Vec3& x, const Vec3& n, double I, const double* widthChange = nullptr) const;
    // The whole of G for an object-space point: true when any image is in.
    bool inside(const Vec3& p, const Vec3& n, double I) const;
    // G averaged over a pixel footprint (filter on): the fraction P in [0, 1]
    // of the footprint that is in. Each set's slab train (Eq. 11-13) is box-
    // filtered over the footprint's extent along the set's normal, and
    //   P = sum_r b_r prod_s (c_s or 1 - c_s)     (Eq. 14, sets independent),
    // images of the fracture combine as 1 - prod_i (1 - P_i). With filter
    // off, or footprint <= 0, it is exactly inside(): 0 or 1.
    double coverage(const ShadeInput& in, double I) const { return coverage(in, I, nullptr); }
    // True when this Q-map's result can depend on a footprint (filter on, or
    // screen_gap > 0, and its in and out cases differ): the renderer need
    // only trace ray cones then.
    bool usesFootprint() const;
    // Screen-stable marks (screen_gap > 0, qmap/screen.h): each slab set's
    // octave at a shading point, from its footprint, in the block's own
    // frame (an adaptive frame's band 0). False (nothing written) when the
    // option is off; with no footprint every set is in octave 0 without fade.
    bool screenOctaves(const ShadeInput& in, ScreenOctave* perSet) const;

    // Fig. 12: this Q-map's compositing block for its coverage P (in when
    // P >= 1, out when P <= 0, else P in + (1 - P) out): X' = O_1(Z, X),
    // Y' = O_2(X', Y) from the previous block's (X, Y), L and D.
    Channels composite(double P, double I, const Channels& previous, const Colour& L, const Colour& D) const {
        if (P >= 1.0) return in_->apply(I, previous, L, D);  // X' = O1(Z, X), Y' = O2(X', Y)
        if (P <= 0.0) return out_->apply(I, previous, L, D);
        const Channels pin = in_->apply(I, previous, L, D), pout = out_->apply(I, previous, L, D);
        return Channels{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
    }
    // Tone-true marks (QMapParams::tone, docs/qmap-reference.md section
    // 5.10): the in and out cases' results at this point give the in-share
    // S their target calls for (toneShare), I's band's widths are scaled by
    // the one factor that reaches S (Eq. 9 solved, after Eq. 10), and the
    // coverage P of those marks mixes the cases as composite() does.
    bool tone() const { return params_.tone.on; }
    Channels toneComposite(const ShadeInput& in, double I, const Channels& previous, const Colour& L,
                           const Colour& D) const;
    // The steps of toneComposite: the share for the cases' results Y'_in,
    // Y'_out (premultiplied), and G's coverage with the widths solved for S.
    double toneShare(double I, const Rgb& light, const Colour& yIn, const Colour& yOut) const;
    double toneCoverage(const ShadeInput& in, double I, double S) const;
    // The same, and the factor k it scaled I's band's widths by (AOVs, qmap/aov.h).
    double toneCoverage(const ShadeInput& in, double I, double S, double* widthScale) const;

    // True when the in and out cases composite alike, whatever the coverage
    // (e.g. photorealism): coverage() need not be computed.
    bool caseIndependent() const { return caseIndependent_; }
    // When the block for coverage P reads neither L, D nor the previous
    // block, its Y' (a constant case, or the mix of two): writes it to *y.
    bool constantResult(double P, Colour* y) const {
        const bool in1 = P >= 1.0, out1 = P <= 0.0;
        if (in1 && in_->constant()) return *y = in_->result().y, true;
        if (out1 && out_->constant()) return *y = out_->result().y, true;
        if (!in1 && !out1 && in_->constant() && out_->constant()) return *y = mix(in_->result().y, out_->result().y, P), true;
        return false;
    }

    // AOVs (qmap/aov.h): each slab set's d (Eq. 13) at the point, and the
    // gap and width in force there (Eq. 8-10, screen_gap's octave, times
    // widthScale: tone's factor k, 1 when not tone-true), into d, g, w (NaN
    // for absent sets, d NaN without an image of N); returns the band k of
    // Eq. 8 for I of the first slab set's gap (0 without a slab set).
    int aovSlabs(const ShadeInput& in, double I, double widthScale, double* d, double* g, double* w) const;

    // Memory held by the shared tables, in bytes (for reports).
    std::size_t tableBytes() const;

    // Stack::shade's paths (qmap/isa.h): inside(), coverage() (with `band`
    // in place of I's, when given), composite() and the frame's steps
    // compiled for the instruction set Isa, a tag type of libqmap's own
    // sources (src/shade_path.cpp defines and instantiates them; not for
    // callers).
    template <class Isa>
    bool insideOn(const Vec3& p, const Vec3& n, double I) const;
    template <class Isa>
    double coverageOn(const ShadeInput& in, double I, const detail::Band* band) const;
    template <class Isa>
    Channels compositeOn(double P, double I, const Channels& previous, const Colour& L, const Colour& D) const;
    template <class Isa>
    Vec3 toQMapSpaceOn(const Vec3& p) const;
    template <class Isa>
    Vec3 normalToQMapSpaceOn(const Vec3& n) const;

private:
    QMapParams params_;
    Mat4 qmapFromObject_{1.0};   // cached inverse of params_.objectFromQMap
    Mat3 normalToQMap_{1.0};     // cached transpose of its linear part
    // The slab sets through M (SlabSets::fold). Each set's d (Eq. 13) as a
    // function of the object-space point has gradient G_s = M^T m_s; with a
    // footprint it gives the extent along m_s, for every Q-map.
    detail::FoldedSlabs folded_;
    void cacheFrame();
    double coverage(const ShadeInput& in, double I, const detail::Band* band) const;  // band: in place of I's
    void toneBand(detail::Band& b, const Vec3& p, const Vec3& n, double I, double S) const;  // b for share S
    std::shared_ptr<const detail::Tables> tables_;  // precomputed, immutable, shared by copies
    // The in and out cases (K) inside tables_, and whether they composite
    // alike, read on every shading point (inline, so a Stack needs no call).
    const CompositeCase* in_ = nullptr;
    const CompositeCase* out_ = nullptr;
    bool caseIndependent_ = false;
};

// Intensity used by every adaptation: I = clamp(max(r, g, b), 0, 1).
inline double intensity(const Rgb& light) {
    const double gb = light.g < light.b ? light.b : light.g;  // std::max(r, std::max(g, b))
    const double m = light.r < gb ? gb : light.r;
    return detail::clamp01(m);  // clamp to [0, 1]; NaN -> 0
}

}  // namespace qmap
