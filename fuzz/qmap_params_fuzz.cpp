// libFuzzer harness for libqmap: random parameter sets (NaN, Inf, zero,
// huge, tiny and negative values included) and random shading points.
//
// Oracle, for every input:
//   * validate() and QMap's constructor agree: the constructor throws
//     InvalidParams exactly when validate() reports a problem;
//   * a valid set builds tables of at most kMaxTableBytes, in bounded CPU time;
//   * Stack::shade returns a finite colour, opacity in 0..1, for finite
//     L and D (whatever the point and normal: NaN and Inf included); when
//     every straight colour involved lies in 0..1, each premultiplied
//     channel lies in 0..alpha;
//   * evaluation is deterministic: a second shade gives the same bits;
//   * fracture() never reports more than kMaxImages images.
// The sets cover every part of the model: squiggle and fracture, slab sets,
// binary textures, M and the fracture angle adapting to I, screen-stable
// and tone-true marks, stacks, footprints; and line styles (lines.h), drawn
// over planes: validate() and LineStyle agree, the colour is finite,
// deterministic and in 0..1 for colours in 0..1.
// A violated check calls abort(), which libFuzzer (or the replay main)
// reports as a crash with the input saved.
//
// Build (fuzz/run.sh does this):
//   clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined \
//     -Ilibqmap/include -Ilibqmap/src fuzz/qmap_params_fuzz.cpp <libqmap sources>
// The same file also builds without libFuzzer, with fuzz/replay_main.cpp,
// to replay the corpus under any compiler (tests/hardening).
#include <qmap/lines.h>
#include <qmap/pattern.h>
#include <qmap/qmap.h>
#include <qmap/stack.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace qmap;

constexpr std::size_t kMaxTableBytes = std::size_t{64} << 20;  // one Q-map: 64 MB
constexpr double kMaxBuildSeconds = 5.0;                        // of CPU time: generous for ASan

// This thread's CPU time in seconds: a table build's cost, whatever else the
// machine is doing (wall-clock time made a loaded machine's slow build a finding).
double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "qmap_params_fuzz: %s\n  %s\n", what, detail.c_str());
    std::abort();
}

// Reads the fuzzer's bytes as a stream of choices; past the end it gives zeros.
class Reader {
public:
    Reader(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
    bool flag() { return byte() & 1u; }
    std::uint64_t u64() {
        std::uint64_t v = 0;
        for (int k = 0; k < 8; ++k) v = (v << 8) | byte();
        return v;
    }
    double raw() {
        const std::uint64_t bits = u64();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    // A number of any kind: special values, small integers, fractions, raw bits.
    double any() {
        static const double special[] = {
            0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 3.0, 4.0, 8.0, 13.0, 14.0, 63.0, 64.0, 65.0, 180.0, 181.0,
            4095.0, 4096.0, 4097.0, 1e-9, 1e-12, 1e-15, 1e-300, 1e300, 1e9, 1e15, 1e18, 9.3e18,
            std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::min(),
            std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
            std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::epsilon(),
            0x1.0p52, 0x1.0p53, 0.1, 0.999999999, 1.000000001, -1e-300,
        };
        const std::uint8_t k = byte();
        switch (k & 3u) {
        case 0: return special[byte() % (sizeof special / sizeof special[0])];
        case 1: return static_cast<double>(static_cast<int>(byte()) - 64);
        case 2: return byte() / 64.0;
        default: return raw();
        }
    }
    // Mostly a plausible value in [lo, hi]; sometimes anything.
    double in(double lo, double hi) {
        const std::uint8_t k = byte();
        if (k < 32) return any();
        if (k < 64) return std::floor(lo + (hi - lo) * (byte() / 255.0));  // a whole number
        return lo + (hi - lo) * (byte() / 255.0);
    }
    bool done() const { return i_ >= n_; }
private:
    const std::uint8_t* d_;
    std::size_t n_;
    std::size_t i_ = 0;
};

Vec3 vec(Reader& r, double lo, double hi) { return Vec3(r.in(lo, hi), r.in(lo, hi), r.in(lo, hi)); }

Transform transform(Reader& r) {
    Transform t;
    const int items = r.byte() % 4;
    for (int i = 0; i < items; ++i) {
        switch (r.byte() % 4) {
        case 0: {  // POV-Ray's Parse_Scale_Vector turns a zero component into 1
            Vec3 s = vec(r, -4.0, 4.0);
            for (int a = 0; a < 3; ++a) s[a] = s[a] == 0.0 ? 1.0 : s[a];
            t = t.followedBy(Transform::scale(s));
            break;
        }
        case 1: t = t.followedBy(Transform::translate(vec(r, -100.0, 100.0))); break;
        case 2: t = t.followedBy(Transform::rotate(vec(r, -360.0, 360.0))); break;
        default: {
            Mat4 m(1.0);
            for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 3; ++k) m[c][k] = r.in(-2.0, 2.0);
            if (glm::determinant(m) != 0.0) t = t.followedBy(Transform::matrix(m));  // POV-Ray: singular is an error
        }
        }
    }
    return t;
}

Adaptive adaptive(Reader& r, double value, double lo, double hi) {
    Adaptive a{value, 1.0, 0.0};
    if (r.flag()) a.value = r.in(lo, hi);
    if (r.flag()) a.base = r.in(0.0, 4.0);
    if (r.flag()) a.bands = r.in(0.0, 10.0);
    return a;
}

NoiseBoxParams noise(Reader& r, double lo, double hi) {
    NoiseBoxParams n;
    if (r.flag()) {
        n.lo = r.in(lo, hi);
        n.hi = r.flag() ? n.lo + r.in(0.0, hi - lo) : r.in(lo, hi);
    }
    if (r.flag()) n.samples = r.in(1.0, 70.0);
    if (r.flag()) n.period = r.in(0.0, 10.0);
    if (r.flag()) n.seed = r.any();
    return n;
}

Rgb straight(Reader& r) { return Rgb{r.in(0.0, 1.0), r.in(0.0, 1.0), r.in(0.0, 1.0)}; }

CompositeParams composite(Reader& r, const CompositeParams& base) {
    CompositeParams c = base;
    if (r.flag()) c.colour = premultiply(straight(r), r.in(0.0, 1.0));
    if (r.flag()) {
        const int n = 1 + r.byte() % 5;
        double v = 0.0;
        for (int i = 0; i < n; ++i) {
            v = r.flag() ? r.in(0.0, 1.0) : v + r.in(0.0, 0.5);
            c.colourMap.push_back(ColourMapEntry{v, straight(r), r.in(0.0, 1.0)});
        }
    }
    if (r.flag()) c.operator1 = r.in(0.0, 14.0);
    if (r.flag()) c.operator2 = r.in(0.0, 14.0);
    c.restoreLight = r.flag();
    c.restoreDiffuse = r.flag();
    return c;
}

// A binary texture's values (section 15): a deterministic function of the
// point with values in [0, 1], or (kind 3) outside it and NaN, as a
// user-defined function pattern can give.
class FuzzPattern : public PatternEvaluator {
public:
    explicit FuzzPattern(int kind) : kind_(kind) {}
    double value(const Vec3& x, void*) const override {
        switch (kind_) {
        case 0: return x.x - std::floor(x.x);                           // a ramp along x
        case 1: return 0.5 + 0.5 * std::sin(3.0 * x.x + 5.0 * x.y + 7.0 * x.z);
        case 2: return 0.25 * (std::floor(x.y * 4.0) - 4.0 * std::floor(x.y));  // four steps in [0, 1)
        default: return x.z > 1.0 ? std::numeric_limits<double>::quiet_NaN() : 2.0 * x.z - 0.5;
        }
    }
    std::string describe() const override { return "fuzz" + std::to_string(kind_); }
private:
    int kind_;
};

QMapParams params(Reader& r) {
    QMapParams p;
    p.objectFromQMap = transform(r);
    if (r.flag()) {  // R
        p.squiggle.amplitude = adaptive(r, 0.2, 0.0, 2.0);
        p.squiggle.wavelength = adaptive(r, 1.0, 0.0, 4.0);
        p.squiggle.amplitudeNoise = noise(r, -2.0, 2.0);
        p.squiggle.wavelengthNoise = noise(r, 0.0, 2.0);
    }
    if (r.flag()) {  // N
        FractureParams f;
        f.angle = r.in(0.0, 190.0);
        f.period = r.in(0.0, 10.0);
        f.samples = r.in(1.0, 70.0);
        f.seed = r.any();
        p.fracture = f;
    }
    p.gap = adaptive(r, 1.0, 0.0, 4.0);
    p.width = adaptive(r, 0.1, 0.0, 2.0);
    const int sets = r.byte() % 5;  // 0..4 (4 is invalid)
    for (int s = 0; s < sets; ++s) {
        SlabSetParams ss;
        ss.normal = vec(r, -1.0, 1.0);
        if (r.flag()) ss.origin = vec(r, -10.0, 10.0);
        if (r.flag()) ss.gap = r.in(0.0, 4.0);
        if (r.flag()) ss.gapBase = r.in(0.0, 4.0);
        if (r.flag()) ss.gapBands = r.in(0.0, 10.0);
        if (r.flag()) ss.width = r.in(0.0, 2.0);
        if (r.flag()) ss.widthBase = r.in(0.0, 4.0);
        if (r.flag()) ss.widthBands = r.in(0.0, 10.0);
        p.slabSets.push_back(ss);
    }
    p.widthAdjust = !r.flag();
    p.filter = r.byte() >= 48;  // mostly on, as by default
    if (r.flag()) {
        const std::size_t S = p.slabSets.empty() ? 3 : (p.slabSets.size() > 3 ? 3 : p.slabSets.size());
        const std::size_t length = std::size_t{1} << S;
        p.marks.clear();
        const int count = r.byte() % 6;  // 0 (invalid) .. 5
        for (int i = 0; i < count; ++i) {
            std::string m;
            const std::size_t len = (r.byte() < 16) ? r.byte() % 10 : length;  // sometimes a wrong length
            for (std::size_t k = 0; k < len; ++k) {
                const std::uint8_t b = r.byte();
                m += b < 4 ? static_cast<char>('2' + b) : ((b & 1u) ? '1' : '0');
            }
            p.marks.push_back(m);
        }
    }
    if (r.flag()) {  // binary textures in the slots after the slab sets (at most 3 together; 4 is invalid)
        const int n = 1 + r.byte() % 3;
        for (int j = 0; j < n; ++j)
            p.patterns.push_back(PatternParams{std::make_shared<FuzzPattern>(r.byte() % 4), adaptive(r, 0.5, 0.0, 1.0)});
    }
    if (r.flag()) {  // M adapting to I (reference 5.1.1)
        if (r.flag()) p.frameAdaptation.scaleBase = vec(r, 0.0, 3.0), p.frameAdaptation.scaleBands = r.in(0.0, 6.0);
        if (r.flag()) p.frameAdaptation.rotateBase = vec(r, -90.0, 90.0), p.frameAdaptation.rotateBands = r.in(0.0, 6.0);
    }
    if (p.fracture && r.flag()) p.fracture->angleBase = r.in(0.0, 4.0), p.fracture->angleBands = r.in(0.0, 17.0);
    if (r.flag()) {  // screen-stable marks (reference 5.9)
        p.screenGap = r.in(0.0, 0.2);
        p.screenForeshortening = r.flag();
        p.imageWidth = r.in(1.0, 4000.0);
    }
    if (r.flag()) {  // tone-true marks (reference 5.10)
        p.tone.on = true;
        if (r.flag()) p.tone.gamma = r.in(0.0, 3.0);
        if (r.flag()) {
            const int n = r.byte() % 6;
            double I = 0.0, share = 0.0;
            for (int k = 0; k < n; ++k) {
                I = r.flag() ? r.in(0.0, 1.0) : I + r.in(0.0, 0.4);
                share = r.flag() ? r.in(0.0, 1.0) : share + r.in(0.0, 0.4);
                p.tone.curve.push_back({I, share});
            }
        }
    }
    p.in = composite(r, p.in);
    p.out = composite(r, p.out);
    if (r.flag()) p.lightOpacity = r.in(0.0, 1.0);
    if (r.flag()) p.diffuseOpacity = r.in(0.0, 1.0);
    return p;
}

LineStyleParams lineStyle(Reader& r) {
    LineStyleParams p;
    for (int k = 0; k < kLineKinds; ++k) {
        LineKindParams& kind = p.kind(static_cast<LineKind>(k));
        kind.enabled = r.byte() >= 64;
        if (r.flag()) kind.width = adaptive(r, 0.004, -0.01, 0.12);
        if (r.flag()) kind.colour = premultiply(straight(r), r.in(-0.1, 1.1));
    }
    if (r.flag()) p.creaseAngle = r.in(-10.0, 190.0);
    if (r.flag()) p.samples = r.in(0.0, 70.0);
    return p;
}

// The scene a line style's stencil rays see: up to three planes (an object
// each, or two of one object), hit where the ray meets the nearest.
struct Planes {
    int count = 0;
    Vec3 normal[3], point[3];
    int object[3];
    LineHit operator()(const Vec3& origin, const Vec3& direction) const {
        static const int ids[3] = {1, 2, 3};
        LineHit best;
        double nearest = HUGE_VAL;
        for (int i = 0; i < count; ++i) {
            const double dn = direction.x * normal[i].x + direction.y * normal[i].y + direction.z * normal[i].z;
            if (!(std::fabs(dn) > 1e-12)) continue;
            const Vec3 q = point[i] - origin;
            const double t = (q.x * normal[i].x + q.y * normal[i].y + q.z * normal[i].z) / dn;
            if (t > 0.0 && t < nearest) {
                nearest = t;
                best.hit = true;
                best.object = &ids[object[i]];
                best.point = origin + direction * t;
                best.normal = normal[i];
            }
        }
        return best;
    }
    LineHit operator()(const StencilRay& ray) const { return (*this)(ray.origin(), ray.direction()); }  // drawLines'
};

bool finite(const Colour& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}
bool unit(double v) { return v >= 0.0 && v <= 1.0; }
bool unit(const Rgb& c) { return unit(c.r) && unit(c.g) && unit(c.b); }
// A premultiplied colour whose straight colour lies in 0..1: 0 <= rgb <= a <= 1.
bool unitPremultiplied(const Colour& c) {
    return unit(c.a) && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0 && c.r <= c.a && c.g <= c.a && c.b <= c.a;
}
bool modest(double v) { return std::fabs(v) < 1e100; }
// Colours of modest size: sums of a few of them cannot overflow.
bool modestColours(const CompositeParams& c) {
    bool ok = modest(c.colour.r) && modest(c.colour.g) && modest(c.colour.b);
    for (const ColourMapEntry& e : c.colourMap) ok = ok && modest(e.rgb.r) && modest(e.rgb.g) && modest(e.rgb.b);
    return ok;
}
bool unitColours(const CompositeParams& c) {
    if (!unitPremultiplied(c.colour)) return false;
    for (const ColourMapEntry& e : c.colourMap)
        if (!unit(e.rgb) || !unit(e.alpha)) return false;
    return true;
}

std::string bits(const Colour& c) {
    char s[160];
    std::snprintf(s, sizeof s, "(%.17g, %.17g, %.17g, %.17g)", c.r, c.g, c.b, c.a);
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader r(data, size);
    const int count = 1 + r.byte() % 3;  // a stack of 1..3 Q-maps
    std::vector<QMapParams> sets;
    for (int i = 0; i < count; ++i) sets.push_back(params(r));

    Stack stack;
    bool unitInputs = true, modestInputs = true;
    for (const QMapParams& p : sets) {
        const std::vector<Problem> problems = validate(p);
        const double start = cpuSeconds();
        try {
            QMap q(p);
            if (!problems.empty()) fail("QMap accepted a set validate() rejects", problems.front().message);
            if (q.tableBytes() > kMaxTableBytes) fail("tables too large", p.toString());
            const double seconds = cpuSeconds() - start;
            if (seconds > kMaxBuildSeconds) fail("tables too slow to build", p.toString());
            // A copy that is only moved (the parser's `qmap { Pen scale .. }`) is not revalidated.
            if (r.flag()) q.transform(transform(r));
            stack.push_back(q);
        } catch (const InvalidParams& e) {
            if (problems.empty()) fail("QMap rejected a set validate() accepts", e.what());
            if (e.problems().size() != problems.size()) fail("constructor and validate() disagree", e.what());
        } catch (const std::exception& e) {
            fail("unexpected exception", std::string(e.what()) + " for " + p.toString());
        }
        modestInputs = modestInputs && modestColours(p.in) && modestColours(p.out);
        unitInputs = unitInputs && unitColours(p.in) && unitColours(p.out) && unit(p.lightOpacity) &&
                     (!p.diffuseOpacity || unit(*p.diffuseOpacity));
    }

    // A line style: validate() and LineStyle's constructor agree; drawn over a
    // few planes, the colour is finite, deterministic and, for colours in
    // 0..1, stays in 0..1.
    if (r.flag()) {
        const LineStyleParams lp = lineStyle(r);
        const std::vector<Problem> problems = validate(lp);
        try {
            const LineStyle style(lp);
            if (!problems.empty()) fail("LineStyle accepted a style validate() rejects", problems.front().message);
            Planes planes;
            planes.count = 1 + r.byte() % 3;
            for (int i = 0; i < planes.count; ++i) {
                planes.normal[i] = glm::normalize(vec(r, -1.0, 1.0) + Vec3(0.0, 0.0, -1e-3));
                planes.point[i] = vec(r, -2.0, 2.0) + Vec3(0.0, 0.0, 5.0);
                planes.object[i] = r.byte() % 3;
            }
            for (int k = 0; k < 8 && !r.done(); ++k) {
                const Vec3 direction = glm::normalize(Vec3(r.in(-0.3, 0.3), r.in(-0.3, 0.3), 1.0));
                const LineHit centre = planes(Vec3(0.0), direction);
                if (!centre.hit) continue;
                const double depth = glm::length(centre.point);
                const Rgb light = straight(r);
                const double pixel = r.flag() ? r.any() : r.in(1e-4, 0.05), width = r.in(1.0, 4000.0);
                const double mask = r.flag() ? r.in(0.0, 1.0) : 1.0;
                const unsigned kinds = r.flag() ? r.byte() % 8u : kAllLineKinds;  // the kinds said to be near
                const Rgb c = drawLines(style, centre, direction, depth, light, pixel, width, planes, mask, kinds);
                const Rgb again = drawLines(style, centre, direction, depth, light, pixel, width, planes, mask, kinds);
                if (std::memcmp(&c, &again, sizeof c) != 0) fail("drawLines is not deterministic", lp.toString());
                if (std::isfinite(light.r) && std::isfinite(light.g) && std::isfinite(light.b) &&
                    !(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)))
                    fail("drawLines gave a non-finite colour", lp.toString());
                bool unitColours = true;
                for (int j = 0; j < kLineKinds; ++j) unitColours = unitColours && unitPremultiplied(lp.kind(static_cast<LineKind>(j)).colour);
                const double e = 1e-12;
                if (unitColours && unit(light) && unit(mask) &&
                    (c.r < -e || c.g < -e || c.b < -e || c.r > 1.0 + e || c.g > 1.0 + e || c.b > 1.0 + e))
                    fail("drawLines left 0..1", lp.toString() + " light " + bits(Colour{light.r, light.g, light.b, 1.0}) + " gave " +
                                                    bits(Colour{c.r, c.g, c.b, 1.0}));
            }
        } catch (const std::invalid_argument& e) {
            if (problems.empty()) fail("LineStyle rejected a style validate() accepts", e.what());
        }
    }

    // Shade points until the bytes run out (at least one, at most 64).
    for (int k = 0; k < 64; ++k) {
        ShadeInput in;
        in.position = r.flag() ? Vec3(r.any(), r.any(), r.any()) : vec(r, -1e3, 1e3);
        in.normal = r.flag() ? Vec3(r.any(), r.any(), r.any()) : vec(r, -1.0, 1.0);
        const bool wild = r.byte() < 16;  // light beyond 0..1 (bright, negative, huge)
        in.light = wild ? Rgb{r.in(-10.0, 1e6), r.in(-10.0, 1e6), r.in(-10.0, 1e6)} : straight(r);
        in.diffuse = straight(r);
        in.diffuseOpacity = r.in(0.0, 1.0);
        if (r.flag()) {  // a pixel footprint and ray direction (filtered marks), any values
            in.direction = r.flag() ? Vec3(r.any(), r.any(), r.any()) : vec(r, -1.0, 1.0);
            in.footprint = r.flag() ? r.any() : r.in(0.0, 0.1);
            if (r.flag()) in.pixelFootprint = r.flag() ? r.any() : in.footprint * r.in(1.0, 4.0);  // a supersample's pixel
        }
        const bool finiteIn = std::isfinite(in.light.r) && std::isfinite(in.light.g) &&
                              std::isfinite(in.light.b) && std::isfinite(in.diffuse.r) &&
                              std::isfinite(in.diffuse.g) && std::isfinite(in.diffuse.b) &&
                              unit(in.diffuseOpacity);
        const bool bounded = finiteIn && modestInputs && std::fabs(in.light.r) < 1e100 && std::fabs(in.light.g) < 1e100 &&
                             std::fabs(in.light.b) < 1e100;
        const Colour c = stack.shade(in);
        const Colour again = stack.shade(in);
        if (std::memcmp(&c, &again, sizeof c) != 0) fail("shade is not deterministic", bits(c) + " vs " + bits(again));
        if (bounded && !finite(c)) fail("non-finite colour", bits(c) + " for " + stack.toString());
        if (bounded && !(c.a >= -1e-12 && c.a <= 1.0 + 1e-12)) fail("opacity outside 0..1", bits(c));
        if (unitInputs && unit(in.light) && unit(in.diffuse) && unit(in.diffuseOpacity)) {
            const double e = 1e-12;
            if (c.r < -e || c.g < -e || c.b < -e || c.r > c.a + e || c.g > c.a + e || c.b > c.a + e)
                fail("premultiplied colour outside 0..alpha", bits(c) + " for " + stack.toString());
        }
        const double I = intensity(in.light);
        for (std::size_t m = 0; m < stack.size(); ++m) {
            Vec3 images[QMap::kMaxImages], normals[QMap::kMaxImages];
            const QMap& q = stack[m];
            const int n = q.fracture(q.squiggle(q.toQMapSpace(in.position), I), q.normalToQMapSpace(in.normal),
                                     images, normals);
            if (n < 0 || n > QMap::kMaxImages) fail("fracture image count out of range", std::to_string(n));
            (void)q.inside(in.position, in.normal, I);
            const double P = q.coverage(in, I);  // filtered: a fraction; else 0 or 1
            if (!(P >= 0.0 && P <= 1.0)) fail("coverage outside 0..1", bits(Colour{P, P, P, P}) + " for " + q.params().toString());
        }
        if (r.done()) break;
    }
    return 0;
}
