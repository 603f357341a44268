// Eq. 5, 6: the squiggle transform R.
#include <qmap/squiggle.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace qmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

SquiggleParams plain(double a, double lambda) {
    SquiggleParams p;
    p.amplitude = Adaptive{a, 1.0, 0.0};
    p.wavelength = Adaptive{lambda, 1.0, 0.0};
    return p;  // noise boxes default to the constant 1
}

TEST(Squiggle, ZeroAmplitudeIsTheIdentity) {
    const Squiggle r(plain(0.0, 1.0));
    EXPECT_TRUE(r.identity());
    const Vec3 y(0.3, -2.0, 5.0);
    EXPECT_EQ(r(y, 0.5), y);
}

TEST(Squiggle, MovesEachComponentByACosineOfTheOtherTwo) {  // Eq. 5
    const Squiggle r(plain(0.2, 1.0));
    const Vec3 y(0.3, 0.4, 0.0);
    const Vec3 z = r(y, 0.5);
    EXPECT_NEAR(z.x, 0.3 + 0.2 * std::cos(2 * kPi * 0.4), 1e-14);  // sqrt(y2^2 + y3^2) = 0.4
    EXPECT_NEAR(z.y, 0.4 + 0.2 * std::cos(2 * kPi * 0.3), 1e-14);  // sqrt(y3^2 + y1^2) = 0.3
    EXPECT_NEAR(z.z, 0.0 - 0.2, 1e-14);                            // sqrt(y1^2 + y2^2) = 0.5
}

TEST(Squiggle, NoiseBoxesScaleAmplitudeAndWavelength) {
    SquiggleParams noisy = plain(0.1, 0.5);
    noisy.amplitudeNoise = NoiseBoxParams{2.0, 2.0, 4.0, 1.0, 0.0};   // A = 2
    noisy.wavelengthNoise = NoiseBoxParams{2.0, 2.0, 4.0, 1.0, 0.0};  // Lambda = 2
    const Squiggle a(noisy), b(plain(0.2, 1.0));
    test::Random rng;
    for (int i = 0; i < 100; ++i) {
        const Vec3 y = rng.vec(-3.0, 3.0);
        const Vec3 da = a(y, 0.5) - y, db = b(y, 0.5) - y;
        EXPECT_NEAR(da.x, db.x, 1e-13);
        EXPECT_NEAR(da.y, db.y, 1e-13);
        EXPECT_NEAR(da.z, db.z, 1e-13);
    }
}

TEST(Squiggle, AmplitudeAdaptsToIntensity) {  // Eq. 8 form: a = a0 base^k
    SquiggleParams p = plain(0.1, 1.0);
    p.amplitude = Adaptive{0.1, 2.0, 2.0};
    const Squiggle r(p);
    const Vec3 y(0.2, 0.3, 0.1);
    const Vec3 dark = r(y, 0.2) - y, bright = r(y, 0.8) - y;
    EXPECT_NEAR(bright.x, 2.0 * dark.x, 1e-15);
    EXPECT_NEAR(bright.z, 2.0 * dark.z, 1e-15);
}

TEST(Squiggle, IsContinuous) {
    SquiggleParams p = plain(0.3, 0.8);
    p.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 2.0, 1.0};
    p.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 2.0, 2.0};
    const Squiggle r(p);
    test::Random rng(5);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 y = rng.vec(-4.0, 4.0);
        const Vec3 d = r(y + Vec3(1e-9, -1e-9, 1e-9), 0.5) - r(y, 0.5);
        EXPECT_LT(std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z), 1e-6);
    }
}

}  // namespace
}  // namespace qmap
