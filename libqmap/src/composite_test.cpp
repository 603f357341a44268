// K: Porter-Duff operators and the compositing block (Fig. 12).
#include <qmap/composite.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace qmap {
namespace {

// The contract's table, one channel at a time: f(a, b, aA, aB) where a, b are
// the same channel (r, g, b or alpha) of premultiplied A and B.
using Channel = std::function<double(double a, double b, double aA, double aB)>;
const Channel kDefinition[kOperatorCount] = {
    [](double, double, double, double) { return 0.0; },                          // QM_CLEAR
    [](double a, double, double, double) { return a; },                          // QM_A_ALONE
    [](double, double b, double, double) { return b; },                          // QM_B_ALONE
    [](double a, double b, double aA, double) { return a + (1 - aA) * b; },      // QM_A_OVER_B
    [](double a, double b, double, double aB) { return b + (1 - aB) * a; },      // QM_B_OVER_A
    [](double a, double, double, double aB) { return a * aB; },                  // QM_A_IN_B
    [](double, double b, double aA, double) { return b * aA; },                  // QM_B_IN_A
    [](double a, double, double, double aB) { return a * (1 - aB); },            // QM_A_OUT_B
    [](double, double b, double aA, double) { return b * (1 - aA); },            // QM_B_OUT_A
    [](double a, double b, double aA, double aB) { return a * aB + b * (1 - aA); },        // QM_A_ATOP_B
    [](double a, double b, double aA, double aB) { return b * aA + a * (1 - aB); },        // QM_B_ATOP_A
    [](double a, double b, double aA, double aB) { return a * (1 - aB) + b * (1 - aA); },  // QM_A_XOR_B
    [](double a, double b, double, double) { return std::min(a + b, 1.0); },               // QM_A_PLUS_B
    [](double, double b, double aA, double aB) { return aB == 0 ? 0.0 : b * aA / aB; },    // QM_A_REPL_B
};

TEST(Composite, EveryOperatorMatchesItsPorterDuffDefinition) {
    test::Random rng(2024);
    for (int op = 0; op < kOperatorCount; ++op) {
        SCOPED_TRACE(opName(static_cast<Op>(op)));
        const Channel& f = kDefinition[op];
        for (int i = 0; i < 1000; ++i) {
            const Colour A = rng.premultiplied(), B = rng.premultiplied();
            const Colour C = composite(static_cast<Op>(op), A, B);
            EXPECT_DOUBLE_EQ(C.r, f(A.r, B.r, A.a, B.a)) << A.toString() << " " << B.toString();
            EXPECT_DOUBLE_EQ(C.g, f(A.g, B.g, A.a, B.a));
            EXPECT_DOUBLE_EQ(C.b, f(A.b, B.b, A.a, B.a));
            EXPECT_DOUBLE_EQ(C.a, f(A.a, B.a, A.a, B.a));
        }
    }
}

TEST(Composite, ReplaceGivesBWithTheOpacityOfA) {
    const Colour A{0.1, 0.2, 0.3, 0.4}, B{0.4, 0.2, 0.1, 0.8};
    const Colour C = composite(Op::AReplB, A, B);
    EXPECT_DOUBLE_EQ(C.r, 0.2);
    EXPECT_DOUBLE_EQ(C.g, 0.1);
    EXPECT_DOUBLE_EQ(C.b, 0.05);
    EXPECT_EQ(C.a, 0.4);
    EXPECT_EQ(composite(Op::AReplB, A, Colour{0.0, 0.0, 0.0, 0.0}), (Colour{0.0, 0.0, 0.0, 0.0}));
}

TEST(Composite, PlusClampsEveryChannelIncludingAlpha) {
    const Colour C = composite(Op::APlusB, Colour{0.7, 0.2, 0.6, 0.9}, Colour{0.5, 0.3, 0.3, 0.6});
    EXPECT_EQ(C.r, 1.0);
    EXPECT_DOUBLE_EQ(C.g, 0.5);
    EXPECT_DOUBLE_EQ(C.b, 0.9);
    EXPECT_EQ(C.a, 1.0);
}

TEST(Composite, OperatorsAreNamedAsInQmapInc) {
    EXPECT_STREQ(opName(Op::Clear), "QM_CLEAR");
    EXPECT_STREQ(opName(Op::AOverB), "QM_A_OVER_B");
    EXPECT_STREQ(opName(Op::AReplB), "QM_A_REPL_B");
    EXPECT_EQ(toOp(12.0), Op::APlusB);
}

CompositeParams block(Colour z, Op o1, Op o2, bool restoreLight = false, bool restoreDiffuse = false) {
    CompositeParams c;
    c.colour = z;
    c.operator1 = test::op(o1);
    c.operator2 = test::op(o2);
    c.restoreLight = restoreLight;
    c.restoreDiffuse = restoreDiffuse;
    return c;
}

const Colour kL{0.6, 0.5, 0.4, 1.0}, kD{0.16, 0.32, 0.64, 0.8}, kZ{0.0, 0.0, 0.3, 0.6};
const Colour kX{0.1, 0.1, 0.1, 0.5}, kY{0.2, 0.0, 0.2, 0.4};

TEST(CompositeCase, XPrimeIsO1OfZAndXThenYPrimeIsO2OfXPrimeAndY) {
    const CompositeCase c(block(kZ, Op::AOverB, Op::AXorB));
    const Channels out = c.apply(0.5, Channels{kX, kY}, kL, kD);
    EXPECT_EQ(out.x, composite(Op::AOverB, kZ, kX));
    EXPECT_EQ(out.y, composite(Op::AXorB, out.x, kY));
}

TEST(CompositeCase, RestoreFlagsBringBackLightAndDiffuse) {
    const CompositeCase light(block(kZ, Op::BAlone, Op::BAlone, true, false));
    EXPECT_EQ(light.apply(0.5, Channels{kX, kY}, kL, kD).x, kL);
    EXPECT_EQ(light.apply(0.5, Channels{kX, kY}, kL, kD).y, kY);
    const CompositeCase diffuse(block(kZ, Op::BAlone, Op::BAlone, false, true));
    EXPECT_EQ(diffuse.apply(0.5, Channels{kX, kY}, kL, kD).x, kX);
    EXPECT_EQ(diffuse.apply(0.5, Channels{kX, kY}, kL, kD).y, kD);
}

TEST(CompositeCase, BAloneThenAAloneGivesLAndAAloneThenBAloneGivesD) {  // Interpretation
    const Channels first{kL, kD};
    EXPECT_EQ(CompositeCase(block(kZ, Op::BAlone, Op::AAlone)).apply(0.5, first, kL, kD).y, kL);
    EXPECT_EQ(CompositeCase(block(kZ, Op::AAlone, Op::BAlone)).apply(0.5, first, kL, kD).y, kD);
}

TEST(CompositeCase, ColourMapInterpolatesStraightColourThenPremultiplies) {
    CompositeParams p;
    p.colourMap = {ColourMapEntry{0.2, Rgb{1.0, 0.0, 0.0}, 1.0}, ColourMapEntry{0.6, Rgb{0.0, 0.0, 1.0}, 0.0}};
    const CompositeCase c(p);
    const Colour mid = c.colour(0.4);  // straight (0.5, 0, 0.5), alpha 0.5
    EXPECT_NEAR(mid.r, 0.25, 1e-15);
    EXPECT_NEAR(mid.g, 0.0, 1e-15);
    EXPECT_NEAR(mid.b, 0.25, 1e-15);
    EXPECT_NEAR(mid.a, 0.5, 1e-15);
    EXPECT_EQ(c.colour(0.0), (Colour{1.0, 0.0, 0.0, 1.0}));  // below the first entry
    EXPECT_EQ(c.colour(1.0), (Colour{0.0, 0.0, 0.0, 0.0}));  // above the last
    EXPECT_EQ(c.colour(0.2), (Colour{1.0, 0.0, 0.0, 1.0}));
}

TEST(CompositeCase, ColourMapWithThreeEntriesUsesTheRightPair) {
    CompositeParams p;
    p.colourMap = {ColourMapEntry{0.0, Rgb{0, 0, 0}, 1.0}, ColourMapEntry{0.5, Rgb{1, 1, 1}, 1.0},
                   ColourMapEntry{1.0, Rgb{1, 0, 0}, 1.0}};
    const CompositeCase c(p);
    EXPECT_NEAR(c.colour(0.25).g, 0.5, 1e-15);
    EXPECT_NEAR(c.colour(0.75).g, 0.5, 1e-15);
    EXPECT_NEAR(c.colour(0.75).r, 1.0, 1e-15);
}

TEST(CompositeCase, CasesThatIgnoreZHaveTheSameEffect) {
    const CompositeCase a(block(kZ, Op::BAlone, Op::AAlone)), b(block(kX, Op::BAlone, Op::AAlone));
    EXPECT_TRUE(a.sameEffectAs(b));
    const CompositeCase c(block(kZ, Op::AAlone, Op::AAlone)), d(block(kX, Op::AAlone, Op::AAlone));
    EXPECT_FALSE(c.sameEffectAs(d));
    EXPECT_TRUE(c.sameEffectAs(c));
    EXPECT_FALSE(a.sameEffectAs(c));
}

// Section 3.4: the operators may depend on the light, band by band as marks
// do (darkest first, band min(floor(n I), n - 1)).
TEST(CompositeCase, OperatorBandsChooseTheOperatorsByIntensity) {
    CompositeParams p;
    p.colour = kZ;
    p.operatorBands = {{test::op(Op::AAlone), test::op(Op::AAlone)}, {test::op(Op::BAlone), test::op(Op::AAlone)}};
    const CompositeCase c(p);
    EXPECT_FALSE(c.constant());
    const Channels prev{kX, kY};
    EXPECT_EQ(c.apply(0.2, prev, kL, kD).y, kZ);  // dark: the case's colour
    EXPECT_EQ(c.apply(0.8, prev, kL, kD).y, kX);  // light: X passes (B alone), then A alone
    EXPECT_EQ(c.apply(1.0, prev, kL, kD).y, kX);  // I = 1 is in the top band
    EXPECT_EQ(c.operator1(0.2), Op::AAlone);
    EXPECT_EQ(c.operator1(0.7), Op::BAlone);
}

TEST(CompositeCase, OperatorBandsCountInTheSameEffect) {
    CompositeParams photoreal;  // (B alone, A alone) in every band: Z is never read
    photoreal.operator1 = test::op(Op::BAlone);
    photoreal.operatorBands = {{test::op(Op::BAlone), test::op(Op::AAlone)}, {test::op(Op::BAlone), test::op(Op::AAlone)}};
    CompositeParams single = photoreal;
    single.operatorBands.clear();
    single.colour = kZ;
    EXPECT_TRUE(CompositeCase(photoreal).sameEffectAs(CompositeCase(single)));
    CompositeParams other = photoreal;
    other.operatorBands[1] = {test::op(Op::AAlone), test::op(Op::AAlone)};
    EXPECT_FALSE(CompositeCase(photoreal).sameEffectAs(CompositeCase(other)));
    EXPECT_FALSE(CompositeCase(other).sameEffectAs(CompositeCase(single)));
}

}  // namespace
}  // namespace qmap
