// K: Porter-Duff operators and the compositing block (Eq. 3, Fig. 12).
#include <qmap/composite.h>

#include "format.h"

#include <algorithm>

namespace qmap {

namespace {
Colour scaled(const Colour& c, double s) { return Colour{c.r * s, c.g * s, c.b * s, c.a * s}; }
Colour sum(const Colour& x, const Colour& y) { return Colour{x.r + y.r, x.g + y.g, x.b + y.b, x.a + y.a}; }
}  // namespace

// The contract's operator table; colours are premultiplied.
Colour composite(Op op, const Colour& A, const Colour& B) {
    switch (op) {
    case Op::Clear: return Colour{0.0, 0.0, 0.0, 0.0};
    case Op::AAlone: return A;
    case Op::BAlone: return B;
    case Op::AOverB: return sum(A, scaled(B, 1.0 - A.a));
    case Op::BOverA: return sum(B, scaled(A, 1.0 - B.a));
    case Op::AInB: return scaled(A, B.a);
    case Op::BInA: return scaled(B, A.a);
    case Op::AOutB: return scaled(A, 1.0 - B.a);
    case Op::BOutA: return scaled(B, 1.0 - A.a);
    case Op::AAtopB: return sum(scaled(A, B.a), scaled(B, 1.0 - A.a));
    case Op::BAtopA: return sum(scaled(B, A.a), scaled(A, 1.0 - B.a));
    case Op::AXorB: return sum(scaled(A, 1.0 - B.a), scaled(B, 1.0 - A.a));
    case Op::APlusB:
        return Colour{std::min(A.r + B.r, 1.0), std::min(A.g + B.g, 1.0), std::min(A.b + B.b, 1.0),
                      std::min(A.a + B.a, 1.0)};
    case Op::AReplB:  // B with A's opacity: B aA / aB, 0 where aB = 0
        if (B.a == 0.0) return Colour{0.0, 0.0, 0.0, 0.0};
        return Colour{B.r * A.a / B.a, B.g * A.a / B.a, B.b * A.a / B.a, A.a};
    }
    return Colour{0.0, 0.0, 0.0, 0.0};
}

const char* opName(Op op) {
    static const char* const names[kOperatorCount] = {
        "QM_CLEAR",    "QM_A_ALONE",  "QM_B_ALONE",  "QM_A_OVER_B", "QM_B_OVER_A",
        "QM_A_IN_B",   "QM_B_IN_A",   "QM_A_OUT_B",  "QM_B_OUT_A",  "QM_A_ATOP_B",
        "QM_B_ATOP_A", "QM_A_XOR_B",  "QM_A_PLUS_B", "QM_A_REPL_B"};
    const int i = static_cast<int>(op);
    return i >= 0 && i < kOperatorCount ? names[i] : "QM_INVALID";
}

Op toOp(double index) {
    return index >= 0.0 && index < kOperatorCount ? static_cast<Op>(static_cast<int>(index)) : Op::Clear;
}

CompositeCase::CompositeCase(const CompositeParams& p)
    : colour_(p.colour), map_(p.colourMap), o1_(toOp(p.operator1)), o2_(toOp(p.operator2)),
      restoreLight_(p.restoreLight), restoreDiffuse_(p.restoreDiffuse) {
    auto readsOnlyA = [](Op op) { return op == Op::Clear || op == Op::AAlone; };
    constant_ = map_.empty() && readsOnlyA(o1_) && readsOnlyA(o2_);
    readsZ_ = o1_ != Op::Clear && o1_ != Op::BAlone;
    if (constant_) {  // B is not read: any colour gives the same bits
        const Colour unused{};
        const Colour x = composite(o1_, colour_, unused);
        result_ = Channels{x, composite(o2_, x, unused)};
    }
}

Colour CompositeCase::colour(double I) const {
    if (map_.empty()) return colour_;
    if (!(I > map_.front().value)) return premultiply(map_.front().rgb, map_.front().alpha);
    if (!(I < map_.back().value)) return premultiply(map_.back().rgb, map_.back().alpha);
    std::size_t i = 1;
    while (map_[i].value <= I) ++i;  // map_[i-1].value <= I < map_[i].value
    const ColourMapEntry& a = map_[i - 1];
    const ColourMapEntry& b = map_[i];
    const double t = (I - a.value) / (b.value - a.value);
    const Rgb rgb{a.rgb.r + t * (b.rgb.r - a.rgb.r), a.rgb.g + t * (b.rgb.g - a.rgb.g),
                  a.rgb.b + t * (b.rgb.b - a.rgb.b)};
    return premultiply(rgb, a.alpha + t * (b.alpha - a.alpha));
}

bool CompositeCase::sameEffectAs(const CompositeCase& other) const {
    if (o1_ != other.o1_ || o2_ != other.o2_ || restoreLight_ != other.restoreLight_ ||
        restoreDiffuse_ != other.restoreDiffuse_) {
        return false;
    }
    if (o1_ == Op::Clear || o1_ == Op::BAlone) return true;  // X' does not read Z
    if (!map_.empty() || !other.map_.empty()) return false;
    return colour_ == other.colour_;
}

std::string Channels::toString() const {
    return "Channels{x " + x.toString() + ", y " + y.toString() + "}";
}

std::string CompositeCase::toString() const {
    std::string z = map_.empty() ? colour_.toString() : "color_map[" + std::to_string(map_.size()) + "]";
    return std::string("CompositeCase{") + z + ", " + opName(o1_) + ", " + opName(o2_) +
           (restoreLight_ ? ", restore_light" : "") + (restoreDiffuse_ ? ", restore_diffuse" : "") + "}";
}

}  // namespace qmap
