#include "band_table.h"

#include <cmath>

namespace qmap::detail {

Band bandAt(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks, double I) {
    Band b;
    b.mask = marks.select(I);
    Marks::polynomial(b.mask, marks.sets(), b.markPolynomial);  // slab sets and patterns
    b.slabs = slabs.adapt(I);
    b.amplitude = squiggle.identity() ? 0.0 : squiggle.amplitudeAt(I);
    b.wavelength = squiggle.identity() ? 1.0 : squiggle.wavelengthAt(I);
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

BandTable::BandTable(const Squiggle& squiggle, const SlabSets& slabs, const Marks& marks) {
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
    std::sort(edges_.begin(), edges_.end());
    edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
    if (!ok || edges_.size() > kMaxEdges) {
        edges_.clear();
        return;
    }
    bands_.push_back(bandAt(squiggle, slabs, marks, 0.0));
    for (const double e : edges_) bands_.push_back(bandAt(squiggle, slabs, marks, e));  // constant up to the next edge
}

}  // namespace qmap::detail
