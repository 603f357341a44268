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
#include "tone.h"

#include <memory>
#include <vector>

namespace qmap::detail {

// A binary texture (PatternParams): its evaluator and its threshold per band.
struct PatternSlot {
    std::shared_ptr<const PatternEvaluator> pattern;
    AdaptiveTable threshold;  // Eq. 8: threshold * threshold_base^k
    // Tone-true marks: the pattern's values at kToneSamples fixed points, sorted, so that its
    // value v is read as its share CDF(v) (value()), uniform on [0, 1]; empty: v as it is.
    std::vector<double> distribution;
    static constexpr int kToneSamples = 4096;
    void sampleDistribution(void* context);
    double value(const Vec3& x, void* context) const {
        const double v = pattern->value(x, context);
        return distribution.empty() ? v : share(v);
    }
    double share(double v) const;  // the fraction of the samples below v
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
    Adaptations adapt;              // M's adaptive part and N per band
    bool frameAdapts = false;       // M adapts to I (the general path applies it)
    bool adaptive = false;          // M or N adapts to I: the general path's adaptive instance
    BandTable bands;                // the per-band values of M, R, N and G
    std::vector<PatternSlot> patterns;  // Eq. 14's sets slabs.count() + j
    ToneTarget tone;                    // tone-true marks (ToneParams)
    std::vector<ImageCounts> imageCounts;  // tone-true marks: how each fracture covers space

    // sampleContext: what a pattern evaluator needs to be read while the Q-map is built
    // (PatternEvaluator::value), for tone-true marks' pattern distributions; may be null.
    explicit Tables(const QMapParams& p, void* sampleContext = nullptr)
        : squiggle(p.squiggle),
          fracture(p.fracture ? Fracture(*p.fracture) : Fracture()),
          slabs(p),
          marks(p.marks, slabs.count() + static_cast<int>(p.patterns.size())),
          widthAdjust(p.widthAdjust),
          plain(squiggle.identity() && fracture.identity() && p.patterns.empty() && !p.frameAdaptation.adapts()),
          in(p.in),
          out(p.out),
          caseIndependent(in.sameEffectAs(out)),
          adapt(p, fracture),
          frameAdapts(adapt.frameAdapts),
          adaptive(adapt.frameAdapts || !adapt.fractures.empty()),
          bands(squiggle, slabs, marks, adapt),
          tone(p.tone) {
        for (const PatternParams& t : p.patterns) {
            patterns.push_back(PatternSlot{t.pattern, AdaptiveTable(t.threshold, AdaptiveTable::Sign::Up), {}});
            if (p.tone.on) patterns.back().sampleDistribution(sampleContext);
        }
        if (p.tone.on && !fracture.identity()) imageCounts.emplace_back(fracture);
        if (p.tone.on)
            for (const Fracture& f : adapt.fractures)
                if (!f.identity()) imageCounts.emplace_back(f);
    }
    // The image counts of fracture f (tone-true marks), or null.
    const ImageCounts* imageCountsOf(const Fracture* f) const {
        for (const ImageCounts& c : imageCounts)
            if (c.fracture == f) return &c;
        return nullptr;
    }

    // Bands and `adapt` point into the tables (the fractures): never copied.
    Tables(const Tables&) = delete;
    Tables& operator=(const Tables&) = delete;

    // The band of I; scratch holds it when there is no table.
    const Band& band(double I, Band& scratch) const {
        if (const Band* b = bands.find(I)) return *b;
        return scratch = bandAt(squiggle, slabs, marks, adapt, I);
    }
};

}  // namespace qmap::detail
