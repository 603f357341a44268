// A stack of Q-maps applied in order (Fig. 12): what a renderer calls once
// per shading point, after lighting.
#pragma once

#include <qmap/colour.h>
#include <qmap/qmap.h>
#include <qmap/transform.h>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace qmap {

class LineStyle;  // lines.h

// light/diffuse opacity come from the first Q-map. An empty stack returns L
// with opacity 1. With a coverage P strictly between 0 and 1 (filter on), a
// Q-map hands on P (X', Y')_in + (1 - P) (X', Y')_out.
class Stack {
public:
    Stack() = default;
    explicit Stack(std::vector<QMap> maps) : maps_(std::move(maps)) {}

    void push_back(const QMap& m) { maps_.push_back(m); }
    std::size_t size() const { return maps_.size(); }
    bool empty() const { return maps_.empty(); }
    const QMap& operator[](std::size_t i) const { return maps_[i]; }
    QMap& operator[](std::size_t i) { return maps_[i]; }

    void transform(const Transform& t);  // every Q-map's frame, and the line style's Q-map
    bool usesFootprint() const;          // any Q-map's does, or there is a line style

    // The finish's line style (lines.h), or null; shared and immutable.
    void setLines(std::shared_ptr<const LineStyle> lines) { lines_ = std::move(lines); }
    const LineStyle* lines() const { return lines_.get(); }

    ShadeResult shade(const ShadeInput& in) const;

    std::string toString() const;
private:
    std::vector<QMap> maps_;
    std::shared_ptr<const LineStyle> lines_;
};

}  // namespace qmap
