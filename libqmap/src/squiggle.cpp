// Eq. 5, 6: the squiggle transform R.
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

Vec3 Squiggle::squiggled(const Vec3& y, double a, double lambda) const {
    const glm::dvec2 noise = noise_(y);                               // A(y), Lambda(y)
    const double amplitude = a * noise.x;                             // a A(y)
    const double turns = 1.0 / (lambda * noise.y);                    // 1 / (lambda Lambda(y))
    const double x2 = y.x * y.x, y2 = y.y * y.y, z2 = y.z * y.z;
    // cos(2 pi r / (lambda Lambda)) = cosTurns(r / (lambda Lambda)), two
    // lanes at a time where the compiler has them.
#if defined(__GNUC__)
    const detail::Double2 r12{std::sqrt(y2 + z2), std::sqrt(z2 + x2)}, r3 = detail::splat(std::sqrt(x2 + y2));
    const detail::Double2 c12 = detail::cosTurns(r12 * detail::splat(turns));
    const double c1 = c12[0], c2 = c12[1], c3 = detail::cosTurns(r3 * detail::splat(turns))[0];
#else
    const double c1 = detail::cosTurns(std::sqrt(y2 + z2) * turns);
    const double c2 = detail::cosTurns(std::sqrt(z2 + x2) * turns);
    const double c3 = detail::cosTurns(std::sqrt(x2 + y2) * turns);
#endif
    return Vec3(y.x + amplitude * c1,   // Eq. 5, i = 1
                y.y + amplitude * c2,   // i = 2
                y.z + amplitude * c3);  // i = 3
}

// Eq. 5 and its derivative: with rho_i = sqrt(y_j^2 + y_k^2) and
// theta_i = 2 pi rho_i / (lambda Lambda),
//   d(dy_i)/dy = a cos(theta_i) grad A - a A sin(theta_i) grad theta_i,
//   grad theta_i = 2 pi (grad rho_i / (lambda Lambda) - rho_i lambda grad Lambda / (lambda Lambda)^2).
// The point's arithmetic is squiggled()'s (cosTurns per lane is the scalar's).
Vec3 Squiggle::applyWithJacobian(const Vec3& y, double a, double lambda, Mat3& J) const {
    J = Mat3(0.0);
    if (identity_) return y;
    Vec3 gradA, gradLambda;
    const glm::dvec2 noise = noise_.withGradients(y, gradA, gradLambda);  // A(y), Lambda(y)
    const double amplitude = a * noise.x;                                   // a A(y)
    const double turns = 1.0 / (lambda * noise.y);                          // 1 / (lambda Lambda(y))
    const double x2 = y.x * y.x, y2 = y.y * y.y, z2 = y.z * y.z;
    const double rho[3] = {std::sqrt(y2 + z2), std::sqrt(z2 + x2), std::sqrt(x2 + y2)};
    constexpr double kTwoPi = 6.283185307179586;
    const Vec3 gradTurns = -(lambda * turns * turns) * gradLambda;  // grad of 1 / (lambda Lambda)
    Vec3 z;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const double t = rho[i] * turns;
        const double c = detail::cosTurns(t);  // cos 2 pi t, as apply() has it
        // sin 2 pi t from it (to about 1e-8 near its zeros; it only scales J's
        // term): positive in the first half turn.
        const double s = std::copysign(std::sqrt(detail::positive(1.0 - c * c)), 0.5 - (t - detail::fastFloor(t)));
        z[i] = y[i] + amplitude * c;                                          // Eq. 5
        Vec3 gradRho(0.0);
        if (rho[i] > 0.0) gradRho[j] = y[j] / rho[i], gradRho[k] = y[k] / rho[i];
        const Vec3 gradTheta = kTwoPi * (gradRho * turns + rho[i] * gradTurns);
        const Vec3 row = (a * c) * gradA - (amplitude * s) * gradTheta;  // grad dy_i
        J[0][i] = row.x, J[1][i] = row.y, J[2][i] = row.z;
    }
    return z;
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
