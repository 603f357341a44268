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

CompositeCase::Operators CompositeCase::compile(Op o1, Op o2) const {
    auto readsOnlyA = [](Op op) { return op == Op::Clear || op == Op::AAlone; };
    Operators o;
    o.o1 = o1;
    o.o2 = o2;
    o.constant = map_.empty() && readsOnlyA(o1) && readsOnlyA(o2);
    o.readsZ = o1 != Op::Clear && o1 != Op::BAlone;
    if (o.constant) {  // B is not read: any colour gives the same bits
        const Colour unused{};
        const Colour x = composite(o1, colour_, unused);
        o.result = Channels{x, composite(o2, x, unused)};
    }
    return o;
}

CompositeCase::CompositeCase(const CompositeParams& p)
    : colour_(p.colour), map_(p.colourMap), o1_(toOp(p.operator1)), o2_(toOp(p.operator2)),
      restoreLight_(p.restoreLight), restoreDiffuse_(p.restoreDiffuse) {
    const Operators only = compile(o1_, o2_);
    constant_ = only.constant;
    readsZ_ = only.readsZ;
    result_ = only.result;
    for (const std::array<double, 2>& band : p.operatorBands) bands_.push_back(compile(toOp(band[0]), toOp(band[1])));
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

Channels CompositeCase::applyBand(double I, const Channels& prev, const Colour& L, const Colour& D) const {
    const Operators& o = bands_[bandOf(I)];
    if (o.constant) return o.result;
    const Colour& X = restoreLight_ ? L : prev.x;
    const Colour& Y = restoreDiffuse_ ? D : prev.y;
    const Colour x = composite(o.o1, o.readsZ ? colour(I) : Colour{}, X);
    return Channels{x, composite(o.o2, x, Y)};
}

bool CompositeCase::sameEffectAs(const CompositeCase& other) const {
    if (restoreLight_ != other.restoreLight_ || restoreDiffuse_ != other.restoreDiffuse_) return false;
    // The operators of every band alike (bands of both cases, or one case's against the other's only pair).
    const std::size_t n = std::max<std::size_t>({bands_.size(), other.bands_.size(), 1});
    if (!bands_.empty() && !other.bands_.empty() && bands_.size() != other.bands_.size()) return false;
    bool readsZ = false;
    for (std::size_t k = 0; k < n; ++k) {
        const Op a1 = bands_.empty() ? o1_ : bands_[k].o1, a2 = bands_.empty() ? o2_ : bands_[k].o2;
        const Op b1 = other.bands_.empty() ? other.o1_ : other.bands_[k].o1;
        const Op b2 = other.bands_.empty() ? other.o2_ : other.bands_[k].o2;
        if (a1 != b1 || a2 != b2) return false;
        readsZ = readsZ || (a1 != Op::Clear && a1 != Op::BAlone);
    }
    if (!readsZ) return true;  // X' never reads Z
    if (!map_.empty() || !other.map_.empty()) return false;
    return colour_ == other.colour_;
}

std::string Channels::toString() const {
    return "Channels{x " + x.toString() + ", y " + y.toString() + "}";
}

std::string CompositeCase::toString() const {
    std::string z = map_.empty() ? colour_.toString() : "color_map[" + std::to_string(map_.size()) + "]";
    std::string ops = std::string(opName(o1_)) + ", " + opName(o2_);
    if (!bands_.empty()) {
        ops = "operators {";
        for (std::size_t k = 0; k < bands_.size(); ++k)
            ops += std::string(k ? ", <" : "<") + opName(bands_[k].o1) + ", " + opName(bands_[k].o2) + ">";
        ops += "}";
    }
    return std::string("CompositeCase{") + z + ", " + ops +
           (restoreLight_ ? ", restore_light" : "") + (restoreDiffuse_ ? ", restore_diffuse" : "") + "}";
}

}  // namespace qmap
