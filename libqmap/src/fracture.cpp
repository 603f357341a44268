// Eq. 7: the multi-valued fracture transform N: its tables, built once
// and shared (the lookup on the shading path is in shade_path.cpp).
#include <qmap/fracture.h>

#include "format.h"
#include "fastmath.h"
#include "hash.h"

#include <glm/matrix.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <tuple>

namespace qmap {

struct Fracture::Table {
    std::vector<Mat3> inverse;             // m^-1 per box, index (i * N + j) * N + k
    int sub = 0;                           // S (0: no candidate bytes)
    std::vector<std::uint8_t> candidates;  // index cell * S^3 + (si * S + sj) * S + sk
    std::size_t bytes() const { return inverse.size() * sizeof(Mat3) + candidates.size(); }
};

namespace {

// The candidate bytes stay within this size; S is the largest power of two
// up to 16 that keeps them there.
constexpr std::size_t kMaxCandidateBytes = 64 * 1024;
// Within 0.87 h of a point lie 4/3 pi 0.87^3 = 2.76 box centres on average:
// a table that offers no fewer candidates than that is not kept.
constexpr double kSphereCandidates = 2.75;
// Subcells and boxes are widened by this much (in units of h) in the
// candidate test, far more than the rounding of any lookup with |z| / h < 2^24.
constexpr double kCandidateMargin = 1e-6;

int subcellsFor(int n) {
    const std::size_t cells = static_cast<std::size_t>(n) * n * n;
    for (int s = 16; s >= 4; s /= 2) {
        if (cells * s * s * s <= kMaxCandidateBytes) return s;
    }
    return 0;
}

// Candidate bit c of a subcell: per axis a, bit a set means the box of the
// neighbour cell on the subcell's side (left in the lower half of the cell,
// right in the upper half), clear means the box of the cell itself.
//
// Built box by box, in units of h: box B (centre B + 1/2, m^-1 = R) can meet
// only the subcells of the 27 cells X = B + d whose centre p lies within its
// axis-aligned extent (per axis, |p - c| <= e + q/2, e = 1/2 sum_j |m_aj|,
// q = 1/S the subcell edge), and of those only the ones whose centre is, in
// the box's own frame, within 1/2 + q/2 sum_a |R_ka| of it along each of
// its axes k (the projection of the subcell onto that axis). Both are
// necessary conditions for the two to intersect (6 of the 15 separating
// axes), so a box is never left out; the margin covers rounding.
// Incremental: l = R (p - c) is summed per axis, as R * (p - c) sums it.
void markBox(Fracture::Table& t, int n, const int box[3]) {
    const int S = t.sub;
    const double q = 1.0 / S;
    const std::size_t sub3 = static_cast<std::size_t>(S) * S * S;
    const std::size_t cellStride[3] = {static_cast<std::size_t>(n) * n * sub3, n * sub3, sub3};
    const std::size_t subStride[3] = {static_cast<std::size_t>(S) * S, static_cast<std::size_t>(S), 1};
    const Mat3& R = t.inverse[(static_cast<std::size_t>(box[0]) * n + box[1]) * n + box[2]];
    // One subcell position along one axis: its part of the byte index
    // (cell * S^3 + subcell, split by axis), its part of l = R (p - c), and
    // its candidate bit.
    struct Step {
        std::size_t index;
        Vec3 l;
        unsigned bit;
    };
    Step steps[3][48];
    int count[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
        // R[col][row] (glm); m = R^T, so m_aj = R[a][j].
        const double e = 0.5 * (std::fabs(R[a][0]) + std::fabs(R[a][1]) + std::fabs(R[a][2]));
        for (int d = -1; d <= 1; ++d) {
            for (int s = 0; s < S; ++s) {
                // B is X's left neighbour when d = 1, its right one when d = -1:
                // only the matching half of X looks at it.
                if ((d == 1 && 2 * s >= S) || (d == -1 && 2 * s < S)) continue;
                const double offset = d + (s + 0.5) * q - 0.5;
                if (std::fabs(offset) > e + 0.5 * q + kCandidateMargin) continue;
                const std::size_t cell = static_cast<std::size_t>((box[a] + d + n) % n);
                const std::size_t index = cell * cellStride[a] + static_cast<std::size_t>(s) * subStride[a];
                const unsigned bit = static_cast<unsigned>(d != 0) << a;
                steps[a][count[a]++] = Step{index, R[a] * offset, bit};
            }
        }
    }
    Vec3 reach;  // per box axis k: 1/2 + q/2 sum_a |R_ka| + margin
    for (int k = 0; k < 3; ++k) {
        const double rows = std::fabs(R[0][k]) + std::fabs(R[1][k]) + std::fabs(R[2][k]);
        reach[k] = 0.5 + 0.5 * q * rows + 2.0 * kCandidateMargin;
    }
    for (int x = 0; x < count[0]; ++x) {
        for (int y = 0; y < count[1]; ++y) {
            const Step& sx = steps[0][x];
            const Step& sy = steps[1][y];
            const Vec3 lxy = sx.l + sy.l;
            for (int z = 0; z < count[2]; ++z) {
                const Step& sz = steps[2][z];
                const Vec3 l = lxy + sz.l;  // R (p - c), as R * (p - c) sums it
                if (std::fabs(l.x) > reach.x || std::fabs(l.y) > reach.y) continue;
                if (std::fabs(l.z) > reach.z) continue;
                const unsigned candidate = sx.bit | sy.bit | sz.bit;
                t.candidates[sx.index + sy.index + sz.index] |= static_cast<std::uint8_t>(1u << candidate);
            }
        }
    }
}

void buildCandidates(Fracture::Table& t, int n) {
    t.candidates.assign(static_cast<std::size_t>(n) * n * n * t.sub * t.sub * t.sub, 0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const int box[3] = {i, j, k};
                markBox(t, n, box);
            }
}

std::shared_ptr<const Fracture::Table> buildTable(double thetaDegrees, int n, std::uint64_t seed) {
    auto t = std::make_shared<Fracture::Table>();
    const std::size_t count = static_cast<std::size_t>(n) * n * n;
    t->inverse.resize(count);
    for (std::size_t box = 0; box < count; ++box) {
        Vec3 angles;
        for (int a = 0; a < 3; ++a) {
            const double u = detail::uniform01(detail::hash(seed, Fracture::kStream, 3 * box + a));
            angles[a] = thetaDegrees * (2.0 * u - 1.0);  // uniform in [-theta, theta]
        }
        t->inverse[box] = glm::transpose(rotationXYZ(angles));  // m^-1 = m^T
    }
    t->sub = subcellsFor(n);
    if (t->sub > 0) {
        buildCandidates(*t, n);
        std::size_t candidates = 0;
        for (const std::uint8_t b : t->candidates) {
            for (unsigned v = b; v != 0; v &= v - 1) ++candidates;
        }
        const double mean = static_cast<double>(candidates) / static_cast<double>(t->candidates.size());
        if (mean >= kSphereCandidates) {
            t->sub = 0;  // no better than the sphere (large angles)
            t->candidates = std::vector<std::uint8_t>();
        }
    }
    return t;
}

// Fractures with equal (angle, samples, seed) share one table: a process-wide
// map from those to the live tables, used at construction only. The map is
// never destroyed, so a Fracture built during static destruction still finds it.
struct TableCache {
    using Key = std::tuple<std::uint64_t, int, std::uint64_t>;  // angle's bits, N_N, seed
    std::mutex mutex;
    std::map<Key, std::weak_ptr<const Fracture::Table>> tables;
    std::size_t sweepAt = 16;  // forget dead entries when the map reaches this size

    static TableCache& instance() {
        static TableCache* const cache = new TableCache;
        return *cache;
    }
    void sweep() {
        for (auto it = tables.begin(); it != tables.end();) {
            it = it->second.expired() ? tables.erase(it) : std::next(it);
        }
        sweepAt = 2 * (tables.size() > 8 ? tables.size() : 8);  // amortised: O(1) per table built
    }
};

std::shared_ptr<const Fracture::Table> sharedTable(double thetaDegrees, int n, std::uint64_t seed) {
    std::uint64_t angleBits = 0;
    std::memcpy(&angleBits, &thetaDegrees, sizeof angleBits);
    const TableCache::Key key{angleBits, n, seed};
    TableCache& cache = TableCache::instance();
    std::lock_guard<std::mutex> lock(cache.mutex);
    std::weak_ptr<const Fracture::Table>& entry = cache.tables[key];
    if (std::shared_ptr<const Fracture::Table> live = entry.lock()) return live;
    std::shared_ptr<const Fracture::Table> table = buildTable(thetaDegrees, n, seed);
    entry = table;
    if (cache.tables.size() >= cache.sweepAt) cache.sweep();
    return table;
}

}  // namespace

Fracture::Fracture(const FractureParams& p)
    : identity_(p.angle == 0.0), n_(static_cast<int>(p.samples)), h_(p.period / p.samples),
      invH_(p.samples / p.period), invN_(1.0 / p.samples), reach2_(kReach * kReach * h_ * h_), halfH_(0.5 * h_),
      thetaDegrees_(p.angle) {
    if (identity_) return;
    table_ = sharedTable(thetaDegrees_, n_, detail::seedBits(p.seed));
    inverse_ = table_->inverse.data();
    sub_ = table_->sub;
    candidates_ = table_->candidates.empty() ? nullptr : table_->candidates.data();
    const detail::SmallModulus mod = detail::SmallModulus::of(static_cast<std::uint32_t>(n_));
    modBias_ = mod.bias;
    modMul_ = mod.multiplier;
}

std::size_t Fracture::bytes() const { return table_ ? table_->bytes() : 0; }

std::size_t Fracture::sharedTables() {
    TableCache& cache = TableCache::instance();
    std::lock_guard<std::mutex> lock(cache.mutex);
    std::size_t live = 0;
    for (const auto& entry : cache.tables) live += !entry.second.expired();
    return live;
}

std::string Fracture::toString() const {
    using detail::number;
    if (identity_) return "Fracture{identity}";
    return "Fracture{angle " + number(thetaDegrees_) + ", period " + number(h_ * n_) + ", samples " +
           std::to_string(n_) + "}";
}

}  // namespace qmap
