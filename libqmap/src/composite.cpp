// K: Porter-Duff operators and the compositing block (Eq. 3, Fig. 12),
// built (the operators and the colour map on the shading path are in
// shade_path.cpp).
#include <qmap/composite.h>

#include "format.h"

#include <algorithm>

namespace qmap {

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
