// One Q-map's data path and the stack's compositing (Eq. 1-14, Fig. 12).
#include <qmap/aov.h>
#include <qmap/qmap.h>
#include <qmap/stack.h>
#include <qmap/version.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace qmap {
namespace {

ShadeInput input(const Vec3& p, const Rgb& L, const Rgb& D = Rgb{0.2, 0.4, 0.8}, double dOpacity = 1.0) {
    return ShadeInput{p, Vec3(0.0, 0.0, 1.0), L, D, dOpacity};
}

TEST(Intensity, IsTheLargestChannelClampedToUnit) {
    EXPECT_EQ(intensity(Rgb{0.2, 0.7, 0.4}), 0.7);
    EXPECT_EQ(intensity(Rgb{2.0, 0.1, 0.1}), 1.0);
    EXPECT_EQ(intensity(Rgb{-1.0, -2.0, -0.5}), 0.0);
    EXPECT_EQ(intensity(Rgb{std::nan(""), 0.0, 0.0}), 0.0);
}

TEST(QMap, InsideFollowsTheDataPath) {
    // In iff any image of N(R(M p)) is in the grid (Eq. 1, 5, 7, 10, 14).
    const QMap q(test::fullModel());
    test::Random rng(21);
    int in = 0;
    for (int i = 0; i < 3000; ++i) {
        const Vec3 p = rng.vec(-2.0, 2.0), n = rng.unit();
        const double I = rng.uniform();
        Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
        const Vec3 y = q.toQMapSpace(p), ny = q.normalToQMapSpace(n);
        double buffer[3];
        const double* change = q.widthChange(y, ny, I, buffer) ? buffer : nullptr;  // Eq. 10 through R
        const int count = q.fracture(q.squiggle(y, I), ny, images, normals);
        bool any = false;
        for (int k = 0; k < count; ++k) any = any || q.markAt(images[k], normals[k], I, change);
        EXPECT_EQ(q.inside(p, n, I), any);
        in += any;
    }
    EXPECT_GT(in, 300);
    EXPECT_LT(in, 2700);
}

TEST(QMap, PointWithNoImageIsOut) {
    QMapParams p;
    p.marks = {"11111111"};  // every grid point is in
    p.fracture = FractureParams{30.0, 4.0, 4.0, 1.0};
    const Vec3 corner(1.0, 2.0, 3.0);  // a blank point: no turned box reaches it
    Vec3 images[QMap::kMaxImages];
    ASSERT_EQ(QMap(p).fracture(corner, Vec3(0, 0, 1), images, nullptr), 0);
    EXPECT_FALSE(QMap(p).inside(corner, Vec3(0, 0, 1), 0.5));
    p.fracture.reset();
    EXPECT_TRUE(QMap(p).inside(corner, Vec3(0, 0, 1), 0.5));
}

TEST(QMap, CopiesShareTablesAndTransformIndependently) {
    const QMap a(test::fullModel(16.0));
    QMap b = a;
    EXPECT_EQ(a.tableBytes(), b.tableBytes());
    EXPECT_GE(a.tableBytes(), 16u * 16u * 16u * sizeof(Mat3) + 2u * 8u * 8u * 8u * sizeof(double));
    b.transform(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    EXPECT_EQ(a.toQMapSpace(Vec3(1.0, 0.0, 0.0)), Vec3(test::fullModel().objectFromQMap.inverse * glm::dvec4(1, 0, 0, 1)));
    const Vec3 p(0.3, 0.4, 0.5), n(0, 0, 1);
    EXPECT_EQ(b.inside(p + Vec3(1.0, 0.0, 0.0), n, 0.4), a.inside(p, n, 0.4));
}

TEST(QMap, ConstructorThrowsOnInvalidParams) {
    QMapParams p;
    p.gap.value = -1.0;
    EXPECT_THROW(QMap{p}, InvalidParams);
}

TEST(QMap, ParamsPrintReadably) {
    QMapParams p;
    p.gap.value = 0.25;
    const std::string s = p.toString();
    EXPECT_NE(s.find("gap {0.25, base 1, bands 0}"), std::string::npos) << s;
    EXPECT_NE(s.find("marks {\"01111111\"}"), std::string::npos) << s;
    EXPECT_EQ((Colour{0.25, 0.5, 0.75, 1.0}).toString(), "Colour{0.25, 0.5, 0.75, a 1}");
}

TEST(Stack, EmptyReturnsTheLightOpaque) {
    const Stack s;
    EXPECT_EQ(s.shade(input(Vec3(0.1), Rgb{0.3, 1.7, 0.2})), (Colour{0.3, 1.7, 0.2, 1.0}));
}

// A finish with lines only has a stack without Q-maps: the renderer skips its shade()
// (which returns L), except where a camera hit's AOVs are recorded (L, I).
TEST(Stack, ShadesOnlyWithQMapsOrAovs) {
    EXPECT_FALSE(Stack().shades());
    EXPECT_TRUE(Stack({QMap(QMapParams{})}).shades());
    AovSample sample;
    setAovTarget(&sample);
    EXPECT_TRUE(Stack().shades());
    setAovTarget(nullptr);
    EXPECT_FALSE(Stack().shades());
}

TEST(Stack, BlackAndWhiteByDefault) {  // C_in black, C_out white, A_ALONE everywhere
    const Stack s({QMap(QMapParams{})});
    EXPECT_EQ(s.shade(input(Vec3(0.0, 0.0, 0.0), Rgb{0.5, 0.5, 0.5})), (Colour{0.0, 0.0, 0.0, 1.0}));
    EXPECT_EQ(s.shade(input(Vec3(0.5, 0.5, 0.5), Rgb{0.5, 0.5, 0.5})), (Colour{1.0, 1.0, 1.0, 1.0}));
}

TEST(Stack, PhotorealismReturnsTheLightBitForBit) {
    QMapParams full = test::fullModel();
    test::makePhotoreal(full);
    QMapParams plain;
    test::makePhotoreal(plain);
    const Stack one({QMap(full)}), three({QMap(full), QMap(plain), QMap(full)});
    test::Random rng(99);
    for (int i = 0; i < 5000; ++i) {
        const double scale = i % 3 == 0 ? 5.0 : (i % 3 == 1 ? 1.0 : 1e-300);
        const Rgb L{scale * rng.uniform(), scale * rng.uniform(), scale * rng.uniform()};
        const ShadeInput in{rng.vec(-5.0, 5.0), rng.unit(), L, Rgb{rng.uniform(), 0.5, 0.5}, rng.uniform()};
        for (const Stack* s : {&one, &three}) {
            const Colour c = s->shade(in);
            EXPECT_EQ(c.r, L.r);
            EXPECT_EQ(c.g, L.g);
            EXPECT_EQ(c.b, L.b);
            EXPECT_EQ(c.a, 1.0);
        }
    }
}

TEST(Stack, DiffuseOpacityComesFromTheFirstQmapOrThePigment) {
    QMapParams d;  // (A_ALONE, B_ALONE): Y' = D
    d.in.operator2 = d.out.operator2 = test::op(Op::BAlone);
    const ShadeInput in = input(Vec3(0.5), Rgb{0.5, 0.5, 0.5}, Rgb{0.2, 0.4, 0.8}, 0.5);
    EXPECT_EQ(Stack({QMap(d)}).shade(in), premultiply(Rgb{0.2, 0.4, 0.8}, 0.5));  // pigment's own
    QMapParams own = d;
    own.diffuseOpacity = 0.25;
    EXPECT_EQ(Stack({QMap(own)}).shade(in), premultiply(Rgb{0.2, 0.4, 0.8}, 0.25));
    EXPECT_EQ(Stack({QMap(d), QMap(own)}).shade(in), premultiply(Rgb{0.2, 0.4, 0.8}, 0.5));  // first only
}

TEST(Stack, LightOpacityComesFromTheFirstQmap) {
    QMapParams l;
    test::makePhotoreal(l);
    l.lightOpacity = 0.5;
    QMapParams second;
    test::makePhotoreal(second);
    second.lightOpacity = 0.9;
    const ShadeInput in = input(Vec3(0.5), Rgb{0.4, 0.6, 0.8});
    EXPECT_EQ(Stack({QMap(l), QMap(second)}).shade(in), premultiply(Rgb{0.4, 0.6, 0.8}, 0.5));
}

TEST(Stack, EveryQmapAdaptsToTheLightNotToEarlierOutput) {
    QMapParams black;  // turns X' and Y' black
    black.in.operator1 = black.out.operator1 = test::op(Op::AAlone);
    black.out.colour = black.in.colour = Colour{0.0, 0.0, 0.0, 1.0};
    QMapParams byLight;  // in only when I >= 0.5
    byLight.marks = {"00000000", "11111111"};
    const Stack s({QMap(black), QMap(byLight)});
    EXPECT_EQ(s.shade(input(Vec3(0.5), Rgb{0.9, 0.9, 0.9})), byLight.in.colour);
    EXPECT_EQ(s.shade(input(Vec3(0.5), Rgb{0.1, 0.1, 0.1})), byLight.out.colour);
}

TEST(Stack, Fig12CaptionExample) {
    // over(repl(in3, L), plus(out2, over(in1, D)))
    const Colour in1{0.5, 0.0, 0.0, 0.5}, out2{0.0, 0.2, 0.0, 0.2}, in3{0.0, 0.0, 0.3, 0.6};
    QMapParams q1;  // point in: O1 = A_ALONE, O2 = A_OVER_B
    q1.in.colour = in1;
    q1.in.operator1 = test::op(Op::AAlone);
    q1.in.operator2 = test::op(Op::AOverB);
    QMapParams q2;  // point out: O1 = A_ALONE, O2 = A_PLUS_B
    q2.objectFromQMap = Transform::translate(Vec3(0.5));  // moves the point mid-gap in every set
    q2.out.colour = out2;
    q2.out.operator1 = test::op(Op::AAlone);
    q2.out.operator2 = test::op(Op::APlusB);
    QMapParams q3;  // point in, restore_light: O1 = A_REPL_B, O2 = A_OVER_B
    q3.in.colour = in3;
    q3.in.operator1 = test::op(Op::AReplB);
    q3.in.operator2 = test::op(Op::AOverB);
    q3.in.restoreLight = true;

    const Vec3 p(0.0), n = glm::normalize(Vec3(1.0, 1.0, 1.0));
    const Rgb light{0.6, 0.5, 0.4}, diffuse{0.2, 0.4, 0.8};
    const double I = intensity(light);
    ASSERT_TRUE(QMap(q1).inside(p, n, I));
    ASSERT_FALSE(QMap(q2).inside(p, n, I));
    ASSERT_TRUE(QMap(q3).inside(p, n, I));

    const Stack s({QMap(q1), QMap(q2), QMap(q3)});
    const Colour got = s.shade(ShadeInput{p, n, light, diffuse, 0.8});
    const Colour L = premultiply(light, 1.0), D = premultiply(diffuse, 0.8);
    const Colour expected = composite(
        Op::AOverB, composite(Op::AReplB, in3, L),
        composite(Op::APlusB, out2, composite(Op::AOverB, in1, D)));
    EXPECT_EQ(got, expected) << got.toString() << " vs " << expected.toString();
    // By hand: over(in1, D) = (0.58, 0.16, 0.32, 0.9); plus out2 = (0.58, 0.36, 0.32, 1);
    // repl(in3, L) = (0.36, 0.3, 0.24, 0.6); over = (0.592, 0.444, 0.368, 1).
    EXPECT_NEAR(got.r, 0.592, 1e-15);
    EXPECT_NEAR(got.g, 0.444, 1e-15);
    EXPECT_NEAR(got.b, 0.368, 1e-15);
    EXPECT_NEAR(got.a, 1.0, 1e-15);
}

TEST(Stack, TwoThreadsGiveTheSingleThreadedResults) {
    const Stack s({QMap(test::fullModel(4.0, 1.0)), QMap(test::fullModel(8.0, 5.0))});
    test::Random rng(31);
    std::vector<ShadeInput> inputs;
    for (int i = 0; i < 20000; ++i) {
        inputs.push_back(ShadeInput{rng.vec(-3.0, 3.0), rng.unit(), Rgb{rng.uniform(), rng.uniform(), rng.uniform()},
                                    Rgb{rng.uniform(), rng.uniform(), rng.uniform()}, rng.uniform()});
    }
    EXPECT_EQ(test::firstThreadMismatch(s, inputs), -1);
}

TEST(Stack, SameSceneSameColours) {  // deterministic: a fresh build of the tables agrees
    const Stack a({QMap(test::fullModel())}), b({QMap(test::fullModel())});
    test::Random rng(41);
    for (int i = 0; i < 2000; ++i) {
        const ShadeInput in{rng.vec(-3.0, 3.0), rng.unit(), Rgb{rng.uniform(), 0.3, 0.3}, Rgb{0.5, 0.5, 0.5}, 1.0};
        ASSERT_EQ(a.shade(in), b.shade(in));
    }
}

// qmap/version.h gives CMake's versions: libqmap's project() and the enclosing one's.
TEST(Version, IsTheBuildsVersion) {
    EXPECT_STREQ(version(), QMAP_TEST_LIBRARY_VERSION);
    EXPECT_STREQ(projectVersion(), QMAP_TEST_PROJECT_VERSION);
    EXPECT_STRNE(version(), "unknown");
}

}  // namespace
}  // namespace qmap
