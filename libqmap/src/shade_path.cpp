// Stack::shade's path (qmap/isa.h): the data path of a shading point, from
// Stack::shade through QMap::coverage, inside and composite to the slab
// kernel, the squiggle, the noise boxes, the fracture and the compositing.
// CMakeLists.txt compiles this file once per instruction set: as part of
// the library (QMAP_ISA_NS baseline) and, on x86-64, again with -mavx2
// -mno-fma (QMAP_ISA_NS avx2). Each compilation defines its functions in
// its own namespace, qmap::detail::QMAP_ISA_NS (the hot-path headers open
// it, src/isa_path.h), and the hot classes' member templates for its tag
// qmap::detail::QMAP_ISA_NS::Isa (QMap::coverageOn<Isa>, ...), so that no
// function of one compilation can stand in for the other's; each
// compilation's entry, qmap::detail::QMAP_ISA_NS::shade, is flattened, so
// that the whole point compiles into it (except the far paths marked
// QMAP_NOINLINE, flattened themselves). The types and the tables they read
// are the ones the baseline code built (src/isa_path.h).
//
// The baseline compilation also defines the public members that these
// templates stand for (QMap::coverage, Squiggle::applyWithJacobian, ...),
// as thin calls of their baseline instances, and the tone-true path
// (Stack::shadeTone), which is baseline only.
#include <qmap/composite.h>
#include <qmap/fracture.h>
#include <qmap/noise_box.h>
#include <qmap/qmap.h>
#include <qmap/slab_set.h>
#include <qmap/squiggle.h>
#include <qmap/stack.h>

#include "isa_path.h"

#include "adaptive_path.h"
#include "band_table.h"
#include "fastmath.h"
#include "footprint.h"
#include "general_path.h"
#include "screen.h"
#include "slab_fold.h"
#include "slab_kernel.h"
#include "squiggled.h"
#include "tables.h"
#include "tone.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace qmap {

// ---- Eq. 6: the noise boxes (NoiseBox, NoisePair) ------------------------------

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

template <class Isa>
Vec3 NoiseBox::gradientOn(const Vec3& y) const {
    if (lattice_.empty()) return Vec3(0.0);
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    double f[3], d[3];
    const double* v = cellOf(lattice_.data(), n_, scale_, mod, y, f);
    const std::ptrdiff_t n1 = n_ + 1;
    voxelGradient(v, n1, n1 * n1, f, d);
    return Vec3(d[0], d[1], d[2]) * scale_;  // du/dy = N / D
}

template <class Isa>
double NoiseBox::valueOn(const Vec3& y) const {
    if (lattice_.empty()) return lo_;
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    return trilinear(lattice_.data(), n_, scale_, mod, y);
}

template <class Isa>
glm::dvec2 NoisePair::valueOn(const Vec3& y) const {
    if (lattice_.empty()) return glm::dvec2(a_.valueOn<Isa>(y), b_.valueOn<Isa>(y));
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    return trilinear(lattice_.data(), n_, scale_, mod, y);
}

template <class Isa>
glm::dvec2 NoisePair::withGradientsOn(const Vec3& y, Vec3& a, Vec3& b) const {
    if (lattice_.empty()) {
        a = a_.gradientOn<Isa>(y);
        b = b_.gradientOn<Isa>(y);
        return glm::dvec2(a_.valueOn<Isa>(y), b_.valueOn<Isa>(y));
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

// ---- Eq. 5: the squiggle R --------------------------------------------------------

template <class Isa>
QMAP_BASELINE_NOINLINE Vec3 Squiggle::squiggledOn(const Vec3& y, double a, double lambda) const {
    const glm::dvec2 noise = noise_.valueOn<Isa>(y);                               // A(y), Lambda(y)
    const double amplitude = a * noise.x;                             // a A(y)
    const double turns = 1.0 / (lambda * noise.y);                    // 1 / (lambda Lambda(y))
    const double x2 = y.x * y.x, y2 = y.y * y.y, z2 = y.z * y.z;
    // cos(2 pi r / (lambda Lambda)) = cosTurns(r / (lambda Lambda)), two
    // lanes at a time where the compiler has them.
#if defined(__GNUC__) && defined(__AVX2__)  // the AVX2 path: the three in one register
    const detail::Double4 c = detail::cosTurns(detail::sqrtLanes(detail::Double4{y2 + z2, z2 + x2, x2 + y2, x2 + y2}) * turns);
    const double c1 = c[0], c2 = c[1], c3 = c[2];
#elif defined(__GNUC__)
    const detail::Double2 r12{std::sqrt(y2 + z2), std::sqrt(z2 + x2)}, r3 = detail::splat(std::sqrt(x2 + y2));
    const detail::Double2 c12 = detail::cosTurns(r12 * detail::splat(turns));
    const double c1 = c12[0], c2 = c12[1], c3 = detail::cosTurns(r3 * detail::splat(turns))[0];
#else
    const double c1 = detail::cosTurns(std::sqrt(y2 + z2) * turns);
    const double c2 = detail::cosTurns(std::sqrt(z2 + x2) * turns);
    const double c3 = detail::cosTurns(std::sqrt(x2 + y2) * turns);
#endif
    return Vec3(y.x + amplitude * c1,   // Eq. 5, i = 1
                y.y + amplitude * c2,   // i = 2
                y.z + amplitude * c3);  // i = 3
}

// Eq. 5 and its derivative: with rho_i = sqrt(y_j^2 + y_k^2) and
// theta_i = 2 pi rho_i / (lambda Lambda),
//   d(dy_i)/dy = a cos(theta_i) grad A - a A sin(theta_i) grad theta_i,
//   grad theta_i = 2 pi (grad rho_i / (lambda Lambda) - rho_i lambda grad Lambda / (lambda Lambda)^2).
// The point's arithmetic is squiggled()'s (cosTurns per lane is the scalar's).
// Each step is written once for a lane type: double, Double2 for i = 1, 2 at
// a time (i = 3 alone), or on the AVX2 path Double4 for all three, every
// lane doing the IEEE operations of the scalar code in the same order.
template <class Isa>
QMAP_BASELINE_NOINLINE Vec3 Squiggle::applyWithJacobianOn(const Vec3& y, double a, double lambda, Mat3& J) const {
    J = Mat3(0.0);
    if (identity_) return y;
    Vec3 gradA, gradLambda;
    const glm::dvec2 noise = noise_.withGradientsOn<Isa>(y, gradA, gradLambda);  // A(y), Lambda(y)
    const double amplitude = a * noise.x;                                   // a A(y)
    const double turns = 1.0 / (lambda * noise.y);                          // 1 / (lambda Lambda(y))
    const double x2 = y.x * y.x, y2 = y.y * y.y, z2 = y.z * y.z;
    constexpr double kTwoPi = 6.283185307179586;
    const Vec3 gradTurns = -(lambda * turns * turns) * gradLambda;  // grad of 1 / (lambda Lambda)
    using detail::positive;
    // theta_i's cosine and sine, and grad dy_i (row i of J) from rho_i and
    // grad rho_i = (gx, gy, gz).
    auto step = [&](auto rho, auto gx, auto gy, auto gz, auto& c, auto& rx, auto& ry, auto& rz) {
        const auto t = rho * turns;
        c = detail::cosTurns(t);  // cos 2 pi t, as apply() has it
        // sin 2 pi t from it (to about 1e-8 near its zeros; it only scales J's
        // term): positive in the first half turn.
        const auto s = detail::copySign(detail::sqrtLanes(positive(1.0 - c * c)), 0.5 - (t - detail::fastFloor(t)));
        const auto ac = a * c, as = amplitude * s;
        rx = ac * gradA.x - as * (kTwoPi * (gx * turns + rho * gradTurns.x));
        ry = ac * gradA.y - as * (kTwoPi * (gy * turns + rho * gradTurns.y));
        rz = ac * gradA.z - as * (kTwoPi * (gz * turns + rho * gradTurns.z));
    };
    Vec3 z;
#if defined(__GNUC__) && defined(__AVX2__)
    // The AVX2 path: i = 1, 2, 3 as lanes 0 to 2 (lane 3 idle, a copy of
    // lane 2 or of a neighbour: detail::lanes012). grad rho_i has y_j / rho_i
    // and y_k / rho_i, and 0 at i (and where rho_i = 0).
    using detail::Double4;
    const Double4 rho = detail::sqrtLanes(Double4{y2 + z2, z2 + x2, x2 + y2, x2 + y2});
    const Double4 d1 = Double4{y.y, y.z, y.x, y.z} / Double4{rho[0], rho[0], rho[1], rho[1]};
    const Double4 d2 = Double4{y.x, y.y, y.x, y.y} / Double4{rho[2], rho[2], rho[2], rho[2]};  // lanes 0, 1 read
    const detail::Mask4 some = rho > 0.0;
    const Double4 zero = detail::splat4(0.0);
    Double4 c, rx, ry, rz;
    step(rho, detail::select(some, Double4{0.0, d1[2], d2[0], d2[0]}, zero),
         detail::select(some, Double4{d1[0], 0.0, d2[1], d2[1]}, zero),
         detail::select(some, Double4{d1[1], d1[3], 0.0, 0.0}, zero), c, rx, ry, rz);
    for (int i = 0; i < 3; ++i) {
        J[0][i] = rx[i], J[1][i] = ry[i], J[2][i] = rz[i];
        z[i] = y[i] + amplitude * c[i];  // Eq. 5
    }
#elif defined(__GNUC__)
    using detail::Double2;
    using detail::splat;
    // i = 1, 2 as lanes: rho_1 = |(y, z)|, rho_2 = |(z, x)|; grad rho_1 =
    // (0, y, z) / rho_1, grad rho_2 = (x, 0, z) / rho_2 (0 where rho = 0).
    const Double2 rho{std::sqrt(y2 + z2), std::sqrt(z2 + x2)};
    const Double2 zero = splat(0.0);
    const Double2 g1 = rho[0] > 0.0 ? Double2{y.y, y.z} / splat(rho[0]) : zero;  // (y, z) / rho_1
    const Double2 g2 = rho[1] > 0.0 ? Double2{y.x, y.z} / splat(rho[1]) : zero;  // (x, z) / rho_2
    Double2 c, rx, ry, rz;
    step(rho, Double2{0.0, g2[0]}, Double2{g1[0], 0.0}, Double2{g1[1], g2[1]}, c, rx, ry, rz);
    J[0][0] = rx[0], J[1][0] = ry[0], J[2][0] = rz[0];
    J[0][1] = rx[1], J[1][1] = ry[1], J[2][1] = rz[1];
    z.x = y.x + amplitude * c[0];  // Eq. 5
    z.y = y.y + amplitude * c[1];
    const double rho3 = std::sqrt(x2 + y2);
    double gx3 = 0.0, gy3 = 0.0;
    if (rho3 > 0.0) gx3 = y.x / rho3, gy3 = y.y / rho3;
    double c3, rx3, ry3, rz3;
    step(rho3, gx3, gy3, 0.0, c3, rx3, ry3, rz3);
    J[0][2] = rx3, J[1][2] = ry3, J[2][2] = rz3;
    z.z = y.z + amplitude * c3;
#else
    const double rho[3] = {std::sqrt(y2 + z2), std::sqrt(z2 + x2), std::sqrt(x2 + y2)};
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        Vec3 gradRho(0.0);
        if (rho[i] > 0.0) gradRho[j] = y[j] / rho[i], gradRho[k] = y[k] / rho[i];
        double c;
        step(rho[i], gradRho.x, gradRho.y, gradRho.z, c, J[0][i], J[1][i], J[2][i]);
        z[i] = y[i] + amplitude * c;  // Eq. 5
    }
#endif
    return z;
}

template <class Isa>
Vec3 Squiggle::applyOn(const Vec3& y, double amplitude, double wavelength) const {
    return identity_ ? y : squiggledOn<Isa>(y, amplitude, wavelength);
}

// ---- Eq. 7: the fracture N ----------------------------------------------------------

namespace {
// The images of z found so far (Eq. 7), for lookup() and sphereSearch():
// each candidate box's m^-1 writes z's image c + m^-1 (z - c) into the next
// free slot; only the ones inside their box keep it, and only those (usually
// one) pay for carrying the normal (done()). At most 8 candidates.
struct Images {
    explicit Images(Vec3* out) : images(out) {}  // kept[] is written before it is read
    Vec3* images;
    int found = 0;
    const Mat3* kept[8];

    void test(const Vec3& z, double halfH, const Mat3& mInv, const Vec3& centre) {
        const Vec3 l = mInv * (z - centre);
        const bool inside = (l.x >= -halfH) & (l.x < halfH) & (l.y >= -halfH) & (l.y < halfH) &
                            (l.z >= -halfH) & (l.z < halfH);
        images[found] = centre + l;  // c + m^-1 (z - c)
        kept[found] = &mInv;
        found += inside;
    }
    int done(const Vec3& n, Vec3* normals) const {
        if (normals) {
            for (int k = 0; k < found; ++k) normals[k] = *kept[k] * n;
        }
        return found;
    }
};

inline int lowestBit(unsigned v) {
#if defined(__GNUC__)
    return __builtin_ctz(v);
#else
    int c = 0;
    while (!(v & 1u)) v >>= 1, ++c;
    return c;
#endif
}
}  // namespace

template <class Isa>
QMAP_BASELINE_NOINLINE int Fracture::lookupOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    const Vec3 u = z * invH_;  // in cells
    if (!candidates_ || !(std::fabs(u.x) < detail::kIntegerCells && std::fabs(u.y) < detail::kIntegerCells &&
                          std::fabs(u.z) < detail::kIntegerCells)) {
        return sphereSearchOn<Isa>(z, n, images, normals);
    }
    // Per axis: z's cell (as sphereSearch() finds it), its centre, its table
    // index (cell mod N_N) and z's subcell, all in integers; then the
    // tabulated candidates.
    const detail::SmallModulus mod{static_cast<std::uint32_t>(n_), modBias_, modMul_};
    const std::size_t N = static_cast<std::size_t>(n_);
    const int S = sub_;
    std::int32_t cell[3];
    bool left[3];
    double centre[3][2];
    std::size_t index[3][2];
    std::size_t cellIndex = 0, subIndex = 0;
    for (int a = 0; a < 3; ++a) {
        const std::int32_t ci = detail::floorToInt(u[a]);
        const double c = static_cast<double>(ci);
        int s = static_cast<int>((u[a] - c) * S);  // exact: S is a power of two
        s = s < S ? s : S - 1;                      // u - cell rounds to 1 just below an integer
        cell[a] = ci;
        left[a] = 2 * s < S;
        centre[a][0] = (c + 0.5) * h_;
        const std::size_t b = mod(ci);
        index[a][0] = b;
        cellIndex = cellIndex * N + b;
        subIndex = subIndex * static_cast<std::size_t>(S) + static_cast<std::size_t>(s);
    }
    unsigned bits = candidates_[cellIndex * static_cast<std::size_t>(S * S * S) + subIndex];
    // The exact test, as sphereSearch() makes it, on the candidates alone.
    Images found(images);
    auto test = [&](const Mat3& mInv, const Vec3& centreC) { found.test(z, halfH_, mInv, centreC); };
    if (bits & 1u) test(inverse_[cellIndex], Vec3(centre[0][0], centre[1][0], centre[2][0]));  // z's own box
    bits &= ~1u;
    if (bits != 0) {  // neighbours too (45% of the points at 15 degrees, S = 8)
        for (int a = 0; a < 3; ++a) {
            centre[a][1] = ((static_cast<double>(cell[a]) + (left[a] ? -1.0 : 1.0)) + 0.5) * h_;
            const std::size_t b = index[a][0];
            index[a][1] = left[a] ? (b == 0 ? N - 1 : b - 1) : (b + 1 == N ? 0 : b + 1);
        }
        do {
            const int c = lowestBit(bits), i = c & 1, j = (c >> 1) & 1, l3 = c >> 2;
            bits &= bits - 1;
            test(inverse_[(index[0][i] * N + index[1][j]) * N + index[2][l3]],
                 Vec3(centre[0][i], centre[1][j], centre[2][l3]));
        } while (bits != 0);
    }
    return found.done(n, normals);
}

template <class Isa>
int Fracture::sphereSearchOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    // Per axis, two candidate cells: z's own and the nearer neighbour (the
    // farther one is more than h from z). Each keeps its centre coordinate,
    // the squared distance of z to it and its table index (cell mod N_N).
    double centre[3][2], dist2[3][2];
    std::size_t index[3][2];
    const double count = static_cast<double>(n_);
    const std::size_t N = static_cast<std::size_t>(n_);
    for (int a = 0; a < 3; ++a) {
        const double cell = detail::fastFloor(z[a] * invH_);
        double w = cell - count * detail::fastFloor(cell * invN_);  // cell mod N_N
        w = w >= count ? w - count : (w < 0.0 ? w + count : w);       // 1/N_N rounding
        if (!(w >= 0.0 && w < count)) w = 0.0;                       // huge |z|, NaN
        const std::size_t b = static_cast<std::size_t>(w);
        centre[a][0] = (cell + 0.5) * h_;
        const double t = z[a] - centre[a][0];
        dist2[a][0] = t * t;
        index[a][0] = b;
        const bool left = t < 0.0;
        centre[a][1] = ((cell + (left ? -1.0 : 1.0)) + 0.5) * h_;
        const double u = z[a] - centre[a][1];
        dist2[a][1] = u * u;
        index[a][1] = left ? (b == 0 ? N - 1 : b - 1) : (b + 1 == N ? 0 : b + 1);
    }
    // Keep the candidates whose centre is within reach (squared distance),
    // without branching on the (random) outcome.
    int near[8];
    int candidates = 0;
    for (int c = 0; c < 8; ++c) {
        const double d2 = dist2[0][c & 1] + dist2[1][(c >> 1) & 1] + dist2[2][c >> 2];
        near[candidates] = c;
        candidates += d2 <= reach2_;
    }
    // Only those pay for the 3x3 multiply (Images: only the ones inside their
    // box keep their image).
    Images found(images);
    for (int k = 0; k < candidates; ++k) {
        const int c = near[k], i = c & 1, j = (c >> 1) & 1, l3 = c >> 2;
        found.test(z, halfH_, inverse_[(index[0][i] * N + index[1][j]) * N + index[2][l3]],
                   Vec3(centre[0][i], centre[1][j], centre[2][l3]));
    }
    return found.done(n, normals);
}

template <class Isa>
int Fracture::imagesOn(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    if (identity_) {  // as operator()
        images[0] = z;
        if (normals) normals[0] = n;
        return 1;
    }
    return lookupOn<Isa>(z, n, images, normals);
}

// ---- Eq. 10-14: the slab sets of one image --------------------------------------

template <class Isa>
unsigned SlabSets::indexOn(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust,
                         const double* widthChange) const {
    const detail::SetFrame frame = frameAt(x, n, widthChange);
    return detail::slabBits(frame, a, detail::slabWidths(frame, a, adjust)) & ((1u << count_) - 1u);  // Eq. 10-14
}

// ---- Eq. 3, Fig. 12: the compositing block -------------------------------------------

namespace detail {
QMAP_ISA_BEGIN
namespace {
Colour scaled(const Colour& c, double s) { return Colour{c.r * s, c.g * s, c.b * s, c.a * s}; }
Colour sum(const Colour& x, const Colour& y) { return Colour{x.r + y.r, x.g + y.g, x.b + y.b, x.a + y.a}; }
}  // namespace

// The contract's operator table; colours are premultiplied.
QMAP_ALWAYS_INLINE Colour compositeOp(Op op, const Colour& A, const Colour& B) {
    switch (op) {
    case Op::Clear: return Colour{0.0, 0.0, 0.0, 0.0};
    case Op::AAlone: return A;
    case Op::BAlone: return B;
    case Op::AOverB: return sum(A, scaled(B, 1.0 - A.a));
    case Op::BOverA: return sum(B, scaled(A, 1.0 - B.a));
    case Op::AInB: return scaled(A, B.a);
    case Op::BInA: return scaled(B, A.a);
    case Op::AOutB: return scaled(A, 1.0 - B.a);
    case Op::BOutA: return scaled(B, 1.0 - A.a);
    case Op::AAtopB: return sum(scaled(A, B.a), scaled(B, 1.0 - A.a));
    case Op::BAtopA: return sum(scaled(B, A.a), scaled(A, 1.0 - B.a));
    case Op::AXorB: return sum(scaled(A, 1.0 - B.a), scaled(B, 1.0 - A.a));
    case Op::APlusB:
        return Colour{std::min(A.r + B.r, 1.0), std::min(A.g + B.g, 1.0), std::min(A.b + B.b, 1.0),
                      std::min(A.a + B.a, 1.0)};
    case Op::AReplB:  // B with A's opacity: B aA / aB, 0 where aB = 0
        if (B.a == 0.0) return Colour{0.0, 0.0, 0.0, 0.0};
        return Colour{B.r * A.a / B.a, B.g * A.a / B.a, B.b * A.a / B.a, A.a};
    }
    return Colour{0.0, 0.0, 0.0, 0.0};
}
QMAP_ISA_END
}  // namespace detail

template <class Isa>
Colour CompositeCase::colourOn(double I) const {
    if (map_.empty()) return colour_;
    if (!(I > map_.front().value)) return premultiply(map_.front().rgb, map_.front().alpha);
    if (!(I < map_.back().value)) return premultiply(map_.back().rgb, map_.back().alpha);
    std::size_t i = 1;
    while (map_[i].value <= I) ++i;  // map_[i-1].value <= I < map_[i].value
    const ColourMapEntry& a = map_[i - 1];
    const ColourMapEntry& b = map_[i];
    const double t = (I - a.value) / (b.value - a.value);
    const Rgb rgb{a.rgb.r + t * (b.rgb.r - a.rgb.r), a.rgb.g + t * (b.rgb.g - a.rgb.g),
                  a.rgb.b + t * (b.rgb.b - a.rgb.b)};
    return premultiply(rgb, a.alpha + t * (b.alpha - a.alpha));
}

template <class Isa>
Channels CompositeCase::applyBandOn(double I, const Channels& prev, const Colour& L, const Colour& D) const {
    const Operators& o = bands_[bandOf(I)];
    if (o.constant) return o.result;
    const Colour& X = restoreLight_ ? L : prev.x;
    const Colour& Y = restoreDiffuse_ ? D : prev.y;
    const Colour x = detail::compositeOp(o.o1, o.readsZ ? colourOn<Isa>(I) : Colour{}, X);
    return Channels{x, detail::compositeOp(o.o2, x, Y)};
}

template <class Isa>
Channels CompositeCase::applyOn(double I, const Channels& prev, const Colour& L, const Colour& D) const {  // as apply()
    if (!bands_.empty()) return applyBandOn<Isa>(I, prev, L, D);
    if (constant_) return result_;
    const Colour& X = restoreLight_ ? L : prev.x;
    const Colour& Y = restoreDiffuse_ ? D : prev.y;
    const Colour x = detail::compositeOp(o1_, readsZ_ ? colourOn<Isa>(I) : Colour{}, X);  // Clear, B alone: no Z
    return Channels{x, detail::compositeOp(o2_, x, Y)};
}

// ---- one Q-map: M, and G on its paths ---------------------------------------------

// Eq. 1: y = M p.
template <class Isa>
Vec3 QMap::toQMapSpaceOn(const Vec3& p) const {
    return Vec3(qmapFromObject_ * glm::dvec4(p, 1.0));
}

// Eq. 4: the inverse transpose of M is the transpose of M^-1's linear part
// (a zero or non-finite normal gives zero: no Eq. 10).
template <class Isa>
Vec3 QMap::normalToQMapSpaceOn(const Vec3& n) const {
    return detail::carriedNormal(normalToQMap_, n);
}

template <class Isa>
Channels QMap::compositeOn(double P, double I, const Channels& previous, const Colour& L, const Colour& D) const {
    if (P >= 1.0) return in_->applyOn<Isa>(I, previous, L, D);  // as composite()
    if (P <= 0.0) return out_->applyOn<Isa>(I, previous, L, D);
    const Channels pin = in_->applyOn<Isa>(I, previous, L, D), pout = out_->applyOn<Isa>(I, previous, L, D);
    return Channels{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
}

// The general path for Q-maps whose M or N adapts to I (adaptive_path.h):
// out of line, so that the code of the Q-maps without adaptation is
// inlined and allocated as it would be without them.
namespace detail {
QMAP_ISA_BEGIN
namespace {
// The sets folded through a band's frame A^-1 M (or, for screen_gap's
// octaves, through R^T M: the frame without its scale), for coverageImages
// and screenImages.
struct BandFold {
    const QMap& m;
    const Tables& t;
    const Band& b;
    bool withoutScale = false;
};

// What the footprint reads of them (SlabSets::fold): each set's gradient
// G_s = (A^-1 M)^T m_s and its length, as fold computes them; the
// rest of the fold is unused. Found by general_path.h through BandFold.
FoldedSlabs foldedOf(const BandFold& fold) {
    const Mat3 M(fold.m.params().objectFromQMap.inverse);
    const Band& b = fold.b;
    const Mat3 L = b.frameAdapts ? (fold.withoutScale ? b.frameRotation : b.framePoint) * M : M;
    FoldedSlabs f;
    for (int s = 0; s < fold.t.slabs.count(); ++s) foldGradient(f, s, L, fold.t.slabs[s].normal);
    return f;
}
}  // namespace

QMAP_NOINLINE QMAP_FLATTEN bool adaptiveInside(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn) {
    return insideImages<false, true>(m, t, b, p, n, allIn, 0.0, nullptr);
}

QMAP_NOINLINE QMAP_FLATTEN double adaptiveCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn) {
    return coverageImages<false, true>(m, t, b, in, allIn, BandFold{m, t, b}, 0.0);
}

QMAP_NOINLINE QMAP_FLATTEN double adaptiveScreenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn) {
    return screenImages<true>(m, t, b, in, allIn, BandFold{m, t, b, false}, BandFold{m, t, b, true});
}
QMAP_ISA_END
}  // namespace detail

namespace {
using detail::Band;
using detail::Tables;

using detail::bendsSlabs;
using detail::coverageImages;
using detail::insideImages;
using detail::screenImages;
using detail::screenSets;
using detail::widthChanges;

// G with screen-stable marks for a plain Q-map (no squiggle, no fracture): the sets folded
// into object space, as detail::foldedCoverage evaluates them (d_s = p . G_s
// + offset_s; Eq. 10's cosine from n . N_s and |n_q|^2). False when the
// normal's Q-map length leaves the normal range: the general path then.
bool screenFolded(const QMapParams& p, const Tables& t, const Band& b, const ShadeInput& in,
                  const detail::FoldedSlabs& f, double* P) {
    detail::FoldedFrame frame(f, in.position, in.normal);  // Eq. 1, 4, 13
    if (t.widthAdjust && !frame.valid()) return false;
    const int sets = t.slabs.count();
    ScreenOctave octave[SlabSets::kMaxSets];
    double fs[SlabSets::kMaxSets];
    screenSets<false>(p, t.slabs, f, f, in, octave, fs);
    const SlabSets::Adapted& a = b.slabs;
    detail::SlabLanes l;
    detail::slabBits<detail::SlabOut::Distances>(frame, a, detail::slabWidths(frame, a, t.widthAdjust), &l);  // Eq. 10, 13
    double c[SlabSets::kMaxSets] = {};  // unused sets: 0, so the polynomial drops them
    for (int s = 0; s < sets; ++s) c[s] = detail::screenSlab(l.d[s], a.g[s], l.w[s], octave[s], fs[s]);  // Eq. 11, 12 in the octave
    *P = detail::clamp01(Marks::evaluate(b.markPolynomial, c));  // Eq. 14
    return true;
}

// G with screen-stable marks (general_path.h's screenImages; the plain
// Q-maps' sets folded into object space where they can be, and the adaptive
// frames' in adaptiveScreenCoverage).
QMAP_NOINLINE double screenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                                    const detail::FoldedSlabs& folded) {
    if (QMAP_ADAPTS(t.adaptive)) return detail::adaptiveScreenCoverage(m, t, b, in, allIn);  // M or N adapts to I
    double folded1;
    if (t.plain && !allIn && screenFolded(m.params(), t, b, in, folded, &folded1)) return folded1;
    return screenImages<false>(m, t, b, in, allIn, folded, folded);
}

// The instances with binary textures, out of line: the slab-only instances
// stay inlined in QMap::inside and QMap::coverage.
QMAP_NOINLINE bool insideWithPatterns(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n,
                                      bool allIn, double I, void* context) {
    return insideImages<true, false>(m, t, b, p, n, allIn, I, context);
}
QMAP_NOINLINE double coverageWithPatterns(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in,
                                          bool allIn, const detail::FoldedSlabs& folded, double I, bool filtered) {
    if (!filtered) return insideImages<true, false>(m, t, b, in.position, in.normal, allIn, I, in.context) ? 1.0 : 0.0;
    return coverageImages<true, false>(m, t, b, in, allIn, folded, I);
}
}  // namespace

template <class Isa>
bool QMap::insideOn(const Vec3& p, const Vec3& n, double I) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;              // Eq. 14: the entry of H for I
    if (mask == 0) return false;               // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return true;  // one image, and every r is in
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, p, n, t.widthAdjust, mask, b.markPolynomial,
                                          nullptr, &P))
        return P != 0.0;
    if (QMAP_ADAPTS(t.adaptive)) return detail::adaptiveInside(*this, t, b, p, n, allIn);  // M or N adapts to I
    if (!t.patterns.empty()) return insideWithPatterns(*this, t, b, p, n, allIn, I, nullptr);
    return insideImages<false, false>(*this, t, b, p, n, allIn, I, nullptr);
}

// G averaged over the footprint (see detail::Footprint for each set's extent).
// With `band`, that band's values in place of I's (tone-true marks).
template <class Isa>
double QMap::coverageOn(const ShadeInput& in, double I, const detail::Band* band) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = band ? *band : t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;
    if (mask == 0) return 0.0;                        // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return 1.0;  // one image, and every r is in
    if (params_.screenGap > 0.0) return screenCoverage(*this, t, b, in, allIn, folded_);
    const double W = in.footprint;
    const bool filtered = params_.filter && W > 0.0 && std::isfinite(W);
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, in.position, in.normal, t.widthAdjust, mask,
                                          b.markPolynomial, filtered ? &in : nullptr, &P))
        return P;
    if (QMAP_ADAPTS(t.adaptive))  // M or N adapts to I (adaptive_path.h)
        return filtered ? detail::adaptiveCoverage(*this, t, b, in, allIn)
                        : (detail::adaptiveInside(*this, t, b, in.position, in.normal, allIn) ? 1.0 : 0.0);
    if (!t.patterns.empty()) return coverageWithPatterns(*this, t, b, in, allIn, folded_, I, filtered);
    if (!filtered) return insideImages<false, false>(*this, t, b, in.position, in.normal, allIn, I, nullptr) ? 1.0 : 0.0;
    return coverageImages<false, false>(*this, t, b, in, allIn, folded_, I);
}

// ---- the stack: Fig. 12 for one point ----------------------------------------------

template <class Isa>
ShadeResult Stack::shadeOn(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);  // one I for every Q-map
    const QMap& front = maps_.front();
    const bool one = maps_.size() == 1;  // read before the call (else it is read again after it)
    const double P0 = front.caseIndependent() ? 0.0 : front.coverageOn<Isa>(in, I, nullptr);  // 0 or 1 unless filtered
    // One Q-map whose cases are constant: Y' reads neither L nor D.
    Colour constant;
    if (one && front.constantResult(P0, &constant)) return constant;
    const QMapParams& first = front.params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p = front.compositeOn<Isa>(P0, I, Channels{L, D}, L, D);  // X_prev, Y_prev of the first: L, D
    for (std::size_t i = 1; i < maps_.size(); ++i) {
        const QMap& m = maps_[i];
        p = m.compositeOn<Isa>(m.caseIndependent() ? 0.0 : m.coverageOn<Isa>(in, I, nullptr), I, p, L, D);
    }
    return p.y;
}

namespace detail {
QMAP_ISA_BEGIN
// This path's entry (stack.cpp keeps it in shadeEntry when it is the
// active path).
QMAP_FLATTEN ShadeResult shade(const Stack& stack, const ShadeInput& in) { return stack.shadeOn<Isa>(in); }
QMAP_ISA_END
}  // namespace detail

#if QMAP_ISA_BASELINE
// ---- the baseline's public members: the baseline instances ------------------------

glm::dvec2 NoisePair::operator()(const Vec3& y) const { return valueOn<detail::Isa>(y); }
glm::dvec2 NoisePair::withGradients(const Vec3& y, Vec3& a, Vec3& b) const { return withGradientsOn<detail::Isa>(y, a, b); }
Vec3 NoiseBox::gradient(const Vec3& y) const { return gradientOn<detail::Isa>(y); }
double NoiseBox::interpolate(const Vec3& y) const { return valueOn<detail::Isa>(y); }

Vec3 Squiggle::squiggled(const Vec3& y, double a, double lambda) const { return squiggledOn<detail::Isa>(y, a, lambda); }
Vec3 Squiggle::applyWithJacobian(const Vec3& y, double a, double lambda, Mat3& J) const {
    return applyWithJacobianOn<detail::Isa>(y, a, lambda, J);
}

int Fracture::lookup(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    return lookupOn<detail::Isa>(z, n, images, normals);
}
int Fracture::sphereSearch(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    return sphereSearchOn<detail::Isa>(z, n, images, normals);
}

unsigned SlabSets::index(const Adapted& a, const Vec3& x, const Vec3& n, bool adjust, const double* widthChange) const {
    return indexOn<detail::Isa>(a, x, n, adjust, widthChange);
}

// The contract's operator table; colours are premultiplied.
Colour composite(Op op, const Colour& A, const Colour& B) { return detail::compositeOp(op, A, B); }
Colour CompositeCase::colour(double I) const { return colourOn<detail::Isa>(I); }
Channels CompositeCase::applyBand(double I, const Channels& prev, const Colour& L, const Colour& D) const {
    return applyBandOn<detail::Isa>(I, prev, L, D);
}

Vec3 QMap::toQMapSpace(const Vec3& p) const { return toQMapSpaceOn<detail::Isa>(p); }
Vec3 QMap::normalToQMapSpace(const Vec3& n) const { return normalToQMapSpaceOn<detail::Isa>(n); }
bool QMap::inside(const Vec3& p, const Vec3& n, double I) const { return insideOn<detail::Isa>(p, n, I); }
double QMap::coverage(const ShadeInput& in, double I, const detail::Band* band) const {
    return coverageOn<detail::Isa>(in, I, band);
}

using detail::Band;

Vec3 QMap::toQMapSpace(const Vec3& p, double I) const {
    Band scratch;
    return detail::frameOf<true>(*this, tables_->band(I, scratch), p);
}

Vec3 QMap::normalToQMapSpace(const Vec3& n, double I) const {
    Band scratch;
    return detail::normalFrameOf<true>(*this, tables_->band(I, scratch), n);
}

int QMap::fracture(const Vec3& z, const Vec3& n, double I, Vec3* images, Vec3* normals) const {
    Band scratch;
    return (*tables_->band(I, scratch).fracture)(z, n, images, normals);
}

bool QMap::markAt(const Vec3& x, const Vec3& n, double I, const double* widthChange) const {
    const detail::Tables& t = *tables_;
    const SlabSets::Adapted a = t.slabs.adapt(I);
    return Marks::classify(t.marks.select(I), t.slabs.index(a, x, n, t.widthAdjust, widthChange));
}

bool QMap::screenOctaves(const ShadeInput& in, ScreenOctave* perSet) const {
    if (!(params_.screenGap > 0.0)) return false;
    double f[SlabSets::kMaxSets];
    screenSets<false>(params_, tables_->slabs, folded_, folded_, in, perSet, f, true);
    return true;
}

bool QMap::widthChange(const Vec3& y, const Vec3& n, double I, double* change) const {
    const detail::Tables& t = *tables_;
    Band scratch;
    const Band& b = t.band(I, scratch);
    if (!bendsSlabs(t, b, t.widthAdjust)) return false;
    widthChanges(t, t.squiggle.jacobian(y, b.amplitude, b.wavelength), n, change);
    return true;
}

// Tone-true marks (ToneParams): I's band with every slab set's width scaled
// by the one factor that gives the in-share S (Eq. 9 solved for the tone,
// after Eq. 10: each set's duty is w |n x m| / g at this point's normal).
// R's bending of the slabs enters each duty as it enters Eq. 10 (the slab is
// w |((I + J_R)^T m) x n| wide where the planes are |(I + J_R)^T m| closer);
// N's rotations are left out, as the footprint leaves them out (section
// 5.8). A binary texture's value is read through its own distribution
// (PatternSlot::distribution), so its threshold is its share, scaled by the
// same factor. Through a fracture the share of one image is solved from how
// the fracture covers space (detail::ImageCounts), so that the cracks and
// the overlaps keep the mean.
void QMap::toneBand(detail::Band& b, const Vec3& p, const Vec3& n, double I, double S) const {
    const detail::Tables& t = *tables_;
    const int slabSets = t.slabs.count();
    const int sets = t.marks.sets();
    double u[SlabSets::kMaxSets] = {}, fixed[SlabSets::kMaxSets] = {};
    Vec3 nq(0.0);
    if (t.widthAdjust && slabSets > 0) nq = t.frameAdapts ? normalToQMapSpace(n, I) : normalToQMapSpace(n);
    const bool adjust = t.widthAdjust && (nq.x != 0.0 || nq.y != 0.0 || nq.z != 0.0);
    double change[SlabSets::kMaxSets] = {};  // Eq. 10 through R: the bent slabs' width factors
    if (adjust && bendsSlabs(t, b, true)) {
        const Vec3 y = t.frameAdapts ? toQMapSpace(p, I) : toQMapSpace(p);
        widthChanges(t, t.squiggle.jacobian(y, b.amplitude, b.wavelength), nq, change);
    }
    for (int s = 0; s < slabSets; ++s) {
        const double duty = b.slabs.w[s] * b.slabs.invG[s];
        if (!adjust) {
            u[s] = duty;
            continue;
        }
        u[s] = duty * detail::bentSine(detail::slabSine(glm::dot(nq, t.slabs[s].normal)), change[s]);  // Eq. 10
    }
    for (int j = slabSets; j < sets; ++j) u[j] = detail::clamp01(t.patterns[j - slabSets].threshold.at(I));
    // N: the images of a point combine as 1 - prod (1 - P_i), and the cracks have none.
    const detail::ImageCounts* counts = b.fracture ? t.imageCountsOf(b.fracture) : nullptr;
    if (counts) S = counts->perImage(S);
    const double k = detail::widthFactor(b.markPolynomial, u, sets, fixed, sets, S);
    for (int s = 0; s < slabSets; ++s) b.slabs.w[s] *= k;
    b.thresholdScale = k;
}

double QMap::toneCoverage(const ShadeInput& in, double I, double S) const { return toneCoverage(in, I, S, nullptr); }

double QMap::toneCoverage(const ShadeInput& in, double I, double S, double* widthScale) const {
    Band scratch;
    Band b = tables_->band(I, scratch);
    toneBand(b, in.position, in.normal, I, S);
    if (widthScale) *widthScale = b.thresholdScale;  // the factor k on the band's widths
    return coverage(in, I, &b);
}

double QMap::toneShare(double I, const Rgb& light, const Colour& yIn, const Colour& yOut) const {
    using detail::luminance;
    return tables_->tone.share(I, light, luminance(yIn.r, yIn.g, yIn.b), luminance(yOut.r, yOut.g, yOut.b));
}

Channels QMap::toneComposite(const ShadeInput& in, double I, const Channels& previous, const Colour& L,
                             const Colour& D) const {
    const Channels pin = in_->apply(I, previous, L, D), pout = out_->apply(I, previous, L, D);
    if (caseIndependent_) return pout;
    const double P = toneCoverage(in, I, toneShare(I, in.light, pin.y, pout.y));
    if (P >= 1.0) return pin;
    if (P <= 0.0) return pout;
    return Channels{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
}

QMAP_FLATTEN ShadeResult Stack::shadeHere(const ShadeInput& in) const { return shadeOn<detail::Isa>(in); }

// A stack with a tone-true Q-map (QMap::toneComposite needs the cases'
// results before the coverage), on the baseline path.
QMAP_FLATTEN ShadeResult Stack::shadeTone(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);
    const QMapParams& first = maps_.front().params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p{L, D};
    for (const QMap& m : maps_)
        p = m.tone() ? m.toneComposite(in, I, p, L, D) : m.composite(m.caseIndependent() ? 0.0 : m.coverage(in, I), I, p, L, D);
    return p.y;
}
#endif  // QMAP_ISA_BASELINE

}  // namespace qmap
