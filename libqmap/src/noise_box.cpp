// Eq. 6: noise boxes, built (their lookups on the shading path are in
// shade_path.cpp).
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



std::string NoiseBox::toString() const {
    using detail::number;
    return "NoiseBox{range <" + number(lo_) + ", " + number(hi_) + ">, samples " +
           std::to_string(n_) + ", period " + number(period_) + "}";
}

}  // namespace qmap
