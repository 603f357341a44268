// Eq. 5, 6: the squiggle transform R, built (R and its Jacobian on the
// shading path are in shade_path.cpp).
#include <qmap/squiggle.h>

#include "fastmath.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace qmap {

Squiggle::Squiggle(const SquiggleParams& p)
    : identity_(p.amplitude.value == 0.0),
      amplitude_(p.amplitude, AdaptiveTable::Sign::Up),
      wavelength_(p.wavelength, AdaptiveTable::Sign::Up) {
    if (identity_) return;  // no lattices needed
    const NoiseBox amplitudeNoise(p.amplitudeNoise, kAmplitudeStream);
    const NoiseBox wavelengthNoise(p.wavelengthNoise, kWavelengthStream);
    noise_ = NoisePair(amplitudeNoise, wavelengthNoise);
    noiseText_ = amplitudeNoise.toString() + ", " + wavelengthNoise.toString();
}

std::size_t Squiggle::bytes() const {
    return amplitude_.bytes() + wavelength_.bytes() + noise_.bytes();
}

std::string Squiggle::toString() const {
    if (identity_) return "Squiggle{identity}";
    return "Squiggle{amplitude " + amplitude_.toString() + ", wavelength " + wavelength_.toString() +
           ", noise " + noiseText_ + "}";
}

}  // namespace qmap
