// Anti-aliased marks (filter on): slab trains box-filtered over a pixel
// footprint, and the coverage that weights the in and out composites.
#include <qmap/marks.h>
#include <qmap/qmap.h>
#include <qmap/stack.h>
#include <qmap/slab_set.h>

#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace qmap {
namespace {

// The fraction of [d - f/2, d + f/2] in the slabs, by dense sampling.
double sampledCoverage(double d, double g, double w, double f, int samples = 20000) {
    int in = 0;
    for (int i = 0; i < samples; ++i) in += inSlab(d - 0.5 * f + f * (i + 0.5) / samples, g, w);
    return static_cast<double>(in) / samples;
}

TEST(SlabCoverage, AZeroFootprintIsThePointTest) {  // Eq. 11 exactly
    test::Random rng(7);
    for (int i = 0; i < 2000; ++i) {
        const double d = rng.uniform(-50.0, 50.0), g = rng.uniform(0.1, 3.0), w = rng.uniform(0.0, g);
        EXPECT_EQ(slabCoverage(d, g, w, 0.0), inSlab(d, g, w) ? 1.0 : 0.0) << d << " " << g << " " << w;
    }
}

TEST(SlabCoverage, ClosedFormMatchesTheSampledAverage) {
    test::Random rng(8);
    for (int i = 0; i < 300; ++i) {
        const double g = rng.uniform(0.2, 2.0), w = rng.uniform(0.0, g), d = rng.uniform(-20.0, 20.0);
        const double f = g * std::pow(10.0, rng.uniform(-2.0, 1.5));  // a hundredth of a slab to 30 slabs
        const double tolerance = (2.0 * f / g + 4.0) / 20000.0;  // each slab edge: one sample
        EXPECT_NEAR(slabCoverage(d, g, w, f), sampledCoverage(d, g, w, f), tolerance)
            << "d " << d << " g " << g << " w " << w << " f " << f;
    }
}

TEST(SlabCoverage, KnownValues) {
    const double g = 1.0, w = 0.5;
    EXPECT_DOUBLE_EQ(slabCoverage(0.0, g, w, 0.5), 1.0);   // exactly one slab, centred
    EXPECT_DOUBLE_EQ(slabCoverage(0.5, g, w, 0.5), 0.0);   // exactly one gap, centred
    EXPECT_DOUBLE_EQ(slabCoverage(0.25, g, w, 0.5), 0.5);  // half and half
    EXPECT_DOUBLE_EQ(slabCoverage(0.0, g, w, 1.0), 0.5);   // a whole period: w / g
    EXPECT_NEAR(slabCoverage(123.4, g, 0.2, 37.0), 0.2, 1e-12);  // whole periods: w / g anywhere
    EXPECT_DOUBLE_EQ(slabCoverage(0.3, g, 1.0, 0.4), 1.0);  // slabs as wide as the gap touch
    EXPECT_DOUBLE_EQ(slabCoverage(0.3, g, 0.0, 0.4), 0.0);  // no slabs
}

TEST(SlabCoverage, WideFootprintsTendToTheMean) {  // even when f is far beyond the range of k g
    EXPECT_NEAR(slabCoverage(0.1, 1.0, 0.3, 1e9), 0.3, 1e-8);
    EXPECT_DOUBLE_EQ(slabCoverage(0.1, 1.0, 0.3, std::numeric_limits<double>::infinity()), 0.3);
    EXPECT_EQ(slabCoverage(0.1, 1.0, 0.3, std::numeric_limits<double>::quiet_NaN()), 1.0);  // NaN: a point
}

TEST(SlabCoverage, IsContinuousInTheFootprint) {  // no step where the filter takes over
    const double d = 0.0499, g = 1.0, w = 0.1;  // just inside a slab
    EXPECT_EQ(slabCoverage(d, g, w, 0.0), 1.0);
    EXPECT_NEAR(slabCoverage(d, g, w, 1e-6), 1.0, 1e-9);
    EXPECT_NEAR(slabCoverage(d, g, w, 0.0004), 0.75, 1e-9);  // [0.0497, 0.0501]: three quarters in
}

TEST(MarkPolynomial, IsTheTruthTableAtCornersAndItsExpectationInside) {
    test::Random rng(12);
    for (int sets = 1; sets <= 3; ++sets) {
        const unsigned n = 1u << sets;
        for (unsigned mask = 0; mask < (1u << n); ++mask) {
            double a[Marks::kPolynomialTerms];
            Marks::polynomial(mask, sets, a);
            for (unsigned r = 0; r < n; ++r) {  // corners: exactly the binary mark
                double c[3] = {};
                for (int s = 0; s < sets; ++s) c[s] = (r >> s) & 1u;
                EXPECT_EQ(Marks::evaluate(a, c), Marks::classify(mask, r) ? 1.0 : 0.0) << mask << " " << r;
            }
            for (int k = 0; k < 20; ++k) {  // inside: sum_r b_r prod_s (c_s or 1 - c_s)
                double c[3] = {};
                for (int s = 0; s < sets; ++s) c[s] = rng.uniform();
                double expected = 0.0;
                for (unsigned r = 0; r < n; ++r) {
                    if (!Marks::classify(mask, r)) continue;
                    double q = 1.0;
                    for (int s = 0; s < sets; ++s) q *= ((r >> s) & 1u) ? c[s] : 1.0 - c[s];
                    expected += q;
                }
                EXPECT_NEAR(Marks::evaluate(a, c), expected, 1e-14) << "mask " << mask << ", " << sets << " sets";
            }
        }
    }
}

// A plain Q-map with one set of planes z = k g ("01": in where the set is in).
QMapParams oneSet(double gap = 1.0, double width = 0.25) {
    QMapParams p;
    p.gap.value = gap;
    p.width.value = width;
    p.slabSets.resize(1);
    p.slabSets[0].normal = Vec3(0.0, 0.0, 1.0);
    p.marks = {"01"};
    return p;
}

ShadeInput at(const Vec3& p, const Vec3& n, const Vec3& dir, double footprint) {
    ShadeInput in{p, n, Rgb{0.5, 0.5, 0.5}, Rgb{0.2, 0.4, 0.8}, 1.0};
    in.direction = dir;
    in.footprint = footprint;
    return in;
}

TEST(QMapCoverage, WithoutAFootprintItIsInside) {
    const QMap m(test::fullModel());
    QMapParams off = test::fullModel();
    off.filter = false;
    const QMap mOff(off);
    test::Random rng(9);
    for (int i = 0; i < 3000; ++i) {
        const Vec3 p = rng.vec(-3.0, 3.0), n = rng.unit(), v = rng.unit();
        const double I = rng.uniform();
        const double expected = m.inside(p, n, I) ? 1.0 : 0.0;
        EXPECT_EQ(m.coverage(at(p, n, v, 0.0), I), expected);
        EXPECT_EQ(mOff.coverage(at(p, n, v, 0.05), I), expected);  // filter off: footprint ignored
    }
}

TEST(QMapCoverage, FaceOnMatchesTheAverageOverThePixel) {
    // The surface x = 0 (normal x), rays along -x, planes z = k g: the pixel
    // square of edge W covers z in [z0 - W/2, z0 + W/2] and the set's extent
    // is W, so the coverage is the slab train's average there.
    const QMap m(oneSet(1.0, 0.25));
    const Vec3 n(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0);
    test::Random rng(10);
    for (int i = 0; i < 200; ++i) {
        const double z0 = rng.uniform(-3.0, 3.0), W = rng.uniform(0.05, 3.0);
        EXPECT_NEAR(m.coverage(at(Vec3(0.0, 0.3, z0), n, v, W), 0.5), sampledCoverage(z0, 1.0, 0.25, W), 2e-4);
    }
}

TEST(QMapCoverage, ObliqueRaysStretchTheFootprint) {
    // Tilting the ray by 60 degrees in the x-z plane stretches the footprint
    // along z by 1 / cos 60 = 2: the same coverage as a face-on footprint of 2 W.
    const QMap m(oneSet(1.0, 0.25));
    const Vec3 n(1.0, 0.0, 0.0);
    const double c = std::cos(M_PI / 3.0), s = std::sin(M_PI / 3.0);
    const Vec3 oblique(-c, 0.0, s), faceOn(-1.0, 0.0, 0.0);
    for (double z0 : {0.0, 0.2, 0.45, 1.7}) {
        const Vec3 p(0.0, 0.0, z0);
        EXPECT_NEAR(m.coverage(at(p, n, oblique, 0.3), 0.5), m.coverage(at(p, n, faceOn, 0.6), 0.5), 1e-12);
        // Tilting about the set's normal instead (in the x-y plane) leaves z alone.
        EXPECT_NEAR(m.coverage(at(p, n, Vec3(-c, s, 0.0), 0.3), 0.5), m.coverage(at(p, n, faceOn, 0.3), 0.5), 1e-12);
    }
    // Grazing: finite, and the average w / g.
    EXPECT_NEAR(m.coverage(at(Vec3(0.0, 0.0, 0.3), n, Vec3(0.0, 0.0, 1.0), 0.3), 0.5), 0.25, 1e-3);
}

TEST(QMapCoverage, ASurfaceInASlabPlaneStaysBinary) {  // d is constant over the footprint
    QMapParams p = oneSet(1.0, 0.25);
    p.widthAdjust = false;  // with Eq. 10 such a surface has width 0: always out
    const QMap m(p);
    const Vec3 n(0.0, 0.0, 1.0), v(0.3, 0.2, -1.0);
    EXPECT_EQ(m.coverage(at(Vec3(0.1, 0.2, 0.05), n, v, 5.0), 0.5), 1.0);
    EXPECT_EQ(m.coverage(at(Vec3(0.1, 0.2, 0.5), n, v, 5.0), 0.5), 0.0);
}

TEST(QMapCoverage, TheFootprintIsCarriedThroughM) {
    // scale 0.5 halves the marks: coverage of footprint W at p equals the
    // unscaled Q-map's coverage of 2 W at 2 p.
    QMapParams half = oneSet(1.0, 0.25);
    half.objectFromQMap = Transform::scale(Vec3(0.5));
    const QMap scaled(half), unscaled(oneSet(1.0, 0.25));
    const Vec3 n(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.2);
    for (double z0 : {0.05, 0.3, 0.61}) {
        const Vec3 p(0.0, 0.1, z0);
        EXPECT_NEAR(scaled.coverage(at(p, n, v, 0.2), 0.5), unscaled.coverage(at(2.0 * p, n, v, 0.4), 0.5), 1e-12);
    }
}

TEST(QMapCoverage, MarksCombineTheSetsAsIndependent) {
    // Two sets (z and y) on the surface x = 0, face-on: P = c_z + c_y - c_z c_y
    // for cross-hatch "0111", c_z c_y for dots "0001".
    QMapParams p = oneSet(1.0, 0.25);
    p.slabSets.resize(2);
    p.slabSets[1].normal = Vec3(0.0, 1.0, 0.0);
    p.marks = {"0111"};
    const QMap hatch(p);
    p.marks = {"0001"};
    const QMap dots(p);
    const Vec3 n(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0), x(0.0, 0.1, 0.2);
    const double W = 0.3, cz = slabCoverage(0.2, 1.0, 0.25, W), cy = slabCoverage(0.1, 1.0, 0.25, W);
    ASSERT_GT(cz, 0.0);
    ASSERT_GT(cy, 0.0);
    EXPECT_NEAR(hatch.coverage(at(x, n, v, W), 0.5), cz + cy - cz * cy, 1e-12);
    EXPECT_NEAR(dots.coverage(at(x, n, v, W), 0.5), cz * cy, 1e-12);
}

TEST(QMapCoverage, StaysInRangeForTheFullModel) {
    const QMap m(test::fullModel());
    test::Random rng(11);
    for (int i = 0; i < 3000; ++i) {
        const double P = m.coverage(at(rng.vec(-3.0, 3.0), rng.unit(), rng.unit(), rng.uniform(0.0, 2.0)), rng.uniform());
        EXPECT_GE(P, 0.0);
        EXPECT_LE(P, 1.0);
    }
    // Degenerate rays and footprints give a finite answer, never NaN.
    const Vec3 p(0.3, 0.2, 0.1), n(0.0, 0.0, 1.0);
    for (const Vec3& v : {Vec3(0.0), Vec3(1.0, 0.0, 0.0), Vec3(std::numeric_limits<double>::quiet_NaN())}) {
        for (double W : {1e-300, 0.1, 1e300, std::numeric_limits<double>::infinity()}) {
            const double P = m.coverage(at(p, n, v, W), 0.4);
            EXPECT_TRUE(P >= 0.0 && P <= 1.0) << P;
        }
    }
}

TEST(QMapFolded, PlainQMapsMatchTheGeneralPath) {
    // Without squiggle and fracture the sets are folded into object space
    // (d = p . M^T m + k). A squiggle of amplitude 1e-300 moves no point by a
    // bit but takes the general path (M p, then the sets): the two must agree,
    // binary and filtered, but for rounding at slab edges.
    QMapParams plain;
    plain.objectFromQMap = Transform::scale(Vec3(0.3, 0.5, 0.2))
                               .followedBy(Transform::rotate(Vec3(20.0, -35.0, 50.0)))
                               .followedBy(Transform::translate(Vec3(0.7, -1.1, 2.3)));
    plain.gap = Adaptive{0.4, 2.0, 3.0};
    plain.width = Adaptive{0.1, 1.5, 2.0};
    plain.slabSets.resize(3);
    plain.slabSets[0].normal = Vec3(1.0, 2.0, 0.5);
    plain.slabSets[1].normal = Vec3(0.0, 1.0, -1.0);
    plain.slabSets[1].origin = Vec3(0.1, 0.2, 0.3);
    plain.slabSets[2].normal = Vec3(0.3, 0.0, 1.0);
    plain.marks = {"01111111", "00010111", "00000001"};
    QMapParams general = plain;
    general.squiggle.amplitude.value = 1e-300;
    const QMap folded(plain), reference(general);
    test::Random rng(13);
    int binaryMismatches = 0, filteredMismatches = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        ShadeInput in = at(rng.vec(-5.0, 5.0), rng.unit(), rng.unit(), 0.0);
        const double I = rng.uniform();
        binaryMismatches += folded.inside(in.position, in.normal, I) != reference.inside(in.position, in.normal, I);
        in.footprint = rng.uniform(0.0, 0.3);
        filteredMismatches += !(std::fabs(folded.coverage(in, I) - reference.coverage(in, I)) < 1e-9);
    }
    EXPECT_LE(binaryMismatches, n / 2000) << "binary marks differ beyond rounding at edges";
    EXPECT_LE(filteredMismatches, n / 2000) << "filtered coverages differ beyond rounding";
    // A zero normal takes the general path's rule (no Eq. 10) in both.
    const Vec3 p(0.2, 0.3, 0.4);
    EXPECT_EQ(folded.inside(p, Vec3(0.0), 0.5), reference.inside(p, Vec3(0.0), 0.5));
}

TEST(StackFilter, CoverageWeightsTheInAndOutComposites) {
    // Black ink on white paper: the colour is 1 - P, grey at the slab edges.
    const Stack s({QMap(oneSet(1.0, 0.25))});
    const Vec3 n(1.0, 0.0, 0.0), v(-1.0, 0.0, 0.0);
    const double W = 0.25;
    for (double z0 : {0.0, 0.1, 0.125, 0.2, 0.5}) {
        const double P = slabCoverage(z0, 1.0, 0.25, W);
        const Colour c = s.shade(at(Vec3(0.0, 0.0, z0), n, v, W));
        EXPECT_NEAR(c.r, 1.0 - P, 1e-12) << z0;
        EXPECT_NEAR(c.g, 1.0 - P, 1e-12);
        EXPECT_EQ(c.a, 1.0);
    }
}

TEST(StackFilter, UsesFootprintOnlyWhenItCanMatter) {
    QMapParams photo = test::fullModel();
    test::makePhotoreal(photo);
    QMapParams off = test::fullModel();
    off.filter = false;
    EXPECT_TRUE(QMap(test::fullModel()).usesFootprint());
    EXPECT_FALSE(QMap(photo).usesFootprint());
    EXPECT_FALSE(QMap(off).usesFootprint());
    EXPECT_FALSE(Stack({QMap(photo), QMap(off)}).usesFootprint());
    EXPECT_TRUE(Stack({QMap(photo), QMap(test::fullModel())}).usesFootprint());
    EXPECT_NE(off.toString().find("filter off"), std::string::npos);
}

}  // namespace
}  // namespace qmap
