// Eq. 8, 9: intensity bands.
#include <qmap/adaptation.h>

#include <gtest/gtest.h>

namespace qmap {
namespace {

TEST(Adaptation, BandIsFloorOfBandsTimesIntensity) {
    EXPECT_EQ(band(3, 0.0), 0);
    EXPECT_EQ(band(3, 0.33), 0);
    EXPECT_EQ(band(3, 0.34), 1);
    EXPECT_EQ(band(3, 0.66), 1);
    EXPECT_EQ(band(3, 0.67), 2);
}

TEST(Adaptation, FullIntensityFallsInTheTopBand) {
    EXPECT_EQ(band(3, 1.0), 2);
    EXPECT_EQ(band(1, 1.0), 0);
}

TEST(Adaptation, ZeroBandsIsBandZero) {
    EXPECT_EQ(band(0, 0.0), 0);
    EXPECT_EQ(band(0, 0.7), 0);
    EXPECT_EQ(band(0, 1.0), 0);
}

TEST(Adaptation, IntensityIsClampedToUnitInterval) {
    EXPECT_EQ(band(4, -0.5), 0);
    EXPECT_EQ(band(4, 7.0), 3);
    EXPECT_EQ(band(4, std::nan("")), 0);
}

TEST(Adaptation, GapGrowsWithLight) {  // Eq. 8: g = g0 gb^k
    const Adaptive gap{1.0, 2.0, 3.0};
    EXPECT_EQ(adaptUp(gap, 0.1), 1.0);
    EXPECT_EQ(adaptUp(gap, 0.5), 2.0);
    EXPECT_EQ(adaptUp(gap, 0.9), 4.0);
    EXPECT_EQ(adaptUp(gap, 1.0), 4.0);
}

TEST(Adaptation, WidthShrinksWithLight) {  // Eq. 9: w = w0 wb^-k
    const Adaptive width{0.2, 2.0, 3.0};
    EXPECT_EQ(adaptDown(width, 0.0), 0.2);
    EXPECT_EQ(adaptDown(width, 0.5), 0.1);
    EXPECT_EQ(adaptDown(width, 1.0), 0.05);
}

TEST(AdaptiveTable, AgreesWithTheFormula) {
    for (double bands : {0.0, 1.0, 3.0, 17.0, 5000.0}) {
        const Adaptive a{0.3, 1.1, bands};
        const AdaptiveTable up(a, AdaptiveTable::Sign::Up), down(a, AdaptiveTable::Sign::Down);
        for (int i = 0; i <= 1000; ++i) {
            const double I = i / 1000.0;
            EXPECT_EQ(up.at(I), adaptUp(a, I)) << "bands " << bands << " I " << I;
            EXPECT_EQ(down.at(I), adaptDown(a, I)) << "bands " << bands << " I " << I;
        }
    }
}

}  // namespace
}  // namespace qmap
