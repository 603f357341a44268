// Binary textures from a renderer's patterns (docs/qmap-reference.md,
// section 15): a scalar pattern v(x) at the Q-map-space point x (after M, R
// and N) and a threshold t(I) that adapts to the light as gap does (Eq. 8),
// in where v(x) < t(I). libqmap knows nothing of the renderer's patterns:
// the renderer implements PatternEvaluator.
#pragma once

#include <qmap/vec.h>

#include <memory>
#include <string>

namespace qmap {

// A pattern's value at a Q-map-space point. value() is called concurrently
// from the renderer's threads, each with its own `context` (ShadeInput::
// context, e.g. the renderer's per-thread state; null when the caller has
// none), so it must not modify shared state. Values are expected in [0, 1];
// the comparison with the threshold takes them as they are.
class PatternEvaluator {
public:
    virtual ~PatternEvaluator() = default;
    virtual double value(const Vec3& x, void* context) const = 0;
    // What the pattern is, for QMapParams::toString (e.g. "granite").
    virtual std::string describe() const { return "pattern"; }
};

}  // namespace qmap
