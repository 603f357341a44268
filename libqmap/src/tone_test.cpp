// Tone-true marks (ToneParams, docs/qmap-reference.md section 5.10): Eq. 9
// solved so that the marks' in-share gives the target tone.
#include <qmap/lines_reader.h>
#include <qmap/marks.h>
#include <qmap/qmap.h>
#include <qmap/reader.h>
#include <qmap/stack.h>
#include <qmap/validate.h>

#include "test_util.h"
#include "tone.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace qmap {
namespace {

std::vector<double> polynomialOf(const std::string& mark, int sets) {
    std::vector<double> a(Marks::kPolynomialTerms);
    Marks::polynomial(Marks::compile(mark), sets, a.data());
    return a;
}

double shareAt(const std::vector<double>& a, const double* u, int slabSets, const double* fixed, int sets, double k) {
    double c[3] = {};
    for (int s = 0; s < 3; ++s) c[s] = s < slabSets ? std::fmin(1.0, k * u[s]) : (s < sets ? fixed[s] : 0.0);
    return Marks::evaluate(a.data(), c);
}

TEST(ToneSolve, ReachesTheShareForEveryStyleMark) {
    const struct { const char* mark; int sets; } marks[] = {
        {"01111111", 3}, {"00000001", 3}, {"0111", 2}, {"0001", 2}, {"01", 1}, {"00010111", 3}, {"00110111", 3}};
    test::Random rng(3);
    for (const auto& m : marks) {
        const std::vector<double> a = polynomialOf(m.mark, m.sets);
        for (int i = 0; i < 400; ++i) {
            double u[3] = {rng.uniform(0.01, 0.5), rng.uniform(0.01, 0.5), rng.uniform(0.01, 0.5)};
            if (i % 4 == 0) u[1] = u[2] = u[0];  // equal duties: the closed forms
            const double fixed[3] = {};
            const double S = rng.uniform(0.0, 1.0);
            const double k = detail::widthFactor(a.data(), u, m.sets, fixed, m.sets, S);
            EXPECT_NEAR(shareAt(a, u, m.sets, fixed, m.sets, k), S, 2e-6) << m.mark << " S " << S << " k " << k;
        }
    }
}

TEST(ToneSolve, BeyondTheMarksReachItTakesTheNearerEnd) {
    const std::vector<double> a = polynomialOf("0111", 2);
    const double u[3] = {0.2, 0.4, 0.0}, fixed[3] = {};
    EXPECT_EQ(detail::widthFactor(a.data(), u, 2, fixed, 2, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(detail::widthFactor(a.data(), u, 2, fixed, 2, 1.0), 1.0 / 0.2);  // every set full
    // A binary texture's coverage stays: with it at 0.5 under "all in", the share cannot pass 0.5.
    const std::vector<double> all = polynomialOf("0001", 2);
    const double half[3] = {0.0, 0.5, 0.0};
    EXPECT_DOUBLE_EQ(detail::widthFactor(all.data(), u, 1, half, 2, 0.9), 1.0 / 0.2);
    EXPECT_NEAR(shareAt(all, u, 1, half, 2, detail::widthFactor(all.data(), u, 1, half, 2, 0.3)), 0.3, 1e-7);
    // No slab set, or every duty 0: nothing to scale.
    const double none[3] = {};
    EXPECT_EQ(detail::widthFactor(a.data(), none, 2, fixed, 2, 0.5), 1.0);
}

TEST(ToneTarget, ShareFromTheCasesLuminances) {
    ToneParams p;
    p.on = true;
    const detail::ToneTarget t(p);
    EXPECT_DOUBLE_EQ(t.share(0.5, Rgb{0.25, 0.25, 0.25}, 0.0, 1.0), 0.75);  // black ink on white paper
    EXPECT_DOUBLE_EQ(t.share(0.5, Rgb{0.25, 0.25, 0.25}, 0.2, 0.6), 0.875);  // grey on grey: (0.6 - 0.25) / 0.4
    EXPECT_EQ(t.share(0.5, Rgb{0.1, 0.1, 0.1}, 0.2, 0.6), 1.0);    // darker than the ink: solid ink
    EXPECT_EQ(t.share(1.0, Rgb{2.0, 2.0, 2.0}, 0.0, 1.0), 0.0);    // a highlight: bare paper
    EXPECT_EQ(t.share(0.5, Rgb{0.5, 0.5, 0.5}, 0.4, 0.4), 0.0);    // alike: no tone to carry
    p.gamma = 2.0;
    EXPECT_DOUBLE_EQ(detail::ToneTarget(p).share(0.5, Rgb{0.5, 0.5, 0.5}, 0.0, 1.0), 0.75);  // 1 - 0.5^2
    p.curve = {{0.0, 1.0}, {0.5, 0.2}, {1.0, 0.0}};
    const detail::ToneTarget c(p);
    EXPECT_DOUBLE_EQ(c.share(0.25, Rgb{}, 0.0, 1.0), 0.6);
    EXPECT_DOUBLE_EQ(c.share(0.75, Rgb{}, 0.0, 1.0), 0.1);
    EXPECT_DOUBLE_EQ(c.curveAt(-1.0), 1.0);
    EXPECT_DOUBLE_EQ(c.curveAt(2.0), 0.0);
}

// A cross-hatching Q-map of three sets, adapting its gap over four bands and
// its marks over two (the contract's defaults otherwise), in tone mode.
QMapParams toneHatch(bool filter) {
    QMapParams p;
    p.gap = Adaptive{0.3, 1.5, 4.0};
    p.width = Adaptive{0.06, 1.0, 0.0};
    p.marks = {"01111111", "00000001"};
    p.filter = filter;
    p.tone.on = true;
    return p;
}

// The mean in-share of G at intensity I over points scattered on planes of
// random orientation (each plane's normal given), with footprint W.
double meanShare(const QMap& m, double I, double S, double W, int planes = 40, int points = 400) {
    test::Random rng(11);
    double sum = 0.0;
    for (int j = 0; j < planes; ++j) {
        const Vec3 n = rng.unit();
        const Vec3 t1 = glm::normalize(glm::cross(n, std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
        const Vec3 t2 = glm::cross(n, t1);
        for (int i = 0; i < points; ++i) {
            ShadeInput in;
            in.position = rng.uniform(-20.0, 20.0) * t1 + rng.uniform(-20.0, 20.0) * t2;
            in.normal = n;
            in.direction = -n;
            in.footprint = W;
            sum += m.toneCoverage(in, I, S);
        }
    }
    return sum / (planes * points);
}

TEST(ToneMarks, BinaryMarksInkTheShareOnEverySurface) {
    const QMap m(toneHatch(false));
    for (double S : {0.05, 0.2, 0.5, 0.8}) {
        for (double I : {0.1, 0.45, 0.8}) EXPECT_NEAR(meanShare(m, I, S, 0.0), S, 0.02) << "S " << S << " I " << I;
    }
}

TEST(ToneMarks, FilteredMarksInkTheShareOnEverySurface) {
    const QMap m(toneHatch(true));
    for (double S : {0.1, 0.5, 0.9}) EXPECT_NEAR(meanShare(m, 0.3, S, 0.05), S, 0.02) << "S " << S;
}

TEST(ToneMarks, StackDrawsTheLuminanceOfTheLightAcrossBandsAndMarks) {
    // The composited colour, averaged over the marks, is L's luminance: no step at the
    // gap's band edges (0.25, 0.5, 0.75) nor where the marks change (0.5).
    const Stack stack{std::vector<QMap>{QMap(toneHatch(false))}};
    double previous = -1.0;
    for (int h = 5; h <= 95; ++h) {
        const double I = h / 100.0;
        test::Random rng(5);
        double sum = 0.0;
        const int count = 8000;
        for (int i = 0; i < count; ++i) {
            const Vec3 n = rng.unit();
            ShadeInput in;
            in.position = rng.vec(-30.0, 30.0);
            in.normal = n;
            in.light = Rgb{I, I, I};
            in.diffuse = Rgb{1, 1, 1};
            in.diffuseOpacity = 1.0;
            const ShadeResult r = stack.shade(in);
            sum += detail::luminance(r.r, r.g, r.b);
        }
        const double tone = sum / count;
        EXPECT_NEAR(tone, I, 0.03) << "I " << I;
        if (previous >= 0.0) {
            EXPECT_LT(std::fabs(tone - previous), 0.03) << "step at I " << I;
        }
        previous = tone;
    }
}

TEST(ToneMarks, OffIsThePapersEq9BitForBit) {
    QMapParams p = toneHatch(true);
    p.tone.on = false;
    QMapParams q = p;
    q.tone.gamma = 3.0;  // a target, but the mode is off
    const Stack a{std::vector<QMap>{QMap(p)}}, b{std::vector<QMap>{QMap(q)}};
    test::Random rng(9);
    for (int i = 0; i < 2000; ++i) {
        ShadeInput in;
        in.position = rng.vec(-5.0, 5.0);
        in.normal = rng.unit();
        in.direction = rng.unit();
        in.footprint = rng.uniform(0.0, 0.1);
        const double I = rng.uniform(0.0, 1.0);
        in.light = Rgb{I, I, I};
        in.diffuse = Rgb{1, 1, 1};
        in.diffuseOpacity = 1.0;
        EXPECT_EQ(a.shade(in), b.shade(in));
    }
}

TEST(ToneMarks, ShareFollowsTheTargetMonotonically) {
    // Darker light, more ink, whatever the band: the coverage a stack hands on
    // never rises with I at one point.
    const QMap m(toneHatch(true));
    test::Random rng(21);
    for (int i = 0; i < 200; ++i) {
        ShadeInput in;
        in.position = rng.vec(-5.0, 5.0);
        in.normal = rng.unit();
        in.direction = -in.normal;
        in.footprint = 0.2;  // a few lines across: the mean
        double last = 2.0;
        for (int h = 0; h <= 20; ++h) {
            const double S = 1.0 - h / 20.0;
            const double P = m.toneCoverage(in, 0.5, S);
            EXPECT_LE(P, last + 1e-12);
            last = P;
        }
    }
}

// A pattern uniform on [0, 1]: the fractional part of a slanted coordinate.
class Ramp : public PatternEvaluator {
public:
    double value(const Vec3& x, void*) const override {
        const double v = 0.37 * x.x + 0.61 * x.y + 0.2 * x.z;
        return v - std::floor(v);
    }
};

TEST(ToneMarks, UniformPatternsInkTheShare) {
    for (bool withSlab : {false, true}) {
        QMapParams p;
        p.patterns.push_back(PatternParams{std::make_shared<Ramp>(), Adaptive{0.8, 0.7, 5.0}});
        p.marks = {"01"};
        if (withSlab) {
            p.slabSets.push_back(SlabSetParams{});
            p.width = Adaptive{0.3, 1.0, 0.0};
            p.marks = {"0111"};  // the slab or the pattern
        }
        p.filter = false;
        p.tone.on = true;
        const QMap m(p);
        for (double S : {0.1, 0.4, 0.7}) EXPECT_NEAR(meanShare(m, 0.6, S, 0.0), S, 0.02) << "S " << S << " slab " << withSlab;
    }
}

// A pattern far from uniform: the ramp cubed (its share below t is t^(1/3)).
class CubedRamp : public PatternEvaluator {
public:
    double value(const Vec3& x, void* context) const override {
        const double v = ramp.value(x, context);
        return v * v * v;
    }
    Ramp ramp;
};

TEST(ToneMarks, PatternsAreReadThroughTheirOwnDistribution) {
    QMapParams p;
    p.patterns.push_back(PatternParams{std::make_shared<CubedRamp>(), Adaptive{0.5, 1.0, 0.0}});
    p.marks = {"01"};
    p.filter = false;
    p.tone.on = true;
    const QMap m(p);
    for (double S : {0.1, 0.4, 0.7}) EXPECT_NEAR(meanShare(m, 0.6, S, 0.0), S, 0.02) << "S " << S;
    p.tone.on = false;  // Eq. 9: in where v < 0.5, a share of 0.5^(1/3)
    const QMap eq9(p);
    test::Random rng(4);
    int in = 0;
    for (int i = 0; i < 20000; ++i) in += eq9.inside(rng.vec(-20.0, 20.0), Vec3(0, 0, 1), 0.6);
    EXPECT_NEAR(in / 20000.0, std::cbrt(0.5), 0.02);
}

std::string problemOf(const QMapParams& p) {
    const std::vector<Problem> problems = validate(p);
    return problems.empty() ? "" : sentences(problems);
}

TEST(ToneErrors, NameTheKeywordAndTheRange) {
    QMapParams p;
    p.tone.on = true;
    p.tone.gamma = 0.0;
    EXPECT_EQ(problemOf(p), "tone_gamma must be > 0 (got 0)");
    p.tone.gamma = 1.0;
    p.tone.curve = {{0.0, 1.0}, {0.5, 1.2}};
    EXPECT_EQ(problemOf(p), "tone_curve point 2 [0.5, 1.2]: the share must be in 0..1");
    p.tone.curve = {{0.0, 1.0}, {0.5, 0.4}, {0.7, 0.6}};
    EXPECT_EQ(problemOf(p), "tone_curve point 3 [0.7, 0.6]: the shares must be monotone (all falling or all rising with I)");
    p.tone.curve = {{0.5, 1.0}, {0.5, 0.4}};
    EXPECT_EQ(problemOf(p), "tone_curve point 2 [0.5, 0.4]: I must be greater than the previous point's (0.5)");
    p.tone.curve = {{-0.1, 1.0}};
    EXPECT_EQ(problemOf(p), "tone_curve point 1 [-0.1, 1]: I must be in 0..1");
    p.tone.curve.clear();
    p.in.colour = Colour{0.5, 0.5, 0.5, 1.0};
    p.out.colour = Colour{0.5, 0.5, 0.5, 1.0};
    EXPECT_EQ(problemOf(p), "tone needs in and out of different luminance to carry a tone (both give 0.5)");
    p.tone.on = false;  // the paper's mode draws them, alike or not
    EXPECT_EQ(problemOf(p), "");
}

TEST(ToneReader, ALinesQMapCannotBeToneTrue) {
    LinesReader r;
    QMapParams p;
    p.tone.on = true;
    r.setQMap(QMap(p));
    EXPECT_NE(r.close().find("cannot be tone-true"), std::string::npos) << r.close();
    p.tone.on = false;
    r.setQMap(QMap(p));
    EXPECT_EQ(r.close(), "");
}

TEST(ToneReader, ItemsSetTheMode) {
    BlockReader r;
    EXPECT_EQ(BlockReader::item(Section::Block, "tone").kind, ItemKind::Flag);
    EXPECT_EQ(BlockReader::item(Section::Block, "tone_gamma").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::Block, "tone_curve").kind, ItemKind::Curve);
    EXPECT_EQ(r.number(Section::Block, "tone_gamma", 1.5), "");
    EXPECT_TRUE(r.params().tone.on);  // a target turns the mode on
    r.flag(Section::Block, "tone", false);
    EXPECT_FALSE(r.params().tone.on);
    r.clearCurve(Section::Block, "tone_curve");
    EXPECT_EQ(r.curvePoint(Section::Block, "tone_curve", 0.0, 0.9), "");
    EXPECT_EQ(r.curvePoint(Section::Block, "tone_curve", 1.0, 0.0), "");
    EXPECT_TRUE(r.params().tone.on);
    EXPECT_EQ(r.curvePoint(Section::Block, "tone_curve", 0.9, 0.0),
              "tone_curve point 3 [0.9, 0]: I must be greater than the previous point's (1)");
}

}  // namespace
}  // namespace qmap
