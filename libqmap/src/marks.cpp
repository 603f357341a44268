// Eq. 14: mark expressions and the table H.
#include <qmap/marks.h>

namespace qmap {

std::string defaultMark(std::size_t slabSets) {
    const std::size_t length = std::size_t{1} << (slabSets > 3 ? 3 : slabSets);  // Eq. 14: 2^S entries
    return "0" + std::string(length - 1, '1');
}

void keepDefaultMarks(std::vector<std::string>& marks, std::size_t slabSets) {
    if (marks.size() != 1) return;
    for (std::size_t s = 1; s <= 3; ++s)
        if (marks[0] == defaultMark(s)) marks[0] = defaultMark(slabSets);
}

unsigned Marks::compile(const std::string& mark) {
    unsigned mask = 0;
    for (std::size_t r = 0; r < mark.size() && r < 32; ++r) {
        if (mark[r] == '1') mask |= 1u << r;  // character r is the status for index r
    }
    return mask;
}

void Marks::polynomial(unsigned mask, int slabSets, double* a) {
    const unsigned n = 1u << slabSets;
    for (unsigned T = 0; T < kPolynomialTerms; ++T) {
        a[T] = 0.0;
        if (T >= n) continue;  // involves a set that does not exist
        for (unsigned U = T;; U = (U - 1) & T) {  // every subset U of T
            unsigned odd = 0;  // parity of the number of sets in T but not in U
            for (unsigned x = T ^ U; x != 0; x >>= 1) odd ^= x & 1u;
            a[T] += (odd ? -1.0 : 1.0) * static_cast<double>(classify(mask, U));
            if (U == 0) break;
        }
    }
}

Marks::Marks(const std::vector<std::string>& h, int slabSets)
    : allIn_((1u << (1u << slabSets)) - 1u), slabSets_(slabSets) {
    masks_.clear();
    for (const std::string& mark : h) masks_.push_back(compile(mark));
    if (masks_.empty()) masks_.push_back(allIn_ & 0xFEu);  // unreachable after validate()
}

std::string Marks::toString() const {
    std::string s = "Marks{";
    const unsigned length = 1u << slabSets_;
    for (std::size_t i = 0; i < masks_.size(); ++i) {
        s += i ? ", \"" : "\"";
        for (unsigned r = 0; r < length; ++r) s += classify(masks_[i], r) ? '1' : '0';
        s += '"';
    }
    return s + "}";
}

}  // namespace qmap
