// Eq. 5, 6: the squiggle transform R.
#include <qmap/qmap.h>
#include <qmap/squiggle.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <cmath>

namespace qmap {
namespace {

constexpr double kPi = 3.14159265358979323846;

SquiggleParams plain(double a, double lambda) {
    SquiggleParams p;
    p.amplitude = Adaptive{a, 1.0, 0.0};
    p.wavelength = Adaptive{lambda, 1.0, 0.0};
    return p;  // noise boxes default to the constant 1
}

TEST(Squiggle, ZeroAmplitudeIsTheIdentity) {
    const Squiggle r(plain(0.0, 1.0));
    EXPECT_TRUE(r.identity());
    const Vec3 y(0.3, -2.0, 5.0);
    EXPECT_EQ(r(y, 0.5), y);
}

TEST(Squiggle, MovesEachComponentByACosineOfTheOtherTwo) {  // Eq. 5
    const Squiggle r(plain(0.2, 1.0));
    const Vec3 y(0.3, 0.4, 0.0);
    const Vec3 z = r(y, 0.5);
    EXPECT_NEAR(z.x, 0.3 + 0.2 * std::cos(2 * kPi * 0.4), 1e-14);  // sqrt(y2^2 + y3^2) = 0.4
    EXPECT_NEAR(z.y, 0.4 + 0.2 * std::cos(2 * kPi * 0.3), 1e-14);  // sqrt(y3^2 + y1^2) = 0.3
    EXPECT_NEAR(z.z, 0.0 - 0.2, 1e-14);                            // sqrt(y1^2 + y2^2) = 0.5
}

TEST(Squiggle, NoiseBoxesScaleAmplitudeAndWavelength) {
    SquiggleParams noisy = plain(0.1, 0.5);
    noisy.amplitudeNoise = NoiseBoxParams{2.0, 2.0, 4.0, 1.0, 0.0};   // A = 2
    noisy.wavelengthNoise = NoiseBoxParams{2.0, 2.0, 4.0, 1.0, 0.0};  // Lambda = 2
    const Squiggle a(noisy), b(plain(0.2, 1.0));
    test::Random rng;
    for (int i = 0; i < 100; ++i) {
        const Vec3 y = rng.vec(-3.0, 3.0);
        const Vec3 da = a(y, 0.5) - y, db = b(y, 0.5) - y;
        EXPECT_NEAR(da.x, db.x, 1e-13);
        EXPECT_NEAR(da.y, db.y, 1e-13);
        EXPECT_NEAR(da.z, db.z, 1e-13);
    }
}

TEST(Squiggle, AmplitudeAdaptsToIntensity) {  // Eq. 8 form: a = a0 base^k
    SquiggleParams p = plain(0.1, 1.0);
    p.amplitude = Adaptive{0.1, 2.0, 2.0};
    const Squiggle r(p);
    const Vec3 y(0.2, 0.3, 0.1);
    const Vec3 dark = r(y, 0.2) - y, bright = r(y, 0.8) - y;
    EXPECT_NEAR(bright.x, 2.0 * dark.x, 1e-15);
    EXPECT_NEAR(bright.z, 2.0 * dark.z, 1e-15);
}

TEST(Squiggle, IsContinuous) {
    SquiggleParams p = plain(0.3, 0.8);
    p.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 2.0, 1.0};
    p.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 2.0, 2.0};
    const Squiggle r(p);
    test::Random rng(5);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 y = rng.vec(-4.0, 4.0);
        const Vec3 d = r(y + Vec3(1e-9, -1e-9, 1e-9), 0.5) - r(y, 0.5);
        EXPECT_LT(std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z), 1e-6);
    }
}

// The noise boxes' gradients and J_R are analytic; central differences agree
// away from voxel faces (where the trilinear gradient jumps).
TEST(Squiggle, JacobianIsTheDerivativeOfEq5) {
    SquiggleParams p = plain(0.2, 0.7);
    p.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 4.0, 2.0, 1.0};
    p.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 4.0, 2.0, 2.0};
    const Squiggle r(p);
    const NoiseBox A(p.amplitudeNoise, Squiggle::kAmplitudeStream);
    test::Random rng(9);
    const double h = 1e-6;
    int checked = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 y = rng.vec(-3.0, 3.0);
        const Vec3 u = y * 2.0;  // lattice units: N / D = 2
        const Vec3 f = u - glm::floor(u);
        if (glm::any(glm::lessThan(f, Vec3(1e-3))) || glm::any(glm::greaterThan(f, Vec3(1.0 - 1e-3)))) continue;
        const Mat3 J = r.jacobian(y, 0.2, 0.7);
        Mat3 same;
        EXPECT_EQ(r.applyWithJacobian(y, 0.2, 0.7, same), r.apply(y, 0.2, 0.7));  // the same bits as R itself
        const Vec3 gA = A.gradient(y);
        for (int m = 0; m < 3; ++m) {
            Vec3 e(0.0);
            e[m] = h;
            const Vec3 d = (r(y + e, 0.5) - r(y - e, 0.5)) / (2.0 * h) - e / h;  // dR/dy_m - e_m
            EXPECT_NEAR(J[m].x, d.x, 1e-6) << "column " << m;
            EXPECT_NEAR(J[m].y, d.y, 1e-6);
            EXPECT_NEAR(J[m].z, d.z, 1e-6);
            EXPECT_NEAR(gA[m], (A(y + e) - A(y - e)) / (2.0 * h), 1e-6);
        }
        ++checked;
    }
    EXPECT_GT(checked, 400);
    EXPECT_EQ(Squiggle().jacobian(Vec3(1, 2, 3), 0.2, 0.7), Mat3(0.0));  // the identity bends nothing
}

// Eq. 10 through R: a squiggled slab draws a band of even width on the
// surface. On a unit sphere (Q-map space = object space), walk across the
// band of one slab set (normal x) along the steepest direction of d on the
// surface and measure where inside() says in: within 10% of w for 95% of
// the crossings. Without R's width change (widthChange ignored in
// SlabSets::halfWidths) 32 of the 150 are; mutation-checked.
TEST(Squiggle, SquiggledSlabsKeepTheirWidthOnTheSurface) {
    QMapParams p;
    p.squiggle = plain(0.05, 0.7);
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.8, 1.2, 4.0, 2.0, 3.0};
    p.gap = Adaptive{0.4, 1.0, 0.0};
    p.width = Adaptive{0.04, 1.0, 0.0};
    p.slabSets = {SlabSetParams{}};
    p.slabSets[0].normal = Vec3(1, 0, 0);
    p.marks = {"01"};
    const QMap q(p);
    const double w = 0.04, I = 0.5, h = 1e-6, step = 2e-5;
    test::Random rng(17);
    int measured = 0, even = 0;
    while (measured < 150) {
        const Vec3 p0 = rng.unit();
        auto d = [&](const Vec3& y) { return q.squiggle(y, I).x; };  // Eq. 13 for m = x, q = 0
        Vec3 grad;
        for (int m = 0; m < 3; ++m) {
            Vec3 e(0.0);
            e[m] = h;
            grad[m] = (d(p0 + e) - d(p0 - e)) / (2.0 * h);
        }
        const Vec3 gt = grad - glm::dot(grad, p0) * p0;  // on the surface
        if (glm::length(gt) < 0.5) continue;              // grazing: the band is wide and curved
        const Vec3 t = glm::normalize(gt);
        auto at = [&](double s) { return std::cos(s) * p0 + std::sin(s) * t; };  // the great circle
        // The in-runs along s in [-0.15, 0.15]; keep the one nearest 0 that ends inside the window.
        double best = 1e9, width = 0.0;
        bool rose = false;  // a run began inside the window
        double start = 0.0;
        bool was = q.inside(at(-0.15), at(-0.15), I);
        for (double s = -0.15 + step; s <= 0.15; s += step) {
            const bool now = q.inside(at(s), at(s), I);
            if (now && !was) start = s, rose = true;
            if (!now && was && rose) {
                const double mid = 0.5 * (start + s);
                if (std::fabs(mid) < best) best = std::fabs(mid), width = s - start;
            }
            was = now;
        }
        if (width == 0.0) continue;
        ++measured;
        even += std::fabs(width / w - 1.0) < 0.1;
    }
    EXPECT_GE(even, 0.95 * measured) << even << " of " << measured << " crossings within 10% of w";
}

}  // namespace
}  // namespace qmap
