// The AVX2 path (qmap/isa.h): forcing each path, and the same bits from both.
#include <qmap/isa.h>
#include <qmap/stack.h>

#include "isa_path.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace qmap {
namespace {

// The stacks: a plain Q-map, filtered and not; the full model; a stack of
// three full models with different seeds.
std::vector<Stack> stacks() {
    QMapParams plain;
    plain.objectFromQMap = Transform::scale(Vec3(0.2)).followedBy(Transform::rotate(Vec3(0.0, 30.0, 10.0)));
    plain.gap = Adaptive{0.5, 2.0, 3.0};
    plain.width = Adaptive{0.1, 2.0, 3.0};
    plain.marks = {"11111111", "01111111", "00000001"};
    QMapParams binary = plain;
    binary.filter = false;
    std::vector<Stack> s;
    s.emplace_back(std::vector<QMap>{QMap(plain)});
    s.emplace_back(std::vector<QMap>{QMap(binary)});
    s.emplace_back(std::vector<QMap>{QMap(test::fullModel())});
    s.emplace_back(std::vector<QMap>{QMap(test::fullModel(4.0, 1.0)), QMap(test::fullModel(2.0, 5.0, 0.5)),
                                     QMap(test::fullModel(8.0, 9.0, 0.1))});
    return s;
}

std::vector<ShadeInput> inputs() {
    test::Random rng(7);
    std::vector<ShadeInput> in;
    for (int i = 0; i < 4000; ++i) {
        ShadeInput p{rng.vec(-3.0, 3.0), rng.unit(), Rgb{rng.uniform(), rng.uniform(), rng.uniform()},
                     Rgb{rng.uniform(), rng.uniform(), rng.uniform()}, rng.uniform()};
        p.direction = rng.unit();
        p.footprint = i % 3 == 0 ? 0.0 : rng.uniform(0.0, 0.05);  // a third point samples
        in.push_back(p);
    }
    return in;
}

std::vector<ShadeResult> shadeAll(const std::vector<Stack>& s, const std::vector<ShadeInput>& in) {
    std::vector<ShadeResult> out;
    for (const Stack& stack : s)
        for (const ShadeInput& p : in) out.push_back(stack.shade(p));
    return out;
}

class IsaPaths : public ::testing::Test {
protected:
    void TearDown() override { forceIsa(initial_); }  // as the other tests found it
    const Isa initial_ = activeIsa();
};

TEST_F(IsaPaths, NamesAndTheBaselineAlwaysThere) {
    EXPECT_STREQ(isaName(Isa::Baseline), "baseline");
    EXPECT_STREQ(isaName(Isa::Avx2), "avx2");
    EXPECT_TRUE(isaSupported(Isa::Baseline));
    ASSERT_TRUE(forceIsa(Isa::Baseline));
    EXPECT_EQ(activeIsa(), Isa::Baseline);
}

TEST_F(IsaPaths, ForcingAnUnsupportedPathChangesNothing) {
    if (isaSupported(Isa::Avx2)) GTEST_SKIP() << "this CPU has AVX2";
    ASSERT_TRUE(forceIsa(Isa::Baseline));
    EXPECT_FALSE(forceIsa(Isa::Avx2));
    EXPECT_EQ(activeIsa(), Isa::Baseline);
}

// Stack::shade reads the path's entry at every point: forcing a path holds
// for stacks built before it, too; shadeHere is the baseline's whatever
// the path.
TEST_F(IsaPaths, ForcingSetsTheEntryEveryStackReads) {
    const std::vector<Stack> s = stacks();  // built before the paths are forced
    const std::vector<ShadeInput> in = inputs();
    ASSERT_TRUE(forceIsa(Isa::Baseline));
    EXPECT_EQ(detail::shadeEntry.load(), &detail::baseline::shade);
    if (isaSupported(Isa::Avx2)) {
        ASSERT_TRUE(forceIsa(Isa::Avx2));
        EXPECT_NE(detail::shadeEntry.load(), &detail::baseline::shade);
        EXPECT_EQ(activeIsa(), Isa::Avx2);
    }
    int differ = 0;
    for (const Stack& stack : s)
        for (const ShadeInput& p : in) {
            const ShadeResult a = stack.shade(p), b = stack.shadeHere(p);
            differ += std::memcmp(&a, &b, sizeof a) != 0;
        }
    EXPECT_EQ(differ, 0);
    ASSERT_TRUE(forceIsa(Isa::Baseline));
    EXPECT_EQ(activeIsa(), Isa::Baseline);
}

TEST_F(IsaPaths, BothPathsGiveTheSameBits) {
    if (!isaSupported(Isa::Avx2)) GTEST_SKIP() << "no AVX2 here (CPU or build)";
    const std::vector<Stack> s = stacks();
    const std::vector<ShadeInput> in = inputs();
    ASSERT_TRUE(forceIsa(Isa::Baseline));
    const std::vector<ShadeResult> baseline = shadeAll(s, in);
    ASSERT_TRUE(forceIsa(Isa::Avx2));
    EXPECT_EQ(activeIsa(), Isa::Avx2);
    const std::vector<ShadeResult> avx2 = shadeAll(s, in);
    ASSERT_EQ(baseline.size(), avx2.size());
    int fractional = 0, differ = 0;
    for (std::size_t i = 0; i < baseline.size(); ++i) {
        differ += std::memcmp(&baseline[i], &avx2[i], sizeof(ShadeResult)) != 0;
        fractional += baseline[i].a > 0.0 && baseline[i].r != 0.0 && baseline[i].r != 1.0;
    }
    EXPECT_EQ(differ, 0) << "of " << baseline.size();
    EXPECT_GT(fractional, 100);  // the points reach the filtered and compositing code
}

}  // namespace
}  // namespace qmap
