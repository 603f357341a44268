// G's general path (Eq. 1, 4, 5, 7, 10-14): M, R and N, then the slab sets
// (and binary textures) of each image, point-sampled (insideImages),
// filtered (coverageImages) or screen-stable (screenImages), in each path's
// namespace (src/isa_path.h). src/shade_path.cpp instantiates it for
// Q-maps whose frame is fixed, inlined in QMap::coverageOn and insideOn, and
// for those whose frame or fracture angle adapts to I (Adapts;
// docs/qmap-reference.md, section 5.1.1) in functions of their own, out of
// line, so that the fixed Q-maps' code is compiled as it would be without.
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/qmap.h>

#include "band_table.h"
#include "fastmath.h"
#include "footprint.h"
#include "screen.h"
#include "slab_fold.h"
#include "slab_kernel.h"
#include "squiggled.h"
#include "tables.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace qmap::detail {
QMAP_ISA_BEGIN

// The binary textures' bits of Eq. 14's r at the Q-map-space point x (after
// M, R, N): set slabs.count() + j is in where pattern j's value is below its
// threshold t_j(I) (times `scale`: Band::thresholdScale).
static unsigned patternBits(const Tables& t, const Vec3& x, double I, double scale, void* context) {
    unsigned r = 0;
    const int first = t.slabs.count();
    for (std::size_t j = 0; j < t.patterns.size(); ++j) {
        const PatternSlot& s = t.patterns[j];
        r |= static_cast<unsigned>(s.value(x, context) < s.threshold.at(I) * scale) << (first + static_cast<int>(j));
    }
    return r;
}

// The same, filtered (filter on): the fraction of the footprint where v < t,
// with v taken as linear across it. Its object-space gradient comes from
// forward differences one footprint W apart along `steps` unit directions
// (two tangents of the surface, or the object's three axes when there is no
// normal; the footprint's extent does not depend on the gradient's normal
// part), carried to the image x through M as `offsets` (as for the slabs,
// R's and N's own derivatives are left out); Footprint::extent gives v's
// spread f over the pixel. A pattern's values lie in [0, 1], so the spread
// is the interval [lo, hi] = [v - f/2, v + f/2] clipped to [0, 1], and the
// coverage is the fraction of it below t: clamp((t - lo) / (hi - lo), 0, 1),
// the box filter of the step for a small spread, and t itself (the mean of a
// uniform pattern) for one far larger than the pattern's range.
static void patternCoverages(const Tables& t, const Vec3& x, const Vec3* directions, const Vec3* offsets, int steps,
                      const Footprint& fp, double I, double scale, void* context, double* c) {
    for (std::size_t j = 0; j < t.patterns.size(); ++j) {
        const PatternSlot& s = t.patterns[j];
        const double threshold = s.threshold.at(I) * scale;
        const double v = s.value(x, context);
        Vec3 G(0.0);
        for (int k = 0; k < steps; ++k) G += directions[k] * ((s.value(x + offsets[k], context) - v) / fp.W);
        const double f = fp.extent(G.x, G.y, G.z);
        double cj = v < threshold ? 1.0 : 0.0;
        const double lo = std::fmax(v - 0.5 * f, 0.0), hi = std::fmin(v + 0.5 * f, 1.0);
        if (f > 0.0 && hi > lo) {  // (not for NaN, nor for a v outside [0, 1] by more than f/2)
            cj = clamp01((threshold - lo) / (hi - lo));
        }
        c[j] = cj;
    }
}

// Eq. 1: y = M p, or, where the Q-map's frame adapts to I (Adapts, section
// 5.1.1 of the reference), y = A^-1 M p with this band's A.
template <bool Adapts>
static QMAP_ALWAYS_INLINE Vec3 frameOf(const QMap& m, const Band& b, const Vec3& p) {
    const Vec3 y = m.toQMapSpaceOn<Isa>(p);
    if constexpr (Adapts) return b.frameAdapts ? b.framePoint * y : y;
    return y;
}

// Eq. 4: the normal's Q-map-space direction, carried by this band's A^T too
// where the frame adapts to I (Adapts).
template <bool Adapts>
static QMAP_ALWAYS_INLINE Vec3 normalFrameOf(const QMap& m, const Band& b, const Vec3& n) {
    const Vec3 ny = m.normalToQMapSpaceOn<Isa>(n);
    if constexpr (Adapts) return b.frameAdapts ? carriedNormal(b.frameNormal, ny) : ny;
    return ny;
}

// M, R and N of the general path (Eq. 1, 4, 5, 7) for y = frameOf(p) with
// normal n: the images of R(y) and, where Eq. 10 applies (adjust: width_adjust
// on, not all in, a normal), their normals and R's change of each set's width
// factor (widthChange, into change; null where R does not bend the slabs).
// Adapts: the normal is carried by this band's A^T too, and N is this band's
// fracture. Returns the number of images.
template <bool Adapts>
static QMAP_ALWAYS_INLINE int generalImages(const QMap& m, const Tables& t, const Band& b, const Vec3& y,
                                            const Vec3& n, bool allIn, bool& adjust, double* change,
                                            const double*& widthChange, Vec3* images, Vec3* normals) {
    Vec3 ny(0.0);
    adjust = t.widthAdjust && !allIn;  // all in: the normal is not needed
    if (adjust) {
        ny = normalFrameOf<Adapts>(m, b, n);                 // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    const Vec3 z = squiggled(t, b, y, ny, adjust, change, widthChange);  // Eq. 1, 5
    const Fracture& N = Adapts ? *b.fracture : t.fracture;               // at this band's angle
    return N.imagesOn<Isa>(z, ny, images, adjust ? normals : nullptr);   // Eq. 7
}

// G on the general path (Eq. 1, 4, 5, 7, 10-14): M, R and N, then the sets
// of each image; the band's early outs are taken. Patterns: the Q-map has
// binary textures (a separate instance, so that slabs alone run the code
// they ran before). Adapts: its frame or fracture adapts to I (instantiated
// in the adaptive functions only, adaptive_path.h; never with patterns,
// validate refuses them).
template <bool Patterns, bool Adapts>
static bool insideImages(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn,
                         double I, void* context) {
    bool adjust;
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count =
        generalImages<Adapts>(m, t, b, frameOf<Adapts>(m, b, p), n, allIn, adjust, change, widthChange, images, normals);
    if (count == 0) return false;      // blank region: out
    if (allIn) return true;            // every r is in
    for (int i = 0; i < count; ++i) {  // in if any image is in
        unsigned r = t.slabs.indexOn<Isa>(b.slabs, images[i], normals[i], adjust, widthChange);
        if constexpr (Patterns) r |= patternBits(t, images[i], I, b.thresholdScale, context);
        if (Marks::classify(b.mask, r)) return true;
    }
    return false;
}

// The sets folded through the frame, for the footprint: the Q-map's own
// (a FoldedSlabs), or what foldedOf(fold) computes for a band's A^-1 M
// (src/shade_path.cpp's BandFold), only once a point needs them.
inline const FoldedSlabs& foldedOf(const FoldedSlabs& folded) { return folded; }

// The same, filtered (detail::imageCoverage for each image), with the sets
// folded through the frame (fold, through foldedOf). Inlined in its one
// caller each; static, so that its lambda is local and inlined too.
template <bool Patterns, bool Adapts, class Fold>
static QMAP_ALWAYS_INLINE double coverageImages(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in,
                                                bool allIn, const Fold& fold, double I) {
    bool adjust;
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    static_assert(!(Patterns && Adapts), "the pattern offsets below are taken through M alone");
    const Vec3 y = frameOf<Adapts>(m, b, in.position);
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = generalImages<Adapts>(m, t, b, y, in.normal, allIn, adjust, change, widthChange, images, normals);
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    // Binary textures: the Q-map-space steps of one footprint along two
    // tangents of the surface (the three axes without a normal), for their
    // gradients (patternCoverages).
    Vec3 directions[3], offsets[3];
    int steps = 0;
    double pc[SlabSets::kMaxSets];
    const int patterns = Patterns ? static_cast<int>(t.patterns.size()) : 0;
    if constexpr (Patterns) {
        const Vec3& n = in.normal;
        const double nn = glm::dot(n, n);
        directions[0] = Vec3(1.0, 0.0, 0.0), directions[1] = Vec3(0.0, 1.0, 0.0), directions[2] = Vec3(0.0, 0.0, 1.0);
        steps = 3;
        if (nn > 1e-100 && nn < 1e100) {
            const Vec3 u = n / std::sqrt(nn);
            const Vec3 a = std::fabs(u.x) < 0.6 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);  // not along u
            directions[0] = glm::normalize(glm::cross(u, a));
            directions[1] = glm::cross(u, directions[0]);
            steps = 2;
        }
        for (int k = 0; k < steps; ++k) offsets[k] = m.toQMapSpaceOn<Isa>(in.position + directions[k] * in.footprint) - y;
    }
    const FoldedSlabs& folded = foldedOf(fold);
    const SlabSets::Adapted& a = b.slabs;
    const double* mark = b.markPolynomial;
    const Footprint fp(in);
    const double reach = fp.reach();
    double f[SlabSets::kMaxSets] = {-1.0, -1.0, -1.0};  // each set's extent, when needed
    auto image = [&](int i) {
        if constexpr (Patterns) {
            patternCoverages(t, images[i], directions, offsets, steps, fp, I, b.thresholdScale, in.context, pc);
            return imageCoverage(t.slabs, a, images[i], normals[i], adjust, fp, reach, folded, f, mark,
                                         widthChange, pc, patterns);
        }
        return imageCoverage(t.slabs, a, images[i], normals[i], adjust, fp, reach, folded, f, mark,
                                     widthChange);
    };
    if (count == 1) return image(0);
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) missed *= 1.0 - image(i);
    return 1.0 - missed;
}

// Screen-stable marks (qmap/screen.h): each set's octave from its
// footprint extent f_s = W |H_s| (screen_foreshortening off) or its
// tangential extent W |G_t| (on) (Footprint, G_s of the fold: R's and N's
// own derivatives are left out, as for the filter), its extent for the
// filter (0 with filter off: point tests) and, with foreshortening and the
// filter, its crowding for the frequency clamp.
// The reference gap is the set's own unadapted gap g0 (its slab_set gap, or
// the block's), so every band's gap keeps its ratio to it (Eq. 8). Adapts:
// the octave is taken through the band's frame without its scale
// (octaveFolded, R^T M), the extents through the whole frame (folded,
// A^-1 M), so that a scale band keeps its ratio too; otherwise the two are
// the same fold and octaveFolded is not read.
template <bool Adapts>
static void screenSets(const QMapParams& p, const SlabSets& sets, const FoldedSlabs& folded,
                       const FoldedSlabs& octaveFolded, const ShadeInput& in, ScreenOctave* octave, double* f,
                       bool phase = false) {
    const FoldedSlabs& o = *(Adapts ? &octaveFolded : &folded);
    const int count = sets.count();
    const double W = in.footprint;
    const bool footprint = W > 0.0 && std::isfinite(W);
    const double target = p.screenGap * p.imageWidth;  // T, pixels
    for (int s = 0; s < count; ++s) {
        f[s] = 0.0;
        octave[s] = ScreenOctave{};
    }
    if (!footprint) return;  // octave 0, no fade: the object-space marks
    const Footprint fp(in);
    // The octave follows the whole pixel (a supersample's cone is a share of it).
    const double P = in.pixelFootprint;
    const double pixel = P > 0.0 && std::isfinite(P) ? target * (P / W) : target;
    for (int s = 0; s < count; ++s) {
        const double gx = folded.gradientX[s], gy = folded.gradientY[s], gz = folded.gradientZ[s];
        const double ox = o.gradientX[s], oy = o.gradientY[s], oz = o.gradientZ[s];
        const double extent = fp.extent(gx, gy, gz);
        const double g0 = sets[s].gap.value();
        if (p.screenForeshortening) {
            const double tangential = fp.tangentialExtent(ox, oy, oz);
            octave[s] = octaveOf(2.0 * pixel * tangential / g0, phase);  // 2 T f_t / g0
            if (p.filter && extent > 0.0) octave[s].crowding = target * tangential / (g0 * extent);  // q / g_s
        } else {
            const double octaveExtent = Adapts ? fp.extent(ox, oy, oz) : extent;
            octave[s] = octaveOf(2.0 * pixel * octaveExtent / g0, phase);  // 2 T f / g0
        }
        f[s] = p.filter ? extent : 0.0;
    }
}

// G with screen-stable marks (Eq. 1, 4, 5, 7, 10-14): M, R and N as on the
// general path, then each image's sets in their octaves, combined by the
// mark's polynomial (the sets independent, as filter on does; with filter
// off every c_s is 0 or 1 and the polynomial is the mark itself). fold and
// octaveFold: the sets folded through the frame, and through it without its
// scale (foldedOf; the same for a fixed frame).
template <bool Adapts, class Fold>
static QMAP_ALWAYS_INLINE double screenImages(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in,
                                              bool allIn, const Fold& fold, const Fold& octaveFold) {
    bool adjust;
    double change[SlabSets::kMaxSets];
    const double* widthChange;  // Eq. 10 through R
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = generalImages<Adapts>(m, t, b, frameOf<Adapts>(m, b, in.position), in.normal, allIn, adjust,
                                            change, widthChange, images, normals);
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    const int sets = t.slabs.count();
    ScreenOctave octave[SlabSets::kMaxSets];
    double f[SlabSets::kMaxSets];
    screenSets<Adapts>(m.params(), t.slabs, foldedOf(fold), foldedOf(octaveFold), in, octave, f);
    const SlabSets::Adapted& a = b.slabs;
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) {
        const Vec3& x = images[i];
        const Vec3& n = normals[i];
        SlabLanes l;
        const SetFrame frame = t.slabs.frameAt(x, n, widthChange);
        slabBits<SlabOut::Distances>(frame, a, slabWidths(frame, a, adjust), &l);  // Eq. 10, 13
        double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
        for (int s = 0; s < sets; ++s) c[s] = screenSlab(l.d[s], a.g[s], l.w[s], octave[s], f[s]);  // Eq. 11, 12 in the octave
        const double P = clamp01(Marks::evaluate(b.markPolynomial, c));  // Eq. 14
        missed *= 1.0 - P;
    }
    return 1.0 - missed;
}

QMAP_ISA_END
}  // namespace qmap::detail
