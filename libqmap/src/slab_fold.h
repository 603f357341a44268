// G of a plain Q-map (no squiggle, no fracture) on the fast path: the slab
// sets folded into object space (SlabSets::fold), for QMap::inside and
// QMap::coverage, and one image of the general path, filtered. Both run the
// one slab kernel (slab_kernel.h). Inline, so that the whole shading point
// compiles into one function.
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/marks.h>
#include <qmap/slab_set.h>

#include "fastmath.h"
#include "footprint.h"
#include "slab_kernel.h"

namespace qmap::detail {
QMAP_ISA_BEGIN

// The filtered counterpart of Marks::classify(mask, sets.index(a, x, n,
// adjust)) for one image x of the general path (Q-map space, unit normal n):
// the probability sum_r b_r prod_s (c_s or 1 - c_s) that the mark is in, with
// c_s = filteredSlab() of set s over its footprint extent f_s (Eq. 14, sets
// independent; `mark` is the mark's Marks::polynomial). Each f_s is
// computed only when the bound reach |G_s| does not clear the set's slab
// edges, once per shading point: fs[s] < 0 until then (G_s of the fold).
// widthChange, when given, adds to each set's Eq. 10 factor
// (warpedWidthChange). `patterns` coverages of binary textures, when given,
// are the c of the sets after the slab sets.
QMAP_ALWAYS_INLINE double imageCoverage(const SlabSets& sets, const SlabSets::Adapted& a, const Vec3& x, const Vec3& n,
                            bool adjust, const Footprint& fp, double reach, const detail::FoldedSlabs& f, double* fs,
                            const double* mark, const double* widthChange, const double* patternCoverage = nullptr,
                            int patterns = 0) {
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int j = 0; j < patterns && sets.count() + j < SlabSets::kMaxSets; ++j) c[sets.count() + j] = patternCoverage[j];
    const int count = sets.count();
    SlabLanes l;
    const SetFrame frame = sets.frameAt(x, n, widthChange);
    const unsigned r = slabBits<SlabOut::Residues>(frame, a, slabWidths(frame, a, adjust), &l);  // Eq. 10-13
    filteredSets(count, a, l, r, nearEdges(count, a, l, reach, f), f, fp, fs, c);                 // Eq. 11, filtered
    return clamp01(Marks::evaluate(mark, c));                                                       // Eq. 14
}

// The filtered part of foldedCoverage (filteredSets): false (nothing
// written) when every set's footprint is cleared of its slab edges. Out of
// line: it keeps the binary path's registers.
QMAP_NOINLINE inline bool filteredFolded(int count, const SlabSets::Adapted& a, const detail::FoldedSlabs& f,
                                         const ShadeInput& footprint, unsigned r, const SlabLanes& l,
                                         const double* mark, double* P) {
    const Footprint fp(footprint);
    const unsigned near = nearEdges(count, a, l, fp.reach(), f);
    if (!near) return false;
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    filteredSets(count, a, l, r, near, f, fp, nullptr, c);
    *P = clamp01(Marks::evaluate(mark, c));  // Eq. 14 as imageCoverage evaluates it
    return true;
}

// The whole of G (Eq. 10-14) for the object-space point p with normal n
// through the fold f of `sets`, for the mark `mask` (and its
// Marks::polynomial `mark`): *P = 0 or 1, or, given a footprint (filter on,
// footprint->footprint > 0 and finite), the coverage imageCoverage gives.
// False (nothing written) when n is zero or its Q-map length leaves
// the normal range: take the general path, which handles those.
QMAP_ALWAYS_INLINE bool foldedCoverage(const SlabSets& sets, const SlabSets::Adapted& a, const detail::FoldedSlabs& f, const Vec3& p,
                           const Vec3& n, bool adjust, unsigned mask, const double* mark, const ShadeInput* footprint,
                           double* P) {
    FoldedFrame frame(f, p, n);  // Eq. 1, 4, 13
    SetValues w;                 // Eq. 10
    if (adjust) {
        if (!frame.valid()) return false;
        w = slabWidths<true>(frame, a);
    } else {
        w = slabWidths<false>(frame, a);
    }
    if (footprint) {
        SlabLanes l;
        const unsigned r = slabBits<SlabOut::Residues>(frame, a, w, &l);  // r of Eq. 14
        if (filteredFolded(sets.count(), a, f, *footprint, r, l, mark, P)) return true;
        // Every c_s is 0 or 1: the polynomial is the mark (Marks::polynomial).
        *P = Marks::classify(mask, r) ? 1.0 : 0.0;
        return true;
    }
    *P = Marks::classify(mask, slabBits(frame, a, w)) ? 1.0 : 0.0;
    return true;
}

QMAP_ISA_END
}  // namespace qmap::detail
