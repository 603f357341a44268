// Eq. 6: noise boxes.
#include <qmap/noise_box.h>

#include "format.h"
#include "fastmath.h"
#include "hash.h"

#include <cmath>
#include <cstddef>

namespace qmap {

NoiseBox::NoiseBox(const NoiseBoxParams& p, std::uint64_t stream)
    : lo_(p.lo), hi_(p.hi), n_(static_cast<int>(p.samples)), period_(p.period),
      invPeriod_(1.0 / p.period), scale_(static_cast<double>(n_) * invPeriod_) {
    if (lo_ == hi_) return;  // constant: no lattice
    const detail::SmallModulus mod = detail::SmallModulus::of(static_cast<std::uint32_t>(n_));
    modBias_ = mod.bias;
    modMul_ = mod.multiplier;
    // Vertex (i, j, k), 0 <= i, j, k <= N, with vertex N a copy of vertex 0,
    // so that a voxel's far vertices never wrap; the values are those of
    // vertex index (i * N + j) * N + k taken mod N.
    const std::uint64_t seed = detail::seedBits(p.seed);
    const std::size_t n = static_cast<std::size_t>(n_), n1 = n + 1;
    lattice_.resize(n1 * n1 * n1);
    for (std::size_t i = 0; i < n1; ++i)
        for (std::size_t j = 0; j < n1; ++j)
            for (std::size_t k = 0; k < n1; ++k) {
                const std::size_t v = ((i % n) * n + j % n) * n + k % n;
                const double u = detail::uniform01(detail::hash(seed, stream, v));
                lattice_[(i * n1 + j) * n1 + k] = lo_ + (hi_ - lo_) * u;
            }
}

double NoiseBox::vertex(int i, int j, int k) const {
    if (lattice_.empty()) return lo_;
    auto wrap = [this](int a) { return static_cast<std::size_t>(((a % n_) + n_) % n_); };
    const std::size_t n1 = static_cast<std::size_t>(n_) + 1;
    return lattice_[(wrap(i) * n1 + wrap(j)) * n1 + wrap(k)];
}

namespace {

// Eq. 6 for a lattice of T (double, or a pair of doubles for two boxes on
// one lattice): u = N (y/D - floor(y/D)) per component, trilinear in the
// voxel holding u. The lattice has N + 1 vertices per edge (vertex N is
// vertex 0), so a voxel's eight vertices are at fixed offsets.
//
// N (y/D - floor(y/D)) = (N y/D) mod N: the lattice cell of u = y N/D, taken
// modulo N, and the fraction within it.
template <class T>
T voxel(const T* v, std::ptrdiff_t dy, std::ptrdiff_t dx, const double f[3]) {
    // Along z, then y, then x.
    const T c00 = v[0] + f[2] * (v[1] - v[0]);
    const T c01 = v[dy] + f[2] * (v[dy + 1] - v[dy]);
    const T c10 = v[dx] + f[2] * (v[dx + 1] - v[dx]);
    const T c11 = v[dx + dy] + f[2] * (v[dx + dy + 1] - v[dx + dy]);
    const T c0 = c00 + f[1] * (c01 - c00);
    const T c1 = c10 + f[1] * (c11 - c10);
    return c0 + f[0] * (c1 - c0);
}

// The derivative of voxel() along each of u's axes (x, y, z), in lattice
// units: the trilinear interpolation's gradient within the voxel.
template <class T>
void voxelGradient(const T* v, std::ptrdiff_t dy, std::ptrdiff_t dx, const double f[3], T d[3]) {
    const T c00 = v[0] + f[2] * (v[1] - v[0]);
    const T c01 = v[dy] + f[2] * (v[dy + 1] - v[dy]);
    const T c10 = v[dx] + f[2] * (v[dx + 1] - v[dx]);
    const T c11 = v[dx + dy] + f[2] * (v[dx + dy + 1] - v[dx + dy]);
    d[0] = (c10 + f[1] * (c11 - c10)) - (c00 + f[1] * (c01 - c00));
    d[1] = (c01 - c00) + f[0] * ((c11 - c10) - (c01 - c00));
    const T e0 = (v[1] - v[0]) + f[1] * ((v[dy + 1] - v[dy]) - (v[1] - v[0]));
    const T e1 = (v[dx + 1] - v[dx]) + f[1] * ((v[dx + dy + 1] - v[dx + dy]) - (v[dx + 1] - v[dx]));
    d[2] = e0 + f[0] * (e1 - e0);
}

// The voxel of y (u = y N/D) in a lattice of N + 1 vertices per edge: its
// first vertex, and the fractions f of u within it.
//
// |u| >= 2^24 cells, or NaN: the cells and residues from floors of doubles.
template <class T>
const T* farCell(const T* lattice, int samples, const Vec3& u, double f[3]) {
    const double n = static_cast<double>(samples), invN = 1.0 / n;
    const std::ptrdiff_t n1 = samples + 1;
    std::ptrdiff_t cell[3];
    for (int a = 0; a < 3; ++a) {
        const double g = detail::fastFloor(u[a]);
        f[a] = u[a] - g;
        double c = g - n * detail::fastFloor(g * invN);
        c = c >= n ? c - n : (c < 0.0 ? c + n : c);  // 1/N rounding
        if (!(c >= 0.0 && c < n)) c = 0.0;            // huge |y|, NaN
        cell[a] = static_cast<std::ptrdiff_t>(c);
    }
    return lattice + (cell[0] * n1 + cell[1]) * n1 + cell[2];
}

// Below 2^24 cells (every point of a sensible scene) the cell and its residue
// are integers.
template <class T>
const T* cellOf(const T* lattice, int samples, double scale, const detail::SmallModulus& mod, const Vec3& y,
                double f[3]) {
    const Vec3 u = y * scale;
    if (!(std::fabs(u.x) < detail::kIntegerCells && std::fabs(u.y) < detail::kIntegerCells &&
          std::fabs(u.z) < detail::kIntegerCells)) {
        return farCell(lattice, samples, u, f);
    }
    const std::int32_t g[3] = {detail::floorToInt(u.x), detail::floorToInt(u.y), detail::floorToInt(u.z)};
    f[0] = u.x - static_cast<double>(g[0]);
    f[1] = u.y - static_cast<double>(g[1]);
    f[2] = u.z - static_cast<double>(g[2]);
    const std::ptrdiff_t n1 = samples + 1, n2 = n1 * n1;
    const auto cell = [&mod, &g](int a) { return static_cast<std::ptrdiff_t>(mod(g[a])); };
    return lattice + cell(0) * n2 + cell(1) * n1 + cell(2);
}

template <class T>
T trilinear(const T* lattice, int samples, double scale, const detail::SmallModulus& mod, const Vec3& y) {
    double f[3];
    const T* v = cellOf(lattice, samples, scale, mod, y, f);
    const std::ptrdiff_t n1 = samples + 1;
    return voxel(v, n1, n1 * n1, f);
}

}  // namespace

Vec3 NoiseBox::gradient(const Vec3& y) const {
    if (lattice_.empty()) return Vec3(0.0);
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    double f[3], d[3];
    const double* v = cellOf(lattice_.data(), n_, scale_, mod, y, f);
    const std::ptrdiff_t n1 = n_ + 1;
    voxelGradient(v, n1, n1 * n1, f, d);
    return Vec3(d[0], d[1], d[2]) * scale_;  // du/dy = N / D
}

double NoiseBox::interpolate(const Vec3& y) const {
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    return trilinear(lattice_.data(), n_, scale_, mod, y);
}

NoisePair::NoisePair(const NoiseBox& a, const NoiseBox& b) {
    if (a.constant() || b.constant() || a.samples() != b.samples() || a.period() != b.period()) {
        a_ = a;
        b_ = b;
        return;
    }
    n_ = a.samples();
    scale_ = a.scale_;
    modBias_ = a.modBias_;
    modMul_ = a.modMul_;
    lattice_.resize(a.lattice_.size());
    for (std::size_t v = 0; v < lattice_.size(); ++v) lattice_[v] = glm::dvec2(a.lattice_[v], b.lattice_[v]);
}

glm::dvec2 NoisePair::operator()(const Vec3& y) const {
    if (lattice_.empty()) return glm::dvec2(a_(y), b_(y));
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    return trilinear(lattice_.data(), n_, scale_, mod, y);
}

glm::dvec2 NoisePair::withGradients(const Vec3& y, Vec3& a, Vec3& b) const {
    if (lattice_.empty()) {
        a = a_.gradient(y);
        b = b_.gradient(y);
        return glm::dvec2(a_(y), b_(y));
    }
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    double f[3];
    glm::dvec2 d[3];
    const glm::dvec2* v = cellOf(lattice_.data(), n_, scale_, mod, y, f);  // one cell for both
    const std::ptrdiff_t n1 = n_ + 1;
    voxelGradient(v, n1, n1 * n1, f, d);
    a = Vec3(d[0].x, d[1].x, d[2].x) * scale_;
    b = Vec3(d[0].y, d[1].y, d[2].y) * scale_;
    return voxel(v, n1, n1 * n1, f);  // the values operator() gives
}

std::string NoiseBox::toString() const {
    using detail::number;
    return "NoiseBox{range <" + number(lo_) + ", " + number(hi_) + ">, samples " +
           std::to_string(n_) + ", period " + number(period_) + "}";
}

}  // namespace qmap
