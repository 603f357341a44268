// Eq. 14: mark expressions and the table H.
#include <qmap/marks.h>

namespace qmap {

unsigned Marks::compile(const std::string& mark) {
    unsigned mask = 0;
    for (std::size_t r = 0; r < mark.size() && r < 32; ++r) {
        if (mark[r] == '1') mask |= 1u << r;  // character r is the status for index r
    }
    return mask;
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
