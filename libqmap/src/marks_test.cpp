// Eq. 14: mark expressions and the table H.
#include <qmap/marks.h>
#include <qmap/slab_set.h>

#include "test_util.h"

#include <gtest/gtest.h>

namespace qmap {
namespace {

// A point whose index r (Eq. 14) is `r` for the default sets (gap 1, width
// 0.1): set s is in when its coordinate is 0, out when it is 0.5.
Vec3 pointWithIndex(unsigned r) {
    const double in = 0.0, out = 0.5;
    return Vec3((r & 2u) ? in : out, (r & 4u) ? in : out, (r & 1u) ? in : out);
}

QMap withMarks(std::vector<std::string> marks, std::vector<SlabSetParams> sets = {}) {
    QMapParams p;
    p.widthAdjust = false;
    p.marks = std::move(marks);
    p.slabSets = std::move(sets);
    return QMap(p);
}

TEST(Marks, CharacterRIsBitR) {
    EXPECT_EQ(Marks::compile("00000001"), 0x80u);
    EXPECT_EQ(Marks::compile("10000000"), 0x01u);
    EXPECT_EQ(Marks::compile("01111111"), 0xFEu);
    EXPECT_EQ(Marks::compile("0110"), 0x6u);
}

TEST(Marks, IntensityPicksTheEntryDarkestFirst) {  // min(floor(|H| I), |H| - 1)
    const Marks h({"11111111", "01111111", "00000001", "00000000"}, 3);
    EXPECT_EQ(h.select(0.0), 0xFFu);
    EXPECT_EQ(h.select(0.24), 0xFFu);
    EXPECT_EQ(h.select(0.25), 0xFEu);
    EXPECT_EQ(h.select(0.6), 0x80u);
    EXPECT_EQ(h.select(0.99), 0x00u);
    EXPECT_EQ(h.select(1.0), 0x00u);  // I = 1 is in the last entry
}

TEST(Marks, PointsWithIndexRHaveTheirIndex) {
    const SlabSets sets{QMapParams{}};
    for (unsigned r = 0; r < 8; ++r) {
        EXPECT_EQ(sets.index(sets.adapt(0.5), pointWithIndex(r), Vec3(0), false), r);
    }
}

TEST(Marks, HalfToneDotsAreInOnlyWhereAllThreeSetsAreIn) {  // "00000001"
    const QMap q = withMarks({"00000001"});
    for (unsigned r = 0; r < 8; ++r) EXPECT_EQ(q.markAt(pointWithIndex(r), Vec3(0, 0, 1), 0.5), r == 7) << r;
}

TEST(Marks, CrossHatchIsInWhereAnySetIsIn) {  // "01111111"
    const QMap q = withMarks({"01111111"});
    for (unsigned r = 0; r < 8; ++r) EXPECT_EQ(q.markAt(pointWithIndex(r), Vec3(0, 0, 1), 0.5), r != 0) << r;
}

TEST(Marks, TwoSetsUseFourCharacters) {
    SlabSetParams a, b;  // normals z, x
    b.normal = Vec3(1, 0, 0);
    const QMap q = withMarks({"0110"}, {a, b});  // exactly one set in
    EXPECT_FALSE(q.markAt(Vec3(0.5, 0.0, 0.5), Vec3(0), 0.5));  // r = 0
    EXPECT_TRUE(q.markAt(Vec3(0.5, 0.0, 0.0), Vec3(0), 0.5));   // r = 1
    EXPECT_TRUE(q.markAt(Vec3(0.0, 0.0, 0.5), Vec3(0), 0.5));   // r = 2
    EXPECT_FALSE(q.markAt(Vec3(0.0, 0.0, 0.0), Vec3(0), 0.5));  // r = 3
}

TEST(Marks, OneSetUsesTwoCharacters) {
    SlabSetParams a;
    const QMap stripes = withMarks({"01"}, {a}), gaps = withMarks({"10"}, {a});
    EXPECT_TRUE(stripes.markAt(Vec3(0.5, 0.5, 0.0), Vec3(0), 0.5));
    EXPECT_FALSE(stripes.markAt(Vec3(0.0, 0.0, 0.5), Vec3(0), 0.5));
    EXPECT_FALSE(gaps.markAt(Vec3(0.5, 0.5, 0.0), Vec3(0), 0.5));
    EXPECT_TRUE(gaps.markAt(Vec3(0.0, 0.0, 0.5), Vec3(0), 0.5));
}

TEST(Marks, PrintAsTheirStrings) {
    EXPECT_EQ(Marks({"00000001", "01111111"}, 3).toString(), "Marks{\"00000001\", \"01111111\"}");
}

}  // namespace
}  // namespace qmap

namespace qmap {
TEST(Marks, DefaultCrossHatchHasOneCharacterPerIndex) {
    EXPECT_EQ(defaultMark(1), "01");
    EXPECT_EQ(defaultMark(2), "0111");
    EXPECT_EQ(defaultMark(3), "01111111");
    EXPECT_EQ(defaultMark(3), QMapParams{}.marks.front());
    for (std::size_t s = 1; s <= 3; ++s) EXPECT_EQ(checkMark(defaultMark(s), s), "");
}
}  // namespace qmap
