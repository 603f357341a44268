// Feature lines drawn by a ray tracer (docs/qmap-reference.md, section 14):
// profile, inner (crease) and boundary lines found with a stencil of rays
// around each shading ray
// (Choudhury and Parker, "Ray tracing NPR-style feature lines", NPAR 2009).
//
// The renderer traces the centre ray as usual. For a surface whose finish has
// a line style it then traces a ring of `samples` stencil rays parallel to
// the centre ray, offset across it by each kind's stencil radius, and hands
// libqmap what each ray hit. libqmap compares every stencil hit with the
// centre, gives each kind of line a coverage in [0, 1] (anti-aliased at one
// sample per pixel) and composites the line colours over the surface's light.
//
// Units. Widths are fractions of the image width (0.005 = 2 pixels at 400
// pixels wide), so a scene draws the same lines at every resolution. The
// renderer turns pixels into world units at the hit with the ray's cone
// (its footprint), which also sizes lines seen through mirrors and glass.
//
// Everything here is a value type, const and re-entrant; nothing allocates
// during evaluation.
#pragma once

#include <qmap/adaptation.h>
#include <qmap/colour.h>
#include <qmap/qmap.h>
#include <qmap/transform.h>
#include <qmap/validate.h>
#include <qmap/vec.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace qmap {

enum class LineKind : int { Profile = 0, Inner = 1, Boundary = 2 };
constexpr int kLineKinds = 3;
const char* lineKindName(LineKind k);  // "profile", "inner", "boundary"

// One kind of line, as a scene writes it.
struct LineKindParams {
    bool enabled = true;
    // Eq. 9 (as the marks' width): width * width_base^-k for the light's band
    // k, so with width_base > 1 lines are heavier in shadow. width is a
    // fraction of the image width, 0..kMaxLineWidth; 0 draws nothing.
    Adaptive width{0.004, 1.0, 0.0};
    Colour colour{0.0, 0.0, 0.0, 1.0};  // premultiplied; alpha = 1 - filter - transmit
};

struct LineStyleParams {
    LineKindParams profile{true, {0.004, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
    LineKindParams inner{true, {0.002, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
    LineKindParams boundary{true, {0.002, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
    // Inner lines: where the shading normal turns by more than this (degrees,
    // 0..180) between the centre and a stencil hit on the same object.
    double creaseAngle = 60.0;
    double samples = 8.0;  // stencil rays per ring: whole, kMinLineSamples..kMaxLineSamples

    const LineKindParams& kind(LineKind k) const;
    LineKindParams& kind(LineKind k);
    std::string toString() const;
};

constexpr double kMaxLineWidth = 0.1;  // a tenth of the image width
constexpr int kMinLineSamples = 4;
constexpr int kMaxLineSamples = 64;

// Validation, as the check* functions of validate.h: "" when allowed, otherwise
// one sentence naming the keyword and the allowed range, e.g.
//   "profile width must be in 0..0.1 (got -1)".
enum class LineKeyword { Width, WidthBase, WidthBands, Angle, Samples };
std::string checkLineValue(LineKind kind, LineKeyword k, double v);  // kind ignored for Angle, Samples
std::string checkLineColour(LineKind kind, const Colour& c);
// Every problem of a whole style (keyword e.g. "inner.width"), as validate()
// of a Q-map reports them (validate.h).
std::vector<Problem> validate(const LineStyleParams& p);

// What one ray (the centre or a stencil ray) hit. `object` is an identity
// token chosen by the renderer: surfaces with the same token are one object
// (POV-Ray uses the object's texture, so the parts of a CSG that share its
// texture are one object and its seams are creases, not boundaries).
struct LineHit {
    bool hit = false;
    const void* object = nullptr;
    Vec3 point{0.0};   // world point
    Vec3 normal{0.0};  // shading normal (unit, either orientation; smooth meshes interpolate)
};

// The classification of one stencil hit against the centre (NPAR 2009):
//   * miss, or a surface much farther back (depth discontinuity) = profile:
//     the line is drawn on the near side only;
//   * the same object at continuous depth, with normals turning by more than
//     the crease angle = inner;
//   * another object at continuous depth = boundary;
//   * a surface much nearer: nothing here (its own side draws the profile).
// Depth is continuous when the two surfaces' tangent planes explain it: each
// hit lies within kContinuity stencil radii of the other's tangent plane, or
// the depth step is within kContinuity radii plus what the slopes allow.
struct LineFlags {
    bool profile = false, inner = false, boundary = false;
};
constexpr double kContinuity = 2.0;
constexpr double kMaxSlope = 8.0;  // slopes steeper than this (about 83 degrees) count as 8
LineFlags classify(const LineHit& centre, const LineHit& stencil, const Vec3& direction, double radius,
                   double cosCrease);

namespace detail {
// The depth step a tangent plane with unit normal n allows per unit of lateral
// offset across the ray: tan of its angle to the view, at most kMaxSlope.
inline double lineSlope(const Vec3& n, const Vec3& d) {
    const double c = std::fabs(glm::dot(n, d));
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));  // std::max, not fmax: a call to libm
    return (c * kMaxSlope > s) ? s / c : kMaxSlope;
}
// n as a unit vector facing against d (toward the viewer); -d where n is 0
inline Vec3 lineUnitToward(const Vec3& n, const Vec3& d) {
    const double l = glm::length(n);
    if (!(l > 0.0)) return -d;
    const Vec3 u = n / l;
    return glm::dot(u, d) > 0.0 ? -u : u;
}
// classify of a stencil hit s (s.hit) against the centre c (c.hit), with both unit
// normals toward the viewer given: nc = lineUnitToward(c.normal, d), ns likewise
inline LineFlags classifyHits(const LineHit& c, const Vec3& nc, const LineHit& s, const Vec3& ns, const Vec3& d,
                              double r, double cosCrease) {
    LineFlags f;
    const Vec3 diff = s.point - c.point;
    const double depth = glm::dot(diff, d);  // > 0: the stencil's surface is farther
    const double tol = kContinuity * r;
    const bool planes = std::fabs(glm::dot(diff, nc)) <= tol && std::fabs(glm::dot(diff, ns)) <= tol;
    const bool continuous =
        planes || std::fabs(depth) <= tol + std::max(lineSlope(nc, d), lineSlope(ns, d)) * glm::length(diff - depth * d);
    if (!continuous) {
        f.profile = depth > 0.0;  // drawn on the near side only
        return f;
    }
    if (s.object != c.object) {
        f.boundary = true;
        return f;
    }
    f.inner = glm::dot(nc, ns) < cosCrease;
    return f;
}
// classify, with the centre's unit normal toward the viewer nc (lineUnitToward) given
inline LineFlags classifyToward(const LineHit& c, const Vec3& nc, const LineHit& s, const Vec3& d, double r,
                                double cosCrease) {
    LineFlags f;
    if (!c.hit) return f;
    if (!s.hit) {
        f.profile = true;  // against the background
        return f;
    }
    return classifyHits(c, nc, s, lineUnitToward(s.normal, d), d, r, cosCrease);
}
}  // namespace detail

// The coverage of a line from the flagged fraction f of a ring of radius R
// around the point: for a straight edge at distance delta the fraction is
// acos(delta / R) / pi, so delta = R cos(pi min(f, 1/2)). A line reaching
// `extent` (<= R) from its edge covers delta < extent, anti-aliased over one
// pixel of size `pixel` (same units). 0 when nothing is flagged; 1 when half
// the ring or more is (and extent >= pixel / 2).
double lineCoverage(double flaggedFraction, double ringRadius, double extent, double pixel);

// A ring sample's offset across a ray: the unit vector at angle
// 2 pi (j + 1/2) / K in a fixed frame perpendicular to `direction`
// (deterministic, so any thread draws the same pixels). The frame is the
// same for every sample of a ray: ringFrame(direction) computes it once.
struct RingFrame {
    Vec3 u{1.0, 0.0, 0.0}, v{0.0, 1.0, 0.0};
};
RingFrame ringFrame(const Vec3& direction);

namespace detail {
// cos and sin of every ring's sample angles, for rings of 1..kMaxLineSamples (ring
// K's sample j at K (K - 1) / 2 + j), and cos(pi / K) at K; made before main.
struct RingTables {
    static constexpr int kEntries = kMaxLineSamples * (kMaxLineSamples + 1) / 2;
    double c[kEntries], s[kEntries], halfStep[kMaxLineSamples + 1];
    RingTables();
};
extern const RingTables ringTables;
Vec3 ringOffsetComputed(const RingFrame& frame, int j, int K);  // any j, K
double lineRingCosComputed(int K);
}  // namespace detail

// Ring K's sample j, as drawLinesBy hands it to its flagsOf: the cos and sin of its
// angle in the frame; offset() is its unit offset across the ray (ringOffset). A flagsOf
// that places the samples elsewhere (on the image) projects the frame's two axes once, not
// each offset.
struct RingSample {
    const RingFrame& frame;
    double c, s;
    Vec3 offset() const { return frame.u * c + frame.v * s; }
};

// Ring K's samples (drawLinesBy's rings), their cos and sin looked up once a ring.
class RingSamples {
public:
    RingSamples(const RingFrame& frame, int K) : frame_(frame), K_(K) {
        if (K >= 1 && K <= kMaxLineSamples) {
            c_ = detail::ringTables.c + K * (K - 1) / 2;
            s_ = detail::ringTables.s + K * (K - 1) / 2;
        }
    }
    // sample j, 0 <= j < K
    RingSample operator[](int j) const {
        if (c_ != nullptr) return RingSample{frame_, c_[j], s_[j]};
        const Vec3 o = detail::ringOffsetComputed(RingFrame{Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0)}, j, K_);
        return RingSample{frame_, o.x, o.y};
    }

private:
    const RingFrame& frame_;
    int K_;
    const double *c_ = nullptr, *s_ = nullptr;
};

inline Vec3 ringOffset(const RingFrame& frame, int j, int K) {
    if (j < 0 || j >= K) return detail::ringOffsetComputed(frame, j, K);
    return RingSamples(frame, K)[j].offset();
}
Vec3 ringOffset(const Vec3& direction, int j, int K);

// cos(pi / K): see drawLines.
inline double lineRingCos(int K) {
    return K >= 1 && K <= kMaxLineSamples ? detail::ringTables.halfStep[K] : detail::lineRingCosComputed(K);
}

struct LineCoverage {
    std::array<double, kLineKinds> coverage{};  // per LineKind, in [0, 1]
};

class LineStyle {
public:
    // Throws std::invalid_argument with every problem (one sentence each,
    // separated by "; ") when validate() reports any. The widths are
    // fractions of an image width that the renderer knows and hands to
    // drawLines (radiusPixels).
    explicit LineStyle(const LineStyleParams& params);

    const LineStyleParams& params() const { return params_; }
    int samples() const { return samples_; }
    bool enabled(LineKind k) const { return on_[static_cast<int>(k)]; }
    // A number of this style's widths and crease angle, shared by its copies only (a
    // cache's key: two styles with one serial draw the same reaches at the same light).
    uint64_t serial() const { return serial_; }
    // Whether some kind's width adapts to the light (Eq. 9: width_bands with a
    // width_base other than 1): radiusPixels depends on I only then.
    bool widthsAdapt() const { return widthsAdapt_; }

    // How far a kind's line reaches from its edge, in pixels, for the
    // light's intensity I (Eq. 9) and an image `imageWidth` pixels wide: a
    // profile is drawn on the near side of its edge (extent = width), inner
    // and boundary lines on both sides (extent = width / 2). 0 when off.
    double radiusPixels(LineKind k, double I, double imageWidth) const {
        const int i = static_cast<int>(k);
        if (!on_[i]) return 0.0;
        const double w = width_[i].at(I) * imageWidth;  // Eq. 9, in pixels
        return k == LineKind::Profile ? w : 0.5 * w;
    }
    // The widest reach of any kind at any light, as a fraction of the image width.
    double maxRadiusFraction() const;

    // The line coverage of each kind from its ring: flagged[kind] of the samples()
    // stencil hits traced at that kind's extent[kind] (world units) around the centre
    // flag it (-1 or extent 0: no ring, nothing drawn). pixelWorld is the pixel's
    // footprint at the centre hit, for the anti-aliasing.
    LineCoverage coverage(const int flagged[kLineKinds], const double extent[kLineKinds], double pixelWorld) const;

    // classify() with the style's crease angle
    double cosCrease() const { return cosCrease_; }

    // The lines over the surface's light L (straight, opaque): boundary, then
    // inner, then profile on top, each `colour` over what is below with
    // alpha = coverage * colour.a.
    Rgb composite(const Rgb& light, const LineCoverage& c) const;

    // Q-mapped lines (the paper's "edges too can be Q-mapped"): with a Q-map
    // the lines are drawn only where it is in, at the line's surface point
    // with that point's light: every kind's coverage is multiplied by the
    // Q-map's in-coverage there (mask()), so dashes and broken or
    // light-dependent lines stay fixed to the object. The Q-map follows the
    // object's transforms (transformed()).
    void setQMap(const QMap& q) { qmap_ = std::make_shared<QMap>(q); }
    bool hasQMap() const { return qmap_ != nullptr; }
    const QMap* qmap() const { return qmap_.get(); }
    // The Q-map's in-coverage at the point (1 without a Q-map), I from in.light.
    double mask(const ShadeInput& in) const;
    // A copy whose Q-map has t composed onto its frame (QMap::transform).
    LineStyle transformed(const Transform& t) const;

    std::string toString() const { return params_.toString() + (qmap_ ? " + qmap" : ""); }

private:
    LineStyleParams params_;
    std::shared_ptr<const QMap> qmap_;
    int samples_ = 8;
    double cosCrease_ = 0.5;
    AdaptiveTable width_[kLineKinds];
    bool on_[kLineKinds] = {false, false, false};  // enabled, with a width
    bool widthsAdapt_ = false;
    uint64_t serial_ = 0;
};

// Classifies stencil hits against one centre hit (classify, with a style's crease
// angle), with the centre's normal turned toward the viewer once.
class LineClassifier {
public:
    LineClassifier(const LineStyle& style, const LineHit& centre, const Vec3& direction);
    // the flags of stencil hit s on a ring of radius R
    LineFlags operator()(const LineHit& s, double R) const {
        return detail::classifyToward(centre_, toward_, s, direction_, R, cosCrease_);
    }
    // the same for a hit s (s.hit) whose unit normal toward the viewer, sToward, is
    // known (detail::lineUnitToward(s.normal, the classifier's direction))
    LineFlags operator()(const LineHit& s, const Vec3& sToward, double R) const {
        if (!centre_.hit) return LineFlags();
        return detail::classifyHits(centre_, toward_, s, sToward, direction_, R, cosCrease_);
    }

private:
    const LineHit& centre_;
    Vec3 direction_, toward_;
    double cosCrease_;
};

// One stencil ray, as drawLines hands it to the tracer: parallel to the centre ray
// (direction()), offset across it by lateral() = offset * radius (world units; offset
// is a unit vector across the ray), starting at origin(), which is made only when
// asked (a tracer that finds the hit elsewhere, in image space, never needs it):
// 4 kMaxSlope radii before the centre hit, or farther where that start would lie
// behind the centre's tangent plane (a sample offset into a surface seen at a grazing
// angle: a floor near its horizon), so that the ray still meets that surface; never
// more than 0.99 centreDepth. A sample that cannot start in front of the plane
// within that (the plane's horizon is within its reach) sees past it.
class StencilRay {
public:
    StencilRay(const LineHit& centre, const Vec3& direction, double centreDepth, const Vec3& offset, double radius)
        : centre_(centre), direction_(direction), depth_(centreDepth), offset_(offset), radius_(radius) {}
    Vec3 lateral() const { return offset_ * radius_; }
    const Vec3& direction() const { return direction_; }
    Vec3 origin() const;

private:
    const LineHit& centre_;
    const Vec3& direction_;
    double depth_;
    const Vec3& offset_;
    double radius_;
};

// The whole of one shading point, for renderers that can trace a ray on
// demand: trace(const StencilRay&) returns the LineHit the ray finds (or a
// reference to one that stays valid until the next call). `direction` is the
// centre ray's unit direction and centreDepth the distance the centre ray
// travelled to its hit. Each kind that is on gets a ring of samples() rays
// at its own extent (kinds with equal extents share one), since one ring
// wider than a line cannot place the line's edge: with 8 samples the drawn
// width would jump with the edge's direction. A first look with half the
// samples (when samples() >= 8) decides whether there is any edge near; then
// the widest ring is traced, and the narrower ones only where it sees an edge.
// The stencil rays start before the centre hit (StencilRay::origin), so that
// surfaces the centre ray has already crossed (the glass a refracted ray left)
// are not hit again, and a floor's horizon is a profile no wider than a
// sphere's. imageWidth is the image's width in units of
// the ray's footprint pixelWorld (pixels; more for the supersamples of +A).
//
// mask (0..1) scales every kind's coverage: LineStyle::mask() for Q-mapped
// lines, 1 otherwise; where it is 0 no stencil ray is traced. kinds (bit k for
// LineKind k) are the kinds whose lines may be near, as a renderer that knows
// more than the stencil tells it (image space: the window's marks within each
// kind's reach); the others are drawn as off, and their rings not traced.
constexpr unsigned kAllLineKinds = 7u;

// drawLines' rings over `light` in the ring frame `frame` (ringFrame(direction)), each
// sample's flags given by flagsOf(sample, R): the flags (classify, against the centre) of
// the stencil sample offset across the ray by sample.offset() * R (a unit vector; R the
// ring's radius in world units).
template <class FlagsOf>
Rgb drawLinesBy(const LineStyle& style, const RingFrame& frame, const Rgb& light, double pixelWorld,
                double imageWidth, FlagsOf&& flagsOf, double mask = 1.0, unsigned kinds = kAllLineKinds) {
    if (!(mask > 0.0)) return light;
    const double I = intensity(light);  // what the widths adapt to (Eq. 9)
    const int K = style.samples();
    double extent[kLineKinds] = {0.0, 0.0, 0.0};
    int widest = -1;
    for (int k = 0; k < kLineKinds; ++k) {
        if (!((kinds >> k) & 1u)) continue;
        extent[k] = style.radiusPixels(static_cast<LineKind>(k), I, imageWidth) * pixelWorld;
        if (extent[k] > 0.0 && (widest < 0 || extent[k] > extent[widest])) widest = k;
    }
    if (widest < 0) return light;
    // Each stencil hit is classified once, as it is traced: counts[k][m] of ring k's
    // samples flag kind m; traced[k], ring k (kind k's extent) has been traced.
    int counts[kLineKinds][kLineKinds] = {};
    bool traced[kLineKinds] = {false, false, false};
    const RingSamples ring(frame, K);
    auto traceRing = [&](int k) {  // whether any sample flags a line of any kind (enabled or not)
        bool any = false;
        for (int j = 0; j < K; ++j) {
            const LineFlags f = flagsOf(ring[j], extent[k]);
            counts[k][0] += f.profile, counts[k][1] += f.inner, counts[k][2] += f.boundary;
            any = any || f.profile || f.inner || f.boundary;
        }
        traced[k] = true;
        return any;
    };
    // A first look with half the samples, on a ring wide enough that any
    // straight edge within the widest reach R crosses one of its samples
    // (R / cos(pi / Kp)): where it sees no edge, there are no lines and
    // nothing more is traced. It stops at the first sample that sees one.
    const int Kp = K / 2 >= 4 ? K / 2 : K;
    if (Kp < K) {
        const double Rp = extent[widest] / lineRingCos(Kp);
        const RingSamples look(frame, Kp);
        bool seen = false;
        for (int j = 0; j < Kp && !seen; ++j) {
            const LineFlags f = flagsOf(look[j], Rp);
            seen = f.profile || f.inner || f.boundary;
        }
        if (!seen) return light;
    }
    // A narrower kind's own ring is traced only when the widest ring sees an
    // edge of any kind: an edge within a reach e < R cos(pi / K) of the
    // centre crosses at least one sample of the ring of radius R.
    const bool edgeNear = traceRing(widest);
    const double skipBelow = extent[widest] * lineRingCos(K);
    for (int k = 0; k < kLineKinds; ++k) {
        if (k == widest || !(extent[k] > 0.0)) continue;
        for (int m = 0; m < kLineKinds; ++m)  // kinds with equal extents share one ring
            if (traced[m] && extent[m] == extent[k]) {
                for (int n = 0; n < kLineKinds; ++n) counts[k][n] = counts[m][n];
                traced[k] = true;
            }
        if (traced[k]) continue;
        if (!edgeNear && extent[k] < skipBelow) continue;  // no line of kind k here
        traceRing(k);
    }
    int flagged[kLineKinds];
    for (int k = 0; k < kLineKinds; ++k) flagged[k] = traced[k] ? counts[k][k] : -1;
    LineCoverage c = style.coverage(flagged, extent, pixelWorld);
    if (mask < 1.0)
        for (double& v : c.coverage) v *= mask;
    return style.composite(light, c);
}

// drawLines as described above: each sample traced (trace) and classified.
template <class Tracer>
Rgb drawLines(const LineStyle& style, const LineHit& centre, const Vec3& direction, double centreDepth,
              const Rgb& light, double pixelWorld, double imageWidth, Tracer&& trace, double mask = 1.0,
              unsigned kinds = kAllLineKinds) {
    const LineClassifier classifyHit(style, centre, direction);
    return drawLinesBy(
        style, ringFrame(direction), light, pixelWorld, imageWidth,
        [&](const RingSample& sample, double R) {
            const Vec3 offset = sample.offset();
            return classifyHit(trace(StencilRay(centre, direction, centreDepth, offset, R)), R);
        },
        mask, kinds);
}

}  // namespace qmap
