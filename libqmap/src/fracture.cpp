// Eq. 7: the multi-valued fracture transform N.
#include <qmap/fracture.h>

#include "format.h"
#include "fastmath.h"
#include "hash.h"

#include <glm/matrix.hpp>

#include <cmath>

namespace qmap {

Fracture::Fracture(const FractureParams& p)
    : identity_(p.angle == 0.0), n_(static_cast<int>(p.samples)), h_(p.period / p.samples),
      invH_(p.samples / p.period), invN_(1.0 / p.samples), reach2_(kReach * kReach * h_ * h_), halfH_(0.5 * h_),
      thetaDegrees_(p.angle) {
    if (identity_) return;
    const std::uint64_t seed = detail::seedBits(p.seed);
    const std::size_t count = static_cast<std::size_t>(n_) * n_ * n_;
    inverse_.resize(count);
    for (std::size_t box = 0; box < count; ++box) {
        Vec3 angles;
        for (int a = 0; a < 3; ++a) {
            const double u = detail::uniform01(detail::hash(seed, kStream, 3 * box + a));
            angles[a] = thetaDegrees_ * (2.0 * u - 1.0);  // uniform in [-theta, theta]
        }
        inverse_[box] = glm::transpose(rotationXYZ(angles));  // m^-1 = m^T
    }
}

int Fracture::operator()(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    if (identity_) {
        images[0] = z;
        if (normals) normals[0] = n;
        return 1;
    }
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
    // Only those pay for the 3x3 multiply. Every candidate writes its image
    // into the next free slot; only the ones inside their box keep it, and
    // only those (usually one) pay for carrying the normal.
    int found = 0;
    const Mat3* kept[8];
    for (int k = 0; k < candidates; ++k) {
        const int c = near[k], i = c & 1, j = (c >> 1) & 1, l3 = c >> 2;
        const Mat3& mInv = inverse_[(index[0][i] * N + index[1][j]) * N + index[2][l3]];
        const Vec3 centreC(centre[0][i], centre[1][j], centre[2][l3]);
        const Vec3 l = mInv * (z - centreC);
        const bool inside = (l.x >= -halfH_) & (l.x < halfH_) & (l.y >= -halfH_) & (l.y < halfH_) &
                            (l.z >= -halfH_) & (l.z < halfH_);
        images[found] = centreC + l;  // c + m^-1 (z - c)
        kept[found] = &mInv;
        found += inside;
    }
    if (normals) {
        for (int k = 0; k < found; ++k) normals[k] = *kept[k] * n;
    }
    return found;
}

std::string Fracture::toString() const {
    using detail::number;
    if (identity_) return "Fracture{identity}";
    return "Fracture{angle " + number(thetaDegrees_) + ", period " + number(h_ * n_) + ", samples " +
           std::to_string(n_) + "}";
}

}  // namespace qmap
