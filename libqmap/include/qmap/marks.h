// G's mark expressions and the table H (Eq. 14, Fig. 9).
#pragma once

#include <qmap/detail/clamp.h>
#include <cstddef>
#include <string>
#include <vector>

namespace qmap {

// The mark expression a block uses when it writes no `marks`: cross-hatch,
// "in where any set is in", for its number of slab sets ("01", "0111",
// "01111111"; the contract's default for 1, 2 and 3 sets).
std::string defaultMark(std::size_t slabSets);
// The marks a block ends with when it writes none of its own but sets its
// slab sets (`slab_set`): inherited marks that are a default mark become
// the default for the block's final number of sets; other marks stay.
void keepDefaultMarks(std::vector<std::string>& marks, std::size_t slabSets);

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
        const double x = detail::clamp01(I);
        std::size_t k = static_cast<std::size_t>(static_cast<double>(n) * x);
        if (k > n - 1) k = n - 1;
        return masks_[k];
    }
    static bool classify(unsigned mask, unsigned r) { return ((mask >> r) & 1u) != 0; }

    // The mark as a multilinear polynomial of the sets' coverages c_s (filter
    // on): sum_r b_r prod_s (c_s or 1 - c_s) = sum_T a[T] prod_{s in T} c_s,
    // T a subset of the sets as bits (Moebius inversion of the truth table).
    // The a[T] are whole numbers, so 0/1 coverages give classify() exactly.
    static constexpr int kPolynomialTerms = 8;
    static void polynomial(unsigned mask, int slabSets, double* a);
    // Its value at c[0..2] (a set beyond slabSets has c = 0).
    static double evaluate(const double* a, const double* c) {
        const double low = (a[0] + a[1] * c[0]) + c[1] * (a[2] + a[3] * c[0]);
        const double high = (a[4] + a[5] * c[0]) + c[1] * (a[6] + a[7] * c[0]);
        return low + c[2] * high;
    }

    unsigned allIn() const { return allIn_; }  // the mask of "1...1"
    int sets() const { return slabSets_; }      // S: slab sets and binary textures
    std::size_t size() const { return masks_.size(); }
    std::size_t bytes() const { return masks_.size() * sizeof(unsigned); }
    std::string toString() const;

private:
    std::vector<unsigned> masks_{0xFEu};
    unsigned allIn_ = 0xFFu;
    int slabSets_ = 3;
};

}  // namespace qmap
