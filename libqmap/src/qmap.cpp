// One Q-map: point -> M -> R -> N -> slabs -> marks (Eq. 1-14).
#include <qmap/qmap.h>

#include <qmap/composite.h>
#include <qmap/fracture.h>
#include <qmap/marks.h>
#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include "format.h"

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
          in(p.in),
          out(p.out),
          caseIndependent(in.sameEffectAs(out)) {
        buildBands();
    }

    // I clamped to [0, 1] (NaN -> 0), as every table lookup clamps it.
    static double clamp01(double I) { return I > 0.0 ? (I < 1.0 ? I : 1.0) : 0.0; }

    // scratch holds the band when there is no table.
    const Band& band(double I, Band& scratch) const {
        if (bands.empty()) return scratch = bandAt(I);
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
    : params_(checked(params)),
      qmapFromObject_(params_.objectFromQmap.inverse),
      normalToQmap_(glm::transpose(Mat3(params_.objectFromQmap.forward))),
      tables_(std::make_shared<const Tables>(params_)) {}

void QMap::transform(const Transform& t) {
    params_.objectFromQmap = params_.objectFromQmap.followedBy(t);
    qmapFromObject_ = params_.objectFromQmap.inverse;
    normalToQmap_ = glm::transpose(Mat3(params_.objectFromQmap.forward));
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

bool QMap::inside(const Vec3& p, const Vec3& n, double I) const {
    const Tables& t = *tables_;
    Tables::Band scratch;
    const Tables::Band& b = t.band(I, scratch);  // Eq. 8, 9, 14 for I's band
    const unsigned mask = b.mask;              // Eq. 14: the entry of H for I
    if (mask == 0) return false;               // nothing is ever in
    const bool allIn = mask == t.marks.allIn();
    if (allIn && t.fracture.identity()) return true;  // one image, and every r is in

    Vec3 ny(0.0);
    bool adjust = t.widthAdjust && !allIn;  // all in: the normal is not needed
    if (adjust) {
        ny = normalToQmapSpace(n);                          // Eq. 4
        adjust = ny.x != 0.0 || ny.y != 0.0 || ny.z != 0.0;  // no normal: no Eq. 10
    }
    const Vec3 z = t.squiggle.apply(toQmapSpace(p), b.amplitude, b.wavelength);  // Eq. 1, 5

    Vec3 images[kMaxImages], normals[kMaxImages];
    const int count = t.fracture(z, ny, images, adjust ? normals : nullptr);  // Eq. 7
    if (count == 0) return false;                // blank region: out
    if (allIn) return true;                      // every r is in

    const SlabSets::Adapted& a = b.slabs;        // Eq. 8, 9
    for (int i = 0; i < count; ++i) {            // in if any image is in
        if (Marks::classify(mask, t.slabs.index(a, images[i], normals[i], adjust))) return true;
    }
    return false;
}

std::size_t QMap::tableBytes() const {
    const Tables& t = *tables_;
    return sizeof(Tables) + t.squiggle.bytes() + t.fracture.bytes() + t.slabs.bytes() + t.marks.bytes() +
           t.in.bytes() + t.out.bytes();
}

double intensity(const Rgb& light) {
    const double m = std::max(light.r, std::max(light.g, light.b));
    return m > 0.0 ? (m < 1.0 ? m : 1.0) : 0.0;  // clamp to [0, 1]; NaN -> 0
}

// ---------------------------------------------------------------------------
// Stack (Fig. 12)
// ---------------------------------------------------------------------------

void Stack::transform(const Transform& t) {
    for (QMap& m : maps_) m.transform(t);
}

ShadeResult Stack::shade(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);  // one I for every Q-map
    const QMapParams& first = maps_.front().params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Pipeline p{L, D};  // X_prev, Y_prev of the first Q-map
    for (const QMap& m : maps_) {
        const QMap::Tables& t = *m.tables_;
        const bool isIn = !t.caseIndependent && m.inside(in.position, in.normal, I);
        p = (isIn ? t.in : t.out).apply(I, p, L, D);  // X' = O1(Z, X), Y' = O2(X', Y)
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
