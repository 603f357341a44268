// Eq. 8-13: slab sets.
#include <qmap/slab_set.h>

#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace qmap {
namespace {

TEST(SlabSet, SlabIsWidthWCentredOnEachPlane) {  // Eq. 11, 12 (Interpretation)
    const double g = 1.0, w = 0.2;
    EXPECT_TRUE(inSlab(0.0, g, w));
    EXPECT_TRUE(inSlab(0.0999, g, w));   // e just below w/2
    EXPECT_FALSE(inSlab(0.1001, g, w));  // e just above w/2
    EXPECT_FALSE(inSlab(0.5, g, w));     // mid-gap
    EXPECT_FALSE(inSlab(0.8999, g, w));  // e just below g - w/2
    EXPECT_TRUE(inSlab(0.9001, g, w));   // e just above g - w/2
    EXPECT_TRUE(inSlab(3.0, g, w));
    EXPECT_FALSE(inSlab(3.5, g, w));
}

TEST(SlabSet, NegativeDistancesWrapIntoTheGap) {  // e = d - g floor(d/g) is in [0, g)
    const double g = 1.0, w = 0.2;
    EXPECT_TRUE(inSlab(-0.0999, g, w));   // e = 0.9001
    EXPECT_FALSE(inSlab(-0.1001, g, w));  // e = 0.8999
    EXPECT_TRUE(inSlab(-2.95, g, w));     // e = 0.05
    EXPECT_FALSE(inSlab(-2.5, g, w));
}

TEST(SlabSet, GapScalesThePattern) {
    EXPECT_TRUE(inSlab(4.05, 2.0, 0.2));
    EXPECT_FALSE(inSlab(4.15, 2.0, 0.2));
    EXPECT_FALSE(inSlab(1.0, 2.0, 0.2));
    EXPECT_TRUE(inSlab(5.95, 2.0, 0.2));
}

TEST(SlabSet, ZeroWidthHasNoSlabAndFullWidthFillsSpace) {
    EXPECT_FALSE(inSlab(0.0, 1.0, 0.0));
    EXPECT_FALSE(inSlab(0.3, 1.0, 0.0));
    EXPECT_TRUE(inSlab(0.5, 1.0, 1.0 + 1e-12));
    EXPECT_TRUE(inSlab(0.37, 1.0, 1.0));
}

TEST(SlabSet, WidthSeenOnASurfaceIsWTimesSinOfTheAngle) {  // Eq. 10: w |n x m|
    const Vec3 m(1.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(adjustedWidth(0.2, Vec3(0, 0, 1), m), 0.2);  // surface across the slabs
    EXPECT_DOUBLE_EQ(adjustedWidth(0.2, m, m), 0.0);              // surface parallel to the slabs
    const double a = 30.0 * 3.14159265358979323846 / 180.0;
    EXPECT_NEAR(adjustedWidth(0.2, Vec3(std::cos(a), std::sin(a), 0.0), m), 0.1, 1e-15);
}

TEST(SlabSets, DefaultsAreTheMajorPlanesZXY) {
    const SlabSets sets{QMapParams{}};
    ASSERT_EQ(sets.count(), 3);
    EXPECT_EQ(sets[0].normal, Vec3(0, 0, 1));  // xy planes: bit 0
    EXPECT_EQ(sets[1].normal, Vec3(1, 0, 0));  // yz planes: bit 1
    EXPECT_EQ(sets[2].normal, Vec3(0, 1, 0));  // zx planes: bit 2
}

TEST(SlabSets, IndexHasOneBitPerSetInOrder) {  // Eq. 14: r = In0 + 2 In1 + 4 In2
    QMapParams p;  // gap 1, width 0.1
    const SlabSets sets(p);
    const SlabSets::Adapted a = sets.adapt(0.5);
    const Vec3 n(0, 0, 1);
    EXPECT_EQ(sets.index(a, Vec3(0.5, 0.5, 0.0), n, false), 1u);
    EXPECT_EQ(sets.index(a, Vec3(0.0, 0.5, 0.5), n, false), 2u);
    EXPECT_EQ(sets.index(a, Vec3(0.5, 0.0, 0.5), n, false), 4u);
    EXPECT_EQ(sets.index(a, Vec3(0.0, 0.0, 0.0), n, false), 7u);
    EXPECT_EQ(sets.index(a, Vec3(0.5, 0.5, 0.5), n, false), 0u);
    EXPECT_EQ(sets.index(a, Vec3(3.0, -2.0, 0.5), n, false), 6u);
}

TEST(SlabSets, NormalIsNormalisedAndOriginShiftsThePlanes) {  // Eq. 13: d = (x - q) . m
    QMapParams p;
    p.width = Adaptive{0.2, 1.0, 0.0};
    SlabSetParams s;
    s.normal = Vec3(0.0, 0.0, 5.0);
    s.origin = Vec3(7.0, 8.0, 0.25);
    p.slabSets = {s};
    const SlabSets sets(p);
    ASSERT_EQ(sets.count(), 1);
    EXPECT_EQ(sets[0].normal, Vec3(0, 0, 1));
    const SlabSets::Adapted a = sets.adapt(0.5);
    EXPECT_EQ(sets.index(a, Vec3(0.0, 0.0, 0.25), Vec3(1, 0, 0), false), 1u);
    EXPECT_EQ(sets.index(a, Vec3(0.0, 0.0, 0.0), Vec3(1, 0, 0), false), 0u);
    EXPECT_EQ(sets.index(a, Vec3(0.0, 0.0, 1.3), Vec3(1, 0, 0), false), 1u);
}

TEST(SlabSets, ObliqueNormalMeasuresAlongIt) {
    QMapParams p;
    p.width = Adaptive{0.2, 1.0, 0.0};
    SlabSetParams s;
    s.normal = Vec3(1.0, 1.0, 0.0);
    p.slabSets = {s};
    const SlabSets sets(p);
    const SlabSets::Adapted a = sets.adapt(0.5);
    const double r = 1.0 / std::sqrt(2.0);
    EXPECT_EQ(sets.index(a, Vec3(r, r, 0.0), Vec3(0, 0, 1), false), 1u);        // d = 1
    EXPECT_EQ(sets.index(a, Vec3(r, 0.0, 0.0), Vec3(0, 0, 1), false), 0u);      // d = 0.5
    EXPECT_EQ(sets.index(a, Vec3(0.5, -0.5, 9.0), Vec3(0, 0, 1), false), 1u);   // d = 0
}

TEST(SlabSets, SetsOverrideBlockGapAndWidth) {
    QMapParams p;
    p.gap = Adaptive{1.0, 1.0, 0.0};
    p.width = Adaptive{0.1, 2.0, 2.0};
    SlabSetParams a, b;
    a.gap = 2.0;
    a.widthBase = 4.0;
    b.normal = Vec3(1, 0, 0);
    p.slabSets = {a, b};
    const SlabSets sets(p);
    const SlabSets::Adapted dark = sets.adapt(0.2), bright = sets.adapt(0.9);
    EXPECT_EQ(dark.g[0], 2.0);
    EXPECT_EQ(dark.g[1], 1.0);
    EXPECT_EQ(dark.w[0], 0.1);
    EXPECT_EQ(bright.w[0], 0.1 / 4.0);
    EXPECT_EQ(bright.w[1], 0.1 / 2.0);
}

TEST(SlabSets, GapAndWidthAdaptByBand) {  // Eq. 8, 9
    QMapParams p;
    p.gap = Adaptive{1.0, 2.0, 2.0};    // g = 1 (I < 0.5), 2 (I >= 0.5)
    p.width = Adaptive{0.4, 2.0, 2.0};  // w = 0.4, 0.2
    const SlabSets sets(p);
    const Vec3 x(0.5, 0.5, 1.0);  // only set 0 can hold it: d = 1
    EXPECT_EQ(sets.index(sets.adapt(0.3), x, Vec3(0), false), 1u);  // on a plane of gap 1
    EXPECT_EQ(sets.index(sets.adapt(0.7), x, Vec3(0), false), 0u);  // mid-gap of gap 2
    const Vec3 y(0.5, 0.5, 0.15);  // d = 0.15: in at w 0.4, out at w 0.2
    EXPECT_EQ(sets.index(sets.adapt(0.3), y, Vec3(0), false), 1u);
    EXPECT_EQ(sets.index(sets.adapt(0.7), y, Vec3(0), false), 0u);
}

TEST(SlabSets, WidthAdjustNarrowsSlabsOnGrazingSurfaces) {  // Eq. 10
    QMapParams p;
    p.width = Adaptive{0.2, 1.0, 0.0};
    SlabSetParams s;  // normal z
    p.slabSets = {s};
    const SlabSets sets(p);
    const SlabSets::Adapted a = sets.adapt(0.5);
    const Vec3 x(0.0, 0.0, 0.07);                      // in at width 0.2, out at width 0.1
    const Vec3 across(1, 0, 0);                        // |n x m| = 1
    const Vec3 tilted(std::sqrt(0.25), 0, std::sqrt(0.75));  // |n x m| = 0.5
    EXPECT_EQ(sets.index(a, x, across, true), 1u);
    EXPECT_EQ(sets.index(a, x, tilted, true), 0u);
    EXPECT_EQ(sets.index(a, x, tilted, false), 1u);  // width_adjust off
}

// The reference functions are the kernel that ships (src/slab_kernel.h):
// per set, inSlab at the distance d_s with the width adjustedWidth gives
// index()'s bit s, bit for bit, on the build's own lanes.
TEST(SlabSets, IndexIsInSlabOfTheAdjustedWidthPerSet) {  // Eq. 10-14
    std::uint64_t state = 12345;
    auto uniform = [&state](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    auto unit = [&]() {
        const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        return glm::normalize(v);
    };
    int ins = 0, outs = 0;
    for (int trial = 0; trial < 200; ++trial) {
        QMapParams p;
        p.gap = Adaptive{uniform(0.05, 2.0), 1.0, 0.0};
        p.width = Adaptive{uniform(0.0, 1.0), 1.0, 0.0};
        p.slabSets.resize(1 + trial % 3);
        for (SlabSetParams& q : p.slabSets) q.normal = unit(), q.origin = Vec3(uniform(-3, 3), uniform(-3, 3), 0.0);
        const SlabSets sets(p);
        const SlabSets::Adapted a = sets.adapt(0.5);
        for (int k = 0; k < 50; ++k) {
            const Vec3 x(uniform(-20, 20), uniform(-20, 20), uniform(-20, 20));
            const Vec3 n = unit();
            const bool adjust = k % 4 != 0;
            unsigned expected = 0;
            for (int s = 0; s < sets.count(); ++s) {
                const Vec3& m = sets[s].normal;
                const double d = glm::dot(x, m) - sets[s].originDotNormal;
                const double w = adjust ? adjustedWidth(a.w[s], n, m) : a.w[s];
                expected |= static_cast<unsigned>(inSlab(d, a.g[s], w)) << s;
            }
            ASSERT_EQ(sets.index(a, x, n, adjust), expected) << "trial " << trial << " point " << k;
            (expected ? ins : outs) += 1;
            // Just inside and just outside set 0's slab edge at this normal's width.
            const Vec3& m = sets[0].normal;
            const double edge = 0.5 * adjustedWidth(a.w[0], n, m), g = a.g[0];
            if (!(edge > 1e-6 && edge < 0.5 * g - 1e-6)) continue;
            const Vec3 base = x - m * (glm::dot(x, m) - sets[0].originDotNormal);  // d = 0 there
            for (double side : {1.0 - 1e-9, 1.0 + 1e-9}) {
                const Vec3 y = base + m * (std::floor(uniform(-5, 5)) * g + edge * side);
                ASSERT_EQ(sets.index(a, y, n, true) & 1u, side < 1.0 ? 1u : 0u) << "trial " << trial << " point " << k;
            }
        }
    }
    EXPECT_GT(ins, 1000);  // both verdicts are exercised
    EXPECT_GT(outs, 1000);
}

// ---- Hardening -----------------------------------------------------------------

TEST(SlabSetsHardening, TinyAndHugeNormalsNormalise) {
    // glm::normalize(<1e-200, 0, 0>) is NaN (|m|^2 underflows) and of <1e200, 0, 0> is 0:
    // a valid slab_set normal used to make every mark test NaN.
    const double tiny = std::numeric_limits<double>::denorm_min();
    for (const Vec3& m : {Vec3(1e-200, 0.0, 0.0), Vec3(1e200, 0.0, 0.0), Vec3(tiny, 0.0, 0.0),
                          Vec3(-1e-300, 1e-300, 0.0), Vec3(1e300, -1e300, 1e300)}) {
        const Vec3 u = unitNormal(m);
        EXPECT_NEAR(glm::length(u), 1.0, 1e-15) << m.x << " " << m.y << " " << m.z;
        const double big = std::fmax(std::fabs(m.x), std::fmax(std::fabs(m.y), std::fabs(m.z)));
        EXPECT_NEAR(glm::length(glm::cross(u, m / big)), 0.0, 1e-15) << "same direction";
    }
    EXPECT_EQ(unitNormal(Vec3(1e-200, 0.0, 0.0)), Vec3(1.0, 0.0, 0.0));
    EXPECT_EQ(unitNormal(Vec3(0.0, -1e200, 0.0)), Vec3(0.0, -1.0, 0.0));
    QMapParams p;
    SlabSetParams s;
    s.normal = Vec3(0.0, 0.0, 1e-200);
    p.slabSets = {s};
    p.marks = {"01"};
    const SlabSets sets(p);
    EXPECT_EQ(sets[0].normal, Vec3(0.0, 0.0, 1.0));
    EXPECT_EQ(sets.index(sets.adapt(0.5), Vec3(0.0, 0.0, 0.01), Vec3(1.0, 0.0, 0.0), true), 1u);
}

TEST(SlabSetsHardening, GapsBelowCoordinatePrecisionAreWellDefined) {
    // gap 1e-9 at coordinates around 1e3 (and far smaller gaps): no loop, no division
    // by zero, no NaN; the same point always gets the same answer. Below the
    // precision of d (|d| / gap >= 2^52) the slabs degrade to a fixed pattern of
    // rounding, which is documented in the reference manual.
    for (double g : {1e-6, 1e-9, 1e-13, 1e-17, 1e-300, std::numeric_limits<double>::min()}) {
        QMapParams p;
        p.gap.value = g;
        p.width.value = 0.5 * g;
        const SlabSets sets(p);
        const SlabSets::Adapted a = sets.adapt(0.5);
        for (int s = 0; s < 3; ++s) {
            EXPECT_TRUE(std::isfinite(a.g[s]) && a.g[s] > 0.0);
            EXPECT_TRUE(std::isfinite(a.invG[s])) << g;
        }
        test::Random rng(7);
        int in = 0;
        for (int i = 0; i < 2000; ++i) {
            const Vec3 x = rng.vec(999.0, 1001.0), n = rng.unit();
            const unsigned r = sets.index(a, x, n, true);
            EXPECT_LT(r, 8u);
            EXPECT_EQ(sets.index(a, x, n, true), r);
            in += r != 0;
        }
        if (g == 1e-9) {  // still resolved: about 7/8 of points have some slab (cross-hatch of 3 sets)
            EXPECT_GT(in, 1500);
            EXPECT_LT(in, 1900);
        }
    }
}

}  // namespace
}  // namespace qmap
