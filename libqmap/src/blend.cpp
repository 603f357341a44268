// Two Q-maps blended at t (qmap/blend.h; docs/qmap-reference.md section 8.1).
#include <qmap/blend.h>

#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace qmap {

namespace {

// (1 - t) a + t b, exactly a at t = 0 and b at t = 1.
double lerp(double a, double b, double t) {
    if (t == 0.0) return a;
    if (t == 1.0) return b;
    return a + t * (b - a);
}
Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
    return Vec3(lerp(a.x, b.x, t), lerp(a.y, b.y, t), lerp(a.z, b.z, t));
}
Rgb lerp(const Rgb& a, const Rgb& b, double t) {
    return Rgb{lerp(a.r, b.r, t), lerp(a.g, b.g, t), lerp(a.b, b.b, t)};
}
Colour lerp(const Colour& a, const Colour& b, double t) {
    return Colour{lerp(a.r, b.r, t), lerp(a.g, b.g, t), lerp(a.b, b.b, t), lerp(a.a, b.a, t)};
}

// The discrete rule: a's below t = 1/2, b's from it on.
template <class T>
const T& pick(const T& a, const T& b, double t) {
    return t < 0.5 ? a : b;
}

// Eq. 8, 9's adapted quantities: value and base interpolated, the band count switched.
Adaptive lerp(const Adaptive& a, const Adaptive& b, double t) {
    return Adaptive{lerp(a.value, b.value, t), lerp(a.base, b.base, t), pick(a.bands, b.bands, t)};
}

// Eq. 6's noise box: range and period interpolated, the lattice (samples, seed) switched.
NoiseBoxParams lerp(const NoiseBoxParams& a, const NoiseBoxParams& b, double t) {
    NoiseBoxParams r = pick(a, b, t);
    r.lo = lerp(a.lo, b.lo, t);
    r.hi = lerp(a.hi, b.hi, t);
    r.period = lerp(a.period, b.period, t);
    return r;
}

// Eq. 7: a missing fracture is the identity, i.e. angle 0 on the other's lattice.
FractureParams lerp(const FractureParams& a, const FractureParams& b, double t) {
    FractureParams r = pick(a, b, t);
    r.angle = lerp(a.angle, b.angle, t);
    r.period = lerp(a.period, b.period, t);
    r.angleBase = lerp(a.angleBase, b.angleBase, t);
    return r;
}

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// The affine map whose object -> Q-map matrix is the blend of the two (Eq. 1:
// each point's Q-map coordinates y = M p are interpolated).
Transform lerp(const Transform& a, const Transform& b, double t) {
    Mat4 inverse(1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) inverse[c][r] = lerp(a.inverse[c][r], b.inverse[c][r], t);
    const double d = glm::determinant(Mat3(inverse));
    const double da = std::fabs(glm::determinant(Mat3(a.inverse))), db = std::fabs(glm::determinant(Mat3(b.inverse)));
    if (!(std::fabs(d) > 1e-9 * std::max(da, db)))
        throw BlendError("their transforms cancel at t = " + number(t) +
                         " (the blended map from object to Q-map space is singular)");
    return Transform{glm::inverse(inverse), inverse};
}

// A set's gap and width: its override, else its block's value.
SlabSetParams resolved(const SlabSetParams& s, const QMapParams& q) {
    SlabSetParams r = s;
    r.gap = s.gap.value_or(q.gap.value);
    r.gapBase = s.gapBase.value_or(q.gap.base);
    r.gapBands = s.gapBands.value_or(q.gap.bands);
    r.width = s.width.value_or(q.width.value);
    r.widthBase = s.widthBase.value_or(q.width.base);
    r.widthBands = s.widthBands.value_or(q.width.bands);
    return r;
}

// The slab sets as the Q-map uses them: the default three planes when none is given.
std::vector<SlabSetParams> slabSetsOf(const QMapParams& q) {
    if (!q.slabSets.empty() || !q.patterns.empty()) return q.slabSets;
    SlabSetParams z, x, y;
    z.normal = Vec3(0.0, 0.0, 1.0);
    x.normal = Vec3(1.0, 0.0, 0.0);
    y.normal = Vec3(0.0, 1.0, 0.0);
    return {z, x, y};
}

std::vector<SlabSetParams> lerpSets(const QMapParams& a, const QMapParams& b, double t) {
    const std::vector<SlabSetParams> sa = slabSetsOf(a), sb = slabSetsOf(b);
    std::vector<SlabSetParams> r = pick(sa, sb, t);
    for (std::size_t i = 0; i < std::min(sa.size(), sb.size()); ++i) {
        const SlabSetParams x = resolved(sa[i], a), y = resolved(sb[i], b);
        SlabSetParams& s = r[i];
        // Eq. 10-13: m and q interpolated (m normalised by the library)
        s.normal = lerp(glm::normalize(x.normal), glm::normalize(y.normal), t);
        if (!(glm::length(s.normal) > 1e-9))
            throw BlendError("their slab set " + std::to_string(i + 1) + "'s normals cancel at t = " + number(t));
        s.origin = lerp(x.origin, y.origin, t);
        s.gap = lerp(*x.gap, *y.gap, t);
        s.gapBase = lerp(*x.gapBase, *y.gapBase, t);
        s.gapBands = pick(*x.gapBands, *y.gapBands, t);
        s.width = lerp(*x.width, *y.width, t);
        s.widthBase = lerp(*x.widthBase, *y.widthBase, t);
        s.widthBands = pick(*x.widthBands, *y.widthBands, t);
    }
    // a set only the chosen side has keeps its own values, resolved against its block
    const QMapParams& side = pick(a, b, t);
    for (std::size_t i = std::min(sa.size(), sb.size()); i < r.size(); ++i) r[i] = resolved(r[i], side);
    return r;
}

// A colour map as entries: a constant colour is the other map's values in that colour.
std::vector<ColourMapEntry> entriesOf(const CompositeParams& c, const std::vector<ColourMapEntry>& other) {
    if (!c.colourMap.empty()) return c.colourMap;
    std::vector<ColourMapEntry> r = other;
    const double a = c.colour.a;
    const Rgb straight = a > 0.0 ? Rgb{c.colour.r / a, c.colour.g / a, c.colour.b / a} : Rgb{};
    for (ColourMapEntry& e : r) {
        e.rgb = straight;
        e.alpha = a;
    }
    return r;
}

CompositeParams lerp(const CompositeParams& a, const CompositeParams& b, double t, const char* name) {
    CompositeParams r = pick(a, b, t);  // operators, their bands, restore_light, restore_diffuse
    if (a.colourMap.empty() && b.colourMap.empty()) {
        r.colour = lerp(a.colour, b.colour, t);  // premultiplied: opacity blends too (Eq. 3)
        return r;
    }
    if (!a.colourMap.empty() && !b.colourMap.empty() && a.colourMap.size() != b.colourMap.size())
        throw BlendError(std::string("their ") + name + " colour maps have " + std::to_string(a.colourMap.size()) +
                         " and " + std::to_string(b.colourMap.size()) +
                         " entries (colour maps blend entry by entry: give both the same number)");
    const std::vector<ColourMapEntry> ea = entriesOf(a, b.colourMap), eb = entriesOf(b, a.colourMap);
    r.colourMap.clear();
    for (std::size_t i = 0; i < ea.size(); ++i)
        r.colourMap.push_back(ColourMapEntry{lerp(ea[i].value, eb[i].value, t), lerp(ea[i].rgb, eb[i].rgb, t),
                                             lerp(ea[i].alpha, eb[i].alpha, t)});
    return r;
}

}  // namespace

QMapParams blend(const QMapParams& a, const QMapParams& b, double t) {
    if (!(t >= 0.0 && t <= 1.0)) throw BlendError("the blend parameter must be in 0..1, got " + number(t));
    // the ends: either Q-map as it is
    if (t == 0.0) return a;
    if (t == 1.0) return b;

    QMapParams r = pick(a, b, t);  // every discrete item, then the numeric ones over it
    r.objectFromQMap = lerp(a.objectFromQMap, b.objectFromQMap, t);  // M (Eq. 1, 4)
    r.frameAdaptation.scaleBase = lerp(a.frameAdaptation.scaleBase, b.frameAdaptation.scaleBase, t);
    r.frameAdaptation.rotateBase = lerp(a.frameAdaptation.rotateBase, b.frameAdaptation.rotateBase, t);

    // R (Eq. 5, 6)
    r.squiggle.amplitude = lerp(a.squiggle.amplitude, b.squiggle.amplitude, t);
    r.squiggle.wavelength = lerp(a.squiggle.wavelength, b.squiggle.wavelength, t);
    r.squiggle.amplitudeNoise = lerp(a.squiggle.amplitudeNoise, b.squiggle.amplitudeNoise, t);
    r.squiggle.wavelengthNoise = lerp(a.squiggle.wavelengthNoise, b.squiggle.wavelengthNoise, t);

    // N (Eq. 7)
    if (a.fracture || b.fracture) {
        FractureParams fa = a.fracture.value_or(*b.fracture), fb = b.fracture.value_or(*a.fracture);
        if (!a.fracture) fa.angle = 0.0;
        if (!b.fracture) fb.angle = 0.0;
        r.fracture = lerp(fa, fb, t);
    }

    // G (Eq. 8-13); the marks, width_adjust and the set counts are the chosen side's
    r.gap = lerp(a.gap, b.gap, t);
    r.width = lerp(a.width, b.width, t);
    r.slabSets = lerpSets(a, b, t);
    const std::vector<PatternParams>& pa = a.patterns;
    const std::vector<PatternParams>& pb = b.patterns;
    for (std::size_t i = 0; i < std::min(pa.size(), pb.size()); ++i)
        if (pa[i].pattern == pb[i].pattern) r.patterns[i].threshold = lerp(pa[i].threshold, pb[i].threshold, t);

    // K (Eq. 3, Fig. 12)
    r.in = lerp(a.in, b.in, t, "in");
    r.out = lerp(a.out, b.out, t, "out");
    r.lightOpacity = lerp(a.lightOpacity, b.lightOpacity, t);
    if (a.diffuseOpacity && b.diffuseOpacity) r.diffuseOpacity = lerp(*a.diffuseOpacity, *b.diffuseOpacity, t);

    // extensions: screen-stable marks (both on), tone-true marks
    if (a.screenGap > 0.0 && b.screenGap > 0.0) r.screenGap = lerp(a.screenGap, b.screenGap, t);
    r.tone.gamma = lerp(a.tone.gamma, b.tone.gamma, t);
    if (!a.tone.curve.empty() && !b.tone.curve.empty()) {
        if (a.tone.curve.size() != b.tone.curve.size())
            throw BlendError("their tone curves have " + std::to_string(a.tone.curve.size()) + " and " +
                             std::to_string(b.tone.curve.size()) +
                             " points (curves blend point by point: give both the same number)");
        for (std::size_t i = 0; i < a.tone.curve.size(); ++i)
            for (int k = 0; k < 2; ++k) r.tone.curve[i][k] = lerp(a.tone.curve[i][k], b.tone.curve[i][k], t);
    }
    return r;
}

}  // namespace qmap
