#include "band_table.h"

#include <qmap/adaptation.h>
#include <qmap/transform.h>

#include <glm/matrix.hpp>

#include <cmath>

namespace qmap::detail {

Adaptations::Adaptations(const QMapParams& p, const Fracture& fixed)
    : frame(p.frameAdaptation), frameAdapts(p.frameAdaptation.adapts()), fracture(&fixed) {
    if (!p.fracture) return;
    const FractureParams& f = *p.fracture;
    if (f.angle == 0.0 || f.angleBase == 1.0 || !(f.angleBands >= 2.0)) return;  // one angle
    angleBands = f.angleBands;
    for (double k = 0.0; k < f.angleBands; k += 1.0) {
        FractureParams band = f;
        band.angle = f.angle * std::pow(f.angleBase, k);  // Eq. 8 form (checkFractureBands)
        fractures.emplace_back(band);
    }
}

void Adaptations::fill(Band& b, double I) const {
    b.fracture = fractures.empty() ? fracture : &fractures[static_cast<std::size_t>(band(angleBands, I))];
    b.frameAdapts = false;
    if (!frameAdapts) return;
    // A = scale s, then rotate r: A = R S, A^-1 = S^-1 R^T, A^T = S R^T. In
    // band 0 of both A is the identity: the band is the fixed frame itself.
    const double ks = frame.scales() ? band(frame.scaleBands, I) : 0.0;
    const double kr = frame.rotates() ? band(frame.rotateBands, I) : 0.0;
    if (ks == 0.0 && kr == 0.0) return;
    b.frameAdapts = true;
    const Vec3 s(std::pow(frame.scaleBase.x, ks), std::pow(frame.scaleBase.y, ks), std::pow(frame.scaleBase.z, ks));
    const Mat3 R = rotationXYZ(frame.rotateBase * kr);
    Mat3 S(1.0), invS(1.0);
    for (int a = 0; a < 3; ++a) S[a][a] = s[a], invS[a][a] = 1.0 / s[a];
    b.frameRotation = glm::transpose(R);
    b.framePoint = invS * b.frameRotation;
    b.frameNormal = S * b.frameRotation;
}

std::size_t Adaptations::bytes() const {
    std::size_t total = fractures.size() * sizeof(Fracture);
    const void* counted[64] = {};
    std::size_t n = 0;
    for (const Fracture& f : fractures) {  // each distinct table once, the fixed one not again
        const void* id = f.tableId();
        bool seen = id == nullptr || id == fracture->tableId();
        for (std::size_t i = 0; i < n && !seen; ++i) seen = counted[i] == id;
        if (seen) continue;
        if (n < 64) counted[n++] = id;
        total += f.bytes();
    }
    return total;
}

Band bandAt(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks, const Adaptations& adapt, double I) {
    Band b;
    adapt.fill(b, I);
    b.mask = marks.select(I);
    Marks::polynomial(b.mask, marks.sets(), b.markPolynomial);  // slab sets and patterns
    b.slabs = slabs.adapt(I);
    b.amplitude = squiggle.identity() ? 0.0 : squiggle.amplitudeAt(I);
    b.wavelength = squiggle.identity() ? 1.0 : squiggle.wavelengthAt(I);
    b.thresholdScale = 1.0;
    return b;
}

namespace {
// The smallest x in (0, 1] with (size_t)(n * x) >= e (0 < e < n).
double edge(std::size_t n, std::size_t e) {
    const double dn = static_cast<double>(n);
    auto reaches = [&](double x) { return static_cast<std::size_t>(dn * x) >= e; };
    double x = static_cast<double>(e) / dn;
    while (x > 0.0 && reaches(x)) x = std::nextafter(x, 0.0);
    while (!reaches(x)) x = std::nextafter(x, 2.0);
    return x;
}
}  // namespace

BandTable::BandTable(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks, const Adaptations& adapt) {
    bool ok = true;
    auto addEdges = [&](std::size_t n) {
        if (n == 0) ok = false;  // not tabulated
        for (std::size_t e = 1; ok && e < n; ++e) {
            edges_.push_back(edge(n, e));
            if (edges_.size() > 4 * kMaxEdges) ok = false;
        }
    };
    addEdges(marks.size());
    for (int s = 0; s < slabs.count(); ++s) {
        addEdges(slabs[s].gap.tabulated());
        addEdges(slabs[s].width.tabulated());
    }
    if (!squiggle.identity()) {
        addEdges(squiggle.amplitudeTable().tabulated());
        addEdges(squiggle.wavelengthTable().tabulated());
    }
    if (adapt.frame.scales()) addEdges(adapt.frame.scaleBands <= AdaptiveTable::kMaxTabulated ? static_cast<std::size_t>(adapt.frame.scaleBands) : 0);
    if (adapt.frame.rotates()) addEdges(adapt.frame.rotateBands <= AdaptiveTable::kMaxTabulated ? static_cast<std::size_t>(adapt.frame.rotateBands) : 0);
    if (!adapt.fractures.empty()) addEdges(adapt.fractures.size());
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    if (!ok || edges_.size() > kMaxEdges) {
        edges_.clear();
        return;
    }
    bands_.push_back(bandAt(squiggle, slabs, marks, adapt, 0.0));
    for (const double e : edges_) bands_.push_back(bandAt(squiggle, slabs, marks, adapt, e));  // constant up to the next edge
}

}  // namespace qmap::detail
