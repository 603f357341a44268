// G of a plain Q-map (no squiggle, no fracture) on the fast path: the slab
// sets folded into object space (SlabSets::fold), for QMap::inside and
// QMap::coverage, and the box-filtered slab train (also slabCoverage's).
// Inline, so that the whole shading point compiles into one function.
#pragma once

#include <qmap/marks.h>
#include <qmap/slab_set.h>

#include "fastmath.h"
#include "footprint.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace qmap::detail {

// The box filter of one slab train over an interval of length f, for a point
// whose Eq. 12 residue is e in [0, g) and whose slabs have half-width hw.
// With t = e + hw the slabs are the intervals [k g, k g + w), w = 2 hw, and
// the train's integral over [0, t], t >= 0, is floor(t/g) w + min(t mod g, w).
// Below 1e-9 g the footprint is a point: the Eq. 11 test itself.
QMAP_ALWAYS_INLINE double filteredSlabInline(double e, double g, double invG, double hw, double f) {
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
    const double c = inside / f;
    return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
}
// The same, where the compiler chooses whether to inline it (filteredFolded
// always inlines it: there the call cost 22 instructions a point).
inline double filteredSlab(double e, double g, double invG, double hw, double f) {
    return filteredSlabInline(e, g, invG, hw, f);
}

// The filtered counterpart of Marks::classify(mask, sets.index(a, x, n,
// adjust)) for one image x of the general path (Q-map space, unit normal n):
// the probability sum_r b_r prod_s (c_s or 1 - c_s) that the mark is in, with
// c_s = filteredSlab() of set s over its footprint extent f_s (Eq. 14, sets
// independent; `mark` is the mark's Marks::polynomial). Each f_s is
// computed only when the bound reach |G_s| does not clear the set's slab
// edges, once per shading point: fs[s] < 0 until then (G_s = f.gradientX[s], ...,
// of the fold). widthChange, when given, adds to each set's Eq. 10 factor
// (warpedWidthChange). `patterns` coverages of binary textures, when given,
// are the c of the sets after the slab sets.
inline double imageCoverage(const SlabSets& sets, const SlabSets::Adapted& a, const Vec3& x, const Vec3& n,
                            bool adjust, const Footprint& fp, double reach, const detail::FoldedSlabs& f, double* fs,
                            const double* mark, const double* widthChange, const double* patternCoverage = nullptr,
                            int patterns = 0) {
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int j = 0; j < patterns && sets.count() + j < SlabSets::kMaxSets; ++j) c[sets.count() + j] = patternCoverage[j];
    for (int s = 0; s < sets.count(); ++s) {
        const SlabSet& set = sets[s];
        const Vec3& m = set.normal;
        double hw = 0.5 * a.w[s];
        if (adjust) {
            const double cosine = n.x * m.x + n.y * m.y + n.z * m.z;  // n . m
            double sine = std::sqrt(positive(1.0 - cosine * cosine));  // |n x m|
            if (widthChange) sine = positive(sine + widthChange[s]);   // through R
            hw = 0.5 * (a.w[s] * sine);                                // Eq. 10
        }
        const double d = (x.x * m.x + x.y * m.y + x.z * m.z) - set.originDotNormal;  // Eq. 13
        const double g = a.g[s];
        const double e = d - g * fastFloor(d * a.invG[s]);  // Eq. 12
        const double half = reach * f.gradientLength[s];          // >= f_s / 2
        if (half < std::fabs(e - hw) && half < std::fabs(e - (g - hw))) {
            c[s] = ((e < hw) | (e > g - hw)) ? 1.0 : 0.0;  // Eq. 11: filteredSlab's quick exit
        } else {
            if (fs[s] < 0.0) fs[s] = fp.extent(f.gradientX[s], f.gradientY[s], f.gradientZ[s]);
            c[s] = filteredSlab(e, g, a.invG[s], hw, fs[s]);  // Eq. 11, filtered
        }
    }
    const double p = Marks::evaluate(mark, c);  // Eq. 14
    return p > 0.0 ? (p < 1.0 ? p : 1.0) : 0.0;
}

// The filtered part of foldedCoverage, from each set's Eq. 12 residue e_s
// and half width: filteredSlab() of each set, but the exact footprint f_s
// only for the sets whose footprint may reach a slab edge: bit s of `near`
// unless the bound reach |G_s| >= f_s / 2 clears both edges (at hw and g - hw
// in residue space), as filteredSlab's own quick exit would with f_s; a
// cleared set keeps its point test (bit s of r). False (nothing written) when
// every set is cleared. Out of line: it keeps the binary path's registers.
QMAP_NOINLINE inline bool filteredFolded(int count, const SlabSets::Adapted& a, const detail::FoldedSlabs& f,
                                         const ShadeInput& footprint, unsigned r, const double* e,
                                         const double* halfW, const double* mark, double* P) {
    constexpr int kMaxSets = SlabSets::kMaxSets;
    const Footprint fp(footprint);
    const double reach = fp.reach();
    auto cleared = [](auto e, auto g, auto hw, auto half) {  // filteredSlab's quick exit, with half >= f / 2
        return laneBits(half < absLanes(e - hw)) & laneBits(half < absLanes(e - (g - hw)));
    };
#if defined(__GNUC__) && defined(__AVX2__)  // the AVX2 copy: the three sets as lanes (lane 3 idle)
    unsigned near = ~cleared(lanes012(e), lanes012(a.g), lanes012(halfW), reach * lanes012(f.gradientLength));
#elif defined(__GNUC__)
    unsigned near = ~(cleared(lanes01(e), lanes01(a.g), lanes01(halfW), reach * lanes01(f.gradientLength)) |
                      cleared(e[2], a.g[2], halfW[2], reach * f.gradientLength[2]) << 2);
#else
    unsigned near = 0;
    for (int s = 0; s < kMaxSets; ++s) near |= (cleared(e[s], a.g[s], halfW[s], reach * f.gradientLength[s]) ^ 1u) << s;
#endif
    near &= (1u << count) - 1u;
    if (!near) return false;
    double c[kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int s = 0; s < count; ++s) {
        c[s] = (near >> s) & 1u ? filteredSlabInline(e[s], a.g[s], a.invG[s], halfW[s],
                                               fp.extent(f.gradientX[s], f.gradientY[s], f.gradientZ[s]))  // Eq. 11, filtered
                                : static_cast<double>((r >> s) & 1u);
    }
    const double v = Marks::evaluate(mark, c);  // Eq. 14 as imageCoverage evaluates it
    *P = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
    return true;
}

#if defined(__GNUC__)
// |n_q|^2 = glm::dot(n, Q n) for the fold's normal metric Q, with (Q n).x
// and .y as lanes (glm's order of operations).
inline double normalLength2(const Mat3& Q, const Vec3& n) {
    const Double2 qxy = lanes01(&Q[0][0]) * n.x + lanes01(&Q[1][0]) * n.y + lanes01(&Q[2][0]) * n.z;
    const double qz = Q[0][2] * n.x + Q[1][2] * n.y + Q[2][2] * n.z;
    const Double2 t = lanes01(&n.x) * qxy;
    return t[0] + t[1] + n.z * qz;
}
#endif

// The whole of G (Eq. 10-14) for the object-space point p with normal n
// through the fold f of `sets`, for the mark `mask` (and its
// Marks::polynomial `mark`): *P = 0 or 1, or, given a footprint (filter on,
// footprint->footprint > 0 and finite), the coverage imageCoverage gives.
// False (nothing written) when n is zero or its Q-map length leaves
// the normal range: take the general path, which handles those.
inline bool foldedCoverage(const SlabSets& sets, const SlabSets::Adapted& a, const detail::FoldedSlabs& f, const Vec3& p,
                           const Vec3& n, bool adjust, unsigned mask, const double* mark, const ShadeInput* footprint,
                           double* P) {
    constexpr int kMaxSets = SlabSets::kMaxSets;
    const int count = sets.count();
    // Eq. 10-14 per set, each step written once for a lane type (double, or
    // Double2 for two sets at a time): every lane does the same IEEE
    // operations in the same order.
    auto cosine = [&](auto nx, auto ny, auto nz) { return n.x * nx + n.y * ny + n.z * nz; };  // n_q . m |n_q|
    auto halfWidth = [](auto c, auto w, double inv) {  // Eq. 10, inv = 1 / |n_q|^2
        return 0.5 * (w * sqrtLanes(positive(1.0 - c * c * inv)));
    };
    auto distance = [&](auto gx, auto gy, auto gz, auto k) { return p.x * gx + p.y * gy + p.z * gz + k; };  // Eq. 1, 13
    auto residue = [](auto d, auto g, auto invG) { return d - g * fastFloor(d * invG); };  // Eq. 12
    auto in = [](auto e, auto g, auto hw) { return laneBits(e < hw) | laneBits(e > g - hw); };  // Eq. 11
    // r of Eq. 14. An unused set (no normal: d = 0 or NaN; g = 1, w = 0) is
    // never in: e = 0 or NaN, neither below 0 nor above 1.
    unsigned r = 0;
#if defined(__GNUC__) && defined(__AVX2__)
    // The AVX2 copy: the three sets as lanes 0 to 2 of a Double4 (lane 3
    // idle, its bit dropped).
    Double4 hw;
    if (adjust) {
        const double nq2 = normalLength2(f.normalMetric, n);  // |n_q|^2
        if (!(nq2 > 1e-280 && nq2 < 1e280)) return false;
        hw = halfWidth(cosine(lanes012(f.objectNormalX), lanes012(f.objectNormalY), lanes012(f.objectNormalZ)), lanes012(a.w), 1.0 / nq2);
    } else {
        hw = 0.5 * lanes012(a.w);
    }
    const Double4 g = lanes012(a.g);
    const Double4 e4 = residue(distance(lanes012(f.gradientX), lanes012(f.gradientY), lanes012(f.gradientZ), lanes012(f.offset)), g, lanes012(a.invG));
    r = in(e4, g, hw) & 7u;
#elif defined(__GNUC__)
    // Sets 0 and 1 as the two lanes of a Double2, set 2 alone.
    Double2 hw01;
    double hw2;
    if (adjust) {
        const double nq2 = normalLength2(f.normalMetric, n);  // |n_q|^2
        if (!(nq2 > 1e-280 && nq2 < 1e280)) return false;
        const double inv = 1.0 / nq2;
        hw01 = halfWidth(cosine(lanes01(f.objectNormalX), lanes01(f.objectNormalY), lanes01(f.objectNormalZ)), lanes01(a.w), inv);
        hw2 = halfWidth(cosine(f.objectNormalX[2], f.objectNormalY[2], f.objectNormalZ[2]), a.w[2], inv);
    } else {
        hw01 = 0.5 * lanes01(a.w);
        hw2 = 0.5 * a.w[2];
    }
    const Double2 g01 = lanes01(a.g);
    const Double2 e01 = residue(distance(lanes01(f.gradientX), lanes01(f.gradientY), lanes01(f.gradientZ), lanes01(f.offset)), g01, lanes01(a.invG));
    const double e2 = residue(distance(f.gradientX[2], f.gradientY[2], f.gradientZ[2], f.offset[2]), a.g[2], a.invG[2]);
    r = in(e01, g01, hw01) | in(e2, a.g[2], hw2) << 2;
#else
    double halfW[kMaxSets], e[kMaxSets];
    if (adjust) {
        const double nq2 = glm::dot(n, f.normalMetric * n);  // |n_q|^2
        if (!(nq2 > 1e-280 && nq2 < 1e280)) return false;
        const double inv = 1.0 / nq2;
        for (int s = 0; s < kMaxSets; ++s) halfW[s] = halfWidth(cosine(f.objectNormalX[s], f.objectNormalY[s], f.objectNormalZ[s]), a.w[s], inv);
    } else {
        for (int s = 0; s < kMaxSets; ++s) halfW[s] = 0.5 * a.w[s];
    }
    for (int s = 0; s < kMaxSets; ++s) {
        e[s] = residue(distance(f.gradientX[s], f.gradientY[s], f.gradientZ[s], f.offset[s]), a.g[s], a.invG[s]);
        r |= in(e[s], a.g[s], halfW[s]) << s;
    }
#endif
    if (footprint) {
#if defined(__GNUC__) && defined(__AVX2__)
        const double halfW[kMaxSets] = {hw[0], hw[1], hw[2]}, e[kMaxSets] = {e4[0], e4[1], e4[2]};
#elif defined(__GNUC__)
        const double halfW[kMaxSets] = {hw01[0], hw01[1], hw2}, e[kMaxSets] = {e01[0], e01[1], e2};
#endif
        if (filteredFolded(count, a, f, *footprint, r, e, halfW, mark, P)) return true;
        // Every c_s is 0 or 1: the polynomial is the mark (Marks::polynomial).
    }
    *P = Marks::classify(mask, r) ? 1.0 : 0.0;
    return true;
}

}  // namespace qmap::detail
