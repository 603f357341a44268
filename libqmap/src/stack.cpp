// A stack of Q-maps (Fig. 12): one I for every Q-map, their compositing
// blocks in order.
#include <qmap/stack.h>

#include <qmap/lines.h>

namespace qmap {

void Stack::transform(const Transform& t) {
    for (QMap& m : maps_) m.transform(t);
    if (lines_ && lines_->hasQMap()) lines_ = std::make_shared<const LineStyle>(lines_->transformed(t));
}

bool Stack::usesFootprint() const {
    if (lines_) return true;  // lines size their stencil with the footprint
    for (const QMap& m : maps_)
        if (m.usesFootprint()) return true;
    return false;
}

ShadeResult Stack::shade(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);  // one I for every Q-map
    const QMap& front = maps_.front();
    const bool one = maps_.size() == 1;  // read before the call (else it is read again after it)
    const double P0 = front.caseIndependent() ? 0.0 : front.coverage(in, I);  // 0 or 1 unless filtered
    // One Q-map whose cases are constant: Y' reads neither L nor D.
    Colour constant;
    if (one && front.constantResult(P0, &constant)) return constant;
    const QMapParams& first = front.params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p = front.composite(P0, I, Channels{L, D}, L, D);  // X_prev, Y_prev of the first: L, D
    for (std::size_t i = 1; i < maps_.size(); ++i) {
        const QMap& m = maps_[i];
        p = m.composite(m.caseIndependent() ? 0.0 : m.coverage(in, I), I, p, L, D);
    }
    return p.y;
}

}  // namespace qmap
