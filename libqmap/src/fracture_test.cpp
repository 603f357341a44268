// Eq. 7: the multi-valued fracture transform N.
#include <qmap/fracture.h>

#include "test_util.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace qmap {
namespace {

struct Image {
    Vec3 point, normal;
    bool operator<(const Image& o) const {
        return std::tie(point.x, point.y, point.z) < std::tie(o.point.x, o.point.y, o.point.z);
    }
    bool operator==(const Image& o) const { return point == o.point && normal == o.normal; }
};

std::vector<Image> lookup(const Fracture& f, const Vec3& z, const Vec3& n) {
    Vec3 images[Fracture::kMaxImages], normals[Fracture::kMaxImages];
    const int count = f(z, n, images, normals);
    std::vector<Image> out;
    for (int i = 0; i < count; ++i) out.push_back(Image{images[i], normals[i]});
    std::sort(out.begin(), out.end());
    return out;
}

// Scans every box with global cell index in [lo, hi)^3 (several tiles), with
// no neighbourhood or distance shortcut.
std::vector<Image> bruteForce(const Fracture& f, const Vec3& z, const Vec3& n, int lo, int hi) {
    const int N = f.samples();
    const double half = 0.5 * f.boxEdge();
    std::vector<Image> out;
    for (int i = lo; i < hi; ++i)
        for (int j = lo; j < hi; ++j)
            for (int k = lo; k < hi; ++k) {
                const Mat3& mInv = f.rotationInverse(((i % N) + N) % N, ((j % N) + N) % N, ((k % N) + N) % N);
                const Vec3 c = f.boxCentre(i, j, k);
                const Vec3 l = mInv * (z - c);
                if (l.x >= -half && l.x < half && l.y >= -half && l.y < half && l.z >= -half && l.z < half) {
                    out.push_back(Image{c + l, mInv * n});
                }
            }
    std::sort(out.begin(), out.end());
    return out;
}

// Every box of the 27 cells around z's cell (the boxes farther away are more
// than h from z; LookupAgreesExactlyWithBruteForce checks that claim).
std::vector<Image> neighbourhood(const Fracture& f, const Vec3& z, const Vec3& n) {
    const double N = f.samples(), h = f.boxEdge(), half = 0.5 * h;
    auto mod = [N](double c) { return static_cast<int>(c - N * std::floor(c / N)); };
    std::vector<Image> out;
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            for (int k = -1; k <= 1; ++k) {
                const Vec3 cell(std::floor(z.x / h) + i, std::floor(z.y / h) + j, std::floor(z.z / h) + k);
                const Mat3& mInv = f.rotationInverse(mod(cell.x), mod(cell.y), mod(cell.z));
                const Vec3 c = f.boxCentre(cell.x, cell.y, cell.z);
                const Vec3 l = mInv * (z - c);
                if (l.x >= -half && l.x < half && l.y >= -half && l.y < half && l.z >= -half && l.z < half) {
                    out.push_back(Image{c + l, mInv * n});
                }
            }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(Fracture, ZeroAngleIsTheIdentity) {
    const Fracture f(FractureParams{0.0, 4.0, 4.0, 1.0});
    EXPECT_TRUE(f.identity());
    const auto images = lookup(f, Vec3(0.3, 0.2, 0.1), Vec3(0, 0, 1));
    ASSERT_EQ(images.size(), 1u);
    EXPECT_EQ(images[0].point, Vec3(0.3, 0.2, 0.1));
    EXPECT_EQ(images[0].normal, Vec3(0, 0, 1));
}

TEST(Fracture, RotationsAreUniformWithinTheta) {
    const Fracture f(FractureParams{15.0, 4.0, 8.0, 3.0});
    double largest = 0.0, sumCos = 0.0;
    int count = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            for (int k = 0; k < 8; ++k) {
                const Mat3& m = f.rotationInverse(i, j, k);
                EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12);
                // Rotation angle of Rz Ry Rx with each |angle| <= 15 deg is below 15 sqrt(3) deg.
                const double angle = std::acos(std::min(1.0, 0.5 * (m[0][0] + m[1][1] + m[2][2] - 1.0)));
                largest = std::max(largest, angle);
                sumCos += m[0][0];
                ++count;
            }
    EXPECT_LT(largest, 15.0 * std::sqrt(3.0) * 3.14159265358979 / 180.0);
    EXPECT_GT(largest, 5.0 * 3.14159265358979 / 180.0);  // the boxes really turn
    EXPECT_LT(sumCos / count, 1.0);
}

TEST(Fracture, BoxCentreHasOneImageItself) {
    const Fracture f(FractureParams{15.0, 4.0, 4.0, 1.0});  // h = 1
    const Vec3 c = f.boxCentre(1, 2, 3);
    EXPECT_EQ(c, Vec3(1.5, 2.5, 3.5));
    const Vec3 n = glm::normalize(Vec3(1, 2, 3));
    const auto images = lookup(f, c, n);
    ASSERT_EQ(images.size(), 1u);
    EXPECT_EQ(images[0].point, c);
    EXPECT_EQ(images[0].normal, f.rotationInverse(1, 2, 3) * n);
}

TEST(Fracture, FaceCentreBetweenTwoTurnedBoxesHasTwoImages) {
    const Fracture f(FractureParams{10.0, 4.0, 4.0, 1.0});  // h = 1
    const Vec3 z(2.0, 2.5, 1.5);  // the face between boxes (1,2,1) and (2,2,1)
    const auto images = lookup(f, z, Vec3(1, 0, 0));
    ASSERT_EQ(images.size(), 2u);
    std::vector<Image> expected;
    for (int i : {1, 2}) {
        const Vec3 c = f.boxCentre(i, 2, 1);
        const Mat3& mInv = f.rotationInverse(i, 2, 1);
        expected.push_back(Image{c + mInv * (z - c), mInv * Vec3(1, 0, 0)});
    }
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(images, expected);
}

TEST(Fracture, GridCornerIsBlankWhenEveryBoxTurns) {
    // A corner is at the circumradius of all eight boxes around it; turned,
    // none of them reaches it.
    const Fracture f(FractureParams{30.0, 4.0, 4.0, 1.0});
    EXPECT_TRUE(lookup(f, Vec3(1.0, 2.0, 3.0), Vec3(0, 0, 1)).empty());
}

TEST(Fracture, LookupAgreesExactlyWithBruteForce) {
    for (double angle : {5.0, 25.0, 60.0, 180.0}) {
        const Fracture f(FractureParams{angle, 2.0, 4.0, 9.0});  // h = 0.5
        test::Random rng(static_cast<std::uint64_t>(angle));
        int several = 0, none = 0;
        for (int p = 0; p < 4000; ++p) {
            const Vec3 z = rng.vec(-1.0, 3.0);  // spans three tiles per axis
            const Vec3 n = rng.unit();
            const auto fast = lookup(f, z, n);
            EXPECT_EQ(fast, bruteForce(f, z, n, -4, 8)) << "angle " << angle << " z " << z.x << " " << z.y << " " << z.z;
            several += fast.size() > 1;
            none += fast.empty();
        }
        EXPECT_GT(several, 0) << angle;
        EXPECT_GT(none, 0) << angle;
    }
}

TEST(Fracture, ImagesPerPointAverageOneAndBlanksBalanceOverlaps) {
    // Turned boxes keep their volume h^3 and there is one per h^3, so the
    // mean number of images is 1: the blank fraction equals the overlap
    // excess sum_k (k - 1) P(k).
    const Fracture f(FractureParams{20.0, 4.0, 4.0, 11.0});
    test::Random rng(4);
    const int points = 200000;
    std::array<int, Fracture::kMaxImages + 1> histogram{};
    Vec3 images[Fracture::kMaxImages];
    for (int p = 0; p < points; ++p) ++histogram[f(rng.vec(0.0, 4.0), Vec3(0, 0, 1), images, nullptr)];
    double mean = 0.0, excess = 0.0;
    for (int k = 0; k <= Fracture::kMaxImages; ++k) {
        mean += k * static_cast<double>(histogram[k]) / points;
        if (k > 1) excess += (k - 1) * static_cast<double>(histogram[k]) / points;
    }
    const double blank = static_cast<double>(histogram[0]) / points;
    EXPECT_NEAR(mean, 1.0, 0.005);
    EXPECT_NEAR(blank, excess, 0.005);
    EXPECT_GT(blank, 0.02);
}

TEST(Fracture, BlankFractionGrowsWithAngle) {
    double previous = -1.0;
    for (double angle : {0.0, 5.0, 15.0, 40.0}) {
        const Fracture f(FractureParams{angle, 4.0, 4.0, 2.0});
        test::Random rng(8);
        int blank = 0;
        Vec3 images[Fracture::kMaxImages];
        for (int p = 0; p < 50000; ++p) blank += f(rng.vec(0.0, 4.0), Vec3(0), images, nullptr) == 0;
        const double fraction = blank / 50000.0;
        if (angle == 0.0) {
            EXPECT_EQ(fraction, 0.0);
        }
        EXPECT_GT(fraction, previous) << angle;
        previous = fraction;
    }
}

TEST(Fracture, NormalsTurnWithThePointsAndStayUnit) {
    const Fracture f(FractureParams{40.0, 4.0, 4.0, 5.0});  // h = 1
    test::Random rng(6);
    for (int p = 0; p < 200; ++p) {
        const Vec3 c = f.boxCentre(rng.uniform(-3, 3) > 0 ? 1 : -2, 0, 3);
        const Vec3 v = 0.2 * rng.unit();  // well inside its box
        const auto images = lookup(f, c + v, glm::normalize(v));
        const auto own = std::find_if(images.begin(), images.end(),
                                      [&](const Image& i) { return glm::length(i.point - c) < 0.25; });
        ASSERT_NE(own, images.end());
        EXPECT_NEAR(glm::length(own->normal), 1.0, 1e-12);
        const Vec3 turned = (own->point - c) / 0.2;  // m^-1 v / |v|
        EXPECT_NEAR(own->normal.x, turned.x, 1e-12);
        EXPECT_NEAR(own->normal.y, turned.y, 1e-12);
        EXPECT_NEAR(own->normal.z, turned.z, 1e-12);
    }
}

TEST(Fracture, RepeatsWithPeriodDN) {
    const Fracture f(FractureParams{25.0, 2.0, 4.0, 1.0});
    test::Random rng(10);
    for (int p = 0; p < 2000; ++p) {
        const Vec3 z = rng.vec(0.0, 2.0);
        const auto a = lookup(f, z, Vec3(0, 1, 0));
        const auto b = lookup(f, z + Vec3(2.0, -4.0, 6.0), Vec3(0, 1, 0));
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            const Vec3 d = b[i].point - a[i].point - Vec3(2.0, -4.0, 6.0);
            EXPECT_LT(glm::length(d), 1e-12);
        }
    }
}

TEST(Fracture, TablesHoldOneMatrixPerBoxAndTheCandidateBytes) {
    // S = the largest of 16, 8, 4 with N^3 S^3 <= 64 KB; none beyond N = 10.
    for (const auto& [samples, sub] : {std::pair{1, 16}, {2, 16}, {3, 8}, {4, 8}, {5, 8}, {6, 4}, {10, 4}, {11, 0},
                                       {16, 0}}) {
        const Fracture f(FractureParams{10.0, 1.0, static_cast<double>(samples), 0.0});
        const std::size_t boxes = static_cast<std::size_t>(samples) * samples * samples;
        EXPECT_EQ(f.subcells(), sub) << samples;
        EXPECT_EQ(f.bytes(), boxes * sizeof(Mat3) + boxes * sub * sub * sub) << samples;
        EXPECT_LE(boxes * sub * sub * sub, 64u * 1024u);
    }
    EXPECT_EQ(Fracture(FractureParams{0.0, 1.0, 16.0, 0.0}).bytes(), 0u);
}

// Random points, and points on the faces of cells and subcells (where a
// point lies in two or more boxes, or the rounding of its subcell is
// closest), against every box of three tiles.
TEST(Fracture, TabulatedCandidatesNeverMissABox) {
    for (const double samples : {1.0, 2.0, 3.0, 4.0, 5.0, 7.0, 10.0}) {
        for (const double angle : {0.5, 15.0, 45.0, 180.0}) {
            const double period = 0.75 * samples;  // h = 0.75: faces at inexact multiples of h / S
            const Fracture f(FractureParams{angle, period, samples, samples + angle});
            ASSERT_GT(f.subcells(), 0) << samples << " " << angle;
            const int S = f.subcells();
            const double h = f.boxEdge();
            test::Random rng(static_cast<std::uint64_t>(100 * samples + angle));
            for (int p = 0; p < 3000; ++p) {
                Vec3 z = rng.vec(-period, 2.0 * period);
                if (p % 3 == 1) {  // on subcell faces along one or more axes
                    for (int a = 0; a < 3; ++a) {
                        if (rng.uniform() < 0.6) z[a] = std::floor(z[a] / h * S) * h / S;
                    }
                } else if (p % 3 == 2) {  // one ulp either side of a cell face
                    const int a = static_cast<int>(3.0 * rng.uniform());
                    const double face = std::floor(z[a] / h) * h;
                    z[a] = std::nextafter(face, rng.uniform() < 0.5 ? -1e9 : 1e9);
                }
                const Vec3 n = rng.unit();
                ASSERT_EQ(lookup(f, z, n), neighbourhood(f, z, n))
                    << "samples " << samples << " angle " << angle << " z " << z.x << " " << z.y << " " << z.z;
            }
        }
    }
}

TEST(Fracture, FarPointsTakeTheSphereSearchAndAgree) {
    const Fracture f(FractureParams{20.0, 4.0, 4.0, 5.0});  // h = 1
    ASSERT_GT(f.subcells(), 0);
    test::Random rng(12);
    // Either side of 2^24 cells, where the lookup changes path.
    for (const double base : {16777200.0, -16777200.0, 16777230.0, -16777230.0}) {
        for (int p = 0; p < 300; ++p) {
            const Vec3 z = Vec3(base, -base, 0.5 * base) + rng.vec(-40.0, 40.0);
            const Vec3 n = rng.unit();
            ASSERT_EQ(lookup(f, z, n), neighbourhood(f, z, n)) << z.x << " " << z.y << " " << z.z;
        }
    }
}

TEST(Fracture, EqualAngleSamplesAndSeedShareOneTable) {
    const Fracture a(FractureParams{15.0, 4.0, 4.0, 3.0});
    const Fracture b(FractureParams{15.0, 4.0, 4.0, 3.7});  // the same integer seed
    const Fracture c(FractureParams{15.0, 9.0, 4.0, 3.0});  // another period: the same table, scaled
    const Fracture d(FractureParams{15.0, 4.0, 4.0, 4.0});
    const Fracture e(FractureParams{16.0, 4.0, 4.0, 3.0});
    const Fracture g(FractureParams{15.0, 4.0, 5.0, 3.0});
    EXPECT_EQ(a.tableId(), b.tableId());
    EXPECT_EQ(a.tableId(), c.tableId());
    EXPECT_NE(a.tableId(), d.tableId());
    EXPECT_NE(a.tableId(), e.tableId());
    EXPECT_NE(a.tableId(), g.tableId());
    // Every Fracture reports the whole table it reads, shared or not.
    EXPECT_EQ(a.bytes(), c.bytes());
    EXPECT_EQ(a.bytes(), d.bytes());
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) EXPECT_EQ(a.rotationInverse(i, j, k), c.rotationInverse(i, j, k));
    EXPECT_NE(a.rotationInverse(1, 2, 3), d.rotationInverse(1, 2, 3));
}

TEST(Fracture, ATableLivesAsLongAsAFractureHoldsIt) {
    const FractureParams p{15.0, 4.0, 4.0, 987654.0};  // a seed no other test uses
    const std::size_t before = Fracture::sharedTables();
    {
        const Fracture a(p);
        EXPECT_EQ(Fracture::sharedTables(), before + 1);
        {
            const Fracture b(p), copy = a;
            EXPECT_EQ(Fracture::sharedTables(), before + 1);
            EXPECT_EQ(copy.tableId(), b.tableId());
        }
        EXPECT_EQ(Fracture::sharedTables(), before + 1);
    }
    EXPECT_EQ(Fracture::sharedTables(), before);
    EXPECT_EQ(Fracture(FractureParams{0.0, 4.0, 4.0, 1.0}).tableId(), nullptr);  // the identity holds none
}

TEST(Fracture, EqualQMapsShareOneFractureTable) {
    QMapParams p;
    p.fracture = FractureParams{15.0, 4.0, 4.0, 123456.0};
    const std::size_t before = Fracture::sharedTables();
    const QMap a(p);
    QMapParams other = p;
    other.objectFromQMap = Transform::scale(Vec3(0.5));  // another frame and gap: other tables
    other.gap = Adaptive{2.0, 1.0, 0.0};
    const QMap b(other);
    EXPECT_EQ(Fracture::sharedTables(), before + 1);
    // tableBytes() counts the shared table in full for each (as for copies):
    // the memory each Q-map's evaluation reads, not a share of the heap.
    const std::size_t fracture = Fracture(*p.fracture).bytes();
    EXPECT_GE(a.tableBytes(), fracture);
    EXPECT_EQ(a.tableBytes(), b.tableBytes());
    other.fracture->seed = 123457.0;
    const QMap c(other);
    EXPECT_EQ(Fracture::sharedTables(), before + 2);
}

TEST(Fracture, TablesBuiltOnSeveralThreadsAtOnceAreOne) {
    const FractureParams p{25.0, 2.0, 3.0, 55555.0};
    std::vector<std::unique_ptr<Fracture>> built(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&built, &p, t] { built[t] = std::make_unique<Fracture>(p); });
    }
    for (std::thread& t : threads) t.join();
    for (int t = 1; t < 4; ++t) EXPECT_EQ(built[t]->tableId(), built[0]->tableId());
    test::Random rng(3);
    for (int i = 0; i < 200; ++i) {
        const Vec3 z = rng.vec(-2.0, 4.0), n = rng.unit();
        EXPECT_EQ(lookup(*built[0], z, n), bruteForce(*built[3], z, n, -5, 10));
    }
}

}  // namespace
}  // namespace qmap
