// Everything of G and R that depends on the intensity I only through its
// bands (Eq. 8, 9, 14), tabulated per interval of I between consecutive band
// edges of all a Q-map's tables (marks, every set's gap and width, amplitude,
// wavelength): a shading point looks its interval up once instead of adapting
// six to eight tables.
#pragma once

#include <qmap/detail/clamp.h>
#include <qmap/fracture.h>
#include <qmap/marks.h>
#include <qmap/params.h>
#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace qmap::detail {

// One interval's values. Plain data: a scratch Band costs nothing to declare.
struct Band {
    unsigned mask;                                   // the entry of H (Eq. 14)
    double markPolynomial[Marks::kPolynomialTerms];  // the same, for coverages (filter on)
    SlabSets::Adapted slabs;                         // g, 1/g, w per set (Eq. 8, 9)
    double amplitude, wavelength;                    // a, lambda (Eq. 5)
    const Fracture* fracture;                        // N at this band's angle (Eq. 7)
    bool frameAdapts;                                // A is not the identity here: the three below are set
    Mat3 framePoint;                                 // A^-1: y -> A^-1 y (FrameAdaptation)
    Mat3 frameNormal;                                // A^T, its inverse transpose (normals; A for the footprint)
    Mat3 frameRotation;                              // R^T: A^-1 without its scale (screen_gap's octaves)
    double thresholdScale;                           // the binary textures' thresholds times this (tone-true marks; else 1)
};

// What adapts beside G and R: the adaptive part A of M (FrameAdaptation) and
// the fracture's angle. A costs no table: it is two 3x3 matrices per band
// of the band table (or of the scratch band). Each angle band has its own
// Fracture (equal angles share their tables, fracture.h).
struct Adaptations {
    FrameAdaptation frame;
    bool frameAdapts = false;
    const Fracture* fracture = nullptr;  // the block's N: at every I when `fractures` is empty
    std::vector<Fracture> fractures;     // N per band of angleBands
    double angleBands = 0.0;

    Adaptations() = default;
    Adaptations(const QMapParams& p, const Fracture& fixed);
    void fill(Band& b, double I) const;  // fracture, frameAdapts and, when it adapts, the frame
    std::size_t bytes() const;           // the per-band fractures' tables (the fixed one's not counted)
};

// The band of I computed from the tables themselves.
Band bandAt(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks, const Adaptations& adapt, double I);

// The edges are exact: edge e of a table of n values is the smallest double x
// with (size_t)(n * x) >= e, so an interval gives the very value the table's
// own lookup would. Empty (find() gives null, and the tables are used
// directly) when there are more than kMaxEdges edges or a table is not
// tabulated.
class BandTable {
public:
    static constexpr std::size_t kMaxEdges = 64;

    BandTable() = default;
    BandTable(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks, const Adaptations& adapt);

    // The band of I, or null when there is no table.
    const Band* find(double I) const {
        if (edges_.empty()) return bands_.empty() ? nullptr : &bands_[0];  // no table, or one band
        const double x = clamp01(I);
        std::size_t j = 0;
        if (edges_.size() <= 16) {
            for (const double e : edges_) j += x >= e;  // branch-free: I is random
        } else {
            j = static_cast<std::size_t>(std::upper_bound(edges_.begin(), edges_.end(), x) - edges_.begin());
        }
        return &bands_[j];
    }

private:
    std::vector<double> edges_;  // sorted, unique, in (0, 1]
    std::vector<Band> bands_;    // bands_[j]: I with j edges <= I
};

}  // namespace qmap::detail
