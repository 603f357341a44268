// K: colour and compositing (Eq. 3, Fig. 12).
#pragma once

#include <qmap/detail/clamp.h>
#include <qmap/colour.h>
#include <qmap/params.h>

#include <string>
#include <vector>

namespace qmap {

// The operator jump table (contract table; qmap.inc names QM_*).
enum class Op : int {
    Clear = 0, AAlone = 1, BAlone = 2, AOverB = 3, BOverA = 4, AInB = 5, BInA = 6,
    AOutB = 7, BOutA = 8, AAtopB = 9, BAtopA = 10, AXorB = 11, APlusB = 12, AReplB = 13,
};
constexpr int kOperatorCount = 14;
Colour composite(Op op, const Colour& A, const Colour& B);  // O(A, B), Eq. 3
const char* opName(Op op);  // "QM_A_OVER_B", ...

// P A + (1 - P) B: a case's colour weighted by the coverage P (filter on).
inline Colour mix(const Colour& A, const Colour& B, double P) {
    return Colour{B.r + P * (A.r - B.r), B.g + P * (A.g - B.g), B.b + P * (A.b - B.b), B.a + P * (A.a - B.a)};
}

// The two channels a compositing block hands to the next (Fig. 12): X', the
// light channel, and Y', the result channel (the last Y' is the point's colour).
struct Channels {
    Colour x, y;
    std::string toString() const;
};

// Operator index (a validated whole number 0..13) as an Op.
Op toOp(double index);

// One case (in or out) of a Q-map's compositing, compiled.
//   X  = restore_light   ? L : X_prev
//   Y  = restore_diffuse ? D : Y_prev
//   Z  = colour(I)
//   X' = O_1(Z, X),   Y' = O_2(X', Y)
class CompositeCase {
public:
    CompositeCase() = default;
    explicit CompositeCase(const CompositeParams& p);

    // Z: the constant colour (premultiplied, as given), or the colour map at I:
    // straight rgb and alpha interpolated linearly between the entries around
    // I, clamped to the end entries, then premultiplied.
    Colour colour(double I) const;

    // A constant case hands on the same (X', Y') whatever X_prev, Y_prev, L,
    // D and I are: a constant Z, O_1 Clear or A alone (X' = 0 or Z), O_2
    // Clear or A alone (Y' = 0 or X'). result() is that pipeline.
    bool constant() const { return constant_ && bands_.empty(); }
    const Channels& result() const { return result_; }

    Channels apply(double I, const Channels& prev, const Colour& L, const Colour& D) const {
        if (!bands_.empty()) return applyBand(I, prev, L, D);  // out of line: keeps this inlinable
        if (constant_) return result_;
        const Colour& X = restoreLight_ ? L : prev.x;
        const Colour& Y = restoreDiffuse_ ? D : prev.y;
        const Colour x = composite(o1_, readsZ_ ? colour(I) : Colour{}, X);  // Clear, B alone: no Z
        return Channels{x, composite(o2_, x, Y)};
    }

    // True when this case gives the same result as `other` whatever Z is
    // used, so the in/out test can be skipped (e.g. photorealism).
    bool sameEffectAs(const CompositeCase& other) const;

    // The operators of the band of I (operator bands), or the only ones.
    Op operator1(double I = 0.0) const { return bands_.empty() ? o1_ : bands_[bandOf(I)].o1; }
    Op operator2(double I = 0.0) const { return bands_.empty() ? o2_ : bands_[bandOf(I)].o2; }
    std::size_t bytes() const { return map_.size() * sizeof(ColourMapEntry) + bands_.size() * sizeof(Operators); }
    std::string toString() const;

    // apply() on Stack::shade's path for the instruction set Isa, a tag type
    // of libqmap's own sources (src/shade_path.cpp defines and instantiates
    // it; not for callers; qmap/isa.h).
    template <class Isa>
    Channels applyOn(double I, const Channels& prev, const Colour& L, const Colour& D) const;

private:
    template <class Isa>
    Colour colourOn(double I) const;
    template <class Isa>
    Channels applyBandOn(double I, const Channels& prev, const Colour& L, const Colour& D) const;
    // One band's operators, compiled.
    struct Operators {
        Op o1 = Op::AAlone, o2 = Op::AAlone;
        bool constant = false, readsZ = true;
        Channels result;  // when constant
    };
    Operators compile(Op o1, Op o2) const;
    std::size_t bandOf(double I) const {
        const std::size_t n = bands_.size();
        const double x = detail::clamp01(I);  // NaN -> 0
        const std::size_t k = static_cast<std::size_t>(static_cast<double>(n) * x);
        return k < n ? k : n - 1;
    }
    // apply() with the operators of I's band (operator bands).
    Channels applyBand(double I, const Channels& prev, const Colour& L, const Colour& D) const;

    Colour colour_{1.0, 1.0, 1.0, 1.0};
    std::vector<ColourMapEntry> map_;
    Op o1_ = Op::AAlone, o2_ = Op::AAlone;
    bool restoreLight_ = false, restoreDiffuse_ = false;
    bool constant_ = false, readsZ_ = true;
    Channels result_;
    std::vector<Operators> bands_;  // operator bands, darkest first; empty: o1_, o2_ everywhere
};

}  // namespace qmap
