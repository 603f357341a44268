// M (Eq. 1, 4): POV-Ray-style transforms and the Q-map frame.
#include <qmap/qmap.h>
#include <qmap/stack.h>

#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <limits>

namespace qmap {
namespace {

Vec3 apply(const Mat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }

void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol) << "x of " << glm::length(a);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Transform, ScaleMultipliesAndInverseDivides) {
    const Transform t = Transform::scale(Vec3(2.0, 4.0, 0.5));
    expectNear(apply(t.forward, Vec3(1.0, 1.0, 1.0)), Vec3(2.0, 4.0, 0.5));
    expectNear(apply(t.inverse, Vec3(2.0, 4.0, 0.5)), Vec3(1.0, 1.0, 1.0));
}

TEST(Transform, TranslateMovesPoints) {
    const Transform t = Transform::translate(Vec3(1.0, -2.0, 3.0));
    expectNear(apply(t.forward, Vec3(0.0)), Vec3(1.0, -2.0, 3.0));
    expectNear(apply(t.inverse, Vec3(1.0, -2.0, 3.0)), Vec3(0.0));
}

TEST(Transform, RotateTurnsAboutEachAxis) {
    expectNear(apply(Transform::rotate(Vec3(90.0, 0.0, 0.0)).forward, Vec3(0, 1, 0)), Vec3(0, 0, 1));
    expectNear(apply(Transform::rotate(Vec3(0.0, 90.0, 0.0)).forward, Vec3(0, 0, 1)), Vec3(1, 0, 0));
    expectNear(apply(Transform::rotate(Vec3(0.0, 0.0, 90.0)).forward, Vec3(1, 0, 0)), Vec3(0, 1, 0));
}

TEST(Transform, RotateAppliesXThenYThenZ) {
    // x first: y -> z, then y turns z -> x. (y first would leave y, then x turns it to z.)
    const Transform t = Transform::rotate(Vec3(90.0, 90.0, 0.0));
    expectNear(apply(t.forward, Vec3(0, 1, 0)), Vec3(1, 0, 0));
    expectNear(apply(t.inverse, Vec3(1, 0, 0)), Vec3(0, 1, 0));
}

TEST(Transform, FollowedByAppliesItselfFirst) {
    const Transform t = Transform::scale(Vec3(2.0)).followedBy(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    expectNear(apply(t.forward, Vec3(1.0, 1.0, 0.0)), Vec3(3.0, 2.0, 0.0));
    expectNear(apply(t.inverse, Vec3(3.0, 2.0, 0.0)), Vec3(1.0, 1.0, 0.0));
}

TEST(Transform, MatrixKeepsItsInverse) {
    Mat4 m(1.0);
    m[0][1] = 0.5;  // shear
    m[3] = glm::dvec4(1.0, 2.0, 3.0, 1.0);
    const Transform t = Transform::matrix(m);
    const Vec3 p(0.3, -0.7, 2.0);
    expectNear(apply(t.inverse, apply(t.forward, p)), p);
}

TEST(QMapFrame, PointGoesToQmapSpaceByTheInverse) {  // Eq. 1: y = M p
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.5));
    const QMap q(p);
    expectNear(q.toQMapSpace(Vec3(1.0, 2.0, 3.0)), Vec3(2.0, 4.0, 6.0));
}

TEST(QMapFrame, ObjectTransformComposesAfterTextureTransform) {
    // qmap { scale 0.5 } on an object translated by x: p -> 2 (p - x).
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.5));
    QMap q(p);
    q.transform(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    expectNear(q.toQMapSpace(Vec3(1.5, 0.0, 0.0)), Vec3(1.0, 0.0, 0.0));
    expectNear(q.toQMapSpace(Vec3(1.0, 1.0, 0.0)), Vec3(0.0, 2.0, 0.0));
}

TEST(QMapFrame, StackTransformMovesEveryQmap) {
    Stack s({QMap(QMapParams{}), QMap(QMapParams{})});
    s.transform(Transform::translate(Vec3(0.0, 0.0, 5.0)));
    expectNear(s[0].toQMapSpace(Vec3(0.0, 0.0, 5.0)), Vec3(0.0));
    expectNear(s[1].toQMapSpace(Vec3(0.0, 0.0, 5.0)), Vec3(0.0));
}

TEST(QMapFrame, NormalsStayPerpendicularToTransformedTangents) {  // Eq. 4
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(1.0, 3.0, 0.5))
                           .followedBy(Transform::rotate(Vec3(20.0, -40.0, 70.0)))
                           .followedBy(Transform::translate(Vec3(4.0, 5.0, 6.0)));
    const QMap q(p);
    test::Random rng(7);
    for (int i = 0; i < 100; ++i) {
        const Vec3 n = rng.unit();
        const Vec3 t = glm::normalize(glm::cross(n, rng.unit()));
        const Vec3 base = rng.vec(-2.0, 2.0);
        const Vec3 tangent = q.toQMapSpace(base + t) - q.toQMapSpace(base);
        const Vec3 ny = q.normalToQMapSpace(n);
        EXPECT_NEAR(glm::length(ny), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(ny, glm::normalize(tangent)), 0.0, 1e-12);
    }
}

TEST(QMapFrame, NormalsFollowAnObjectTransformToo) {  // Eq. 4 after QMap::transform
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.5, 1.0, 2.0));
    QMap q(p);
    q.transform(Transform::rotate(Vec3(0.0, 0.0, 45.0)).followedBy(Transform::scale(Vec3(1.0, 3.0, 1.0))));
    test::Random rng(8);
    for (int i = 0; i < 100; ++i) {
        const Vec3 n = rng.unit();
        const Vec3 t = glm::normalize(glm::cross(n, rng.unit()));
        const Vec3 tangent = q.toQMapSpace(t) - q.toQMapSpace(Vec3(0.0));
        EXPECT_NEAR(glm::dot(q.normalToQMapSpace(n), glm::normalize(tangent)), 0.0, 1e-12);
    }
}

TEST(QMapFrame, ScaleHalfMakesMarksHalfAsLarge) {
    QMapParams half;
    half.objectFromQMap = Transform::scale(Vec3(0.5));
    half.widthAdjust = false;
    QMapParams unit = half;
    unit.objectFromQMap = Transform{};
    const QMap a(half), b(unit);
    test::Random rng(3);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p = rng.vec(-3.0, 3.0);
        EXPECT_EQ(a.inside(p, Vec3(0, 0, 1), 0.5), b.inside(2.0 * p, Vec3(0, 0, 1), 0.5)) << p.x;
    }
}

// ---- Hardening -----------------------------------------------------------------

TEST(QMapFrameHardening, TinyAndHugeNormalsNormaliseInQmapSpace) {
    const QMap q{QMapParams{}};
    EXPECT_EQ(q.normalToQMapSpace(Vec3(1e-200, 0.0, 0.0)), Vec3(1.0, 0.0, 0.0));  // was left at 1e-200
    EXPECT_EQ(q.normalToQMapSpace(Vec3(0.0, 1e200, 0.0)), Vec3(0.0, 1.0, 0.0));   // was 0
    EXPECT_NEAR(glm::length(q.normalToQMapSpace(Vec3(1e-160, -1e-160, 1e-160))), 1.0, 1e-15);
    EXPECT_EQ(q.normalToQMapSpace(Vec3(0.0)), Vec3(0.0));  // no normal stays no normal
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(q.normalToQMapSpace(Vec3(nan, 0.0, 1.0)), Vec3(0.0));  // non-finite: no normal (no Eq. 10)
    EXPECT_EQ(q.normalToQMapSpace(Vec3(inf, 0.0, 1.0)), Vec3(0.0));
    EXPECT_EQ(q.normalToQMapSpace(Vec3(0.0, 0.0, 2.0)), Vec3(0.0, 0.0, 1.0));  // the ordinary path
}

}  // namespace
}  // namespace qmap
