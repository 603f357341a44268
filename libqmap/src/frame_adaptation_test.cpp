// M's scale and rotation and the fracture's angle adapting to I
// (docs/qmap-reference.md, section 5.1.1): stepped per band as gap is
// (Eq. 8's k = min(floor(bands I), bands - 1)), the adaptive part A applied
// first (y = A^-1 M p), one fracture table per angle band.
#include <qmap/fracture.h>
#include <qmap/pattern.h>
#include <qmap/qmap.h>
#include <qmap/reader.h>
#include <qmap/stack.h>
#include <qmap/transform.h>
#include <qmap/validate.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace qmap {
namespace {

// The intensity at the middle of band k of n.
double midBand(int k, int n) { return (k + 0.5) / n; }

void expectNear(const Vec3& a, const Vec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

QMapParams fixedFrame() {
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.5)).followedBy(Transform::rotate(Vec3(10.0, 20.0, 30.0)));
    return p;
}

TEST(FrameAdaptation, OffByDefault) {
    const QMapParams p = fixedFrame();
    EXPECT_FALSE(p.frameAdaptation.adapts());
    const QMap m(p);
    test::Random rng(3);
    for (int i = 0; i < 200; ++i) {
        const Vec3 x = rng.vec(-4.0, 4.0), n = rng.unit();
        const double I = rng.uniform();
        ASSERT_EQ(m.toQMapSpace(x, I), m.toQMapSpace(x));
        ASSERT_EQ(m.normalToQMapSpace(n, I), m.normalToQMapSpace(n));
    }
    // A base without bands, or bands without a base, adapts nothing.
    QMapParams q = p;
    q.frameAdaptation.scaleBase = Vec3(2.0);
    q.frameAdaptation.rotateBands = 4.0;
    EXPECT_FALSE(q.frameAdaptation.adapts());
}

// Band k of rotate_bands: as if `rotate k * rotate_base` were written before
// the block's transform items; band k of scale_bands: `scale scale_base^k`,
// before the rotation.
TEST(FrameAdaptation, BandKIsTheTransformWrittenFirst) {
    QMapParams p = fixedFrame();
    p.frameAdaptation.scaleBase = Vec3(2.0, 1.5, 1.0);
    p.frameAdaptation.scaleBands = 3.0;
    p.frameAdaptation.rotateBase = Vec3(0.0, 0.0, 30.0);
    p.frameAdaptation.rotateBands = 4.0;
    const QMap m(p);
    test::Random rng(5);
    for (int k = 0; k < 4; ++k) {
        const double I = midBand(k, 4);
        const double ks = std::fmin(std::floor(3.0 * I), 2.0);
        QMapParams q = fixedFrame();
        q.objectFromQMap = Transform::scale(Vec3(std::pow(2.0, ks), std::pow(1.5, ks), 1.0))
                               .followedBy(Transform::rotate(Vec3(0.0, 0.0, 30.0 * k)))
                               .followedBy(q.objectFromQMap);
        const QMap expected(q);
        for (int i = 0; i < 50; ++i) {
            const Vec3 x = rng.vec(-4.0, 4.0), n = rng.unit();
            expectNear(m.toQMapSpace(x, I), expected.toQMapSpace(x), 1e-12);
            expectNear(m.normalToQMapSpace(n, I), expected.normalToQMapSpace(n), 1e-12);
        }
    }
}

// G sees the adapted frame: one slab set (normal x) whose planes, at band k,
// are the planes of a Q-map rotated by k * 40 degrees about z and scaled by
// 2^k, object transforms included.
TEST(FrameAdaptation, MarksFollowTheBandsFrame) {
    QMapParams p;
    p.slabSets = {SlabSetParams{}};
    p.slabSets[0].normal = Vec3(1.0, 0.0, 0.0);
    p.gap = Adaptive{0.2, 1.0, 0.0};
    p.width = Adaptive{0.05, 1.0, 0.0};
    p.marks = {"01"};
    p.widthAdjust = false;
    p.frameAdaptation.rotateBase = Vec3(0.0, 0.0, 40.0);
    p.frameAdaptation.rotateBands = 3.0;
    p.frameAdaptation.scaleBase = Vec3(2.0);
    p.frameAdaptation.scaleBands = 3.0;
    QMap m(p);
    const Transform object = Transform::rotate(Vec3(0.0, 90.0, 0.0)).followedBy(Transform::translate(Vec3(1.0, 2.0, 3.0)));
    m.transform(object);
    test::Random rng(7);
    long differ = 0, filtered = 0;
    for (int k = 0; k < 3; ++k) {
        const double I = midBand(k, 3);
        QMapParams q = p;
        q.frameAdaptation = FrameAdaptation{};
        q.objectFromQMap = Transform::scale(Vec3(std::pow(2.0, k))).followedBy(Transform::rotate(Vec3(0.0, 0.0, 40.0 * k)));
        QMap expected(q);
        expected.transform(object);
        for (int i = 0; i < 4000; ++i) {
            const Vec3 x = rng.vec(-3.0, 3.0), n = rng.unit();
            const bool in = m.inside(x, n, I);
            ASSERT_EQ(in, expected.inside(x, n, I)) << "band " << k << " point " << i;
            ShadeInput s{x, n, Rgb{I, I, I}, Rgb{0.5, 0.5, 0.5}, 1.0};
            ASSERT_EQ(m.coverage(s, I), in ? 1.0 : 0.0);
            // Filtered: the footprint's extent along the band's slab normal.
            s.direction = rng.unit();
            s.footprint = 0.03;
            ASSERT_NEAR(m.coverage(s, I), expected.coverage(s, I), 1e-9) << "band " << k << " point " << i;
            filtered += m.coverage(s, I) > 0.0 && m.coverage(s, I) < 1.0;
        }
        if (k > 0) {  // and the bands above the darkest really are another picture
            QMap band0(p);
            band0.transform(object);
            for (int i = 0; i < 1000; ++i) {
                const Vec3 x = rng.vec(-3.0, 3.0), n = rng.unit();
                differ += band0.inside(x, n, I) != band0.inside(x, n, 0.0);
            }
        }
    }
    EXPECT_GT(differ, 200);
    EXPECT_GT(filtered, 1000);  // the footprint reaches a slab edge often
}

// The full model (squiggle, fracture, three sets) with its frame rotating by
// `rotate` and scaling by `scale` per band, and its fracture angle growing by
// angleBase per band.
QMapParams adaptingFullModel(const Vec3& rotate, double rotateBands, double scale, double scaleBands, double angleBase,
                             double angleBands) {
    QMapParams p = test::fullModel();
    p.frameAdaptation.rotateBase = rotate;
    p.frameAdaptation.rotateBands = rotateBands;
    p.frameAdaptation.scaleBase = Vec3(scale);
    p.frameAdaptation.scaleBands = scaleBands;
    p.fracture->angleBase = angleBase;
    p.fracture->angleBands = angleBands;
    return p;
}

// The darkest band is the fixed Q-map, bit for bit, on every path (squiggle,
// fracture, Eq. 10 through R, filtered and not): the adaptive general path
// (general_path.h with Adapts, adaptive_path.h) is the fixed one in band 0.
TEST(FrameAdaptation, DarkestBandIsTheFixedQMap) {
    const QMapParams fixed = test::fullModel();
    const QMapParams p = adaptingFullModel(Vec3(0.0, 15.0, 30.0), 2.0, 0.7, 2.0, 1.5, 2.0);
    const QMap a(p), b(fixed);
    test::Random rng(11);
    long same = 0, total = 0;
    for (int i = 0; i < 4000; ++i) {
        ShadeInput in{rng.vec(-3.0, 3.0), rng.unit(), Rgb{}, Rgb{0.5, 0.5, 0.5}, 1.0,
                      rng.unit(), i % 2 ? 0.01 : 0.0};
        const double I0 = rng.uniform(0.34, 0.4999);  // band 0 of 2; the model's cross-hatch (marks band 1 of 3)
        ASSERT_EQ(a.coverage(in, I0), b.coverage(in, I0)) << i;
        ASSERT_EQ(a.inside(in.position, in.normal, I0), b.inside(in.position, in.normal, I0)) << i;
        const double I1 = rng.uniform(0.5, 0.66);  // band 1 of 2; still the cross-hatch
        same += a.coverage(in, I1) == b.coverage(in, I1);
        ++total;
    }
    EXPECT_LT(same, total * 85 / 100);  // a lighter band differs
}

TEST(FractureAngle, EachBandHasItsAngle) {
    QMapParams p;
    p.fracture = FractureParams{10.0, 2.0, 4.0, 3.0, 2.0, 3.0};  // 10, 20, 40 degrees
    const QMap m(p);
    test::Random rng(13);
    for (int k = 0; k < 3; ++k) {
        const Fracture expected(FractureParams{10.0 * std::pow(2.0, k), 2.0, 4.0, 3.0});
        for (int i = 0; i < 500; ++i) {
            const Vec3 z = rng.vec(-5.0, 5.0), n = rng.unit();
            Vec3 got[QMap::kMaxImages], gotN[QMap::kMaxImages], want[QMap::kMaxImages], wantN[QMap::kMaxImages];
            const int count = m.fracture(z, n, midBand(k, 3), got, gotN);
            ASSERT_EQ(count, expected(z, n, want, wantN));
            for (int j = 0; j < count; ++j) {
                ASSERT_EQ(got[j], want[j]);
                ASSERT_EQ(gotN[j], wantN[j]);
            }
        }
    }
    // Without angle bands the fracture is the block's at every I.
    QMapParams q = p;
    q.fracture->angleBands = 0.0;
    const QMap fixed(q);
    const Fracture block(FractureParams{10.0, 2.0, 4.0, 3.0});
    Vec3 got[QMap::kMaxImages], want[QMap::kMaxImages];
    for (int i = 0; i < 200; ++i) {
        const Vec3 z = rng.vec(-5.0, 5.0);
        const int count = fixed.fracture(z, Vec3(0, 0, 1), 0.9, got, nullptr);
        ASSERT_EQ(count, block(z, Vec3(0, 0, 1), want, nullptr));
        for (int j = 0; j < count; ++j) ASSERT_EQ(got[j], want[j]);
    }
}

// The bound: all of a Q-map's fracture tables together hold no more boxes
// than one 64^3 table, so the largest Q-map stays under 24 MB.
TEST(FractureAngle, TablesStayWithinTheBound) {
    QMapParams p = test::largestModel();
    p.fracture = FractureParams{2.0, 4.0, 25.0, 3.0, 1.2, 16.0};  // 16 bands of 25^3 boxes
    const QMap m(p);
    EXPECT_LT(m.tableBytes(), 24u * 1024u * 1024u);
    EXPECT_GE(m.tableBytes(), 16u * 25u * 25u * 25u * sizeof(Mat3));  // one table per band is counted
    // Over the bound: 16 bands of 26^3 boxes, or 17 bands.
    p.fracture->samples = 26.0;
    const std::vector<Problem> problems = validate(p);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].keyword, "fracture.angle_bands");
    EXPECT_EQ(problems[0].message,
              "angle_bands * samples^3 must be <= 262144 (one table of samples^3 boxes per band; got 16 * 26^3 = 281216)");
    p.fracture->samples = 4.0;
    p.fracture->angleBands = 17.0;
    EXPECT_EQ(test::onlyProblem(p), "angle_bands must be a whole number in 0..16 (got 17)");
}

TEST(FractureAngle, EveryBandsAngleIsInRange) {
    QMapParams p;
    p.fracture = FractureParams{100.0, 1.0, 2.0, 0.0, 2.0, 2.0};  // 100, 200 degrees
    EXPECT_EQ(test::onlyProblem(p),
              "angle adapted over angle_bands must stay in 0..180 (got angle * angle_base^(angle_bands - 1) = 100 * 2^1 = 200)");
    p.fracture->angle = 90.0;  // 90, 180: allowed
    EXPECT_TRUE(validate(p).empty());
    p.fracture->angleBase = 0.0;
    EXPECT_EQ(test::onlyProblem(p), "angle_base must be > 0 (got 0)");
}

TEST(FrameAdaptation, BadValuesAreProblems) {
    QMapParams p;
    p.frameAdaptation.scaleBase = Vec3(1.0, 0.0, 1.0);
    p.frameAdaptation.scaleBands = 2.5;
    p.frameAdaptation.rotateBase = Vec3(0.0, NAN, 0.0);
    p.frameAdaptation.rotateBands = -1.0;
    const std::vector<Problem> problems = validate(p);
    ASSERT_EQ(problems.size(), 4u);
    EXPECT_EQ(problems[0].message, "scale_base must be > 0 and finite in every component (got <1, 0, 1>)");
    EXPECT_EQ(problems[1].message, "scale_bands must be a whole number >= 0 (got 2.5)");
    EXPECT_EQ(problems[2].message, "rotate_base must be a finite vector (got <0, nan, 0>)");
    EXPECT_EQ(problems[3].message, "rotate_bands must be a whole number >= 0 (got -1)");
    QMapParams q;
    q.frameAdaptation.scaleBase = Vec3(1e-200, 1.0, 1.0);
    q.frameAdaptation.scaleBands = 3.0;  // 1e-400: 0
    const std::vector<Problem> top = validate(q);
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top[0].keyword, "scale_bands");
    EXPECT_NE(top[0].message.find("scale adapted over scale_bands must stay finite and > 0"), std::string::npos)
        << top[0].message;
}

// A stand-in pattern: the adaptive path draws slab sets only, so the evaluator is never called.
class Flat : public PatternEvaluator {
public:
    double value(const Vec3&, void*) const override { return 0.5; }
};

TEST(FrameAdaptation, NotWithPatterns) {
    QMapParams q;
    q.fracture = FractureParams{10.0, 2.0, 4.0, 3.0, 2.0, 3.0};  // the angle adapts
    q.patterns.push_back(PatternParams{std::make_shared<Flat>(), Adaptive{0.5, 1.0, 0.0}});
    q.marks = {"01"};  // one set: the pattern
    EXPECT_EQ(sentences(validate(q)), "the fracture's angle_bands cannot be used with a pattern");
    EXPECT_THROW(QMap{q}, InvalidParams);
    q.fracture->angleBands = 0.0;  // one angle: allowed
    EXPECT_TRUE(validate(q).empty()) << sentences(validate(q));
    QMapParams p;  // screen_gap: allowed (ScreenGap* below)
    p.frameAdaptation.rotateBase = Vec3(0.0, 0.0, 40.0);
    p.frameAdaptation.rotateBands = 2.0;
    p.screenGap = 0.02;
    p.imageWidth = 640.0;
    EXPECT_TRUE(validate(p).empty()) << sentences(validate(p));
}

// screen_gap (section 5.9) with an adaptive frame: in band 0 the marks are
// the fixed Q-map's screen-stable marks, bit for bit, on the squiggled,
// fractured, filtered model with its angle bands, and on the plain one with
// filter off.
TEST(FrameAdaptation, ScreenGapDarkestBandIsTheFixedQMap) {
    for (bool full : {true, false}) {
        QMapParams fixed = full ? test::fullModel() : QMapParams{};
        fixed.screenGap = 0.03;
        fixed.imageWidth = 320.0;
        fixed.filter = full;
        QMapParams p = fixed;
        p.frameAdaptation.rotateBase = Vec3(0.0, 15.0, 30.0);
        p.frameAdaptation.rotateBands = 2.0;
        p.frameAdaptation.scaleBase = Vec3(0.7);
        p.frameAdaptation.scaleBands = 2.0;
        if (full) p.fracture->angleBase = 1.5, p.fracture->angleBands = 2.0;
        const QMap a(p), b(fixed);
        test::Random rng(17);
        long same = 0, total = 0;
        for (int i = 0; i < 4000; ++i) {
            ShadeInput in{rng.vec(-3.0, 3.0), rng.unit(), Rgb{}, Rgb{0.5, 0.5, 0.5}, 1.0, rng.unit(),
                          rng.uniform(0.001, 0.1)};
            const double I0 = rng.uniform(0.34, 0.4999);  // band 0 of 2
            ASSERT_EQ(a.coverage(in, I0), b.coverage(in, I0)) << full << " " << i;
            const double I1 = rng.uniform(0.5, 0.66);  // band 1 of 2
            same += a.coverage(in, I1) == b.coverage(in, I1);
            ++total;
        }
        EXPECT_LT(same, total * 85 / 100) << full;  // a lighter band differs
    }
}

// One set of lines (normal x, gap 1, width 0.3) seen face-on on the plane
// z = 0, a footprint of W a pixel, with screen_gap's target T = 5 pixels.
QMapParams screenLines() {
    QMapParams p;
    SlabSetParams s;
    s.normal = Vec3(1.0, 0.0, 0.0);
    p.slabSets = {s};
    p.marks = {"01"};
    p.width.value = 0.3;
    p.screenGap = 0.05;
    p.imageWidth = 100.0;
    return p;
}

// Along the line from `from` in the unit direction `along`, over `length`,
// with the view and footprint W of `probe` (the plane z = 0, face-on unless
// it says otherwise): the mean distance between the starts of ink runs
// (coverage >= 1/2) and the mean coverage, sampled every W / 8.
struct Sweep {
    double period = 0.0, tone = 0.0;
};
ShadeInput faceOnZ(double W) {
    return ShadeInput{Vec3(0.0), Vec3(0.0, 0.0, 1.0), Rgb{}, Rgb{1.0, 1.0, 1.0}, 1.0, Vec3(0.0, 0.0, -1.0), W};
}
Sweep runAlong(const QMap& q, double I, const ShadeInput& probe, const Vec3& from, const Vec3& along,
               double length) {
    ShadeInput in = probe;
    const double step = in.footprint / 8.0;
    const int n = static_cast<int>(length / step);
    double first = -1.0, last = -1.0, sum = 0.0;
    int starts = 0;
    bool was = true;
    for (int i = 0; i < n; ++i) {
        in.position = from + along * (i * step);
        const double c = q.coverage(in, I);
        sum += c;
        const bool inked = c >= 0.5;
        if (inked && !was) {
            if (first < 0.0) first = i * step;
            last = i * step;
            ++starts;
        }
        was = inked;
    }
    Sweep r;
    r.period = starts > 1 ? (last - first) / (starts - 1) : 0.0;
    r.tone = sum / n;
    return r;
}

// A scale band keeps its ratio to band 0 with screen_gap, as Eq. 8's gap
// bands do: the octave is chosen through the band's frame without its scale
// (W = 1: lambda = log2(2 T W / g0) = 3.32, octave 3 with its in-between
// lines in, so 4 units apart in band 0 and 8 in band 1 of scale_base 2).
// Taken through the whole frame, the octave would undo the scale (4 and 4).
// The tone stays the object-space w / g = 0.3 in both.
TEST(FrameAdaptation, ScreenGapKeepsTheScaleBandsRatio) {
    QMapParams p = screenLines();
    p.frameAdaptation.scaleBase = Vec3(2.0);
    p.frameAdaptation.scaleBands = 2.0;
    const QMap q(p);
    const Sweep dark = runAlong(q, 0.25, faceOnZ(1.0), Vec3(0.3, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 400.0);
    const Sweep light = runAlong(q, 0.75, faceOnZ(1.0), Vec3(0.3, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), 400.0);
    EXPECT_NEAR(dark.period, 4.0, 0.05);
    EXPECT_NEAR(light.period, 8.0, 0.05);
    EXPECT_NEAR(dark.tone, 0.3, 0.02);
    EXPECT_NEAR(light.tone, 0.3, 0.02);
    // Without screen_gap the same frame gives 1 and 2 units (a finer
    // footprint, so that the 0.3 wide lines still reach 1/2).
    p.screenGap = 0.0;
    const QMap object(p);
    const Vec3 from(0.3, 0.0, 0.0), along(1.0, 0.0, 0.0);
    EXPECT_NEAR(runAlong(object, 0.25, faceOnZ(0.1), from, along, 40.0).period, 1.0, 0.02);
    EXPECT_NEAR(runAlong(object, 0.75, faceOnZ(0.1), from, along, 40.0).period, 2.0, 0.02);
}

// A rotation band turns the lines and their octave with them: on a plane
// seen at a slant, foreshortened along x by 4 (the footprint's extent along x
// is 4 W, along y W), with screen_foreshortening off each set keeps the
// target in its own direction, so the lines across x (band 0) are spaced
// like the lines across y (band 1, rotated 90 degrees about z) on screen.
TEST(FrameAdaptation, ScreenGapTakesTheOctaveThroughTheRotatedFrame) {
    QMapParams p = screenLines();
    p.screenForeshortening = false;
    p.frameAdaptation.rotateBase = Vec3(0.0, 0.0, 90.0);
    p.frameAdaptation.rotateBands = 2.0;
    const QMap q(p);
    // The plane z = 0 seen along (-sqrt(15), 0, -1) / 4: 4 W along x per pixel.
    const double W = 0.5;
    ShadeInput probe{Vec3(0.0), Vec3(0.0, 0.0, 1.0), Rgb{}, Rgb{1.0, 1.0, 1.0}, 1.0,
                     Vec3(-std::sqrt(15.0), 0.0, -1.0) / 4.0, W};
    const Vec3 from(0.3, 0.3, 0.0);
    const double across = runAlong(q, 0.25, probe, from, Vec3(1.0, 0.0, 0.0), 250.0).period;  // band 0: across x
    const double turned = runAlong(q, 0.75, probe, from, Vec3(0.0, 1.0, 0.0), 250.0).period;  // band 1: across y
    // On screen: across / (4 W) and turned / W pixels, each near the target
    // (within an octave), and equal: the octave followed the turned normal.
    EXPECT_GT(across / (4.0 * W), 2.5);
    EXPECT_LT(across / (4.0 * W), 10.0);
    EXPECT_NEAR(across / (4.0 * W), turned / W, 0.05 * turned / W);
    // (Through the fixed frame instead, band 1's octave would be the one of
    // x, 4 times too coarse for y: 16 pixels against 4.)
}

TEST(FrameAdaptation, ReaderItems) {
    EXPECT_EQ(BlockReader::item(Section::Block, "scale_base").kind, ItemKind::Vector);
    EXPECT_EQ(BlockReader::item(Section::Block, "rotate_base").kind, ItemKind::Vector);
    EXPECT_EQ(BlockReader::item(Section::Block, "scale_bands").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::Block, "rotate_bands").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::Fracture, "angle_base").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::Fracture, "angle_bands").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::SlabSet, "rotate_base").kind, ItemKind::None);
    BlockReader r;
    EXPECT_EQ(r.vector(Section::Block, "rotate_base", Vec3(0.0, 0.0, 45.0)), "");
    EXPECT_EQ(r.number(Section::Block, "rotate_bands", 2.0), "");
    EXPECT_EQ(r.vector(Section::Block, "scale_base", Vec3(-1.0)),
              "scale_base must be > 0 and finite in every component (got <-1, -1, -1>)");
    EXPECT_EQ(r.vector(Section::Block, "scale_base", Vec3(2.0)), "");
    EXPECT_EQ(r.number(Section::Block, "scale_bands", 2.0), "");
    r.transform(Transform::scale(Vec3(0.25)));
    EXPECT_EQ(r.open(Section::Fracture), "");
    EXPECT_EQ(r.number(Section::Fracture, "angle", 10.0), "");
    EXPECT_EQ(r.number(Section::Fracture, "angle_base", 2.0), "");
    EXPECT_EQ(r.number(Section::Fracture, "angle_bands", 1.5), "angle_bands must be a whole number in 0..16 (got 1.5)");
    EXPECT_EQ(r.number(Section::Fracture, "angle_bands", 2.0), "");
    EXPECT_EQ(r.close(Section::Fracture), "");
    const QMap m = r.build();
    EXPECT_EQ(m.params().frameAdaptation.rotateBase, Vec3(0.0, 0.0, 45.0));
    EXPECT_EQ(m.params().frameAdaptation.scaleBase, Vec3(2.0));
    EXPECT_EQ(m.params().fracture->angleBands, 2.0);
    // Light points (band 1): scale 2, then rotate 45, then the block's scale 0.25.
    const Vec3 p(1.0, 2.0, 3.0);
    const Transform band1 = Transform::scale(Vec3(2.0)).followedBy(Transform::rotate(Vec3(0.0, 0.0, 45.0)))
                                .followedBy(Transform::scale(Vec3(0.25)));
    expectNear(m.toQMapSpace(p, 0.9), Vec3(band1.inverse * glm::dvec4(p, 1.0)), 1e-12);
    EXPECT_EQ(m.toQMapSpace(p, 0.1), m.toQMapSpace(p));
    // A copy keeps its base's adaptation: qmap { Pen translate .. }.
    BlockReader copy(m);
    copy.transform(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    const QMap moved = copy.build();
    EXPECT_EQ(moved.params().frameAdaptation.rotateBands, 2.0);
    const Transform movedBand1 = band1.followedBy(Transform::translate(Vec3(1.0, 0.0, 0.0)));
    expectNear(moved.toQMapSpace(p, 0.9), Vec3(movedBand1.inverse * glm::dvec4(p, 1.0)), 1e-12);
}

// Shared tables, const evaluation: two threads shading an adaptive stack
// give the single-threaded results, and a fresh build gives the same.
TEST(FrameAdaptation, ThreadsAndRebuildsAgree) {
    const QMapParams p = adaptingFullModel(Vec3(0.0, 0.0, 25.0), 3.0, 1.5, 2.0, 2.0, 3.0);
    const Stack s({QMap(p), QMap(test::fullModel(8.0, 5.0))});
    const Stack again({QMap(p), QMap(test::fullModel(8.0, 5.0))});
    test::Random rng(17);
    std::vector<ShadeInput> inputs;
    for (int i = 0; i < 20000; ++i) {
        inputs.push_back(ShadeInput{rng.vec(-3.0, 3.0), rng.unit(), Rgb{rng.uniform(), rng.uniform(), rng.uniform()},
                                    Rgb{rng.uniform(), rng.uniform(), rng.uniform()}, rng.uniform(), rng.unit(),
                                    i % 3 == 0 ? 0.02 : 0.0});
    }
    EXPECT_EQ(test::firstThreadMismatch(s, inputs), -1);
    for (std::size_t i = 0; i < inputs.size(); ++i) ASSERT_EQ(again.shade(inputs[i]), s.shade(inputs[i])) << i;
}

}  // namespace
}  // namespace qmap
