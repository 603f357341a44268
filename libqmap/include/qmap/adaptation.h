// Intensity adaptation (Eq. 8, 9): a quantity that steps with the light.
#pragma once

#include <qmap/detail/clamp.h>
#include <qmap/params.h>

#include <string>
#include <vector>

namespace qmap {

// The band of intensity I (clamped to [0, 1]; NaN counts as 0) for `bands`
// bands: k = min(floor(bands * I), bands - 1), and k = 0 when bands = 0, so
// I = 1 falls in the top band rather than a band of its own.
double band(double bands, double I);

// Eq. 8: value * base^k (gap, amplitude, wavelength).
double adaptUp(const Adaptive& a, double I);
// Eq. 9: value * base^(-k) (width).
double adaptDown(const Adaptive& a, double I);

// An Adaptive with its per-band values tabulated (bands = 0 is one band;
// up to kMaxTabulated bands; beyond that the power is computed on the fly).
// at(I) gives the same value as adaptUp / adaptDown.
class AdaptiveTable {
public:
    enum class Sign { Up = 1, Down = -1 };
    static constexpr double kMaxTabulated = 4096;

    AdaptiveTable() = default;  // the constant 1
    AdaptiveTable(const Adaptive& a, Sign sign);

    double at(double I) const {
        if (values_.empty()) return power(band(bands_, I));
        const double x = detail::clamp01(I);  // NaN -> 0
        std::size_t k = static_cast<std::size_t>(static_cast<double>(values_.size()) * x);
        if (k >= values_.size()) k = values_.size() - 1;  // I = 1: the top band
        return values_[k];
    }
    bool constant() const { return bands_ == 0.0 || base_ == 1.0; }
    // How many values at() chooses from by (size_t)(count * I), 0 when the
    // power is computed on the fly (more than kMaxTabulated bands).
    std::size_t tabulated() const { return values_.size(); }
    double value() const { return value_; }  // the unadapted value
    std::size_t bytes() const { return values_.size() * sizeof(double); }
    std::string toString() const;

private:
    double power(double k) const;
    double value_ = 1.0, base_ = 1.0, bands_ = 0.0, sign_ = 1.0;
    std::vector<double> values_{1.0};  // values_[k], empty when not tabulated
};

}  // namespace qmap
