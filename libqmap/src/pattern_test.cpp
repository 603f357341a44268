// Binary textures from a renderer's patterns (reference section 15): in
// where the pattern's value at the Q-map-space point is below t(I).
#include <qmap/qmap.h>
#include <qmap/adaptation.h>
#include <qmap/reader.h>
#include <qmap/slab_set.h>
#include <qmap/stack.h>
#include <qmap/validate.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

namespace qmap {
namespace {

// White noise, uniform on [0, 1): a hash of the lattice cell of x at 1/64.
class Dither : public PatternEvaluator {
public:
    double value(const Vec3& x, void*) const override {
        auto cell = [](double c) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(c * 64.0))); };
        std::uint64_t h = cell(x.x) * 0x9E3779B97F4A7C15ull ^ cell(x.y) * 0xC2B2AE3D27D4EB4Full ^ cell(x.z) * 0x165667B19E3779F9ull;
        h ^= h >> 31; h *= 0xBF58476D1CE4E5B9ull; h ^= h >> 27; h *= 0x94D049BB133111EBull; h ^= h >> 31;
        return static_cast<double>(h >> 11) * 0x1.0p-53;
    }
    std::string describe() const override { return "dither"; }
};

// v = x.x: a ramp along Q-map x, for the filter's closed form.
class Ramp : public PatternEvaluator {
public:
    double value(const Vec3& x, void* context) const override {
        if (context) static_cast<std::atomic<int>*>(context)->fetch_add(1);
        return x.x;
    }
};

QMapParams withPattern(std::shared_ptr<const PatternEvaluator> e, Adaptive threshold) {
    QMapParams p;
    p.patterns.push_back(PatternParams{std::move(e), threshold});
    p.marks = {"01"};
    return p;
}

ShadeInput at(const Vec3& p, double I) {
    ShadeInput in{p, Vec3(0.0, 0.0, 1.0), Rgb{I, I, I}, Rgb{1.0, 1.0, 1.0}, 1.0};
    return in;
}

TEST(Pattern, ToneByConstructionCoverageIsTheThreshold) {
    // A uniform dither thresholded at t(I): the fraction in is t(I).
    const Adaptive t{0.9, 0.75, 8.0};
    const QMap q(withPattern(std::make_shared<Dither>(), t));
    test::Random rng(7);
    for (double I : {0.05, 0.2, 0.4, 0.6, 0.8, 0.99}) {
        int in = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i) in += q.inside(rng.vec(-4.0, 4.0), Vec3(0.0, 0.0, 1.0), I);
        EXPECT_NEAR(static_cast<double>(in) / n, adaptUp(t, I), 0.015) << "I = " << I;
    }
}

TEST(Pattern, DarkerTonesKeepEveryMarkOfLighterOnes) {
    // threshold_base < 1: t(I) falls with I, so in at a light I is in at every darker I.
    const QMap q(withPattern(std::make_shared<Dither>(), Adaptive{1.0, 0.7, 6.0}));
    test::Random rng(8);
    int lightIn = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 p = rng.vec(-3.0, 3.0);
        for (double light = 0.95; light > 0.0; light -= 0.15) {
            if (!q.inside(p, Vec3(0.0, 0.0, 1.0), light)) continue;
            ++lightIn;
            for (double dark = light; dark >= 0.0; dark -= 0.05) ASSERT_TRUE(q.inside(p, Vec3(0.0, 0.0, 1.0), dark));
        }
    }
    EXPECT_GT(lightIn, 1000);
}

TEST(Pattern, TakesTheSlotAfterTheSlabSets) {
    // slab_set A (normal z) and pattern B: "0001" is A and B, "0110" A xor B.
    QMapParams p;
    SlabSetParams a;
    a.normal = Vec3(0.0, 0.0, 1.0);
    p.slabSets = {a};
    p.gap = Adaptive{0.5, 1.0, 0.0};
    p.width = Adaptive{0.2, 1.0, 0.0};
    p.widthAdjust = false;
    auto ramp = std::make_shared<Ramp>();
    p.patterns.push_back(PatternParams{ramp, Adaptive{0.3, 1.0, 0.0}});
    for (const char* mark : {"0001", "0110"}) {
        p.marks = {mark};
        const QMap q(p);
        test::Random rng(9);
        for (int i = 0; i < 3000; ++i) {
            const Vec3 x = rng.vec(-1.0, 1.0);
            const bool A = inSlab(x.z, 0.5, 0.2), B = x.x < 0.3;
            const bool want = std::string(mark) == "0001" ? (A && B) : (A != B);
            ASSERT_EQ(q.inside(x, Vec3(0.0, 0.0, 1.0), 0.5), want) << mark;
        }
    }
}

TEST(Pattern, ABlockWithOnlyAPatternHasNoSlabSets) {
    BlockReader r;
    ASSERT_EQ(r.open(Section::Pattern), "");
    r.pattern(std::make_shared<Ramp>());
    EXPECT_EQ(r.number(Section::Pattern, "threshold", 0.25), "");
    ASSERT_EQ(r.close(Section::Pattern), "");
    const QMap q = r.build();
    EXPECT_EQ(q.params().setCount(), 1u);
    EXPECT_EQ(q.params().marks, std::vector<std::string>{"01"});  // the default mark for one set
    EXPECT_TRUE(q.inside(Vec3(0.2, 5.0, 5.0), Vec3(0.0, 0.0, 1.0), 0.5));
    EXPECT_FALSE(q.inside(Vec3(0.3, 5.0, 5.0), Vec3(0.0, 0.0, 1.0), 0.5));
}

TEST(Pattern, ABlockBasedOnAnotherKeepsItsPatternsUntilItWritesItsOwn) {
    BlockReader pen;
    pen.open(Section::SlabSet);
    pen.vector(Section::SlabSet, "normal", Vec3(0.0, 1.0, 0.0));
    pen.close(Section::SlabSet);
    pen.open(Section::Pattern);
    pen.pattern(std::make_shared<Ramp>());
    pen.close(Section::Pattern);
    const QMap base = pen.build();
    ASSERT_EQ(base.params().setCount(), 2u);
    EXPECT_EQ(base.params().marks, std::vector<std::string>{"0111"});  // default mark for two sets

    BlockReader moved(base);  // qmap { Pen threshold ... }: the pattern stays
    moved.transform(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    EXPECT_EQ(moved.build().params().patterns.size(), 1u);

    BlockReader replaced(base);  // its own pattern replaces Pen's; Pen's slab set stays
    replaced.open(Section::Pattern);
    replaced.pattern(std::make_shared<Dither>());
    replaced.close(Section::Pattern);
    const QMap q = replaced.build();
    ASSERT_EQ(q.params().patterns.size(), 1u);
    EXPECT_EQ(q.params().patterns[0].pattern->describe(), "dither");
    EXPECT_EQ(q.params().slabSets.size(), 1u);
}

TEST(Pattern, ThresholdsOutOfRangeAreReported) {
    BlockReader r;
    r.open(Section::Pattern);
    EXPECT_EQ(r.number(Section::Pattern, "threshold", 1.5), "threshold must be in 0..1 (got 1.5)");
    EXPECT_EQ(r.number(Section::Pattern, "threshold", -0.1), "threshold must be in 0..1 (got -0.1)");
    EXPECT_EQ(r.number(Section::Pattern, "threshold_base", 0.0), "threshold_base must be > 0 (got 0)");
    EXPECT_EQ(r.number(Section::Pattern, "threshold_bands", 2.5), "threshold_bands must be a whole number >= 0 (got 2.5)");
    EXPECT_EQ(r.number(Section::Pattern, "gap", 1.0), "gap is not an item of pattern");
    EXPECT_NE(r.close(Section::Pattern).find("pattern must name a pattern first"), std::string::npos);
}

TEST(Pattern, AtMostThreeSlabSetsAndPatterns) {
    BlockReader r;
    for (int s = 0; s < 3; ++s) ASSERT_EQ(r.open(Section::SlabSet), "");
    EXPECT_EQ(r.open(Section::Pattern),
              "slab_set and pattern may be given at most 3 times together (got 3 slab sets and 1 patterns)");
    QMapParams p = withPattern(std::make_shared<Ramp>(), Adaptive{0.5, 1.0, 0.0});
    p.marks = {"0111"};  // 1 set: 2 characters
    EXPECT_THROW(QMap{p}, InvalidParams);
    p.marks = {"01"};
    p.patterns[0].pattern = nullptr;
    EXPECT_THROW(QMap{p}, InvalidParams);
}

TEST(Pattern, ScreenGapIsForSlabSetsOnly) {
    // screen_gap's octaves nest slab planes; a pattern has none, so the two are refused together.
    QMapParams p = withPattern(std::make_shared<Ramp>(), Adaptive{0.5, 1.0, 0.0});
    p.screenGap = 0.02;
    p.imageWidth = 640.0;
    EXPECT_EQ(sentences(validate(p)), "screen_gap applies to slab sets only and cannot be used with a pattern");
    EXPECT_THROW(QMap{p}, InvalidParams);
    p.screenGap = 0.0;
    EXPECT_TRUE(validate(p).empty());
}

TEST(Pattern, WithoutPatternsParamsPrintAsBefore) {
    EXPECT_EQ(QMapParams().toString().find("pattern"), std::string::npos);
    EXPECT_NE(withPattern(std::make_shared<Dither>(), Adaptive{0.5, 1.0, 0.0}).toString().find("pattern {dither threshold"),
              std::string::npos);
}

TEST(Pattern, FilterBoxFiltersTheStepOverTheFootprint) {
    // v = x, face-on footprint W: the fraction of [x - W/2, x + W/2] (within [0, 1]) below t.
    const double t = 0.3, W = 0.2;
    const QMap q(withPattern(std::make_shared<Ramp>(), Adaptive{t, 1.0, 0.0}));
    for (double x = 0.0; x <= 0.6; x += 0.01) {
        ShadeInput in = at(Vec3(x, 0.0, 0.0), 0.5);
        in.direction = Vec3(0.0, 0.0, -1.0);
        in.footprint = W;
        const double lo = std::fmax(0.0, x - 0.5 * W), hi = std::fmin(1.0, x + 0.5 * W);
        const double want = std::fmin(1.0, std::fmax(0.0, (t - lo) / (hi - lo)));
        EXPECT_NEAR(q.coverage(in, 0.5), want, 1e-9) << "x = " << x;
        in.footprint = 0.0;
        EXPECT_EQ(q.coverage(in, 0.5), x < t ? 1.0 : 0.0);
    }
}

TEST(Pattern, AFootprintFarWiderThanThePatternsRangeGivesTheThreshold) {
    // v = x over a footprint 50 units wide: the spread clipped to [0, 1] is all of it, so
    // the coverage is t, what a uniform pattern averages to (not 1/2).
    const QMap q(withPattern(std::make_shared<Ramp>(), Adaptive{0.3, 1.0, 0.0}));
    for (double x : {0.1, 0.5, 0.9}) {
        ShadeInput in = at(Vec3(x, 0.0, 0.0), 0.5);
        in.direction = Vec3(0.0, 0.0, -1.0);
        in.footprint = 50.0;
        EXPECT_NEAR(q.coverage(in, 0.5), 0.3, 1e-12) << "x = " << x;
    }
}

TEST(Pattern, TheRenderersContextReachesTheEvaluator) {
    std::atomic<int> calls{0};
    const QMap q(withPattern(std::make_shared<Ramp>(), Adaptive{0.5, 1.0, 0.0}));
    ShadeInput in = at(Vec3(0.1, 0.0, 0.0), 0.5);
    in.context = &calls;
    q.coverage(in, 0.5);
    EXPECT_EQ(calls.load(), 1);  // a point sample: one value
    in.footprint = 0.01;
    in.direction = Vec3(0.0, 0.0, -1.0);
    q.coverage(in, 0.5);
    EXPECT_EQ(calls.load(), 4);  // filtered: the value and two differences along the surface
}

TEST(Pattern, ThreadsGiveTheSameCoverages) {
    const QMap q(withPattern(std::make_shared<Dither>(), Adaptive{0.8, 0.8, 5.0}));
    const Stack s({q});
    std::vector<Vec3> points;
    test::Random rng(10);
    for (int i = 0; i < 4000; ++i) points.push_back(rng.vec(-2.0, 2.0));
    auto shade = [&](std::vector<double>& out) {
        for (const Vec3& p : points) out.push_back(s.shade(at(p, std::fmod(p.x * p.x + p.y, 1.0) + 0.0)).r);
    };
    std::vector<double> one, two, three;
    shade(one);
    std::thread a([&] { shade(two); }), b([&] { shade(three); });
    a.join();
    b.join();
    EXPECT_EQ(one, two);
    EXPECT_EQ(one, three);
}

}  // namespace
}  // namespace qmap
