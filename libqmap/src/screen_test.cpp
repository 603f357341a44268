// Screen-stable marks (screen_gap, qmap/screen.h): octaves that nest, lines
// that never move, tone kept through the fade, spacing on screen near the
// target, and no swimming in a dolly.
#include <qmap/qmap.h>
#include <qmap/reader.h>
#include <qmap/screen.h>
#include <qmap/stack.h>
#include <qmap/validate.h>

#include "../bench/screen_sim.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <set>
#include <vector>

namespace qmap {
namespace {

constexpr double kGap = 1.0, kWidth = 0.3;  // r = w / g = 0.3
constexpr double kScreenGap = 0.05, kImageWidth = 100.0;  // T = 5 pixels

QMapParams lines(bool filter, double screenGap = kScreenGap) {
    QMapParams p;
    SlabSetParams s;
    s.normal = Vec3(1.0, 0.0, 0.0);
    p.slabSets = {s};
    p.marks = {"01"};
    p.gap.value = kGap;
    p.width.value = kWidth;
    p.filter = filter;
    p.screenGap = screenGap;
    p.imageWidth = kImageWidth;
    return p;
}

// A face-on view of the plane y = 0 at x = d: the set's extent is W itself.
ShadeInput faceOn(double d, double W) {
    ShadeInput in;
    in.position = Vec3(d, 0.0, 0.0);
    in.normal = Vec3(0.0, 1.0, 0.0);
    in.direction = Vec3(0.0, -1.0, 0.0);
    in.light = Rgb{1.0, 1.0, 1.0};
    in.diffuse = Rgb{1.0, 1.0, 1.0};
    in.diffuseOpacity = 1.0;
    in.footprint = W;
    return in;
}

// The footprint at which lambda = log2(2 T W / g) is `lambda`.
double footprintAt(double lambda) { return std::exp2(lambda) * kGap / (2.0 * kScreenGap * kImageWidth); }

TEST(ScreenOctave, TheOctaveIsTheFloorOfLambdaAndTheFadeHasRigidEnds) {
    for (int o = -6; o <= 6; ++o) {
        const ScreenOctave a = screenOctave(footprintAt(o + 0.5), kGap, kScreenGap * kImageWidth);
        EXPECT_EQ(a.octave, o);
        EXPECT_NEAR(a.phase, 0.5, 1e-9);
        EXPECT_NEAR(a.fade, 0.5, 1e-9);
        EXPECT_TRUE(a.fading());
        EXPECT_EQ(screenOctave(footprintAt(o + 0.1), kGap, 5.0).fade, 1.0);  // all in-between lines
        EXPECT_EQ(screenOctave(footprintAt(o + 0.9), kGap, 5.0).fade, 0.0);  // none
    }
    EXPECT_EQ(screenOctave(0.0, kGap, 5.0).octave, 0);  // no footprint: the object-space marks
    EXPECT_EQ(screenOctave(0.0, kGap, 5.0).fade, 0.0);
    EXPECT_EQ(screenOctave(NAN, kGap, 5.0).octave, 0);
    EXPECT_EQ(screenOctave(1e300, kGap, 5.0).octave, kScreenMaxOctave);
    EXPECT_EQ(screenOctave(1e-300, kGap, 5.0).octave, -kScreenMaxOctave);
}

// The ink runs along d in [0, span) at footprint W (filter off: point tests),
// as their centres.
std::vector<double> lineCentres(const QMap& m, double W, double span, double step) {
    std::vector<double> centres;
    double start = 0.0;
    bool run = false;
    for (double d = -8.0; d < span + 8.0; d += step) {
        const bool ink = m.coverage(faceOn(d, W), 1.0) >= 0.5;
        if (ink && !run) start = d, run = true;
        if (!ink && run) {
            const double c = 0.5 * (start + d - step);
            if (c >= 0.0 && c < span) centres.push_back(c);
            run = false;
        }
    }
    return centres;
}

TEST(ScreenMarks, OctavesNestAndNoLineMoves) {
    // Approaching (W shrinking over six octaves) only adds lines, each centred
    // on a plane of the set, and every line seen farther away is still there.
    const QMap m(lines(false));
    const double span = 64.0, step = 1.0 / 512.0;
    std::vector<double> previous;  // the lines at the last, larger footprint
    int steps = 0, added = 0;
    for (double lambda = 5.0; lambda > -1.0; lambda -= 1.0 / 8.0, ++steps) {
        const double W = footprintAt(lambda);
        const int o = static_cast<int>(std::floor(lambda));
        const double plane = std::ldexp(kGap, o - 1);  // every line is on a plane k g 2^(o-1)
        const std::vector<double> now = lineCentres(m, W, span, step);
        for (double c : now) {
            const double k = std::round(c / plane);
            ASSERT_NEAR(c, k * plane, 2.0 * step) << "lambda " << lambda;
        }
        for (double c : previous) {
            bool kept = false;
            for (double n : now) kept = kept || std::fabs(n - c) <= 2.0 * step;
            ASSERT_TRUE(kept) << "the line at " << c << " went at lambda " << lambda;
        }
        added += static_cast<int>(now.size()) - static_cast<int>(previous.size());
        previous = now;
    }
    EXPECT_GE(added, 200);  // lines did appear between lines: 64 / 16 at first, 64 / 0.5 at the end
}

// Mean coverage over d (whole periods of the coarsest octave), filter on.
double meanCoverage(const QMap& m, double W, int samples = 16384) {
    double sum = 0.0;
    const double span = 64.0;
    for (int i = 0; i < samples; ++i) sum += m.coverage(faceOn(span * (i + 0.5) / samples, W), 1.0);
    return sum / samples;
}

TEST(ScreenMarks, ToneIsKeptThroughTheFadeAndAcrossOctaves) {
    const QMap m(lines(true));
    double worst = 0.0;
    for (double lambda = -2.0; lambda < 4.0; lambda += 1.0 / 16.0) {
        const double mean = meanCoverage(m, footprintAt(lambda));
        worst = std::fmax(worst, std::fabs(mean - kWidth / kGap));
    }
    RecordProperty("worst_tone_error", std::to_string(worst));
    EXPECT_LT(worst, 0.01);  // the object-space Q-map's mean coverage, w / g
}

TEST(ScreenMarks, CoverageIsContinuousInTheFootprint) {
    // At fixed points, across every octave change and through the fade: no
    // jump (filter on and off: off, the point test flips only where an edge
    // passes, so at few points).
    const QMap on(lines(true)), off(lines(false));
    test::Random rng(18);
    double worstJump = 0.0;
    int flips = 0, points = 0;
    for (int o = -2; o <= 3; ++o) {
        for (double at : {0.0, kScreenFadeStart, kScreenFadeEnd}) {
            const double W = footprintAt(o + at);
            for (int i = 0; i < 400; ++i, ++points) {
                const double d = rng.uniform(0.0, 16.0);
                const double a = on.coverage(faceOn(d, W * (1.0 - 1e-7)), 1.0), b = on.coverage(faceOn(d, W * (1.0 + 1e-7)), 1.0);
                worstJump = std::fmax(worstJump, std::fabs(a - b));
                flips += (off.coverage(faceOn(d, W * (1.0 - 1e-7)), 1.0) != off.coverage(faceOn(d, W * (1.0 + 1e-7)), 1.0));
            }
        }
    }
    RecordProperty("worst_jump", std::to_string(worstJump));
    EXPECT_LT(worstJump, 1e-4);
    EXPECT_EQ(flips, 0) << "of " << points;
}

TEST(ScreenMarks, OffIsTheObjectSpaceQMapBitForBit) {
    // screen_gap 0 (the default): the image width changes nothing, and no footprint is asked for.
    QMapParams p = lines(false, 0.0);
    p.imageWidth = 1234.0;
    const QMap a(p), b(lines(false, 0.0));
    QMapParams q = lines(true, 0.0);
    q.imageWidth = 1234.0;
    const QMap c(q), d(lines(true, 0.0));
    test::Random rng(3);
    for (int i = 0; i < 2000; ++i) {
        const double x = rng.uniform(-10.0, 10.0), W = rng.uniform(0.0, 2.0);
        EXPECT_EQ(a.coverage(faceOn(x, W), 1.0), b.coverage(faceOn(x, W), 1.0));
        EXPECT_EQ(c.coverage(faceOn(x, W), 1.0), d.coverage(faceOn(x, W), 1.0));
    }
    EXPECT_EQ(a.params().toString(), b.params().toString());
    EXPECT_FALSE(a.usesFootprint());  // filter off, no screen_gap: no ray cones
    EXPECT_TRUE(QMap(lines(false)).usesFootprint());  // screen_gap needs the footprint even with filter off
    ScreenOctave o[3];
    EXPECT_FALSE(a.screenOctaves(faceOn(0.0, 1.0), o));
}

TEST(ScreenMarks, ASupersampleTakesItsPixelsOctave) {
    // A cone of a third of the pixel (antialiasing method 1, +R3) with the
    // whole pixel's footprint beside it: the pixel's octave, filtered over the cone.
    const QMap m(lines(true));
    for (double lambda = -1.0; lambda < 3.0; lambda += 0.1) {
        const double W = footprintAt(lambda);
        ShadeInput pixel = faceOn(0.0, W), sub = faceOn(0.0, W / 3.0);
        sub.pixelFootprint = W;
        ScreenOctave a[1], b[1];
        m.screenOctaves(pixel, a);
        m.screenOctaves(sub, b);
        EXPECT_NEAR(a[0].octave + a[0].phase, b[0].octave + b[0].phase, 1e-9);  // the same lambda
        ShadeInput third = faceOn(0.0, W / 3.0);  // without it: a finer octave
        ScreenOctave c[1];
        m.screenOctaves(third, c);
        EXPECT_LT(c[0].octave + c[0].phase, a[0].octave + a[0].phase - 1.5);
    }
}

TEST(ScreenMarks, NoFootprintGivesTheObjectSpaceMarks) {
    const QMap s(lines(false)), plain(lines(false, 0.0));
    for (double d = 0.0; d < 8.0; d += 0.01) EXPECT_EQ(s.coverage(faceOn(d, 0.0), 1.0), plain.coverage(faceOn(d, 0.0), 1.0));
}

TEST(ScreenMarks, BadValuesAreErrors) {
    QMapParams p = lines(true, 1.5);
    EXPECT_EQ(sentences(validate(p)), "screen_gap must be in 0..1 (got 1.5)");
    p = lines(true, -0.01);
    EXPECT_EQ(sentences(validate(p)), "screen_gap must be in 0..1 (got -0.01)");
    p = lines(true);
    p.imageWidth = 0.0;
    EXPECT_EQ(sentences(validate(p)), "image_width must be > 0 (got 0)");
    p.screenGap = 0.0;
    EXPECT_TRUE(validate(p).empty());  // off: the width is not used
    BlockReader r;
    EXPECT_EQ(BlockReader::item(Section::Block, "screen_gap").kind, ItemKind::Number);
    EXPECT_EQ(r.number(Section::Block, "screen_gap", 0.02), "");
    EXPECT_EQ(r.imageWidth(640.0), "");
    EXPECT_EQ(r.build().params().screenGap, 0.02);
    EXPECT_EQ(r.build().params().imageWidth, 640.0);
    EXPECT_EQ(r.imageWidth(-1.0), "image_width must be > 0 (got -1)");
    EXPECT_EQ(r.number(Section::Block, "screen_gap", 2.0), "screen_gap must be in 0..1 (got 2)");
}

TEST(ScreenMarks, ForeshorteningIsAFlagOnByDefault) {
    EXPECT_TRUE(QMapParams{}.screenForeshortening);
    BlockReader r;
    EXPECT_EQ(BlockReader::item(Section::Block, "screen_foreshortening").kind, ItemKind::Flag);
    EXPECT_EQ(r.number(Section::Block, "screen_gap", 0.02), "");
    EXPECT_TRUE(r.build().params().screenForeshortening);
    r.flag(Section::Block, "screen_foreshortening", false);
    EXPECT_FALSE(r.build().params().screenForeshortening);
    EXPECT_NE(r.build().params().toString().find("screen_foreshortening off"), std::string::npos)
        << r.build().params().toString();
}

// The dominant period (pixels) of rows of coverage: the Hann-windowed power
// spectrum (mean removed) summed over the rows, at periods from 2 pixels to
// two thirds of the band, on a fine grid of frequencies.
double dominantPeriod(const std::vector<std::vector<double>>& rows) {
    const int n = static_cast<int>(rows[0].size());
    double best = 0.0, bestPeriod = 0.0;
    for (double period = 2.0; period <= n / 1.5; period *= 1.01) {
        double power = 0.0;
        for (const std::vector<double>& row : rows) {
            double mean = 0.0;
            for (double v : row) mean += v / n;
            std::complex<double> s = 0.0;
            for (int x = 0; x < n; ++x) {
                const double hann = 0.5 - 0.5 * std::cos(2.0 * M_PI * (x + 0.5) / n);
                s += hann * (row[x] - mean) * std::polar(1.0, -2.0 * M_PI * x / period);
            }
            power += std::norm(s);
        }
        if (power > best) best = power, bestPeriod = period;
    }
    return bestPeriod;
}

// The wall's dominant spacing in the band of `band` columns from column x0.
double spacingAt(const QMap& m, const sim::WallCamera& cam, int x0, int band) {
    std::vector<std::vector<double>> rows;
    for (int y = cam.height / 4; y < 3 * cam.height / 4; y += 4) {
        std::vector<double> row;
        for (int x = x0; x < x0 + band; ++x) {
            Vec3 p;
            cam.wall(x, y, &p);
            row.push_back(m.coverage(cam.at(p), 1.0));
        }
        rows.push_back(row);
    }
    return dominantPeriod(rows);
}

// The wall's vertical lines (planes z = k g: across the wall's slant). With
// screen_foreshortening off they keep the target spacing on screen; on, the
// slant crowds them toward the far end.
QMapParams wall(double screenGap, double imageWidth, bool foreshortening = false) {
    QMapParams p = lines(true, screenGap);
    p.screenForeshortening = foreshortening;
    p.slabSets[0].normal = Vec3(0.0, 0.0, 1.0);  // vertical lines on the wall
    p.gap.value = 0.05;
    p.width.value = 0.015;
    p.imageWidth = imageWidth;
    return p;
}

double depthAt(const sim::WallCamera& cam, double x) {
    Vec3 p;
    cam.wall(x, cam.height / 2.0, &p);
    return p.z - cam.z;
}

// The wall's dominant spacing down the columns of the band of `band` columns
// from column x0 (lines along the wall's slant, as the planes y = k g draw).
double spacingDownAt(const QMap& m, const sim::WallCamera& cam, int x0, int band) {
    std::vector<std::vector<double>> columns;
    for (int x = x0; x < x0 + band; x += 4) {
        std::vector<double> column;
        for (int y = 0; y < cam.height; ++y) {
            Vec3 p;
            cam.wall(x, y, &p);
            column.push_back(m.coverage(cam.at(p), 1.0));
        }
        columns.push_back(column);
    }
    return dominantPeriod(columns);
}

TEST(ScreenMarks, SpacingOnScreenStaysNearTheTargetOverTwentyFoldDepth) {
    // screen_foreshortening off: the lines across the slant keep the spacing.
    const int W = 640, H = 96, band = 40;
    const sim::WallCamera cam(W, H, 0.0);
    const double target = 0.02 * W;  // 12.8 pixels
    const QMap screen(wall(0.02, W)), object(wall(0.0, W));
    const int far = static_cast<int>(cam.vanishingColumn()) + 4, near = W - band;
    const double depthRatio = depthAt(cam, far + band / 2) / depthAt(cam, near + band / 2);
    double lo = 1e9, hi = 0.0;
    for (int x0 = far; x0 <= near; x0 += band) {
        const double s = spacingAt(screen, cam, x0, band);
        lo = std::fmin(lo, s), hi = std::fmax(hi, s);
    }
    // Object space, where its lines are resolved (3 pixels or more): the spacing follows the depth.
    const double objectNear = spacingAt(object, cam, near, band), objectMid = spacingAt(object, cam, (near + far) / 2, band);
    RecordProperty("depth_ratio", std::to_string(depthRatio));
    RecordProperty("screen_spacing", std::to_string(lo) + ".." + std::to_string(hi));
    RecordProperty("object_spacing", std::to_string(objectMid) + ".." + std::to_string(objectNear));
    EXPECT_GE(depthRatio, 20.0);
    EXPECT_GE(lo, target / 2.0);
    EXPECT_LE(hi, target * 2.0);
    EXPECT_GT(objectNear / objectMid, 2.0);  // without the option the spacing follows the depth
}

TEST(ScreenMarks, WithForeshorteningLinesAlongTheSlantKeepTheSpacing) {
    // screen_foreshortening on (the default): the octave follows distance alone, so the
    // wall's horizontal lines (planes y = k g, along its slant) stay near the target from
    // the far end to the near one, and the vertical ones (across it) crowd toward the far
    // end, where they become their tone.
    const int W = 640, H = 128, band = 40;
    const sim::WallCamera cam(W, H, 0.0);
    const double target = 0.02 * W;  // 12.8 pixels
    QMapParams p = wall(0.02, W, true);
    p.slabSets[0].normal = Vec3(0.0, 1.0, 0.0);
    const QMap along(p);
    const int far = static_cast<int>(cam.vanishingColumn()) + 4, near = W - band;
    double lo = 1e9, hi = 0.0;
    for (int x0 = far; x0 <= near; x0 += band) {
        const double s = spacingDownAt(along, cam, x0, band);
        lo = std::fmin(lo, s), hi = std::fmax(hi, s);
    }
    RecordProperty("spacing_along", std::to_string(lo) + ".." + std::to_string(hi));
    EXPECT_GE(lo, target / 2.0);
    EXPECT_LE(hi, target * 2.0);
    // Across the slant: near the target close by, crowded far away.
    const QMap across(wall(0.02, W, true)), off(wall(0.02, W, false));
    const double nearSpacing = spacingAt(across, cam, near, band);
    EXPECT_GE(nearSpacing, target / 2.0);
    EXPECT_LE(nearSpacing, target * 2.0);
    // Far away the crowded lines are their tone: no contrast left, the mean kept.
    double lowest = 1.0, highest = 0.0, mean = 0.0;
    int n = 0;
    for (int x = far; x < far + 32; ++x) {
        Vec3 q;
        cam.wall(x, H / 2, &q);
        const double c = across.coverage(cam.at(q), 1.0);
        lowest = std::fmin(lowest, c), highest = std::fmax(highest, c), mean += c, ++n;
    }
    mean /= n;
    RecordProperty("far_coverage", std::to_string(lowest) + ".." + std::to_string(highest));
    EXPECT_LT(highest - lowest, 1e-9);
    EXPECT_NEAR(mean, 0.015 / 0.05, 1e-9);
    // Off, the same band still draws lines.
    double offLowest = 1.0, offHighest = 0.0;
    for (int x = far; x < far + 32; ++x) {
        Vec3 q;
        cam.wall(x, H / 2, &q);
        const double c = off.coverage(cam.at(q), 1.0);
        offLowest = std::fmin(offLowest, c), offHighest = std::fmax(offHighest, c);
    }
    EXPECT_GT(offHighest - offLowest, 0.5);
}

// A plane y = 0 seen at `slant` radians from its normal (the ray in the x-y
// plane), at x = d, with footprint W: the set of normal x lies across the slant.
ShadeInput slanted(double d, double W, double slant) {
    ShadeInput in = faceOn(d, W);
    in.direction = Vec3(std::sin(slant), -std::cos(slant), 0.0);
    return in;
}

TEST(ScreenMarks, ForeshorteningTakesTheOctaveFromTheSurfaceFacingTheRay) {
    QMapParams p = lines(true);
    const QMap on(p);
    p.screenForeshortening = false;
    const QMap off(p);
    for (double lambda : {-1.3, 0.2, 2.7}) {
        const double W = footprintAt(lambda);
        ScreenOctave face[1], a[1], b[1];
        on.screenOctaves(faceOn(0.0, W), face);
        on.screenOctaves(slanted(0.0, W, 1.2), a);   // cos 1.2 = 0.36: the footprint 2.76 W across
        off.screenOctaves(slanted(0.0, W, 1.2), b);
        EXPECT_EQ(a[0].octave, face[0].octave) << lambda;
        EXPECT_NEAR(a[0].phase, face[0].phase, 1e-12) << lambda;
        EXPECT_NEAR(b[0].octave + b[0].phase, lambda + std::log2(1.0 / std::cos(1.2)), 1e-9) << lambda;
        EXPECT_EQ(b[0].crowding, 0.0);  // off: no clamp
        EXPECT_NEAR(a[0].crowding, kScreenGap * kImageWidth * std::cos(1.2) / kGap, 1e-9);  // T cos / g0
    }
    // Filter off: no clamp, the marks stay binary.
    p.screenForeshortening = true;
    p.filter = false;
    ScreenOctave o[1];
    QMap(p).screenOctaves(slanted(0.0, footprintAt(0.2), 1.5), o);
    EXPECT_EQ(o[0].crowding, 0.0);
}

TEST(ScreenMarks, CrowdedLinesFadeToTheirToneContinuously) {
    // The slant sweeps from face-on to grazing at a fixed footprint: the lines'
    // period on screen falls from 5 pixels (T) toward 0. Their contrast (the
    // coverage's range over d) goes from whole to none between 4 and 2 pixels,
    // the tone (its mean) stays w / g, and the coverage at every d is continuous
    // in the slant.
    const QMap m(lines(true));
    const double W = footprintAt(0.2);
    const int samples = 2048;
    std::vector<double> before(samples, -1.0);
    double worstTone = 0.0, worstJump = 0.0, contrastAt3 = -1.0;
    const double step = 1.0 / 4096.0;
    for (double slant = 0.0; slant < 1.55; slant += step) {
        const double q = kScreenGap * kImageWidth * std::cos(slant);  // the period in pixels, at least
        double mean = 0.0, lo = 1.0, hi = 0.0;
        for (int i = 0; i < samples; ++i) {
            const double c = m.coverage(slanted(8.0 * (i + 0.5) / samples, W, slant), 1.0);
            mean += c / samples, lo = std::fmin(lo, c), hi = std::fmax(hi, c);
            if (before[i] >= 0.0) worstJump = std::fmax(worstJump, std::fabs(c - before[i]));
            before[i] = c;
        }
        worstTone = std::fmax(worstTone, std::fabs(mean - kWidth / kGap));
        if (q <= kScreenCrowdGrey) {
            EXPECT_LT(hi - lo, 1e-12) << "slant " << slant;
        }
        if (q >= kScreenCrowdFull) {
            EXPECT_GT(hi - lo, 0.5) << "slant " << slant;
        }
        if (contrastAt3 < 0.0 && q < 3.0) contrastAt3 = hi - lo;
    }
    RecordProperty("worst_tone_error", std::to_string(worstTone));
    RecordProperty("worst_jump", std::to_string(worstJump));
    EXPECT_LT(worstTone, 0.01);
    EXPECT_GT(contrastAt3, 0.05);  // half way, part of the contrast is left
    EXPECT_LT(worstJump, 0.02);    // no step anywhere in the sweep
}

TEST(ScreenMarks, ResolutionDoesNotChangeTheOctaves) {
    // The same view at 160 and 640 pixels across: the same octave at each wall point.
    // The frequency clamp's crowding is in pixels, as the filter is: four times as many.
    for (bool foreshortening : {false, true}) {
    const QMap small(wall(0.04, 160.0, foreshortening)), large(wall(0.04, 640.0, foreshortening));
    const sim::WallCamera a(160, 120, 0.0), b(640, 480, 0.0);
    int same = 0, all = 0;
    for (int y = 0; y < 120; y += 5) {
        for (int x = 30; x < 160; x += 3, ++all) {
            Vec3 p;
            a.wall(x, y, &p);
            ScreenOctave oa[1], ob[1];
            small.screenOctaves(a.at(p), oa);
            large.screenOctaves(b.at(p), ob);
            same += oa[0].octave == ob[0].octave && std::fabs(oa[0].phase - ob[0].phase) < 0.01 &&
                    std::fabs(4.0 * oa[0].crowding - ob[0].crowding) <= 0.01 * ob[0].crowding;  // pixels: 4 x as many
        }
    }
    EXPECT_GE(same, all * 95 / 100) << same << " of " << all << ", foreshortening " << foreshortening;
    }
}

TEST(ScreenMarks, NoSwimmingInADolly) {
    // 16 frames toward the wall: a surface point's ink changes only where an
    // octave fades between the frames (sim::windowsBetween).
    // With screen_foreshortening on, also where the frequency clamp changes a
    // set's contrast (sim::windowsBetween), counted apart.
    const int W = 160, H = 120;
    for (bool foreshortening : {false, true}) {
        QMapParams p = wall(0.04, W, foreshortening);
        p.slabSets.push_back(SlabSetParams{});  // and the y-normal set: a cross-hatch
        p.slabSets[1].normal = Vec3(0.0, 1.0, 0.0);
        p.marks = {"0111"};
        const QMap m(p);
        const std::string tag = foreshortening ? "_foreshortening" : "";
        const sim::Swimming s = sim::swimming(m, W, H, 16, 0.04, 4.0);  // toward the wall
        const sim::Swimming along = sim::swimming(m, W, H, 16, 0.24, 4.0, false);
        RecordProperty("swimming_share_along" + tag, std::to_string(along.share()));
        EXPECT_LT(along.share(), 0.01) << "foreshortening " << foreshortening;
        RecordProperty("swimming_share" + tag, std::to_string(s.share()));
        RecordProperty("changed_all" + tag, std::to_string(s.shareAll()));
        RecordProperty("changed_in_clamp" + tag, std::to_string(s.ink ? double(s.clampChanged) / s.ink : 0.0));
        EXPECT_GT(s.ink, 10000);
        EXPECT_GT(s.fadingChanged, 0);  // the fade does change ink (it is where lines appear)
        if (!foreshortening) {
            EXPECT_EQ(s.clamped, 0);
        }
        EXPECT_LT(s.share(), 0.01) << s.changed << " changed, " << s.fadingChanged << " fading, " << s.clampChanged
                                   << " in the clamp, of " << s.ink << ", foreshortening " << foreshortening;
    }
}

// Mean coverage over random points and normals (face-on views) of a Q-map
// with screen_gap at footprint W, and of the same Q-map without it (filter
// on, at a fifth of its gap).
std::pair<double, double> meanTones(const QMapParams& withScreen, double W, double I) {
    QMapParams q = withScreen;
    q.screenGap = 0.0;
    const QMap screen(withScreen), object(q);
    test::Random rng(5);
    double a = 0.0, b = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        ShadeInput in = faceOn(0.0, W);
        in.position = rng.vec(-100.0 * W, 100.0 * W);  // many periods of the coarsest octave
        in.normal = rng.unit();
        in.direction = -in.normal;
        const double c = screen.coverage(in, I);
        EXPECT_TRUE(c >= 0.0 && c <= 1.0);
        a += c / n;
        in.footprint = 0.2;
        b += object.coverage(in, I) / n;
    }
    return {a, b};
}

QMapParams crossHatch() {
    QMapParams p;  // the three default sets
    p.gap.value = 1.0;
    p.width.value = 0.25;
    p.gap.base = 2.0;
    p.gap.bands = 2.0;                      // Eq. 8: a gap per band
    p.marks = {"01111111", "00010111"};     // Eq. 14: marks per band
    p.imageWidth = kImageWidth;
    p.screenGap = kScreenGap;
    return p;
}

TEST(ScreenMarks, CombinesWithSetsSquiggleMarksAndBands) {
    // Tone over a footprint sweep within 0.05 of the object-space filtered
    // Q-map: three sets, gap bands, two marks, and a squiggle.
    QMapParams p = crossHatch();
    for (bool squiggle : {false, true}) {
        if (squiggle) p.squiggle.amplitude.value = 0.1, p.squiggle.wavelength.value = 3.0;
        for (double W : {0.2, 1.0, 4.0}) {
            for (double I : {0.2, 0.8}) {
                const auto [a, b] = meanTones(p, W, I);
                EXPECT_NEAR(a, b, 0.05) << "squiggle " << squiggle << " W " << W << " I " << I;
            }
        }
    }
}

TEST(ScreenMarks, WithAFractureTheToneIsApproximate) {
    // The fracture's images combine as 1 - prod (1 - P_i); at a coarse octave
    // the images' lines are the same lines, so the union is not the object-space
    // one. Measured 0.037; held to 0.05 (docs/qmap-reference.md section 5.9).
    QMapParams p = crossHatch();
    p.fracture = FractureParams{20.0, 4.0, 4.0, 1.0};
    double worst = 0.0;
    for (double W : {0.2, 1.0, 4.0}) {
        for (double I : {0.2, 0.8}) {
            const auto [a, b] = meanTones(p, W, I);
            worst = std::fmax(worst, std::fabs(a - b));
        }
    }
    RecordProperty("fracture_tone_error", std::to_string(worst));
    EXPECT_LT(worst, 0.05);
}

TEST(ScreenMarks, StacksShade) {
    Stack stack;
    stack.push_back(QMap(crossHatch()));
    QMapParams plain = crossHatch();
    plain.screenGap = 0.0;
    plain.filter = false;
    stack.push_back(QMap(plain));
    EXPECT_TRUE(stack.usesFootprint());
    const ShadeResult r = stack.shade(faceOn(0.3, 0.1));
    EXPECT_TRUE(std::isfinite(r.r) && r.a == 1.0);
}

}  // namespace
}  // namespace qmap
