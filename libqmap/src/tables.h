// A Q-map's precomputed tables: everything built from its parameters except
// the frame M; immutable, shared by copies (and transformed copies) of a QMap.
#pragma once

#include <qmap/composite.h>
#include <qmap/fracture.h>
#include <qmap/marks.h>
#include <qmap/params.h>
#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include "band_table.h"

#include <memory>
#include <vector>

namespace qmap::detail {

// A binary texture (PatternParams): its evaluator and its threshold per band.
struct PatternSlot {
    std::shared_ptr<const PatternEvaluator> pattern;
    AdaptiveTable threshold;  // Eq. 8: threshold * threshold_base^k
};

struct Tables {
    Squiggle squiggle;    // R (Eq. 5, 6)
    Fracture fracture;    // N (Eq. 7)
    SlabSets slabs;       // Eq. 8-13
    Marks marks;          // Eq. 14
    bool widthAdjust = true;
    bool plain = false;             // no squiggle, no fracture: the sets fold into object space
    CompositeCase in, out;          // K (Fig. 12)
    bool caseIndependent = false;   // in and out composite alike: skip G
    BandTable bands;                // the per-band values of G and R
    std::vector<PatternSlot> patterns;  // Eq. 14's sets slabs.count() + j

    explicit Tables(const QMapParams& p)
        : squiggle(p.squiggle),
          fracture(p.fracture ? Fracture(*p.fracture) : Fracture()),
          slabs(p),
          marks(p.marks, slabs.count() + static_cast<int>(p.patterns.size())),
          widthAdjust(p.widthAdjust),
          plain(squiggle.identity() && fracture.identity() && p.patterns.empty()),
          in(p.in),
          out(p.out),
          caseIndependent(in.sameEffectAs(out)),
          bands(squiggle, slabs, marks) {
        for (const PatternParams& t : p.patterns)
            patterns.push_back(PatternSlot{t.pattern, AdaptiveTable(t.threshold, AdaptiveTable::Sign::Up)});
    }

    // The band of I; scratch holds it when there is no table.
    const Band& band(double I, Band& scratch) const {
        if (const Band* b = bands.find(I)) return *b;
        return scratch = bandAt(squiggle, slabs, marks, I);
    }
};

}  // namespace qmap::detail
