// Feature lines in image space (line_cells.h): the neighbour test, the window's marks and
// the block gate.
#include <qmap/line_cells.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace qmap {
namespace {

const int kA = 1, kB = 2;  // two objects' identity tokens

// A cell of a plane z = depth facing the camera (rays along +z), footprint 0.01.
LineCell planeCell(double x, double y, double depth, const void* object, Vec3 normal = Vec3(0, 0, -1)) {
    LineCell c;
    c.hit.hit = true;
    c.hit.object = object;
    c.hit.point = Vec3(x, y, depth);
    c.direction = Vec3(0, 0, 1);
    c.pixelWorld = 0.01;
    c.depth = depth;
    setLineNormal(c, normal);
    return c;
}

LineStyle defaultStyle() { return LineStyle(LineStyleParams()); }

TEST(LineCells, NeighboursOfOneFlatSurfaceMarkNothing) {
    LineCell a = planeCell(0, 0, 5, &kA), b = planeCell(0.01, 0, 5, &kA);
    recordLineStyle(a, defaultStyle(), 1.0, 640, 1.0);
    recordLineStyle(b, defaultStyle(), 1.0, 640, 1.0);
    EXPECT_FALSE(0u != lineEdgeBetween(a, b));
    EXPECT_NEAR(a.reach(), 0.004 * 640, 1e-6);  // the profile's width, the widest kind
}

TEST(LineCells, ProfilesBoundariesAndDepthStepsMark) {
    LineCell a = planeCell(0, 0, 5, &kA);
    recordLineStyle(a, defaultStyle(), 1.0, 640, 1.0);
    LineCell miss;
    EXPECT_TRUE(0u != lineEdgeBetween(a, miss)) << "against the background";
    EXPECT_TRUE(0u != lineEdgeBetween(miss, a));
    EXPECT_FALSE(0u != lineEdgeBetween(miss, miss));
    EXPECT_TRUE(0u != lineEdgeBetween(a, planeCell(0.01, 0, 5, &kB))) << "another object";
    EXPECT_TRUE(0u != lineEdgeBetween(a, planeCell(0.01, 0, 9, &kA))) << "the same object farther back";
    // What each may start: the profile's reach and the inner and boundary lines' are queried apart
    EXPECT_EQ(lineEdgeBetween(a, miss), kMayProfile);
    EXPECT_EQ(lineEdgeBetween(a, planeCell(0.01, 0, 5, &kB)), kMayOther) << "a boundary at one depth";
    EXPECT_EQ(lineEdgeBetween(a, planeCell(0.01, 0, 9, &kB)), kMayProfile) << "a profile over a farther object";
    EXPECT_EQ(lineEdgeBetween(a, planeCell(0.01, 0, 9, &kA)), kMayProfile) << "the same object farther back";
    EXPECT_EQ(lineEdgeBetween(a, planeCell(0.01, 0, 5, &kA, Vec3(1, 0, 0))), kMayOther) << "a crease";
    // Two objects neither of which draws lines: whatever is there, no line of theirs
    EXPECT_FALSE(0u != lineEdgeBetween(planeCell(0, 0, 5, &kA), planeCell(0.01, 0, 5, &kA)));
    // The same object without a normal next to a lined cell: the stencil decides
    LineCell unknown = planeCell(0.01, 0, 5, &kA);
    unknown.hasNormal = false;
    EXPECT_TRUE(0u != lineEdgeBetween(a, unknown));
}

TEST(LineCells, NormalsTurningFasterThanThePairAngleMark) {
    // crease 60 degrees, reach 2.56 px: the pair angle is 60 / 3.56 = 16.9 degrees
    LineCell a = planeCell(0, 0, 5, &kA);
    recordLineStyle(a, defaultStyle(), 1.0, 640, 1.0);
    EXPECT_NEAR(std::acos(a.cosPair) * 180.0 / 3.14159265358979, 60.0 / (0.004 * 640 + 1.0), 1e-2);
    auto turned = [&](double degrees) {
        const double t = degrees * 3.14159265358979 / 180.0;
        LineCell b = planeCell(0.01, 0, 5, &kA, Vec3(std::sin(t), 0, -std::cos(t)));
        recordLineStyle(b, defaultStyle(), 1.0, 640, 1.0);
        return lineEdgeBetween(a, b) != 0u;
    };
    EXPECT_FALSE(turned(10.0));
    EXPECT_TRUE(turned(25.0));
}

TEST(LineCells, QMappedLinesOutHereReachNothing) {
    LineCell a = planeCell(0, 0, 5, &kA);
    recordLineStyle(a, defaultStyle(), 1.0, 640, 0.0);
    EXPECT_TRUE(a.lined);
    EXPECT_EQ(a.reach(), 0.0f);
}

// A cell's reaches are its style's at its light, whatever the cell recorded before it on the
// thread (recordLineStyle keeps the last style's): two styles in turn, a width that adapts to
// the light (Eq. 9) at two lights, and Q-mapped lines out (mask 0) and in again.
TEST(LineCells, RecordLineStyleGivesEachCellItsStylesReaches) {
    LineStyleParams thin, adaptive;
    thin.profile.width.value = 0.002;
    adaptive.profile.width = Adaptive{0.01, 2.0, 4.0};
    const LineStyle a(thin), b(adaptive), copy(b);
    EXPECT_FALSE(a.widthsAdapt());
    EXPECT_TRUE(b.widthsAdapt());
    EXPECT_NE(a.serial(), b.serial());
    EXPECT_EQ(copy.serial(), b.serial());
    struct Case { const LineStyle* style; double I, mask; };
    const Case cases[] = {{&a, 0.5, 1.0}, {&b, 0.1, 1.0}, {&a, 0.5, 1.0}, {&b, 0.9, 1.0}, {&b, 0.9, 0.0},
                          {&copy, 0.9, 1.0}, {&b, 0.1, 1.0}, {&a, 0.7, 0.0}, {&a, 0.7, 1.0}};
    for (const Case& c : cases) {
        LineCell cell;
        recordLineStyle(cell, *c.style, c.I, 640, c.mask);
        const double profile = c.mask > 0.0 ? c.style->radiusPixels(LineKind::Profile, c.I, 640) : 0.0;
        const double other = c.mask > 0.0 ? std::max(c.style->radiusPixels(LineKind::Inner, c.I, 640),
                                                      c.style->radiusPixels(LineKind::Boundary, c.I, 640))
                                          : 0.0;
        EXPECT_EQ(cell.reachProfile, static_cast<float>(profile)) << c.I << " " << c.mask;
        EXPECT_EQ(cell.reachOther, static_cast<float>(other)) << c.I << " " << c.mask;
        const double pair = c.style->params().creaseAngle * M_PI / 180.0 /
                            (std::max({profile, other, c.style->radiusPixels(LineKind::Inner, c.I, 640)}) + 1.0);
        EXPECT_EQ(cell.cosPair, static_cast<float>(std::cos(pair))) << c.I << " " << c.mask;
    }
    LineCell cell;  // another image width
    recordLineStyle(cell, a, 0.5, 320, 1.0);
    EXPECT_EQ(cell.reachProfile, static_cast<float>(a.radiusPixels(LineKind::Profile, 0.5, 320)));
    EXPECT_NE(b.radiusPixels(LineKind::Profile, 0.1, 640), b.radiusPixels(LineKind::Profile, 0.9, 640))
        << "the adaptive width changes with the light";
}

// The W x H cells of a disc of object A (lined, the default style) of radius r pixels
// centred at (cx, cy), over the background.
std::vector<LineCell> discCells(int W, int H, double cx, double cy, double r) {
    std::vector<LineCell> cells(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < r) {
                cells[y * W + x] = planeCell(x * 0.01, y * 0.01, 5, &kA);
                recordLineStyle(cells[y * W + x], defaultStyle(), 1.0, 640, 1.0);
            }
    return cells;
}

// A disc of radius 20 px of object A, centred at (32, 32), over the background: marks lie
// only along its rim, and a pixel sees one within `half` exactly where the rim is that near.
// recordLineHit is setLineNormal, recordLineStyle and the drawing's inputs, in one call.
TEST(LineCells, RecordLineHitIsItsParts) {
    const LineStyle style = defaultStyle();
    const Rgb light{0.2, 0.7, 0.4};
    for (int layers = 1; layers <= 2; ++layers) {
        LineCell a = planeCell(0.1, 0.2, 5, &kA), b = a;
        for (int n = 0; n < layers; ++n) {
            recordLineHit(a, Vec3(0, 0.6, -0.8), style, light, 512, 0.75);
            setLineNormal(b, Vec3(0, 0.6, -0.8));
            recordLineStyle(b, style, intensity(light), 512, 0.75);
            b.style = &style, b.light = light, b.mask = 0.75, b.imageWidth = 512, b.records++;
        }
        EXPECT_EQ(a.hit.normal, b.hit.normal);
        EXPECT_EQ(a.facing, b.facing);
        EXPECT_EQ(a.reachProfile, b.reachProfile);
        EXPECT_EQ(a.reachOther, b.reachOther);
        EXPECT_EQ(a.cosPair, b.cosPair);
        EXPECT_TRUE(a.lined && a.hasNormal);
        EXPECT_EQ(a.style, &style);
        EXPECT_EQ(a.light.g, 0.7);
        EXPECT_EQ(a.mask, 0.75);
        EXPECT_EQ(a.imageWidth, 512.0);
        EXPECT_EQ(a.records, layers);
    }
}

TEST(LineCells, WindowMarksTheRimOnly) {
    const int W = 64, H = 64;
    std::vector<LineCell> cells = discCells(W, H, 32, 32, 20);
    LineEdgeWindow win;
    win.build(0, 0, W, H, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    EXPECT_GT(win.marked(), 2 * 3.14 * 20 * 1.5);
    EXPECT_LT(win.marked(), 2 * 3.14 * 20 * 3.0);
    EXPECT_FALSE(win.anyMarkWithin(32, 32, 5)) << "the disc's middle";
    EXPECT_FALSE(win.anyMarkWithin(32, 17, 3)) << "4 px inside the rim";
    EXPECT_TRUE(win.anyMarkWithin(32, 17, 5));
    EXPECT_TRUE(win.anyMarkWithin(32, 12, 0)) << "on the rim";
    EXPECT_FALSE(win.anyMarkWithin(2, 2, 3)) << "the background's corner";
    EXPECT_TRUE(win.anyMarkWithin(32, 12, 0, kMayProfile)) << "the rim is a profile";
    EXPECT_FALSE(win.anyMarkWithin(32, 12, 2, kMayOther)) << "and no inner or boundary line";
    // The kinds near a pixel: the profile on the rim, within its reach (4 px: its square's
    // half side is 5); none in the middle; never an inner or a boundary line
    const unsigned profile = 1u << static_cast<int>(LineKind::Profile);
    LineCell& rim = cells[17 * W + 32];
    ASSERT_TRUE(rim.lined);
    rim.reachProfile = 4.0f, rim.reachOther = 2.0f;
    EXPECT_EQ(lineReachHalf(4.0), 5);
    EXPECT_EQ(lineReachHalf(3.2), 4);
    EXPECT_EQ(lineReachHalf(0.0), 1);
    EXPECT_EQ(lineReachHalf(-0.5), 0);
    EXPECT_EQ(lineReachHalf(-1.5), -1);
    EXPECT_EQ(lineKindsNear(win, rim, 32, 17), profile) << "4 px inside the rim";
    LineCell& middle = cells[32 * W + 32];
    middle.reachProfile = 4.0f, middle.reachOther = 2.0f;
    EXPECT_EQ(lineKindsNear(win, middle, 32, 32), 0u);
    middle.reachProfile = 0.0f, middle.reachOther = 0.0f;
    EXPECT_EQ(lineKindsNear(win, cells[2 * W + 32], 32, 2), 0u) << "the background, 10 px off the rim, draws no line";
    // A window offset in the image: the same marks at the same pixels
    LineEdgeWindow part;
    part.build(10, 8, 40, 30, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    for (int y = 12; y < 34; ++y)
        for (int x = 14; x < 46; ++x)
            EXPECT_EQ(part.anyMarkWithin(x, y, 2), win.anyMarkWithin(x, y, 2)) << x << ", " << y;
}

// Windows that share a LinePairCache make each pair once: the first fills the cache with
// lineEdgeBetween's bits, the marks are the same as without it, and a later window takes
// the cached bits (here a planted one) instead of making them again.
// The window's square queries, through the dilated marks or the rows, are the squares'
// marks counted one by one (a cell is marked with a bit where one of its four pairs has
// it), for every pixel in and around a window wider than a word of bits, every half side
// up to 9 and either bit, asked in any order (the first half asked of a bit is dilated).
TEST(LineCells, WindowQueriesAreTheSquaresMarks) {
    const int W = 150, H = 23, X0 = -7, Y0 = 4;
    std::vector<LineCell> cells(W * H);
    uint32_t seed = 12345;
    auto next = [&]() { return seed = seed * 1664525u + 1013904223u, seed >> 8; };
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const unsigned r = next() % 100;
            if (r < 8) continue;  // background
            LineCell& c = cells[y * W + x];
            c = planeCell(x * 0.01, -y * 0.01, r < 12 ? 9 : 5, r < 20 ? &kB : &kA,
                          r < 26 ? Vec3(1, 0, -1) : Vec3(0, 0, -1));
            recordLineStyle(c, defaultStyle(), 1.0, 640, 1.0);
        }
    auto cellAt = [&](int x, int y) -> const LineCell& { return cells[(y - Y0) * W + (x - X0)]; };
    // a cell's bits from its four pairs
    auto bitsOf = [&](const LineEdgeWindow& win, int x, int y) {
        return win.pair(x, y, 0) | win.pair(x, y, 1) | win.pair(x - 1, y, 0) | win.pair(x, y - 1, 1);
    };
    for (int order = 0; order < 3; ++order) {
        LineEdgeWindow win;
        win.build(X0, Y0, W, H, cellAt);
        int marked = 0;
        for (int y = Y0; y < Y0 + H; ++y)
            for (int x = X0; x < X0 + W; ++x) marked += bitsOf(win, x, y) != 0;
        EXPECT_EQ(win.marked(), marked);
        ASSERT_GT(marked, 100);
        ASSERT_LT(marked, W * H - 100);
        for (int n = 0; n < 10; ++n) {
            const int half = order == 0 ? n : (order == 1 ? 9 - n : (n * 7) % 10);
            for (unsigned bits = 1; bits <= 3; ++bits)
                for (int y = Y0 - 3; y < Y0 + H + 3; ++y)
                    for (int x = X0 - 3; x < X0 + W + 3; ++x) {
                        bool want = false;
                        for (int v = std::max(Y0, y - half); v <= std::min(Y0 + H - 1, y + half) && !want; ++v)
                            for (int u = std::max(X0, x - half); u <= std::min(X0 + W - 1, x + half) && !want; ++u)
                                want = (bitsOf(win, u, v) & bits) != 0;
                        ASSERT_EQ(win.anyMarkWithin(x, y, half, bits), want)
                            << "pixel " << x << ", " << y << ", half " << half << ", bits " << bits
                            << ", order " << order;
                    }
        }
        EXPECT_FALSE(win.anyMarkWithin(X0 + 5, Y0 + 5, -1)) << "a negative half side holds no cell";
        // a row's pixels near a mark, a word at a time, are the pixels' own queries, left to right
        // (rows in and out of the window, spans wider than it; halves asked again, and new ones)
        for (int n = 0; n < 8; ++n) {
            const int hp = (n * 3 + order) % 7 - 1, ho = (n * 5 + order) % 6 - 1;
            for (int y = Y0 - 2; y < Y0 + H + 2; ++y) {
                std::vector<int> got, want;
                win.forPixelsNear(y, X0 - 3, X0 + W + 2, hp, ho, [&](int x) { got.push_back(x); });
                for (int x = X0 - 3; x <= X0 + W + 2; ++x)
                    if ((hp >= 0 && win.anyMarkWithin(x, y, hp, kMayProfile)) ||
                        (ho >= 0 && win.anyMarkWithin(x, y, ho, kMayOther)))
                        want.push_back(x);
                ASSERT_EQ(got, want) << "row " << y << ", halves " << hp << ", " << ho << ", order " << order;
            }
        }
    }
}

TEST(LineCells, WindowsShareTheirPairsThroughTheCache) {
    const int W = 48, H = 40;
    std::vector<LineCell> cells = discCells(W, H, 24, 20, 12);
    auto cellAt = [&](int x, int y) -> const LineCell& { return cells[y * W + x]; };
    LinePairCache cache;
    cache.reset(cells.size());
    auto pairsAt = [&](int x, int y) { return cache.at(static_cast<size_t>(y) * W + x); };
    LineEdgeWindow plain, first;
    plain.build(0, 0, W, H, cellAt);
    first.build(0, 0, W, H, cellAt, pairsAt);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            EXPECT_EQ(first.anyMarkWithin(x, y, 0), plain.anyMarkWithin(x, y, 0)) << x << ", " << y;
            for (int dir = 0; dir < 2; ++dir) {
                const bool inside = dir == 0 ? x + 1 < W : y + 1 < H;
                const uint8_t cached = cache.at(static_cast<size_t>(y) * W + x)[dir].load();
                const LineCell &a = cells[y * W + x], &b = dir == 0 ? cells[y * W + x + 1] : cells[(y + 1) * W + x];
                if (!inside)
                    EXPECT_EQ(cached, LinePairCache::kPairUnknown) << "a pair out of the window is not made";
                else {
                    EXPECT_NE(cached, LinePairCache::kPairUnknown) << "made, even with no bits";
                    EXPECT_EQ(LinePairCache::bitsOf(cached), lineEdgeBetween(a, b));
                }
            }
        }
    EXPECT_FALSE(first.anyMarkWithin(4, 4, 1)) << "the background's corner";
    EXPECT_FALSE(first.anyMarkWithin(24, 20, 1)) << "the disc's middle";
    cache.at(static_cast<size_t>(20) * W + 24)[0].store(LinePairCache::made(kMayOther));  // planted: an edge there
    LineEdgeWindow later;
    later.build(20, 16, 10, 10, cellAt, pairsAt);
    EXPECT_TRUE(later.anyMarkWithin(24, 20, 0, kMayOther)) << "the cached bits, not made again";
    EXPECT_EQ(cache.at(cells.size()), nullptr);
}

// A stencil sample lands on the cell at its offset on the image (right and up, rows growing
// downward); it stands for the sample only where no mark lies within a pixel of that cell.
TEST(LineCells, ViewTakesASampleFromItsCellWhereNoEdgeIsNear) {
    const int W = 64, H = 64;
    std::vector<LineCell> cells(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (std::hypot(x + 0.5 - 32, y + 0.5 - 32) < 20) {
                cells[y * W + x] = planeCell(x * 0.01, -y * 0.01, 5, &kA);
                recordLineStyle(cells[y * W + x], defaultStyle(), 1.0, 640, 1.0);
            }
    LineEdgeWindow win;
    win.build(0, 0, W, H, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    std::vector<const LineCell*> ptrs(W * H);
    for (int i = 0; i < W * H; ++i) ptrs[i] = &cells[i];
    LineCellView v;
    v.cells = ptrs.data();
    v.w = W, v.h = H, v.marks = &win, v.x = 32, v.y = 32;
    const double pw = 0.01;
    // 3 px to the right, 2 px up: the cell (35, 30), inside the disc
    const LineHit* h = v.sample(Vec3(3 * pw, 2 * pw, 0), pw);
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->point, cells[30 * W + 35].hit.point);
    // between rows 11 and 12, across the rim (the disc's top at row 12): with no
    // crossings to place the edge, the ray is traced
    EXPECT_EQ(v.sample(Vec3(0, 20.5 * pw, 0), pw), nullptr);
    // on row 12, the disc's: the cell stands for it
    ASSERT_NE(v.sample(Vec3(0, 20 * pw, 0), pw), nullptr);
    // outside the disc, away from the rim: a miss that stands for the sample
    v.x = 4, v.y = 4;
    const LineHit* m = v.sample(Vec3(pw, 0, 0), pw);
    ASSERT_NE(m, nullptr);
    EXPECT_FALSE(m->hit);
    // off the window: traced
    EXPECT_EQ(v.sample(Vec3(-10 * pw, 0, 0), pw), nullptr);
    // marks of another window than the cells': no sample comes from the cells, every one is traced
    v.x = 32, v.y = 32;
    ASSERT_TRUE(v.usable());
    LineEdgeWindow other;
    other.build(1, 0, W - 1, H, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    v.marks = &other;
    EXPECT_FALSE(v.usable());
    EXPECT_EQ(v.sample(Vec3(3 * pw, 2 * pw, 0), pw), nullptr);
    const Rgb light{0.5, 0.5, 0.5};
    int traced = 0;
    const LineCell& c = cells[32 * W + 32];
    drawLinesInView(defaultStyle(), c.hit, c.direction, c.depth, light, pw, 640, v,
                    LineStencilTracer::of([&](const StencilRay&) -> const LineHit& { return ++traced, c.hit; }));
    EXPECT_GT(traced, 0) << "the first look traced";
}

// A half plane whose edge runs down the image at x = 10.3 (pixel centres at whole x):
// the cell of image point (x, y), with lines.
LineCell halfPlaneCell(double x, double y) {
    LineCell c;
    if (x < 10.3) {
        c = planeCell(x * 0.01, -y * 0.01, 5, &kA);
        recordLineStyle(c, defaultStyle(), 1.0, 640, 1.0);
    } else {
        c.direction = Vec3(0, 0, 1);
        c.pixelWorld = 0.01;
    }
    return c;
}

// A profile's crossing is found by bisection with camera rays between the two pixels; a
// crease's where the tangent planes meet, with none.
TEST(LineCells, CrossingsLieWhereTheEdgeIs) {
    int rays = 0;
    const double t = lineCrossing(halfPlaneCell(10, 4), halfPlaneCell(11, 4), kMayProfile, [&](double u, LineCell& c) {
        ++rays;
        c = halfPlaneCell(10 + u, 4);
    });
    EXPECT_EQ(rays, kLineCrossingSteps);
    EXPECT_NEAR(t, 0.3, 1.0 / (1 << (kLineCrossingSteps + 1)));
    // a roof: z = 5 + 0.02 |x - 10.3| (pixels of 0.01), its ridge between pixels 10 and 11
    auto roof = [](double x) {
        const double s = x < 10.3 ? -2.0 : 2.0;  // dz/dx in world units
        LineCell c = planeCell(x * 0.01, 0, 5 + 0.02 * std::fabs(x - 10.3), &kA, Vec3(s, 0, -1));
        recordLineStyle(c, defaultStyle(), 1.0, 640, 1.0);
        return c;
    };
    const unsigned m = lineEdgeBetween(roof(10), roof(11));
    ASSERT_EQ(m, kMayOther) << "a crease, not a profile";
    const double r = lineCrossing(roof(10), roof(11), m, [&](double, LineCell&) { ++rays; });
    EXPECT_EQ(rays, kLineCrossingSteps) << "no ray for a crease";
    EXPECT_NEAR(r, 0.3, 0.01);
}

// A smooth surface's profile lies where (n . d)^2 reaches 0, extrapolated from the two
// cells before it: a sphere 79.6 px in radius, its row through the middle, with no ray.
TEST(LineCells, ASmoothProfileIsPlacedByItsNormals) {
    const double r = 0.796;  // world units, pixels of 0.01
    auto sphere = [&](double x) {
        LineCell c;
        c.direction = Vec3(0, 0, 1);
        c.pixelWorld = 0.01;
        const double X = x * 0.01;
        if (std::fabs(X) >= r) return c;
        const Vec3 p(X, 0, 5 - std::sqrt(r * r - X * X));
        c = planeCell(p.x, p.y, p.z, &kA, (p - Vec3(0, 0, 5)) / r);
        recordLineStyle(c, defaultStyle(), 1.0, 640, 1.0);
        return c;
    };
    int rays = 0;
    auto count = [&](double, LineCell&) { ++rays; };
    const LineCell c78 = sphere(78), c79 = sphere(79), c80 = sphere(80), c81 = sphere(81);
    ASSERT_TRUE(c79.hit.hit);
    ASSERT_FALSE(c80.hit.hit);
    EXPECT_NEAR(lineCrossing(c79, c80, kMayProfile, count, &c78, &c81), 0.6, 0.02);
    // the other way round: the hit is b, its neighbour after it
    EXPECT_NEAR(lineCrossing(c80, c79, kMayProfile, count, &c81, &c78), 0.4, 0.02);
    EXPECT_EQ(rays, 0);
    // without the neighbour: bisection
    EXPECT_NEAR(lineCrossing(c79, c80, kMayProfile,
                             [&](double u, LineCell& c) {
                                 ++rays;
                                 c = sphere(79 + u);
                             }),
                0.6, 1.0 / (1 << (kLineCrossingSteps + 1)));
    EXPECT_EQ(rays, kLineCrossingSteps);
}

// A stencil sample in a square of four cells that one edge crosses stands for the cell
// on its side of the edge, nearest to it; the crossing is found once for every sample.
TEST(LineCells, ViewSamplesAcrossAnEdgeFromTheCellOnTheirSide) {
    const int W = 24, H = 24;
    std::vector<LineCell> cells(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) cells[y * W + x] = halfPlaneCell(x, y);
    LineEdgeWindow win;
    win.build(0, 0, W, H, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    ASSERT_EQ(win.pair(10, 5, 0), kMayProfile);
    ASSERT_EQ(win.pair(10, 5, 1), 0u);
    std::vector<const LineCell*> ptrs(W * H);
    for (int i = 0; i < W * H; ++i) ptrs[i] = &cells[i];
    int rays = 0;
    LineCrossings crossings;
    crossings.reset(0, 0, W, H, [&](double x, double y, LineCell& c) {
        ++rays;
        c = halfPlaneCell(x, y);
    });
    LineCellView v;
    v.cells = ptrs.data();
    v.w = W, v.h = H, v.marks = &win, v.crossings = &crossings, v.x = 8, v.y = 12;
    const double pw = 0.01;
    const LineHit* in = v.sample(Vec3(2.2 * pw, -0.3 * pw, 0), pw);  // x 10.2, y 12.3: on the plane
    ASSERT_NE(in, nullptr);
    EXPECT_TRUE(in->hit);
    EXPECT_EQ(in->point, cells[12 * W + 10].hit.point);
    const LineHit* out = v.sample(Vec3(2.45 * pw, 0.4 * pw, 0), pw);  // x 10.45, y 11.6: past the edge
    ASSERT_NE(out, nullptr);
    EXPECT_FALSE(out->hit);
    EXPECT_EQ(crossings.found(), 3) << "rows 11, 12 and 13's crossings";
    EXPECT_EQ(rays, 3 * kLineCrossingSteps);
    v.sample(Vec3(2.1 * pw, 0.2 * pw, 0), pw);
    EXPECT_EQ(rays, 3 * kLineCrossingSteps) << "found once";
    // without crossings a square that an edge crosses is traced
    v.crossings = nullptr;
    EXPECT_EQ(v.sample(Vec3(2.2 * pw, -0.3 * pw, 0), pw), nullptr);
    // a square the edge does not cross stands for its nearest cell, however near the edge
    const LineHit* near = v.sample(Vec3(1.6 * pw, 0, 0), pw);  // x 9.6
    ASSERT_NE(near, nullptr);
    EXPECT_EQ(near->point, cells[12 * W + 10].hit.point);
}

// A scene of profiles, a crease and a boundary for drawLinesInView, at image point (x, y)
// (pixel centres at whole coordinates, footprint 0.01, rays along +z): the background
// left of x 5.6; object A, a plane at depth 5 facing the camera above y 10.4 and a plane
// rising at 63 degrees below it; object B at depth 5 right of x 17.4 (above y 10.4). Column
// 8's normal points away from the camera (either orientation is a normal), and (12, 4)
// has none (a surface without lines there).
LineCell creaseSceneCell(double x, double y, const LineStyle& style) {
    const double pw = 0.01;
    LineCell c;
    c.direction = Vec3(0, 0, 1);
    c.pixelWorld = pw;
    if (x < 5.6) return c;
    const bool lower = y >= 10.4;
    const void* object = (x >= 17.4 && !lower) ? &kB : &kA;
    const double k = 2.0;  // the lower plane: z = 5 + k (y - 10.4) pw
    const double z = lower ? 5.0 + k * (y - 10.4) * pw : 5.0;
    Vec3 n = lower ? glm::normalize(Vec3(0, k, -1)) : Vec3(0, 0, -1);
    if (x == 8.0) n = -n;
    c = planeCell(x * pw, -y * pw, z, object, n);
    if (x == 12.0 && y == 4.0) {
        c.hasNormal = false;
        return c;
    }
    if (x >= 13.0 && x <= 17.0 && y >= 3.0 && y <= 8.0) {  // normals of 0 (facing their own rays), tilted rays
        c.direction = glm::normalize(Vec3(3, 0, 1));
        setLineNormal(c, Vec3(0.0));
    }
    recordLineStyle(c, style, 1.0, 640, 1.0);
    return c;
}

// drawLinesInView draws what drawLines draws with a tracer that asks the view first
// (sample()), and traces the same stencil rays where the view has no cell.
TEST(LineCells, DrawingInTheViewIsDrawingWithItsSamples) {
    const int W = 26, H = 24;
    const double pw = 0.01;
    LineStyleParams params;
    params.inner.enabled = params.boundary.enabled = true;
    const LineStyle style(params);
    std::vector<LineCell> cells(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) cells[y * W + x] = creaseSceneCell(x, y, style);
    std::vector<const LineCell*> ptrs(W * H);
    for (int i = 0; i < W * H; ++i) ptrs[i] = &cells[i];
    LineEdgeWindow win;
    win.build(0, 0, W, H, [&](int x, int y) -> const LineCell& { return cells[y * W + x]; });
    auto crossingsOf = [&](LineCrossings& c) {
        c.reset(0, 0, W, H, [&](double x, double y, LineCell& cell) { cell = creaseSceneCell(x, y, style); });
    };
    LineCrossings crossingsA, crossingsB;  // one for each way of drawing: each finds its own
    crossingsOf(crossingsA), crossingsOf(crossingsB);
    LineCellView view;
    view.cells = ptrs.data();
    view.w = W, view.h = H, view.marks = &win;
    int drawn = 0, traced = 0, tracedInView = 0, pixels = 0;
    for (int y = 2; y < H - 2; ++y)
        for (int x = 2; x < W - 2; ++x) {
            const LineCell& c = cells[y * W + x];
            if (!c.lined) continue;
            view.x = x, view.y = y, view.kinds = lineKindsNear(win, c, x, y);
            // a stencil ray traced: the scene's cell at the sample's image point
            LineCell hit;
            auto trace = [&](int& count) {
                return [&](const StencilRay& s) -> const LineHit& {
                    ++count;
                    hit = creaseSceneCell(x + s.lateral().x / pw, y - s.lateral().y / pw, style);
                    return hit.hit;
                };
            };
            const Rgb light{0.9, 0.8, 0.7};
            view.crossings = &crossingsA;
            auto viaSample = trace(traced);
            const Rgb a = drawLines(style, c.hit, c.direction, c.depth, light, pw, 640, [&](const StencilRay& s) -> const LineHit& {
                if (const LineHit* h = view.sample(s.lateral(), pw)) return *h;
                return viaSample(s);
            }, 1.0, view.kinds);
            view.crossings = &crossingsB;
            const auto viaView = trace(tracedInView);
            const Rgb b = drawLinesInView(style, c.hit, c.direction, c.depth, light, pw, 640, view,
                                          LineStencilTracer::of(viaView));
            ++pixels;
            drawn += !(a.r == light.r && a.g == light.g && a.b == light.b);
            EXPECT_EQ(a.r, b.r) << "at " << x << ", " << y;
            EXPECT_EQ(a.g, b.g) << "at " << x << ", " << y;
            EXPECT_EQ(a.b, b.b) << "at " << x << ", " << y;
        }
    EXPECT_GT(pixels, 200);
    EXPECT_GT(drawn, 60) << "lines were drawn";
    EXPECT_GT(traced, 0) << "some samples had no cell (the rim, the cell without a normal)";
    EXPECT_EQ(tracedInView, traced);

    // Cells whose own rays see their normal from the other side than the pixel's ray does:
    // a plane seen by rays along (1, 0, 0.3), the pixel's along +z. A cell's normal toward
    // the eye is turned toward the pixel's ray; turned the wrong way, every sample would
    // be a crease, and lines would be drawn on the plane.
    const Vec3 n = glm::normalize(Vec3(-1, 0, 0.9));
    std::vector<LineCell> tilted(W * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            LineCell& t = tilted[y * W + x];
            t = planeCell(x * pw, -y * pw, 5 + x * pw / 0.9, &kA);
            t.direction = glm::normalize(Vec3(1, 0, 0.3));
            setLineNormal(t, n);
            recordLineStyle(t, style, 1.0, 640, 1.0);
            ptrs[y * W + x] = &t;
        }
    LineEdgeWindow flat;
    flat.build(0, 0, W, H, [&](int x, int y) -> const LineCell& { return tilted[y * W + x]; });
    ASSERT_EQ(flat.marked(), 0);
    view.marks = &flat, view.crossings = nullptr, view.x = 12, view.y = 12, view.kinds = kAllLineKinds;
    const LineCell& centre = tilted[12 * W + 12];
    int none = 0;
    const Rgb light{0.9, 0.8, 0.7};
    auto untraced = [&](const StencilRay&) -> const LineHit& {
        ++none;
        return centre.hit;
    };
    const Rgb a = drawLines(style, centre.hit, Vec3(0, 0, 1), centre.depth, light, pw, 640, [&](const StencilRay& s) -> const LineHit& {
        if (const LineHit* h = view.sample(s.lateral(), pw)) return *h;
        return untraced(s);
    });
    const Rgb b = drawLinesInView(style, centre.hit, Vec3(0, 0, 1), centre.depth, light, pw, 640, view,
                                  LineStencilTracer::of(untraced));
    EXPECT_EQ(none, 0);
    EXPECT_EQ(a.r, light.r) << "no line on a plane";
    EXPECT_EQ(b.r, a.r);
    EXPECT_EQ(b.g, a.g);
    EXPECT_EQ(b.b, a.b);
}

TEST(LineBlockGate, ABlockIsReadyWhenItsNeighboursAreRendered) {
    LineBlockGate g(3, 3);
    g.enter();
    std::set<int> ready;
    for (int b : {0, 1, 3}) {
        const auto r = g.rendered(b);
        ready.insert(r.begin(), r.end());
    }
    EXPECT_TRUE(ready.empty()) << "block 0 still waits for block 4";
    auto r = g.rendered(4);
    EXPECT_EQ(std::set<int>(r.begin(), r.end()), std::set<int>({0}));
    EXPECT_EQ(g.state(0), LineBlockGate::State::Claimed);
    EXPECT_TRUE(g.rendered(4).empty()) << "a block is rendered once";
    for (int b : {2, 5, 6, 7, 8}) {
        const auto rr = g.rendered(b);
        ready.insert(rr.begin(), rr.end());
    }
    EXPECT_EQ(ready, std::set<int>({1, 2, 3, 4, 5, 6, 7, 8}));
    // Cells are freed when a block and all around it are finished
    std::set<int> freed;
    for (int b = 0; b < 9; ++b) {
        const auto f = g.finished(b);
        for (int x : f) EXPECT_TRUE(freed.insert(x).second) << "freed twice: " << x;
    }
    EXPECT_EQ(freed.size(), 9u);
    EXPECT_TRUE(g.leave().empty());
}

TEST(LineBlockGate, TheLastWorkerOutTakesTheBlocksStillWaiting) {
    LineBlockGate g(2, 1);
    g.enter();
    g.enter();
    EXPECT_TRUE(g.rendered(0).empty()) << "block 1 is never rendered (a partial render)";
    EXPECT_TRUE(g.leave().empty()) << "another worker is still rendering";
    const auto rest = g.leave();
    EXPECT_EQ(rest, std::vector<int>({0}));
    EXPECT_EQ(g.state(1), LineBlockGate::State::Pending);
}

}  // namespace
}  // namespace qmap
