// Eq. 8, 9: intensity bands and the adapted gap, width, amplitude, wavelength.
#include <qmap/adaptation.h>
#include <qmap/detail/clamp.h>

#include "format.h"

#include <cmath>

namespace qmap {

double band(double bands, double I) {
    if (!(bands > 0.0)) return 0.0;
    const double x = detail::clamp01(I);  // NaN -> 0
    return std::fmin(std::floor(bands * x), bands - 1.0);
}

double adaptUp(const Adaptive& a, double I) {
    return a.value * std::pow(a.base, band(a.bands, I));  // Eq. 8
}

double adaptDown(const Adaptive& a, double I) {
    return a.value * std::pow(a.base, -band(a.bands, I));  // Eq. 9
}

AdaptiveTable::AdaptiveTable(const Adaptive& a, Sign sign)
    : value_(a.value), base_(a.base), bands_(a.bands), sign_(static_cast<double>(sign)) {
    values_.clear();
    if (bands_ <= kMaxTabulated) {
        values_.resize(bands_ > 0.0 ? static_cast<std::size_t>(bands_) : 1u);
        for (std::size_t k = 0; k < values_.size(); ++k) values_[k] = power(static_cast<double>(k));
    }
}

double AdaptiveTable::power(double k) const {
    return value_ * std::pow(base_, sign_ * k);
}

std::string AdaptiveTable::toString() const {
    using detail::number;
    return "AdaptiveTable{value " + number(value_) + ", base " + number(base_) + ", bands " +
           number(bands_) + (sign_ < 0 ? ", base^-k}" : ", base^k}");
}

}  // namespace qmap
