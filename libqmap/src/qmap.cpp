// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14).
#include <qmap/qmap.h>
#include <qmap/lines.h>

#include <qmap/composite.h>
#include <qmap/fracture.h>
#include <qmap/marks.h>
#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include "footprint.h"
#include "format.h"
#include "slab_fold.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace qmap {

// Everything precomputed from the parameters except the frame M; immutable,
// shared by copies (and by transformed copies) of a QMap.
struct QMap::Tables {
    Squiggle squiggle;    // R (Eq. 5, 6)
    Fracture fracture;    // N (Eq. 7)
    SlabSets slabs;       // Eq. 8-13
    Marks marks;          // Eq. 14
    bool widthAdjust = true;
    bool plain = false;             // no squiggle, no fracture: the sets fold into object space
    CompositeCase in, out;          // K (Fig. 12)
    bool caseIndependent = false;   // in and out composite alike: skip G

    // Everything of G and R that depends on I only through its bands (Eq. 8,
    // 9, 14), for each interval of I between consecutive band edges of all
    // the tables (marks, every set's gap and width, amplitude, wavelength):
    // the shading point looks its interval up once instead of adapting six
    // to eight tables. The edges are exact: edge e of a table of n values is
    // the smallest double x with (size_t)(n * x) >= e, so the interval gives
    // the very value the table's own lookup would. Empty (and the tables
    // are used directly) when there are more than kMaxEdges edges or a table
    // is not tabulated.
    struct Band {  // plain data: a scratch Band costs nothing to declare
        unsigned mask;                 // the entry of H
        double markPolynomial[Marks::kPolynomialTerms];  // the same, for coverages (filter on)
        SlabSets::Adapted slabs;       // g, 1/g, w per set
        double amplitude, wavelength;  // a, lambda
    };
    static constexpr std::size_t kMaxEdges = 64;
    std::vector<double> edges;  // sorted, unique, in (0, 1]
    std::vector<Band> bands;    // bands[j]: I with j edges <= I

    explicit Tables(const QMapParams& p)
        : squiggle(p.squiggle),
          fracture(p.fracture ? Fracture(*p.fracture) : Fracture()),
          slabs(p),
          marks(p.marks, slabs.count()),
          widthAdjust(p.widthAdjust),
          plain(squiggle.identity() && fracture.identity()),
          in(p.in),
          out(p.out),
          caseIndependent(in.sameEffectAs(out)) {
        buildBands();
    }

    // I clamped to [0, 1] (NaN -> 0), as every table lookup clamps it.
    static double clamp01(double I) { return I > 0.0 ? (I < 1.0 ? I : 1.0) : 0.0; }

    // scratch holds the band when there is no table.
    const Band& band(double I, Band& scratch) const {
        if (edges.empty()) return bands.empty() ? scratch = bandAt(I) : bands[0];  // one band, or no table
        const double x = clamp01(I);
        std::size_t j = 0;
        if (edges.size() <= 16) {
            for (const double e : edges) j += x >= e;  // branch-free: I is random
        } else {
            j = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin());
        }
        return bands[j];
    }

    Band bandAt(double I) const {
        Band b;
        b.mask = marks.select(I);
        Marks::polynomial(b.mask, slabs.count(), b.markPolynomial);
        b.slabs = slabs.adapt(I);
        b.amplitude = squiggle.identity() ? 0.0 : squiggle.amplitudeAt(I);
        b.wavelength = squiggle.identity() ? 1.0 : squiggle.wavelengthAt(I);
        return b;
    }

private:
    // The smallest x in (0, 1] with (size_t)(n * x) >= e (0 < e < n).
    static double edge(std::size_t n, std::size_t e) {
        const double dn = static_cast<double>(n);
        auto reaches = [&](double x) { return static_cast<std::size_t>(dn * x) >= e; };
        double x = static_cast<double>(e) / dn;
        while (x > 0.0 && reaches(x)) x = std::nextafter(x, 0.0);
        while (!reaches(x)) x = std::nextafter(x, 2.0);
        return x;
    }
    void addEdges(std::size_t n, bool& ok) {
        if (n == 0) ok = false;  // not tabulated
        for (std::size_t e = 1; ok && e < n; ++e) {
            edges.push_back(edge(n, e));
            if (edges.size() > 4 * kMaxEdges) ok = false;
        }
    }
    void buildBands() {
        bool ok = true;
        addEdges(marks.size(), ok);
        for (int s = 0; s < slabs.count(); ++s) {
            addEdges(slabs[s].gap.tabulated(), ok);
            addEdges(slabs[s].width.tabulated(), ok);
        }
        if (!squiggle.identity()) {
            addEdges(squiggle.amplitudeTable().tabulated(), ok);
            addEdges(squiggle.wavelengthTable().tabulated(), ok);
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        if (!ok || edges.size() > kMaxEdges) {
            edges.clear();
            return;
        }
        bands.push_back(bandAt(0.0));
        for (const double e : edges) bands.push_back(bandAt(e));  // constant up to the next edge
    }
};

namespace {
const QMapParams& checked(const QMapParams& p) {
    std::vector<Problem> problems = validate(p);
    if (!problems.empty()) throw InvalidParams(std::move(problems));
    return p;
}
}  // namespace

QMap::QMap(const QMapParams& params)
    : params_(checked(params)), tables_(std::make_shared<const Tables>(params_)) {
    cacheFrame();
}

void QMap::transform(const Transform& t) {
    params_.objectFromQmap = params_.objectFromQmap.followedBy(t);
    cacheFrame();
}

void QMap::cacheFrame() {
    qmapFromObject_ = params_.objectFromQmap.inverse;
    normalToQmap_ = glm::transpose(Mat3(params_.objectFromQmap.forward));
    folded_ = tables_->slabs.fold(qmapFromObject_, Mat3(params_.objectFromQmap.forward));
}

// Eq. 1: y = M p.
Vec3 QMap::toQmapSpace(const Vec3& p) const {
    return Vec3(qmapFromObject_ * glm::dvec4(p, 1.0));
}

// Eq. 4: the inverse transpose of M is the transpose of M^-1's linear part.
// A zero normal stays zero, and so does a non-finite one (no Eq. 10). A
// normal so short or long that |m|^2 leaves the normal double range takes
// the scaled path (1 / sqrt(len2) would be Inf or 0 there).
Vec3 QMap::normalToQmapSpace(const Vec3& n) const {
    const Vec3 m = normalToQmap_ * n;
    const double len2 = glm::dot(m, m);
    if (len2 > 1e-280 && len2 < 1e280) return m * (1.0 / std::sqrt(len2));
    if (m.x == 0.0 && m.y == 0.0 && m.z == 0.0) return m;
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) return Vec3(0.0);
    return unitNormal(m);  // |m|^2 under- or overflowed
}

Vec3 QMap::squiggle(const Vec3& y, double I) const { return tables_->squiggle(y, I); }

int QMap::fracture(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const {
    return tables_->fracture(z, n, images, normals);
}

bool QMap::markAt(const Vec3& x, const Vec3& n, double I) const {
    const Tables& t = *tables_;
    const SlabSets::Adapted a = t.slabs.adapt(I);
    return Marks::classify(t.marks.select(I), t.slabs.index(a, x, n, t.widthAdjust));
}

namespace {
using Band = QMap::Tables::Band;

// G on the general path (Eq. 1, 4, 5, 7, 10-14): M, R and N, then the sets
// of each image; the band's early outs are taken.
bool insideImages(const QMap& m, const QMap::Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn) {
    Vec3 ny(0.0);
    bool adjust = t.widthAdjust && !allIn;  // all in: the normal is not needed
    if (adjust) {
        ny = m.normalToQmapSpace(n);                          // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    const Vec3 z = t.squiggle.apply(m.toQmapSpace(p), b.amplitude, b.wavelength);  // Eq. 1, 5

    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = t.fracture(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return false;                // blank region: out
    if (allIn) return true;                      // every r is in

    for (int i = 0; i < count; ++i) {            // in if any image is in
        if (Marks::classify(b.mask, t.slabs.index(b.slabs, images[i], normals[i], adjust))) return true;
    }
    return false;
}

// The same, filtered (detail::imageCoverage for each image).
double coverageImages(const QMap& m, const QMap::Tables& t, const Band& b, const ShadeInput& in, bool allIn,
                      const FoldedSlabs& folded) {
    Vec3 ny(0.0);
    bool adjust = t.widthAdjust && !allIn;
    if (adjust) {
        ny = m.normalToQmapSpace(in.normal);                 // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    const Vec3 z = t.squiggle.apply(m.toQmapSpace(in.position), b.amplitude, b.wavelength);  // Eq. 1, 5
    Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
    const int count = t.fracture(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return 0.0;
    if (allIn) return 1.0;
    const SlabSets::Adapted& a = b.slabs;
    const double* mark = b.markPolynomial;
    const detail::Footprint fp(in);
    const double reach = fp.reach();
    double f[SlabSets::kMaxSets] = {-1.0, -1.0, -1.0};  // each set's extent, when needed
    auto image = [&](int i) {
        return detail::imageCoverage(t.slabs, a, images[i], normals[i], adjust, fp, reach, folded, f, mark);
    };
    if (count == 1) return image(0);
    double missed = 1.0;  // any image in: 1 - prod_i (1 - P_i)
    for (int i = 0; i < count && missed > 0.0; ++i) missed *= 1.0 - image(i);
    return 1.0 - missed;
}
}  // namespace

bool QMap::inside(const Vec3& p, const Vec3& n, double I) const {
    const Tables& t = *tables_;
    Tables::Band scratch;
    const Tables::Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;              // Eq. 14: the entry of H for I
    if (mask == 0) return false;               // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return true;  // one image, and every r is in
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, p, n, t.widthAdjust, mask, b.markPolynomial,
                                          nullptr, &P))
        return P != 0.0;
    return insideImages(*this, t, b, p, n, allIn);
}

// G averaged over the footprint (see detail::Footprint for each set's extent).
double QMap::coverage(const ShadeInput& in, double I) const {
    const Tables& t = *tables_;
    Tables::Band scratch;
    const Tables::Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;
    if (mask == 0) return 0.0;                        // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return 1.0;  // one image, and every r is in
    const double W = in.footprint;
    const bool filtered = params_.filter && W > 0.0 && std::isfinite(W);
    double P;  // plain: one image, the sets folded into object space
    if (t.plain && detail::foldedCoverage(t.slabs, b.slabs, folded_, in.position, in.normal, t.widthAdjust, mask,
                                          b.markPolynomial, filtered ? &in : nullptr, &P))
        return P;
    if (!filtered) return insideImages(*this, t, b, in.position, in.normal, allIn) ? 1.0 : 0.0;
    return coverageImages(*this, t, b, in, allIn, folded_);
}

bool QMap::usesFootprint() const { return params_.filter && !tables_->caseIndependent; }

std::size_t QMap::tableBytes() const {
    const Tables& t = *tables_;
    return sizeof(Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes();
}

// ---------------------------------------------------------------------------
// Stack (Fig. 12)
// ---------------------------------------------------------------------------

void Stack::transform(const Transform& t) {
    for (QMap& m : maps_) m.transform(t);
    if (lines_ && lines_->hasQMap()) lines_ = std::make_shared<const LineStyle>(lines_->transformed(t));
}

bool Stack::usesFootprint() const {
    if (lines_) return true;  // lines size their stencil with the footprint
    for (const QMap& m : maps_)
        if (m.usesFootprint()) return true;
    return false;
}

namespace {
Colour mix(const Colour& in, const Colour& out, double P) {  // P in + (1 - P) out
    return Colour{out.r + P * (in.r - out.r), out.g + P * (in.g - out.g), out.b + P * (in.b - out.b),
                  out.a + P * (in.a - out.a)};
}

// One Q-map's compositing block (Fig. 12) for its coverage P: the in case,
// the out case, or, with P strictly between 0 and 1 (filter on), the two
// weighted by P.
Pipeline compositeStep(const QMap::Tables& t, double P, double I, const Pipeline& p, const Colour& L,
                       const Colour& D) {
    if (P >= 1.0) return t.in.apply(I, p, L, D);  // X' = O1(Z, X), Y' = O2(X', Y)
    if (P <= 0.0) return t.out.apply(I, p, L, D);
    const Pipeline pin = t.in.apply(I, p, L, D), pout = t.out.apply(I, p, L, D);
    return Pipeline{mix(pin.x, pout.x, P), mix(pin.y, pout.y, P)};
}
}  // namespace

ShadeResult Stack::shade(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);  // one I for every Q-map
    const QMap& front = maps_.front();
    const QMap::Tables& t0 = *front.tables_;
    const bool one = maps_.size() == 1;  // read before the call (else it is read again after it)
    const double P0 = t0.caseIndependent ? 0.0 : front.coverage(in, I);  // 0 or 1 unless filtered
    // One Q-map whose cases are constant (CompositeCase::constant): Y' is
    // the case's own, or the mix of the two, and reads neither L nor D.
    if (one) {
        const bool in1 = P0 >= 1.0, out1 = P0 <= 0.0;
        if (in1 && t0.in.constant()) return t0.in.result().y;
        if (out1 && t0.out.constant()) return t0.out.result().y;
        if (!in1 && !out1 && t0.in.constant() && t0.out.constant())
            return mix(t0.in.result().y, t0.out.result().y, P0);
    }
    const QMapParams& first = front.params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Pipeline p = compositeStep(t0, P0, I, Pipeline{L, D}, L, D);  // X_prev, Y_prev of the first: L, D
    for (std::size_t i = 1; i < maps_.size(); ++i) {
        const QMap& m = maps_[i];
        const QMap::Tables& t = *m.tables_;
        p = compositeStep(t, t.caseIndependent ? 0.0 : m.coverage(in, I), I, p, L, D);
    }
    return p.y;
}

// ---------------------------------------------------------------------------
// toString
// ---------------------------------------------------------------------------

namespace {
using detail::number;

std::string adaptive(const Adaptive& a) {
    return "{" + number(a.value) + ", base " + number(a.base) + ", bands " + number(a.bands) + "}";
}
std::string noise(const NoiseBoxParams& n) {
    return "{range <" + number(n.lo) + ", " + number(n.hi) + ">, samples " + number(n.samples) +
           ", period " + number(n.period) + ", seed " + number(n.seed) + "}";
}
std::string optional(const char* name, const std::optional<double>& v) {
    return v ? std::string(", ") + name + " " + number(*v) : "";
}
std::string compositeParams(const CompositeParams& c) {
    std::string s = "{";
    if (c.colourMap.empty()) {
        s += "color " + c.colour.toString();
    } else {
        s += "color_map [";
        for (std::size_t i = 0; i < c.colourMap.size(); ++i) {
            const ColourMapEntry& e = c.colourMap[i];
            s += (i ? ", " : "") + number(e.value) + ": <" + number(e.rgb.r) + ", " + number(e.rgb.g) + ", " +
                 number(e.rgb.b) + "> a " + number(e.alpha);
        }
        s += "]";
    }
    s += std::string(", operators ") + opName(toOp(c.operator1)) + ", " + opName(toOp(c.operator2));
    if (c.restoreLight) s += ", restore_light";
    if (c.restoreDiffuse) s += ", restore_diffuse";
    return s + "}";
}
}  // namespace

std::string QMapParams::toString() const {
    std::string s = "QMapParams{" + objectFromQmap.toString();
    s += ", squiggle {amplitude " + adaptive(squiggle.amplitude) + ", wavelength " +
         adaptive(squiggle.wavelength) + ", amplitude_noise " + noise(squiggle.amplitudeNoise) +
         ", wavelength_noise " + noise(squiggle.wavelengthNoise) + "}";
    if (fracture) {
        s += ", fracture {angle " + number(fracture->angle) + ", period " + number(fracture->period) +
             ", samples " + number(fracture->samples) + ", seed " + number(fracture->seed) + "}";
    }
    s += ", gap " + adaptive(gap) + ", width " + adaptive(width);
    for (const SlabSetParams& ss : slabSets) {
        s += ", slab_set {normal " + detail::vec(ss.normal) + ", origin " + detail::vec(ss.origin) +
             optional("gap", ss.gap) + optional("gap_base", ss.gapBase) + optional("gap_bands", ss.gapBands) +
             optional("width", ss.width) + optional("width_base", ss.widthBase) +
             optional("width_bands", ss.widthBands) + "}";
    }
    if (!widthAdjust) s += ", width_adjust off";
    if (!filter) s += ", filter off";
    s += ", marks {";
    for (std::size_t i = 0; i < marks.size(); ++i) s += (i ? ", \"" : "\"") + marks[i] + "\"";
    s += "}, in " + compositeParams(in) + ", out " + compositeParams(out);
    s += ", light_opacity " + number(lightOpacity);
    if (diffuseOpacity) s += ", diffuse_opacity " + number(*diffuseOpacity);
    return s + "}";
}

std::string Stack::toString() const {
    std::string s = "Stack{";
    for (std::size_t i = 0; i < maps_.size(); ++i) s += (i ? ", " : "") + maps_[i].params().toString();
    return s + "}";
}

}  // namespace qmap
