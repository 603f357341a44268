// Feature lines (docs/qmap-reference.md, section 14): validation, the stencil classification, coverage,
// compositing, and whole stencils traced through analytic scenes.
#include <qmap/lines.h>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace qmap {
namespace {

const Vec3 kView(0.0, 0.0, 1.0);  // rays along +z
const int kA = 1, kB = 2;         // object identities
const void* const A = &kA;
const void* const B = &kB;

LineHit hitAt(const void* object, const Vec3& p, const Vec3& n) { return LineHit{true, object, p, n}; }

// ---- validation ---------------------------------------------------------------

TEST(LinesValidate, DefaultsAreValid) { EXPECT_TRUE(validate(LineStyleParams{}).empty()); }

TEST(LinesValidate, NegativeWidthNamesKindKeywordAndRange) {
    EXPECT_EQ(checkLineValue(LineKind::Inner, LineKeyword::Width, -1),
              "inner width must be in 0..0.1 (a fraction of the image width) (got -1)");
    EXPECT_EQ(checkLineValue(LineKind::Profile, LineKeyword::Width, 0.0), "");
    EXPECT_NE(checkLineValue(LineKind::Profile, LineKeyword::Width, std::nan("")), "");
}

TEST(LinesValidate, AngleOutside0To180) {
    EXPECT_EQ(checkLineValue(LineKind::Inner, LineKeyword::Angle, 181), "inner angle must be in 0..180 degrees (got 181)");
    EXPECT_EQ(checkLineValue(LineKind::Inner, LineKeyword::Angle, -0.5), "inner angle must be in 0..180 degrees (got -0.5)");
    EXPECT_EQ(checkLineValue(LineKind::Inner, LineKeyword::Angle, 180), "");
}

TEST(LinesValidate, SamplesWholeIn4To64) {
    EXPECT_EQ(checkLineValue(LineKind::Profile, LineKeyword::Samples, 3),
              "lines samples must be a whole number in 4..64 (got 3)");
    EXPECT_NE(checkLineValue(LineKind::Profile, LineKeyword::Samples, 8.5), "");
    EXPECT_EQ(checkLineValue(LineKind::Profile, LineKeyword::Samples, 64), "");
}

TEST(LinesValidate, BaseBandsColourAndTopBand) {
    LineStyleParams p;
    p.boundary.width.base = 0.0;
    p.profile.width.bands = 1.5;
    p.inner.colour.a = 1.5;
    const auto problems = validate(p);
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_EQ(problems[0].keyword, "profile.width_bands");
    EXPECT_EQ(problems[1].keyword, "inner.color");
    EXPECT_EQ(problems[2].keyword, "boundary.width_base");
    EXPECT_EQ(problems[2].message, "boundary width_base must be > 0 (got 0)");

    LineStyleParams q;  // width 0.05 * 0.5^-(3 - 1) = 0.2 in the top band
    q.profile.width = Adaptive{0.05, 0.5, 3.0};
    const auto top = validate(q);
    ASSERT_EQ(top.size(), 1u);
    EXPECT_EQ(top[0].message, "profile width * width_base^-(width_bands - 1) must be in 0..0.1 (got 0.2)");
    EXPECT_THROW(LineStyle{q}, std::invalid_argument);
}

// ---- classification ------------------------------------------------------------

TEST(LinesClassify, MissIsProfile) {
    const LineHit c = hitAt(A, Vec3(0, 0, 5), Vec3(0, 0, -1));
    const LineFlags f = classify(c, LineHit{}, kView, 0.01, 0.5);
    EXPECT_TRUE(f.profile);
    EXPECT_FALSE(f.inner || f.boundary);
}

TEST(LinesClassify, SamePlaneIsNothingEvenAtGrazingAngles) {
    for (double deg : {0.0, 45.0, 80.0, 89.0}) {
        const double t = deg * M_PI / 180.0;
        const Vec3 n(0.0, -std::sin(t), -std::cos(t));  // a plane tilted away about x
        const Vec3 c(0, 0, 5), lateral(0.0, 0.01, 0.0);
        // The stencil ray through c + lateral meets the plane at depth -dot(lateral, n) / dot(d, n).
        const double dz = -glm::dot(lateral, n) / glm::dot(kView, n);
        const LineFlags f = classify(hitAt(A, c, n), hitAt(A, c + lateral + kView * dz, n), kView, 0.01, 0.5);
        EXPECT_FALSE(f.profile || f.inner || f.boundary) << deg;
    }
}

TEST(LinesClassify, FarBehindIsProfileNearerIsNothing) {
    const LineHit sphereRim = hitAt(A, Vec3(1, 0, 5), Vec3(1, 0, -0.05));
    const LineHit floor = hitAt(B, Vec3(1.01, 0, 9), Vec3(0, 1, 0));
    EXPECT_TRUE(classify(sphereRim, floor, kView, 0.01, 0.5).profile);
    const LineFlags back = classify(floor, sphereRim, kView, 0.01, 0.5);
    EXPECT_FALSE(back.profile || back.inner || back.boundary);
    // The same object farther back (a torus seen over itself) is a profile too.
    EXPECT_TRUE(classify(sphereRim, hitAt(A, Vec3(1.01, 0, 9), Vec3(0, 0, -1)), kView, 0.01, 0.5).profile);
}

TEST(LinesClassify, CreaseOnSameObjectBoundaryOnAnother) {
    // A box edge along y at the origin, faces at 45 degrees to the view.
    const Vec3 nA = glm::normalize(Vec3(-1, 0, -1)), nB = glm::normalize(Vec3(1, 0, -1));
    const LineHit c = hitAt(A, Vec3(-0.003, 0, 0.003), nA);
    const LineHit sSame = hitAt(A, Vec3(0.007, 0, 0.007), nB);
    const LineFlags f = classify(c, sSame, kView, 0.01, std::cos(60.0 * M_PI / 180.0));
    EXPECT_TRUE(f.inner);
    EXPECT_FALSE(f.profile || f.boundary);
    // 90 degrees is below a crease angle of 100: no line.
    EXPECT_FALSE(classify(c, sSame, kView, 0.01, std::cos(100.0 * M_PI / 180.0)).inner);
    // The same geometry made of two objects: a boundary, whatever the angle.
    const LineFlags g = classify(c, hitAt(B, sSame.point, nB), kView, 0.01, std::cos(100.0 * M_PI / 180.0));
    EXPECT_TRUE(g.boundary);
    EXPECT_FALSE(g.profile || g.inner);
}

TEST(LinesClassify, SmoothNormalsMakeNoCrease) {
    // Two flat facets meeting at 40 degrees, but with interpolated normals.
    const Vec3 n = glm::normalize(Vec3(0, 0, -1));
    const LineHit c = hitAt(A, Vec3(0, 0, 0), n), s = hitAt(A, Vec3(0.01, 0, 0.0036), n);
    EXPECT_FALSE(classify(c, s, kView, 0.01, std::cos(30.0 * M_PI / 180.0)).inner);
}

// ---- coverage, ring, compositing ------------------------------------------------

TEST(LinesCoverage, ZeroHalfAndMonotonic) {
    EXPECT_EQ(lineCoverage(0.0, 2.0, 2.0, 1.0), 0.0);
    EXPECT_EQ(lineCoverage(0.5, 2.0, 2.0, 1.0), 1.0);
    EXPECT_EQ(lineCoverage(0.9, 2.0, 2.0, 1.0), 1.0);
    double last = 0.0;
    for (int k = 1; k <= 4; ++k) {
        const double c = lineCoverage(k / 8.0, 2.0, 2.0, 1.0);
        EXPECT_GE(c, last);
        EXPECT_LE(c, 1.0);
        if (k == 1) {
            EXPECT_LT(c, 1.0);  // the ring's outermost step is a partial pixel
        }
        last = c;
    }
    // Sub-pixel lines fade instead of vanishing.
    EXPECT_NEAR(lineCoverage(0.5, 0.25, 0.25, 1.0), 0.75, 1e-12);
    // A line narrower than the ring: the edge 1.5 away (f = 1/4 at R = 2
    // gives delta = sqrt(2)) is outside a line reaching 1, inside one reaching 2.
    EXPECT_EQ(lineCoverage(0.25, 2.0, 1.0, 0.5), 0.0);
    EXPECT_EQ(lineCoverage(0.25, 2.0, 2.0, 0.5), 1.0);
}

TEST(LinesRing, UnitPerpendicularAndEvenlySpread) {
    const Vec3 d = glm::normalize(Vec3(0.3, -0.5, 0.8));
    Vec3 sum(0.0);
    for (int j = 0; j < 8; ++j) {
        const Vec3 o = ringOffset(d, j, 8);
        EXPECT_NEAR(glm::length(o), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(o, d), 0.0, 1e-12);
        sum += o;
    }
    EXPECT_NEAR(glm::length(sum), 0.0, 1e-12);
    EXPECT_EQ(ringOffset(d, 3, 8), ringOffset(d, 3, 8));
}

TEST(LinesComposite, ProfileOverInnerOverLight) {
    LineStyleParams p;
    p.profile.colour = Colour{1, 0, 0, 1};
    p.inner.colour = Colour{0, 0, 1, 1};
    const LineStyle s(p);
    const Rgb L{0.5, 0.5, 0.5};
    LineCoverage none;
    const Rgb r0 = s.composite(L, none);
    EXPECT_EQ(r0.r, 0.5);
    EXPECT_EQ(r0.b, 0.5);
    LineCoverage both;
    both.coverage = {1.0, 1.0, 0.0};
    const Rgb r1 = s.composite(L, both);
    EXPECT_EQ(r1.r, 1.0);
    EXPECT_EQ(r1.b, 0.0);
    LineCoverage half;
    half.coverage = {0.0, 0.5, 0.0};
    EXPECT_NEAR(s.composite(L, half).b, 0.75, 1e-12);
}

TEST(LinesStyle, RadiusFollowsImageAndLight) {
    LineStyleParams p;
    p.profile.width = Adaptive{0.01, 2.0, 2.0};  // Eq. 9: halves in the bright band
    p.inner.width = Adaptive{0.01, 1.0, 0.0};
    p.boundary.enabled = false;
    const LineStyle s(p);
    EXPECT_DOUBLE_EQ(s.radiusPixels(LineKind::Profile, 0.2, 400), 4.0);  // one-sided: radius = width
    EXPECT_DOUBLE_EQ(s.radiusPixels(LineKind::Profile, 0.9, 400), 2.0);
    EXPECT_DOUBLE_EQ(s.radiusPixels(LineKind::Profile, 0.2, 1600), 16.0);
    EXPECT_DOUBLE_EQ(s.radiusPixels(LineKind::Inner, 0.2, 400), 2.0);  // two-sided: half each side
    EXPECT_EQ(s.radiusPixels(LineKind::Boundary, 0.2, 400), 0.0);
}

// ---- whole stencils through analytic scenes ------------------------------------

// Orthographic rays along +z against a unit sphere at <0, 0, 5> over a
// plane z = 10 (another object), as a renderer would trace them.
std::optional<LineHit> traceSphere(const Vec3& o, const Vec3& d) {
    const Vec3 c(0, 0, 5);
    const Vec3 oc = o - c;
    const double b = glm::dot(oc, d), q = glm::dot(oc, oc) - 1.0, disc = b * b - q;
    if (disc < 0.0) return std::nullopt;
    const double t = -b - std::sqrt(disc);
    if (t <= 0.0) return std::nullopt;
    const Vec3 p = o + t * d;
    return hitAt(A, p, p - c);
}

// A stencil ray lies across the centre ray by its lateral offset and starts 4 kMaxSlope
// radii before the hit; on a surface seen at a grazing angle, a sample offset into it
// starts farther back, in front of the tangent plane, and never farther than 0.99 of the
// centre ray's length.
TEST(LinesDraw, StencilRaysStartInFrontOfTheTangentPlane) {
    const Vec3 d(0, 0, 1);
    const LineHit faceOn = hitAt(A, Vec3(0, 0, 5), Vec3(0, 0, -1));
    const Vec3 right(1, 0, 0);
    const StencilRay r(faceOn, d, 5.0, right, 0.01);
    EXPECT_EQ(r.lateral(), Vec3(0.01, 0, 0));
    EXPECT_EQ(r.direction(), d);
    const Vec3 o = r.origin();
    EXPECT_NEAR(o.x, 0.01, 1e-12);
    EXPECT_NEAR(o.z, 5.0 - 4.0 * kMaxSlope * 0.01, 1e-12);
    // a floor y = -1 seen nearly edge-on (normal 89.9 degrees from the view), the sample
    // offset down into it
    const double a = (90.0 - 0.1) * M_PI / 180.0;
    const Vec3 n(0, std::sin(a), -std::cos(a));
    const LineHit floor = hitAt(A, Vec3(0, -1, 50), n);
    const Vec3 down(0, -1, 0);
    const Vec3 g = StencilRay(floor, d, 50.0, down, 0.01).origin();
    EXPECT_GT(glm::dot(g - floor.point, n), 0.0) << "in front of the floor's plane";
    EXPECT_GE(g.z, 50.0 - 0.99 * 50.0 - 1e-12) << "no farther back than 0.99 of the ray";
}

// drawLines' tracer (StencilRay) from one of a ray's origin and direction
template <class F>
auto rays(F& trace) {
    return [&trace](const StencilRay& r) { return trace(r.origin(), r.direction()); };
}

TEST(LinesDraw, SphereProfileIsABandInsideTheSilhouette) {
    LineStyleParams p;
    p.inner.enabled = p.boundary.enabled = false;
    p.profile.width.value = 0.01;
    const LineStyle style(p);
    const double imageWidth = 400, pixel = 0.005;  // 2 world units wide: profile width 4 px = 0.02
    for (bool withFloor : {false, true}) {
        auto trace = [&](const Vec3& o, const Vec3& d) {
            if (auto h = traceSphere(o, d)) return *h;
            if (withFloor) return hitAt(B, Vec3(o.x, o.y, 10.0), Vec3(0, 0, -1));
            return LineHit{};
        };
        for (double rho = 0.0; rho < 1.0; rho += 0.001) {
            const Vec3 o(rho * 0.6, rho * 0.8, 0.0);
            const LineHit c = *traceSphere(o, kView);
            const double t = c.point.z;
            const Rgb out = drawLines(style, c, kView, t, Rgb{1, 1, 1}, pixel, imageWidth, rays(trace));
            if (rho < 1.0 - 0.02 - pixel) {
                EXPECT_EQ(out.r, 1.0) << rho;  // outside the band: untouched
            }
            if (rho > 1.0 - 0.02 + 0.5 * pixel) {
                EXPECT_LT(out.r, 0.5) << rho;  // in the band: mostly line
            }
        }
    }
}

TEST(LinesDraw, CubeEdgesInnerAndNoLineOnFaces) {
    // A cube seen along +z, rotated so that two faces meet at an edge through
    // the origin at 45 degrees to the view: faces z = 5 + |u| (for |u| < 1),
    // u the distance across the edge, whose direction on screen is turned by
    // alpha. With the profile on too (a ring twice as wide), the inner line
    // keeps its width, whatever the edge's direction against the ring.
    for (bool withProfile : {false, true}) {
        for (double alpha : {0.0, 0.2, 0.39, 0.6, 1.0, 1.3}) {
            LineStyleParams p;
            p.profile.enabled = withProfile;
            p.profile.width.value = 0.01;  // 4 px = 0.02 world
            p.boundary.enabled = false;
            p.inner.width.value = 0.01;  // 4 px: 2 px = 0.01 world each side
            const LineStyle style(p);
            const Vec3 across(std::cos(alpha), std::sin(alpha), 0.0);
            auto trace = [&across](const Vec3& o, const Vec3&) {
                const double u = o.x * across.x + o.y * across.y;
                if (std::fabs(u) >= 1.0) return LineHit{};
                const Vec3 n = glm::normalize(across * (u < 0 ? 1.0 : -1.0) + Vec3(0, 0, -1));
                return hitAt(A, Vec3(o.x, o.y, 5.0 + std::fabs(u)), n);
            };
            int drawn = 0;
            for (double u = -0.5; u <= 0.5; u += 0.001) {
                const LineHit c = trace(across * u, kView);
                const Rgb out = drawLines(style, c, kView, c.point.z, Rgb{1, 1, 1}, 0.005, 400, rays(trace));
                if (std::fabs(u) > 0.01 + 0.005) {
                    EXPECT_EQ(out.r, 1.0) << u << " " << withProfile << " " << alpha;
                }
                if (std::fabs(u) < 0.01 - 0.0025) {
                    EXPECT_LT(out.r, 0.5) << u << " " << withProfile << " " << alpha;
                }
                drawn += out.r < 0.5 ? 1 : 0;
            }
            // The drawn line is 4 px = 0.02 wide (20 steps of 0.001), within a pixel.
            EXPECT_NEAR(drawn, 20, 5) << withProfile << " " << alpha;
        }
    }
}

// Profile and inner lines of different reach (0.02 and 0.01 world) and a crease along
// x = 0 (the faces z = 5 + |x|), traced by counting rays.
struct Crease {
    const LineStyle style{params()};
    int traced = 0;
    static LineStyleParams params() {
        LineStyleParams p;
        p.profile.width.value = 0.01;  // reach 0.02 world
        p.inner.width.value = 0.01;    // reach 0.01 world
        p.boundary.enabled = false;
        return p;
    }
    LineHit operator()(const Vec3& o, const Vec3&) {
        ++traced;
        const Vec3 n = o.x < 0 ? glm::normalize(Vec3(1, 0, -1)) : glm::normalize(Vec3(-1, 0, -1));
        return hitAt(A, Vec3(o.x, o.y, 5.0 + std::fabs(o.x)), n);
    }
    // the lines at the surface point seen through (x, 0), with the given kinds, counting
    // only their rays
    Rgb draw(double x, unsigned kinds = kAllLineKinds) {
        const LineHit c = (*this)(Vec3(x, 0, 0), kView);
        traced = 0;
        return drawLines(style, c, kView, c.point.z, Rgb{1, 1, 1}, 0.005, 400, rays(*this), 1.0, kinds);
    }
};

TEST(LinesDraw, NarrowerRingsOnlyNearAnEdge) {
    // On a face, far from any edge, only the first look (4 rays); near the crease, the
    // look up to its first ray across the crease (the third here) and two rings of 8.
    Crease crease;
    crease.draw(-0.3);
    EXPECT_EQ(crease.traced, 4);
    const Rgb out = crease.draw(-0.005);
    EXPECT_EQ(crease.traced, 3 + 8 + 8);
    EXPECT_LT(out.r, 0.5);
}

// The kinds a renderer says may be near are the only ones drawn: near the crease, with the
// inner line's kind only, its ring alone is traced after the first look and the line is
// drawn; with the profile's only, nothing is (a crease is no profile); with none, no ray.
TEST(LinesDraw, OnlyTheKindsSaidToBeNearAreTraced) {
    Crease crease;
    const unsigned inner = 1u << static_cast<int>(LineKind::Inner), profile = 1u << static_cast<int>(LineKind::Profile);
    const Rgb all = crease.draw(-0.005);
    const int tracedAll = crease.traced;
    const Rgb onlyInner = crease.draw(-0.005, inner);
    EXPECT_LE(crease.traced, 4 + 8);
    EXPECT_LT(crease.traced, tracedAll);
    EXPECT_EQ(onlyInner.r, all.r) << "the same inner line";
    EXPECT_LT(onlyInner.r, 0.5);
    EXPECT_EQ(crease.draw(-0.005, profile).r, 1.0) << "a crease is no profile";
    const Rgb none = crease.draw(-0.005, 0u);
    EXPECT_EQ(crease.traced, 0);
    EXPECT_EQ(none.r, 1.0);
}

// ---- Q-mapped lines -----------------------------------------------------------

QMap dashes() {  // in on half of every unit along y (object space), binary
    QMapParams q;
    q.slabSets = {SlabSetParams{}};
    q.slabSets[0].normal = Vec3(0, 1, 0);
    q.gap = Adaptive{1.0, 1.0, 0.0};
    q.width = Adaptive{0.5, 1.0, 0.0};
    q.widthAdjust = false;
    q.marks = {"01"};
    q.filter = false;
    return QMap(q);
}

ShadeInput at(const Vec3& p) {
    ShadeInput in;
    in.position = p;
    in.normal = Vec3(0, 0, -1);
    in.light = Rgb{0.5, 0.5, 0.5};
    in.diffuse = Rgb{1, 1, 1};
    in.diffuseOpacity = 1.0;
    return in;
}

TEST(LinesQMap, MaskFollowsTheQMapAndItsTransform) {
    LineStyle plain{LineStyleParams{}};
    EXPECT_EQ(plain.mask(at(Vec3(0, 0.3, 0))), 1.0);
    LineStyle dashed{LineStyleParams{}};
    dashed.setQMap(dashes());
    int in = 0, out = 0;
    for (int i = 0; i < 100; ++i) {
        const double m = dashed.mask(at(Vec3(0.1, i / 100.0 + 0.005, 0.2)));
        EXPECT_TRUE(m == 0.0 || m == 1.0);
        (m > 0.5 ? in : out)++;
    }
    EXPECT_EQ(in, 50);
    EXPECT_EQ(out, 50);
    // Moved with the object by half a period: the dashes swap.
    const LineStyle moved = dashed.transformed(Transform::translate(Vec3(0, 0.5, 0)));
    for (int i = 0; i < 100; ++i) {
        const Vec3 p(0.1, i / 100.0 + 0.005, 0.2);
        EXPECT_EQ(moved.mask(at(p + Vec3(0, 0.5, 0))), dashed.mask(at(p))) << i;
        EXPECT_NE(moved.mask(at(p)), dashed.mask(at(p))) << i;
    }
}

TEST(LinesQMap, ZeroMaskTracesNothingAndDrawsNothing) {
    LineStyle style{LineStyleParams{}};
    int traced = 0;
    auto trace = [&traced](const Vec3&, const Vec3&) {
        ++traced;
        return LineHit{};  // every stencil ray misses: a full profile
    };
    const LineHit c = hitAt(A, Vec3(0, 0, 5), Vec3(0, 0, -1));
    const Rgb off = drawLines(style, c, kView, 5.0, Rgb{1, 1, 1}, 0.005, 400, rays(trace), 0.0);
    EXPECT_EQ(traced, 0);
    EXPECT_EQ(off.r, 1.0);
    const Rgb on = drawLines(style, c, kView, 5.0, Rgb{1, 1, 1}, 0.005, 400, rays(trace), 1.0);
    EXPECT_GT(traced, 0);
    EXPECT_EQ(on.r, 0.0);
    const Rgb half = drawLines(style, c, kView, 5.0, Rgb{1, 1, 1}, 0.005, 400, rays(trace), 0.5);
    EXPECT_NEAR(half.r, 0.5, 1e-12);
}

}  // namespace
}  // namespace qmap
