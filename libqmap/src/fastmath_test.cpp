// The hot path's own floor and cosine (libm-independent, so every machine
// gives the same bits).
#include "fastmath.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace qmap {
namespace {

TEST(FastMath, FloorIsExact) {
    for (double x : {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.999999999999999, -2.999999999999999, 1e15 + 0.5,
                     -1e15 - 0.5, 4503599627370495.5, 1e300, -1e300}) {
        EXPECT_EQ(detail::fastFloor(x), std::floor(x)) << x;
    }
    test::Random rng(5);
    for (int i = 0; i < 100000; ++i) {
        const double x = rng.uniform(-1e6, 1e6);
        ASSERT_EQ(detail::fastFloor(x), std::floor(x)) << x;
    }
    EXPECT_TRUE(std::isnan(detail::fastFloor(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_EQ(detail::fastFloor(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
}

TEST(FastMath, CosTurnsIsCosOfTwoPiX) {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    test::Random rng(6);
    for (int i = 0; i < 100000; ++i) {
        const double x = rng.uniform(-50.0, 50.0);
        ASSERT_NEAR(detail::cosTurns(x), std::cos(kTwoPi * x), 1e-13) << x;
    }
    EXPECT_EQ(detail::cosTurns(0.0), 1.0);
    EXPECT_NEAR(detail::cosTurns(0.25), 0.0, 4e-15);  // the series' truncation error
    EXPECT_NEAR(detail::cosTurns(0.5), -1.0, 1e-15);
    EXPECT_NEAR(detail::cosTurns(-3.0), 1.0, 1e-15);
}

TEST(FastMath, CosTurnsIsContinuousAtTheQuarterTurnFold) {
    for (double q : {0.25, 0.75, -0.25}) {
        EXPECT_NEAR(detail::cosTurns(q - 1e-12), detail::cosTurns(q + 1e-12), 1e-10) << q;
    }
}

}  // namespace
}  // namespace qmap
