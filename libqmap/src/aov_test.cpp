// AOVs of a camera hit (qmap/aov.h): recording changes no result, and what
// is recorded is what the stack computed.
#include <qmap/aov.h>
#include <qmap/lines.h>
#include <qmap/slab_set.h>
#include <qmap/stack.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "test_models.h"

namespace qmap {
namespace {

ShadeInput point(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-3.0, 3.0), c(0.0, 1.0);
    ShadeInput in;
    in.position = Vec3(u(rng), u(rng), u(rng));
    in.normal = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0.0, 0.0, 0.01));
    in.light = Rgb{c(rng), c(rng), c(rng)};
    in.diffuse = Rgb{c(rng), c(rng), c(rng)};
    in.diffuseOpacity = 1.0;
    in.direction = Vec3(0.0, 0.0, 1.0);
    in.footprint = 0.02 * c(rng);
    return in;
}

QMapParams hatch(bool filter, bool tone) {
    QMapParams p;
    p.objectFromQMap = Transform::scale(Vec3(0.2));
    p.gap = Adaptive{1.0, 2.0, 3.0};
    p.width = Adaptive{0.25, 1.0, 0.0};
    p.filter = filter;
    p.tone.on = tone;
    return p;
}

bool sameBits(const Colour& a, const Colour& b) { return std::memcmp(&a, &b, sizeof(Colour)) == 0; }

// Every kind of stack gives the same bits recorded or not, and its ink is
// 1 - prod (1 - c_i) of the Q-maps' coverages, each in [0, 1].
TEST(Aov, RecordingChangesNoResult) {
    std::vector<Stack> stacks;
    stacks.emplace_back(std::vector<QMap>{QMap(hatch(false, false))});
    stacks.emplace_back(std::vector<QMap>{QMap(hatch(true, false))});
    stacks.emplace_back(std::vector<QMap>{QMap(hatch(true, true))});
    stacks.emplace_back(std::vector<QMap>{QMap(test::fullModel()), QMap(hatch(true, false)), QMap(hatch(false, true))});
    stacks.emplace_back(std::vector<QMap>{});
    std::mt19937 rng(7);
    int inked = 0;
    AovSample reused;
    reused.shaded = true;
    for (double& c : reused.ink) c = 0.75;  // what a deeper stack left
    reused.band = 5;
    for (const Stack& stack : stacks) {
        for (int i = 0; i < 2000; ++i) {
            ShadeInput in = point(rng);
            const Colour plain = stack.shade(in);
            AovSample s;
            if (i % 2 == 1) {  // a sample used before, cleared, records as a new one
                s = reused;
                s.clear();
            }
            in.aov = &s;
            const Colour recorded = stack.shade(in);
            ASSERT_TRUE(sameBits(plain, recorded)) << stack.toString() << " point " << i;
            ASSERT_TRUE(s.shaded);
            EXPECT_EQ(s.qmaps, static_cast<int>(stack.size()));
            EXPECT_DOUBLE_EQ(s.intensity, intensity(in.light));
            double paper = 1.0;
            for (int k = 0; k < s.qmaps; ++k) {
                ASSERT_GE(s.ink[k], 0.0);
                ASSERT_LE(s.ink[k], 1.0);
                paper *= 1.0 - s.ink[k];
            }
            EXPECT_DOUBLE_EQ(s.stackInk, 1.0 - paper);
            inked += s.stackInk > 0.5;
            for (int k = s.qmaps; k < kAovMaxQMaps; ++k) ASSERT_EQ(s.ink[k], 0.0);
            if (stack.empty()) {
                EXPECT_EQ(s.band, -1);
                EXPECT_TRUE(std::isnan(s.d[0]) && std::isnan(s.gap[0]) && std::isnan(s.width[0]));
            }
            // a second shading of the same hit (a texture_map's next sub-texture) keeps the first's record
            const double ink = s.stackInk;
            ShadeInput other = point(rng);
            other.aov = &s;
            const Colour again = stack.shade(other);
            other.aov = nullptr;
            ASSERT_TRUE(sameBits(again, stack.shade(other)));
            EXPECT_EQ(s.stackInk, ink);
            reused = s;
        }
    }
    EXPECT_GT(inked, 1000);  // the marks lay ink somewhere
}

// The first Q-map's slab AOVs: with binary marks, a point is in where the
// recorded d, gap and width say it is in (Eq. 11-13), whatever the band.
TEST(Aov, SlabDistancesReproduceTheMarks) {
    QMapParams p = hatch(false, false);
    p.slabSets = {SlabSetParams{}, SlabSetParams{}};
    p.slabSets[0].normal = Vec3(1.0, 0.0, 0.0);
    p.slabSets[1].normal = Vec3(0.0, 1.0, 0.0);
    p.marks = {"0111"};  // in either set
    const Stack stack(std::vector<QMap>{QMap(p)});
    std::mt19937 rng(3);
    int in = 0, n = 0;
    for (int i = 0; i < 4000; ++i) {
        ShadeInput x = point(rng);
        AovSample s;
        x.aov = &s;
        stack.shade(x);
        ASSERT_EQ(s.band, static_cast<int>(band(3.0, s.intensity)));
        ASSERT_TRUE(std::isnan(s.d[2]) && std::isnan(s.gap[2]) && std::isnan(s.width[2]));
        bool inside = false;
        bool edge = false;
        for (int k = 0; k < 2; ++k) {
            ASSERT_DOUBLE_EQ(s.gap[k], adaptUp(p.gap, s.intensity));
            ASSERT_GE(s.width[k], 0.0);
            ASSERT_LE(s.width[k], 0.25 + 1e-12);
            const double e = s.d[k] - s.gap[k] * std::floor(s.d[k] / s.gap[k]);  // Eq. 12
            inside = inside || inSlab(s.d[k], s.gap[k], s.width[k]);
            edge = edge || std::fabs(e - s.width[k] / 2) < 1e-9 || std::fabs(s.gap[k] - e - s.width[k] / 2) < 1e-9;
        }
        if (edge) continue;
        ++n;
        in += inside;
        ASSERT_EQ(inside, s.stackInk == 1.0) << "point " << i;
    }
    EXPECT_GT(in, 200);
    EXPECT_GT(n - in, 200);
}

// Lines: composite records each kind's coverage only while the target's
// lines are armed.
TEST(Aov, LineCoverageIsRecordedWhenArmed) {
    const LineStyle style{LineStyleParams{}};
    LineCoverage c;
    c.coverage = {0.25, 0.5, 0.75};
    AovSample s;
    setAovTarget(&s);
    style.composite(Rgb{1.0, 1.0, 1.0}, c);
    EXPECT_EQ(s.lines[0], 0.0);  // not armed
    s.linesArmed = true;
    style.composite(Rgb{1.0, 1.0, 1.0}, c);
    setAovTarget(nullptr);
    EXPECT_EQ(s.lines[0], 0.25);
    EXPECT_EQ(s.lines[1], 0.5);
    EXPECT_EQ(s.lines[2], 0.75);
    c.coverage = {1.0, 1.0, 1.0};
    style.composite(Rgb{1.0, 1.0, 1.0}, c);  // no target
    EXPECT_EQ(s.lines[0], 0.25);
    // a stack with a line style arms the lines of its hit
    Stack lined(std::vector<QMap>{QMap(hatch(true, false))});
    lined.setLines(std::make_shared<const LineStyle>(LineStyleParams{}));
    AovSample t;
    std::mt19937 rng(1);
    ShadeInput x = point(rng);
    x.aov = &t;
    lined.shade(x);
    EXPECT_TRUE(t.linesArmed);
}

}  // namespace
}  // namespace qmap
