// Feature lines (docs/qmap-reference.md, section 14): the stencil classification of NPAR 2009, the
// coverage of each kind of line, and their compositing.
#include <qmap/lines.h>

#include "format.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace qmap {

namespace {

constexpr double kLinePi = 3.14159265358979323846;

bool lineWhole(double v) { return std::isfinite(v) && std::floor(v) == v; }

std::string lineGot(double v) { return " (got " + detail::number(v) + ")"; }

}  // namespace

const char* lineKindName(LineKind k) {
    switch (k) {
    case LineKind::Profile: return "profile";
    case LineKind::Inner: return "inner";
    case LineKind::Boundary: return "boundary";
    }
    return "?";
}

const LineKindParams& LineStyleParams::kind(LineKind k) const {
    return k == LineKind::Profile ? profile : (k == LineKind::Inner ? inner : boundary);
}
LineKindParams& LineStyleParams::kind(LineKind k) {
    return k == LineKind::Profile ? profile : (k == LineKind::Inner ? inner : boundary);
}

std::string LineStyleParams::toString() const {
    using detail::number;
    std::string s = "LineStyle{";
    for (int k = 0; k < kLineKinds; ++k) {
        const LineKindParams& p = kind(static_cast<LineKind>(k));
        s += std::string(k ? ", " : "") + lineKindName(static_cast<LineKind>(k)) + (p.enabled ? " on" : " off") +
             " width " + number(p.width.value) + " base " + number(p.width.base) + " bands " +
             number(p.width.bands) + " colour " + p.colour.toString();
    }
    return s + ", angle " + number(creaseAngle) + ", samples " + number(samples) + "}";
}

// ---- validation ----------------------------------------------------------------

std::string checkLineValue(LineKind kind, LineKeyword k, double v) {
    const std::string name = lineKindName(kind);
    switch (k) {
    case LineKeyword::Width:
        if (std::isfinite(v) && v >= 0.0 && v <= kMaxLineWidth) return "";
        return name + " width must be in 0.." + detail::number(kMaxLineWidth) + " (a fraction of the image width)" +
               lineGot(v);
    case LineKeyword::WidthBase:
        if (std::isfinite(v) && v > 0.0) return "";
        return name + " width_base must be > 0" + lineGot(v);
    case LineKeyword::WidthBands:
        if (lineWhole(v) && v >= 0.0) return "";
        return name + " width_bands must be a whole number >= 0" + lineGot(v);
    case LineKeyword::Angle:
        if (std::isfinite(v) && v >= 0.0 && v <= 180.0) return "";
        return "inner angle must be in 0..180 degrees" + lineGot(v);
    case LineKeyword::Samples:
        if (lineWhole(v) && v >= kMinLineSamples && v <= kMaxLineSamples) return "";
        return "lines samples must be a whole number in " + std::to_string(kMinLineSamples) + ".." +
               std::to_string(kMaxLineSamples) + lineGot(v);
    }
    return "?";
}

std::string checkLineColour(LineKind kind, const Colour& c) {
    const bool finite = std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
    if (finite && c.a >= 0.0 && c.a <= 1.0) return "";
    return std::string(lineKindName(kind)) + " color opacity (1 - filter - transmit) must be in 0..1" + lineGot(c.a);
}

std::vector<Problem> validate(const LineStyleParams& p) {
    std::vector<Problem> out;
    auto add = [&out](const std::string& keyword, const std::string& message) {
        if (!message.empty()) out.push_back(Problem{keyword, message});
    };
    for (int i = 0; i < kLineKinds; ++i) {
        const LineKind k = static_cast<LineKind>(i);
        const LineKindParams& kp = p.kind(k);
        const std::string at = std::string(lineKindName(k)) + ".";
        const std::string w = checkLineValue(k, LineKeyword::Width, kp.width.value);
        const std::string b = checkLineValue(k, LineKeyword::WidthBase, kp.width.base);
        const std::string n = checkLineValue(k, LineKeyword::WidthBands, kp.width.bands);
        add(at + "width", w);
        add(at + "width_base", b);
        add(at + "width_bands", n);
        add(at + "color", checkLineColour(k, kp.colour));
        // Eq. 9's extreme is the top band: width * base^-(bands - 1).
        if (w.empty() && b.empty() && n.empty() && kp.width.bands >= 2.0) {
            const double top = kp.width.value * std::pow(kp.width.base, -(kp.width.bands - 1.0));
            if (!(std::isfinite(top) && top <= kMaxLineWidth))
                add(at + "width",
                    std::string(lineKindName(k)) + " width * width_base^-(width_bands - 1) must be in 0.." +
                        detail::number(kMaxLineWidth) + lineGot(top));
        }
    }
    add("inner.angle", checkLineValue(LineKind::Inner, LineKeyword::Angle, p.creaseAngle));
    add("samples", checkLineValue(LineKind::Profile, LineKeyword::Samples, p.samples));
    return out;
}

// ---- classification and coverage ------------------------------------------------

LineFlags classify(const LineHit& c, const LineHit& s, const Vec3& d, double r, double cosCrease) {
    return detail::classifyToward(c, detail::lineUnitToward(c.normal, d), s, d, r, cosCrease);
}

double lineCoverage(double f, double R, double extent, double pixel) {
    if (!(f > 0.0) || !(R > 0.0) || !(extent > 0.0)) return 0.0;
    const double delta = R * std::cos(kLinePi * std::fmin(f, 0.5));  // the edge's distance
    const double p = pixel > 0.0 ? pixel : extent;
    const double c = (extent - delta) / p + 0.5;
    return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
}

RingFrame ringFrame(const Vec3& d) {
    // A fixed frame across d: u from the axis least aligned with d.
    const Vec3 a = std::fabs(d.x) <= std::fabs(d.y) && std::fabs(d.x) <= std::fabs(d.z)
                       ? Vec3(1.0, 0.0, 0.0)
                       : (std::fabs(d.y) <= std::fabs(d.z) ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0));
    RingFrame f;
    f.u = glm::normalize(glm::cross(d, a));
    f.v = glm::normalize(glm::cross(d, f.u));
    return f;
}

namespace {
double ringAngle(int j, int K) { return 2.0 * kLinePi * (static_cast<double>(j) + 0.5) / static_cast<double>(K); }
}  // namespace

namespace detail {
RingTables::RingTables() {
    for (int K = 1; K <= kMaxLineSamples; ++K) {
        for (int j = 0; j < K; ++j) {
            c[K * (K - 1) / 2 + j] = std::cos(ringAngle(j, K));
            s[K * (K - 1) / 2 + j] = std::sin(ringAngle(j, K));
        }
        halfStep[K] = lineRingCosComputed(K);
    }
    halfStep[0] = 0.0;
}
const RingTables ringTables;

Vec3 ringOffsetComputed(const RingFrame& f, int j, int K) {
    const double phi = ringAngle(j, K);
    return f.u * std::cos(phi) + f.v * std::sin(phi);
}

double lineRingCosComputed(int K) { return std::cos(kLinePi / static_cast<double>(K)); }
}  // namespace detail

Vec3 ringOffset(const Vec3& d, int j, int K) { return ringOffset(ringFrame(d), j, K); }

Vec3 StencilRay::origin() const {
    const Vec3 towardEye = glm::dot(centre_.normal, direction_) > 0.0 ? -centre_.normal : centre_.normal;
    const double facing = -glm::dot(direction_, towardEye);  // cos of the view angle, >= 0
    double back = 4.0 * kMaxSlope * radius_;
    const double below = -glm::dot(offset_, towardEye) * radius_;  // > 0: offset into the surface
    if (below > 0.0 && back * facing < 1.01 * below) back = facing > 0.0 ? 1.01 * below / facing : depth_;
    if (back > 0.99 * depth_) back = 0.99 * depth_;
    return centre_.point + offset_ * radius_ - direction_ * back;
}

LineClassifier::LineClassifier(const LineStyle& style, const LineHit& centre, const Vec3& d)
    : centre_(centre), direction_(d), toward_(detail::lineUnitToward(centre.normal, d)), cosCrease_(style.cosCrease()) {}

// ---- LineStyle --------------------------------------------------------------------

namespace {
std::atomic<uint64_t> nextLineStyleSerial{1};
}

LineStyle::LineStyle(const LineStyleParams& params)
    : params_(params), serial_(nextLineStyleSerial.fetch_add(1, std::memory_order_relaxed)) {
    const std::vector<Problem> problems = validate(params_);
    if (!problems.empty()) throw std::invalid_argument(sentences(problems));
    samples_ = static_cast<int>(params_.samples);
    cosCrease_ = std::cos(params_.creaseAngle * kLinePi / 180.0);
    for (int k = 0; k < kLineKinds; ++k) {
        const LineKindParams& p = params_.kind(static_cast<LineKind>(k));
        width_[k] = AdaptiveTable(p.width, AdaptiveTable::Sign::Down);
        on_[k] = p.enabled && p.width.value > 0.0;
        widthsAdapt_ = widthsAdapt_ || (on_[k] && !width_[k].constant());
    }
}

double LineStyle::maxRadiusFraction() const {
    double r = 0.0;
    for (int k = 0; k < kLineKinds; ++k) {
        if (!enabled(static_cast<LineKind>(k))) continue;
        const double w = std::fmax(width_[k].at(0.0), width_[k].at(1.0));  // Eq. 9 is monotonic in the band
        r = std::fmax(r, k == static_cast<int>(LineKind::Profile) ? w : 0.5 * w);
    }
    return r;
}

LineCoverage LineStyle::coverage(const int flagged[kLineKinds], const double extent[kLineKinds],
                                 double pixelWorld) const {
    LineCoverage out;
    for (int k = 0; k < kLineKinds; ++k) {
        const double R = extent[k];
        if (flagged[k] < 0 || !(R > 0.0) || !enabled(static_cast<LineKind>(k))) continue;
        out.coverage[k] = lineCoverage(static_cast<double>(flagged[k]) / samples_, R, R, pixelWorld);
    }
    return out;
}

double LineStyle::mask(const ShadeInput& in) const {
    if (!qmap_) return 1.0;
    return qmap_->coverage(in, intensity(in.light));
}

LineStyle LineStyle::transformed(const Transform& t) const {
    LineStyle out(*this);
    if (qmap_) {
        auto q = std::make_shared<QMap>(*qmap_);
        q->transform(t);
        out.qmap_ = std::move(q);
    }
    return out;
}

Rgb LineStyle::composite(const Rgb& light, const LineCoverage& c) const {
    detail::aovRecordLines(c.coverage.data());  // a camera hit's AOVs (qmap/aov.h), when recorded
    Rgb out = light;
    const LineKind order[kLineKinds] = {LineKind::Boundary, LineKind::Inner, LineKind::Profile};
    for (LineKind k : order) {
        const double cov = c.coverage[static_cast<int>(k)];
        if (!(cov > 0.0)) continue;
        const Colour& col = params_.kind(k).colour;  // premultiplied
        const double a = cov * col.a;
        out.r = cov * col.r + (1.0 - a) * out.r;
        out.g = cov * col.g + (1.0 - a) * out.g;
        out.b = cov * col.b + (1.0 - a) * out.b;
    }
    return out;
}

}  // namespace qmap
