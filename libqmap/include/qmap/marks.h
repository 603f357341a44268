// G's mark expressions and the table H (Eq. 14, Fig. 9).
#pragma once

#include <qmap/qmap.h>

#include <string>
#include <vector>

namespace qmap {

// A mark expression of 2^S characters '0'/'1' compiled to a bit mask: bit r
// is character r (left to right), the status for r = In_0 + 2 In_1 + 4 In_2.
class Marks {
public:
    Marks() = default;  // one expression, "01111111"
    Marks(const std::vector<std::string>& h, int slabSets);

    // Compiles one (already validated) expression.
    static unsigned compile(const std::string& mark);

    // The entry of H for intensity I (clamped to [0, 1]):
    // min(floor(|H| I), |H| - 1), darkest first.
    unsigned select(double I) const {
        const std::size_t n = masks_.size();
        const double x = I > 0.0 ? (I < 1.0 ? I : 1.0) : 0.0;
        std::size_t k = static_cast<std::size_t>(static_cast<double>(n) * x);
        if (k > n - 1) k = n - 1;
        return masks_[k];
    }
    static bool classify(unsigned mask, unsigned r) { return ((mask >> r) & 1u) != 0; }

    unsigned allIn() const { return allIn_; }  // the mask of "1...1"
    std::size_t size() const { return masks_.size(); }
    std::size_t bytes() const { return masks_.size() * sizeof(unsigned); }
    std::string toString() const;

private:
    std::vector<unsigned> masks_{0xFEu};
    unsigned allIn_ = 0xFFu;
    int slabSets_ = 3;
};

}  // namespace qmap
