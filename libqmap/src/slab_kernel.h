// G's slab sets at one point (Eq. 10-13), written once over a lane type V:
// double (one set), Double2 (sets 0 and 1) or Double4 (sets 0 to 2, lane 3
// idle). Every lane does the scalar code's IEEE operations in the same
// order, so every route gives the same bits: the plain Q-maps' folded sets,
// the general and adaptive paths' images, screen_gap's octaves, and the
// public inSlab, slabCoverage and adjustedWidth.
//
// A frame stage feeds the kernel each set's Eq. 13 distance d_s and Eq. 10
// factor |n x m_s| as lanes: SetFrame for a point in Q-map space (the
// general path, after M, R and N), FoldedFrame for an object-space point
// through the sets folded into object space (detail::FoldedSlabs).
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/detail/clamp.h>
#include <qmap/detail/folded_slabs.h>
#include <qmap/marks.h>
#include <qmap/slab_set.h>

#include "fastmath.h"
#include "footprint.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <tuple>

namespace qmap {
namespace detail {
QMAP_ISA_BEGIN

// ---- lanes of the per-set arrays ------------------------------------------

template <class V>
V setLanes(const double* x, int first);
template <>
inline double setLanes<double>(const double* x, int first) { return x[first]; }
inline void storeLanes(double v, double* x, int first) { x[first] = v; }
#if defined(__GNUC__)
template <>
inline Double2 setLanes<Double2>(const double* x, int first) { return Double2{x[first], x[first + 1]}; }
inline void storeLanes(Double2 v, double* x, int first) { x[first] = v[0], x[first + 1] = v[1]; }
#endif
#if defined(__GNUC__) && defined(__AVX2__)
template <>
inline Double4 setLanes<Double4>(const double* x, int) { return lanes012(x); }
inline void storeLanes(Double4 v, double* x, int) { x[0] = v[0], x[1] = v[1], x[2] = v[2]; }
#endif

// The packs of lanes that cover the three sets on this build: four lanes
// where it has AVX2 (lane 3 idle), else two and one, else one at a time.
// Pack<V, K, First>: pack K, of type V, holding sets First on; bits: the
// mask of its lanes' bits that are sets (an idle lane's bit dropped).
template <class V, int K, int First, unsigned Bits = 0>
struct Pack {
    using Lanes = V;
    static constexpr int index = K, first = First;
    static constexpr unsigned bits = Bits;  // 0: every lane is a set
};
#if defined(__GNUC__) && defined(__AVX2__)
using SetPackTypes = std::tuple<Double4>;
#elif defined(__GNUC__)
using SetPackTypes = std::tuple<Double2, double>;
#else
using SetPackTypes = std::tuple<double, double, double>;
#endif

// f(Pack<...>{}) for each pack in turn.
template <class F>
QMAP_ALWAYS_INLINE void forSetPacks(F&& f) {
#if defined(__GNUC__) && defined(__AVX2__)
    f(Pack<Double4, 0, 0, 7u>{});
#elif defined(__GNUC__)
    f(Pack<Double2, 0, 0>{});
    f(Pack<double, 1, 2>{});
#else
    f(Pack<double, 0, 0>{});
    f(Pack<double, 1, 1>{});
    f(Pack<double, 2, 2>{});
#endif
}

// One value per set, held as the build's packs (in registers, where the
// compiler can).
struct SetValues {
    SetPackTypes packs;
    template <class P>
    typename P::Lanes& at(P) { return std::get<P::index>(packs); }
    template <class P>
    const typename P::Lanes& at(P) const { return std::get<P::index>(packs); }
};

// ---- Eq. 10-13 for one set (or a pack of sets) -----------------------------

// Eq. 10's factor |n x m| = sqrt(1 - (n . m)^2) for unit n and m, from the
// cosine c = n . m; for a normal n of any length, inv = 1 / |n|^2.
template <class V>
QMAP_ALWAYS_INLINE V slabSine(V c) { return sqrtLanes(positive(1.0 - c * c)); }
template <class V>
QMAP_ALWAYS_INLINE V slabSine(V c, double inv) { return sqrtLanes(positive(1.0 - c * c * inv)); }
// The factor through R: |((I + J_R)^T m) x n| = |n x m| + change (change:
// warpedWidthChange), held at 0.
template <class V>
QMAP_ALWAYS_INLINE V bentSine(V sine, V change) { return positive(sine + change); }
// Eq. 12: e = d - g floor(d / g), with 1/g given.
template <class V>
QMAP_ALWAYS_INLINE V slabResidue(V d, V g, V invG) { return d - g * fastFloor(d * invG); }
// Eq. 11 (centred slabs): in iff e < w/2 or e > g - w/2, hw = w/2; lane k is bit k.
template <class V>
QMAP_ALWAYS_INLINE unsigned slabInBits(V e, V g, V hw) { return laneBits(e < hw) | laneBits(e > g - hw); }

// ---- frame stages ------------------------------------------------------------

// Eq. 4: a normal carried by a 3x3 map and normalised; a zero or non-finite
// normal gives zero (no Eq. 10). One so short or long that |m|^2 leaves the
// normal double range takes the scaled path (1 / sqrt(len2) would be Inf or
// 0 there).
inline Vec3 carriedNormal(const Mat3& map, const Vec3& n) {
    const Vec3 m = map * n;
    const double len2 = glm::dot(m, m);
    if (len2 > 1e-280 && len2 < 1e280) return m * (1.0 / std::sqrt(len2));
    if (m.x == 0.0 && m.y == 0.0 && m.z == 0.0) return m;
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) return Vec3(0.0);
    return unitNormal(m);  // |m|^2 under- or overflowed
}

// Set s's gradient G_s = L^T m_s (Eq. 1, 13 through the linear map L of the
// frame) and its length, into the fold f.
inline void foldGradient(FoldedSlabs& f, int s, const Mat3& L, const Vec3& m) {
    const Vec3 G = glm::transpose(L) * m;
    f.gradientX[s] = G.x, f.gradientY[s] = G.y, f.gradientZ[s] = G.z;
    const double length = std::sqrt(glm::dot(G, G));
    f.gradientLength[s] = length > 1e-50 && length < 1e50 ? length : HUGE_VAL;
}

// A point x in Q-map space with unit normal n (after M, R and N): d_s = x .
// m_s - q_s . m_s (Eq. 13) and |n x m_s|, plus R's change where R bends the
// slabs (change: null, or one per set). The sets' normals as structure of
// arrays (zero for unused sets). A type of qmap::detail, declared by
// qmap/slab_set.h, for every path (its members inline, for each lane type).
QMAP_ISA_END
struct SetFrame {
    const Vec3& x;
    const Vec3& n;
    const double *mx, *my, *mz, *originDotNormal, *change;

    template <class V>
    QMAP_ALWAYS_INLINE V distance(int first) const {
        return (x.x * setLanes<V>(mx, first) + x.y * setLanes<V>(my, first) + x.z * setLanes<V>(mz, first)) -
               setLanes<V>(originDotNormal, first);
    }
    template <class V>
    QMAP_ALWAYS_INLINE V sine(int first) const {
        const V s = slabSine(n.x * setLanes<V>(mx, first) + n.y * setLanes<V>(my, first) + n.z * setLanes<V>(mz, first));
        return change ? bentSine(s, setLanes<V>(change, first)) : s;
    }
};

}  // namespace detail

inline detail::SetFrame SlabSets::frameAt(const Vec3& x, const Vec3& n, const double* widthChange) const {
    return detail::SetFrame{x, n, normalX_, normalY_, normalZ_, originDotNormal_, widthChange};
}

namespace detail {
QMAP_ISA_BEGIN

// An object-space point p with normal n through the sets folded into object
// space (Eq. 1, 4, 13): d_s = p . G_s + offset_s, and Eq. 10's cosine
// n_q . m_s / |n_q| from n . N_s and inv = 1 / |n_q|^2 (valid() first: false
// where |n_q|^2 leaves the normal range, and the general path takes it).
struct FoldedFrame {
    const FoldedSlabs& f;
    const Vec3& p;
    const Vec3& n;
    double inv = 0.0;

    FoldedFrame(const FoldedSlabs& fold, const Vec3& point, const Vec3& normal) : f(fold), p(point), n(normal) {}
    // |n_q|^2 = n . (Q n) for the fold's normal metric Q, in glm's order.
    bool valid() {
#if defined(__GNUC__)
        const Mat3& Q = f.normalMetric;  // (Q n).x and .y as lanes
        const Double2 qxy = lanes01(&Q[0][0]) * n.x + lanes01(&Q[1][0]) * n.y + lanes01(&Q[2][0]) * n.z;
        const double qz = Q[0][2] * n.x + Q[1][2] * n.y + Q[2][2] * n.z;
        const Double2 t = lanes01(&n.x) * qxy;
        const double nq2 = t[0] + t[1] + n.z * qz;
#else
        const double nq2 = glm::dot(n, f.normalMetric * n);
#endif
        if (!(nq2 > 1e-280 && nq2 < 1e280)) return false;
        inv = 1.0 / nq2;
        return true;
    }
    template <class V>
    QMAP_ALWAYS_INLINE V distance(int first) const {
        return p.x * setLanes<V>(f.gradientX, first) + p.y * setLanes<V>(f.gradientY, first) +
               p.z * setLanes<V>(f.gradientZ, first) + setLanes<V>(f.offset, first);
    }
    template <class V>
    QMAP_ALWAYS_INLINE V sine(int first) const {
        return slabSine(n.x * setLanes<V>(f.objectNormalX, first) + n.y * setLanes<V>(f.objectNormalY, first) +
                            n.z * setLanes<V>(f.objectNormalZ, first),
                        inv);
    }
};

// ---- the kernel ----------------------------------------------------------------

// Each set's Eq. 12 residue and Eq. 10 half width (point tests and the
// filter), or its Eq. 13 distance and Eq. 10 width (screen_gap, whose
// residue is taken at the octave's gap).
struct SlabLanes {
    double e[SlabSets::kMaxSets], hw[SlabSets::kMaxSets];  // Residues
    double d[SlabSets::kMaxSets], w[SlabSets::kMaxSets];   // Distances
};
enum class SlabOut { Bits, Residues, Distances };

// Eq. 10 for every set of the band `a` at the point the frame gives: each
// set's width on the surface, w |n x m| (Adjust: width_adjust on and a
// normal), or w itself.
template <bool Adjust, class Frame>
QMAP_ALWAYS_INLINE SetValues slabWidths(const Frame& frame, const SlabSets::Adapted& a) {
    SetValues w;
    forSetPacks([&](auto pack) QMAP_LAMBDA_INLINE {
        using V = typename decltype(pack)::Lanes;
        w.at(pack) = setLanes<V>(a.w, pack.first);
        if constexpr (Adjust) w.at(pack) = w.at(pack) * frame.template sine<V>(pack.first);
    });
    return w;
}
template <class Frame>
QMAP_ALWAYS_INLINE SetValues slabWidths(const Frame& frame, const SlabSets::Adapted& a, bool adjust) {
    return adjust ? slabWidths<true>(frame, a) : slabWidths<false>(frame, a);
}

// Eq. 11-13 for every set of the band `a` at the point the frame gives,
// with the widths w (slabWidths): r's bits (Eq. 11, 14; an unused set,
// with no normal, g = 1 and w = 0, is never in: e = 0 or NaN, neither below
// 0 nor above 1) and, as Out asks, the sets' residues and half widths or
// their distances and widths.
template <SlabOut Out = SlabOut::Bits, class Frame>
QMAP_ALWAYS_INLINE unsigned slabBits(const Frame& frame, const SlabSets::Adapted& a, const SetValues& w,
                                     SlabLanes* out = nullptr) {
    unsigned r = 0;
    forSetPacks([&](auto pack) QMAP_LAMBDA_INLINE {
        using V = typename decltype(pack)::Lanes;
        constexpr int first = decltype(pack)::first;
        const V d = frame.template distance<V>(first);  // Eq. 13
        if constexpr (Out == SlabOut::Distances) {
            storeLanes(d, out->d, first), storeLanes(w.at(pack), out->w, first);
        } else {
            const V hw = 0.5 * w.at(pack);
            const V g = setLanes<V>(a.g, first);
            const V e = slabResidue(d, g, setLanes<V>(a.invG, first));  // Eq. 12
            unsigned in = slabInBits(e, g, hw);                          // Eq. 11
            if constexpr (decltype(pack)::bits != 0) in &= decltype(pack)::bits;
            r |= in << first;
            if constexpr (Out == SlabOut::Residues) storeLanes(e, out->e, first), storeLanes(hw, out->hw, first);
        }
    });
    return r;
}

// The box filter of one slab train over an interval of length f, for a point
// whose Eq. 12 residue is e in [0, g) and whose slabs have half-width hw.
// With t = e + hw the slabs are the intervals [k g, k g + w), w = 2 hw, and
// the train's integral over [0, t], t >= 0, is floor(t/g) w + min(t mod g, w).
// Below 1e-9 g the footprint is a point: the Eq. 11 test itself.
QMAP_ALWAYS_INLINE double filteredSlab(double e, double g, double invG, double hw, double f) {
    const double in = ((e < hw) | (e > g - hw)) ? 1.0 : 0.0;  // Eq. 11
    // A point, or a footprint that reaches no slab edge (at hw and g - hw in
    // residue space; the others are farther): the point test is the integral.
    const double half = 0.5 * f;
    if (!(f > 1e-9 * g) || (half < std::fabs(e - hw) && half < std::fabs(e - (g - hw)))) return in;
    const double w = 2.0 * hw;
    if (!(w < g)) return 1.0;  // the slabs touch: all in
    if (!(f < 1e15 * g)) return w * invG;  // the train's mean
    const double t0 = e + hw - 0.5 * f;
    const double lo = t0 - g * fastFloor(t0 * invG);  // start, in [0, g]
    const double hi = lo + f;
    const double k = fastFloor(hi * invG);
    const double inside = k * w + minNum(hi - k * g, w) - minNum(lo, w);
    return clamp01(inside / f);
}

// The sets of the first `count` whose footprint may reach a slab edge: bit
// s unless the bound reach |G_s| >= f_s / 2 clears both edges (at hw and
// g - hw in residue space), as filteredSlab's own quick exit would with f_s.
QMAP_ALWAYS_INLINE unsigned nearEdges(int count, const SlabSets::Adapted& a, const SlabLanes& l, double reach,
                                      const FoldedSlabs& f) {
    unsigned cleared = 0;
    forSetPacks([&](auto pack) QMAP_LAMBDA_INLINE {
        using V = typename decltype(pack)::Lanes;
        constexpr int first = decltype(pack)::first;
        const V e = setLanes<V>(l.e, first), g = setLanes<V>(a.g, first), hw = setLanes<V>(l.hw, first);
        const V half = reach * setLanes<V>(f.gradientLength, first);
        cleared |= (laneBits(half < absLanes(e - hw)) & laneBits(half < absLanes(e - (g - hw)))) << first;
    });
    return ~cleared & ((1u << count) - 1u);
}

// Each of the first `count` sets' coverage c_s over the footprint (filter
// on): filteredSlab with its extent f_s = fp.extent(G_s) where it is near a
// slab edge (`near`), else its point test (bit s of r). extents: each set's
// f_s once computed, < 0 until then (kept across a fracture's images), or
// null.
QMAP_ALWAYS_INLINE void filteredSets(int count, const SlabSets::Adapted& a, const SlabLanes& l, unsigned r,
                                     unsigned near, const FoldedSlabs& f, const Footprint& fp, double* extents,
                                     double* c) {
    for (int s = 0; s < count; ++s) {
        if (!((near >> s) & 1u)) {
            c[s] = static_cast<double>((r >> s) & 1u);
            continue;
        }
        double extent = extents ? extents[s] : -1.0;
        if (extent < 0.0) {
            extent = fp.extent(f.gradientX[s], f.gradientY[s], f.gradientZ[s]);
            if (extents) extents[s] = extent;
        }
        c[s] = filteredSlab(l.e[s], a.g[s], a.invG[s], l.hw[s], extent);  // Eq. 11, filtered
    }
}

QMAP_ISA_END
}  // namespace detail
}  // namespace qmap
