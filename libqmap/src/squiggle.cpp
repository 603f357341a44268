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
#if defined(__GNUC__) && defined(__AVX2__)  // the AVX2 copy: the three in one register
    const detail::Double4 c = detail::cosTurns(detail::sqrtLanes(detail::Double4{y2 + z2, z2 + x2, x2 + y2, 0.0}) * turns);
    const double c1 = c[0], c2 = c[1], c3 = c[2];
#elif defined(__GNUC__)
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
// Each step is written once for a lane type: double, Double2 for i = 1, 2 at
// a time (i = 3 alone), or in the AVX2 copy Double4 for all three, every
// lane doing the IEEE operations of the scalar code in the same order.
Vec3 Squiggle::applyWithJacobian(const Vec3& y, double a, double lambda, Mat3& J) const {
    J = Mat3(0.0);
    if (identity_) return y;
    Vec3 gradA, gradLambda;
    const glm::dvec2 noise = noise_.withGradients(y, gradA, gradLambda);  // A(y), Lambda(y)
    const double amplitude = a * noise.x;                                   // a A(y)
    const double turns = 1.0 / (lambda * noise.y);                          // 1 / (lambda Lambda(y))
    const double x2 = y.x * y.x, y2 = y.y * y.y, z2 = y.z * y.z;
    constexpr double kTwoPi = 6.283185307179586;
    const Vec3 gradTurns = -(lambda * turns * turns) * gradLambda;  // grad of 1 / (lambda Lambda)
    using detail::positive;
    // theta_i's cosine and sine, and grad dy_i (row i of J) from rho_i and
    // grad rho_i = (gx, gy, gz).
    auto step = [&](auto rho, auto gx, auto gy, auto gz, auto& c, auto& rx, auto& ry, auto& rz) {
        const auto t = rho * turns;
        c = detail::cosTurns(t);  // cos 2 pi t, as apply() has it
        // sin 2 pi t from it (to about 1e-8 near its zeros; it only scales J's
        // term): positive in the first half turn.
        const auto s = detail::copySign(detail::sqrtLanes(positive(1.0 - c * c)), 0.5 - (t - detail::fastFloor(t)));
        const auto ac = a * c, as = amplitude * s;
        rx = ac * gradA.x - as * (kTwoPi * (gx * turns + rho * gradTurns.x));
        ry = ac * gradA.y - as * (kTwoPi * (gy * turns + rho * gradTurns.y));
        rz = ac * gradA.z - as * (kTwoPi * (gz * turns + rho * gradTurns.z));
    };
    Vec3 z;
#if defined(__GNUC__) && defined(__AVX2__)
    // The AVX2 copy: i = 1, 2, 3 as lanes 0 to 2 (lane 3 idle). grad rho_i
    // has y_j / rho_i and y_k / rho_i, and 0 at i (and where rho_i = 0).
    using detail::Double4;
    const Double4 rho = detail::sqrtLanes(Double4{y2 + z2, z2 + x2, x2 + y2, 0.0});
    const Double4 d1 = Double4{y.y, y.z, y.x, y.z} / Double4{rho[0], rho[0], rho[1], rho[1]};
    const Double4 d2 = Double4{y.x, y.y, 0.0, 0.0} / Double4{rho[2], rho[2], 1.0, 1.0};
    const detail::Mask4 some = rho > 0.0;
    const Double4 zero = detail::splat4(0.0);
    Double4 c, rx, ry, rz;
    step(rho, detail::select(some, Double4{0.0, d1[2], d2[0], 0.0}, zero),
         detail::select(some, Double4{d1[0], 0.0, d2[1], 0.0}, zero),
         detail::select(some, Double4{d1[1], d1[3], 0.0, 0.0}, zero), c, rx, ry, rz);
    for (int i = 0; i < 3; ++i) {
        J[0][i] = rx[i], J[1][i] = ry[i], J[2][i] = rz[i];
        z[i] = y[i] + amplitude * c[i];  // Eq. 5
    }
#elif defined(__GNUC__)
    using detail::Double2;
    using detail::splat;
    // i = 1, 2 as lanes: rho_1 = |(y, z)|, rho_2 = |(z, x)|; grad rho_1 =
    // (0, y, z) / rho_1, grad rho_2 = (x, 0, z) / rho_2 (0 where rho = 0).
    const Double2 rho{std::sqrt(y2 + z2), std::sqrt(z2 + x2)};
    const Double2 zero = splat(0.0);
    const Double2 g1 = rho[0] > 0.0 ? Double2{y.y, y.z} / splat(rho[0]) : zero;  // (y, z) / rho_1
    const Double2 g2 = rho[1] > 0.0 ? Double2{y.x, y.z} / splat(rho[1]) : zero;  // (x, z) / rho_2
    Double2 c, rx, ry, rz;
    step(rho, Double2{0.0, g2[0]}, Double2{g1[0], 0.0}, Double2{g1[1], g2[1]}, c, rx, ry, rz);
    J[0][0] = rx[0], J[1][0] = ry[0], J[2][0] = rz[0];
    J[0][1] = rx[1], J[1][1] = ry[1], J[2][1] = rz[1];
    z.x = y.x + amplitude * c[0];  // Eq. 5
    z.y = y.y + amplitude * c[1];
    const double rho3 = std::sqrt(x2 + y2);
    double gx3 = 0.0, gy3 = 0.0;
    if (rho3 > 0.0) gx3 = y.x / rho3, gy3 = y.y / rho3;
    double c3, rx3, ry3, rz3;
    step(rho3, gx3, gy3, 0.0, c3, rx3, ry3, rz3);
    J[0][2] = rx3, J[1][2] = ry3, J[2][2] = rz3;
    z.z = y.z + amplitude * c3;
#else
    const double rho[3] = {std::sqrt(y2 + z2), std::sqrt(z2 + x2), std::sqrt(x2 + y2)};
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        Vec3 gradRho(0.0);
        if (rho[i] > 0.0) gradRho[j] = y[j] / rho[i], gradRho[k] = y[k] / rho[i];
        double c;
        step(rho[i], gradRho.x, gradRho.y, gradRho.z, c, J[0][i], J[1][i], J[2][i]);
        z[i] = y[i] + amplitude * c;  // Eq. 5
    }
#endif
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
