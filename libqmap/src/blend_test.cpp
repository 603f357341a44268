// Two Q-maps blended at t (qmap/blend.h): the ends bit for bit, numeric
// parameters interpolated, discrete ones switched at t = 1/2, bad pairs refused.
#include <qmap/blend.h>
#include <qmap/qmap.h>

#include "test_models.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace qmap {
namespace {

// A second style, unlike fullModel in nearly every item: two slab sets, no
// fracture, a constant out colour, other operators.
QMapParams otherModel() {
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.1)).followedBy(Transform::translate(Vec3(0.3, 0.0, 0.1)));
    p.squiggle.amplitude = Adaptive{0.3, 1.0, 0.0};
    p.gap = Adaptive{1.0, 1.5, 4.0};
    p.width = Adaptive{0.4, 1.0, 0.0};
    SlabSetParams s1, s2;
    s1.normal = Vec3(0.0, 1.0, 0.0);
    s2.normal = Vec3(1.0, 0.0, 0.0);
    s2.gap = 2.0;
    p.slabSets = {s1, s2};
    p.marks = {"0111", "0001"};
    p.in.colour = Colour{0.5, 0.0, 0.0, 0.5};
    p.out.colour = Colour{0.9, 0.9, 0.8, 1.0};
    p.out.operator1 = static_cast<double>(Op::AOverB);
    p.lightOpacity = 0.5;
    return p;
}

// Shading values of a Q-map over a fixed set of points, for comparing two Q-maps bit for bit.
std::vector<double> probe(const QMapParams& params) {
    const QMap q(params);
    test::Random rng(7);
    std::vector<double> v;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = rng.vec(-2.0, 2.0), n = rng.unit();
        const double I = rng.uniform();
        const Vec3 y = q.toQMapSpace(p);
        v.insert(v.end(), {y.x, y.y, y.z, q.inside(p, n, I) ? 1.0 : 0.0});
    }
    return v;
}

TEST(Blend, EndsAreEitherQMapBitForBit) {
    const QMapParams a = test::fullModel(), b = otherModel();
    EXPECT_EQ(blend(a, b, 0.0).toString(), a.toString());
    EXPECT_EQ(blend(a, b, 1.0).toString(), b.toString());
    EXPECT_EQ(probe(blend(a, b, 0.0)), probe(a));
    EXPECT_EQ(probe(blend(a, b, 1.0)), probe(b));
    // and the blend just inside the ends is not either (the test can fail)
    EXPECT_NE(probe(blend(a, b, 0.01)), probe(a));
}

TEST(Blend, NumericParametersAreInterpolated) {
    const QMapParams a = test::fullModel(), b = otherModel();
    const QMapParams m = blend(a, b, 0.25);
    EXPECT_DOUBLE_EQ(m.gap.value, 0.75 * 0.5 + 0.25 * 1.0);      // Eq. 8
    EXPECT_DOUBLE_EQ(m.gap.base, 0.75 * 2.0 + 0.25 * 1.5);
    EXPECT_EQ(m.gap.bands, 3.0);                                   // a's: t < 1/2
    EXPECT_DOUBLE_EQ(m.width.value, 0.75 * 0.1 + 0.25 * 0.4);    // Eq. 9
    EXPECT_DOUBLE_EQ(m.squiggle.amplitude.value, 0.75 * 0.1 + 0.25 * 0.3);  // Eq. 5
    ASSERT_TRUE(m.fracture);                                       // b has none: angle 0
    EXPECT_DOUBLE_EQ(m.fracture->angle, 0.75 * 15.0);
    EXPECT_DOUBLE_EQ(m.in.colour.r, 0.25 * 0.5);                  // premultiplied (Eq. 3)
    EXPECT_DOUBLE_EQ(m.in.colour.a, 0.75 + 0.25 * 0.5);
    EXPECT_DOUBLE_EQ(m.lightOpacity, 0.75 + 0.25 * 0.5);
    // b's constant out colour against a's map: a map, entry by entry
    ASSERT_EQ(m.out.colourMap.size(), 2u);
    EXPECT_DOUBLE_EQ(m.out.colourMap[0].rgb.r, 0.75 * 0.2 + 0.25 * 0.9);
    // M: each point's Q-map coordinates blend (Eq. 1)
    const Vec3 p(0.3, -0.7, 1.1);
    const Vec3 y = QMap(m).toQMapSpace(p), ya = QMap(a).toQMapSpace(p), yb = QMap(b).toQMapSpace(p);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(y[k], 0.75 * ya[k] + 0.25 * yb[k], 1e-12);
    // the default three sets of a against b's two: b's first two sets blend with a's z and x
    ASSERT_EQ(m.slabSets.size(), 3u);  // a's count below t = 1/2
    EXPECT_NEAR(m.slabSets[0].normal.y, 0.25, 1e-12);
    EXPECT_DOUBLE_EQ(*m.slabSets[1].gap, 0.75 * 0.5 + 0.25 * 2.0);  // a's block gap, b's override
}

TEST(Blend, DiscreteParametersSwitchAtOneHalf) {
    const QMapParams a = test::fullModel(), b = otherModel();
    for (double t : {0.2, 0.4999}) {
        const QMapParams m = blend(a, b, t);
        EXPECT_EQ(m.marks, a.marks) << t;
        EXPECT_EQ(m.setCount(), 3u) << t;
        EXPECT_EQ(m.out.operator1, a.out.operator1) << t;
        EXPECT_EQ(m.out.operator2, a.out.operator2) << t;
        EXPECT_EQ(m.fracture->samples, a.fracture->samples) << t;
        EXPECT_NO_THROW(QMap{m}) << t;
    }
    for (double t : {0.5, 0.8}) {
        const QMapParams m = blend(a, b, t);
        EXPECT_EQ(m.marks, b.marks) << t;
        EXPECT_EQ(m.setCount(), 2u) << t;
        EXPECT_EQ(m.out.operator1, b.out.operator1) << t;
        EXPECT_EQ(m.gap.bands, b.gap.bands) << t;
        EXPECT_NO_THROW(QMap{m}) << t;
    }
}

TEST(Blend, PairsThatCannotBeInterpolatedAreRefused) {
    const QMapParams a = test::fullModel();
    QMapParams b = a;
    b.out.colourMap.push_back(ColourMapEntry{0.5, Rgb{0.5, 0.5, 0.5}, 1.0});
    try {
        blend(a, b, 0.5);
        ADD_FAILURE() << "colour maps of 2 and 3 entries blended";
    } catch (const BlendError& e) {
        EXPECT_NE(std::string(e.what()).find("out colour maps have 2 and 3 entries"), std::string::npos) << e.what();
    }
    EXPECT_THROW(blend(a, a, 1.5), BlendError);
    EXPECT_THROW(blend(a, a, -0.1), BlendError);
    EXPECT_THROW(blend(a, a, std::nan("")), BlendError);
    // opposite slab normals cancel half way
    QMapParams c, d;
    SlabSetParams s;
    s.normal = Vec3(0.0, 0.0, 1.0);
    c.slabSets = {s};
    s.normal = Vec3(0.0, 0.0, -1.0);
    d.slabSets = {s};
    c.marks = d.marks = {"01"};
    EXPECT_THROW(blend(c, d, 0.5), BlendError);
    EXPECT_NO_THROW(blend(c, d, 0.3));
    // scale 1 against scale -1: M is singular half way
    d = c;
    d.objectFromQMap = Transform::scale(Vec3(-1.0));
    EXPECT_THROW(blend(c, d, 0.5), BlendError);
}

}  // namespace
}  // namespace qmap
