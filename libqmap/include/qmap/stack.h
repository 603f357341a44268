// A stack of Q-maps applied in order (Fig. 12): what a renderer calls once
// per shading point, after lighting.
#pragma once

#include <qmap/colour.h>
#include <qmap/qmap.h>
#include <qmap/transform.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace qmap {
class Stack;
namespace detail {
// Stack::shade's path (qmap/isa.h): the entry of the instruction set that
// activeIsa() names, set at start-up from QMAP_ISA and the CPU, and by
// forceIsa; read once per shading point.
using ShadeEntry = ShadeResult (*)(const Stack& stack, const ShadeInput& in);
extern std::atomic<ShadeEntry> shadeEntry;
}  // namespace detail

class LineStyle;  // lines.h

// light/diffuse opacity come from the first Q-map. An empty stack returns L
// with opacity 1. With a coverage P strictly between 0 and 1 (filter on), a
// Q-map hands on P (X', Y')_in + (1 - P) (X', Y')_out.
class Stack {
public:
    Stack() = default;
    explicit Stack(std::vector<QMap> maps) : maps_(std::move(maps)) {
        for (const QMap& m : maps_) tone_ = tone_ || m.tone();
    }

    void push_back(const QMap& m) {
        maps_.push_back(m);
        tone_ = tone_ || m.tone();
    }
    std::size_t size() const { return maps_.size(); }
    bool empty() const { return maps_.empty(); }
    const QMap& operator[](std::size_t i) const { return maps_[i]; }
    QMap& operator[](std::size_t i) { return maps_[i]; }  // to transform it (not to replace it)

    void transform(const Transform& t);  // every Q-map's frame, and the line style's Q-map
    bool usesFootprint() const;          // any Q-map's does, or there is a line style
    // Whether shade() can change or record anything: false for a stack without Q-maps (a
    // finish with lines only) while this thread records no AOVs (qmap/aov.h), since shade()
    // then returns L, opaque; the renderer need not make its input.
    bool shades() const;

    // The finish's line style (lines.h), or null; shared and immutable.
    void setLines(std::shared_ptr<const LineStyle> lines) { lines_ = std::move(lines); }
    const LineStyle* lines() const { return lines_.get(); }

    // Fig. 12 for one point, on the path activeIsa() names (qmap/isa.h):
    // inline, so that the caller calls the path's code directly.
    ShadeResult shade(const ShadeInput& in) const {
        if (in.aov) return shadeRecorded(in);  // a camera hit's AOVs (qmap/aov.h): the same result, recorded
        if (tone_) return shadeTone(in);  // a tone-true Q-map (QMap::toneComposite), out of line, baseline
        return detail::shadeEntry.load(std::memory_order_relaxed)(*this, in);
    }
    // The same on the baseline path, whatever activeIsa() is.
    ShadeResult shadeHere(const ShadeInput& in) const;
    // The same on the path of the instruction set Isa, a tag type of
    // libqmap's own sources (src/shade_path.cpp defines and instantiates it,
    // one entry per path; not for callers).
    template <class Isa>
    ShadeResult shadeOn(const ShadeInput& in) const;

    std::string toString() const;
private:
    ShadeResult shadeTone(const ShadeInput& in) const;  // some Q-map is tone-true
    ShadeResult shadeRecorded(const ShadeInput& in) const;  // in.aov set (src/aov.cpp), baseline
    std::vector<QMap> maps_;
    bool tone_ = false;  // some Q-map is tone-true (a QMap's mode is fixed when it is built)
    std::shared_ptr<const LineStyle> lines_;
};

}  // namespace qmap
