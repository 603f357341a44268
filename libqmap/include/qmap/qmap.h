// libqmap: Q-mapping (P. Hall, "Nonphotorealistic Rendering by Q-mapping",
// Computer Graphics Forum 18(1), 1999) as a renderer-independent library.
//
// Data path for one shading point, per Q-map of a stack:
//   point -> M (affine, Eq. 1, 4) -> R (squiggle, Eq. 5, 6) -> N (fracture, Eq. 7)
//         -> slabs (Eq. 8-13) -> marks (Eq. 14) -> composite (Eq. 3, Fig. 12)
//
// Everything here is a value type. A QMap is built once from its QMapParams
// (at parse time); its precomputed tables are immutable and shared between
// copies, so copying a QMap (and a Stack) is cheap. Evaluation is const,
// re-entrant, allocation-free and deterministic.
#pragma once

#include <qmap/types.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace qmap {

class LineStyle;  // lines.h

// ---------------------------------------------------------------------------
// Parameters (what a scene writes). Defaults and ranges follow the contract,
// shared/spec/qmap-block.md; validate() reports every value outside them.
// ---------------------------------------------------------------------------

// An intensity-adapted quantity (Eq. 8, 9): value * base^(+-k), where the band
// k = min(floor(bands * I), bands - 1), and k = 0 when bands = 0.
struct Adaptive {
    double value = 1.0;  // g0 / w0 / a / lambda
    double base = 1.0;   // gb / wb: > 0
    double bands = 0.0;  // gr / wr: whole number >= 0
};

// A noise box {[lo, hi], N, D} (Eq. 6): seeded values at the N^3 lattice
// vertices over a cube of edge D, repeated periodically, read by trilinear
// interpolation at N * (y/D - floor(y/D)).
struct NoiseBoxParams {
    double lo = 1.0, hi = 1.0;  // range <lo, hi>: lo <= hi
    double samples = 4.0;       // N: whole, 1..64
    double period = 1.0;        // D: > 0
    double seed = 0.0;          // any finite number; its integer part is used
};

// R (Eq. 5, 6).
struct SquiggleParams {
    Adaptive amplitude{0.0, 1.0, 0.0};   // a: >= 0 (0 = no squiggle)
    Adaptive wavelength{1.0, 1.0, 0.0};  // lambda: > 0
    NoiseBoxParams amplitudeNoise;       // A
    NoiseBoxParams wavelengthNoise;      // Lambda
};

// N (Eq. 7).
struct FractureParams {
    double angle = 0.0;    // theta, degrees: 0..180
    double period = 1.0;   // D_N: > 0
    double samples = 1.0;  // N_N: whole, 1..64
    double seed = 0.0;
};

// One slab set (Eq. 10-13). Unset overrides take the block-level values.
struct SlabSetParams {
    Vec3 normal{0.0, 0.0, 1.0};  // m: non-zero; normalised by the library
    Vec3 origin{0.0, 0.0, 0.0};  // q
    std::optional<double> gap, gapBase, gapBands;
    std::optional<double> width, widthBase, widthBands;
};

// K for one case (in or out), Fig. 12.
struct CompositeParams {
    // Constant colour, or a colour map over I (used when colourMap is non-empty).
    // `colour` is premultiplied like every Colour: premultiply(rgb, 1 - filter - transmit).
    Colour colour{1.0, 1.0, 1.0, 1.0};
    std::vector<ColourMapEntry> colourMap;  // entries sorted by value, values in 0..1
    double operator1 = 1.0;                 // O_1: whole, 0..13 (see Op)
    double operator2 = 1.0;                 // O_2: whole, 0..13
    bool restoreLight = false;              // f_1
    bool restoreDiffuse = false;            // f_2
};

struct QMapParams {
    // M's inverse: the accumulated POV-Ray-style transform that carries Q-map
    // space to object space. A point p is mapped to y = M p = objectFromQmap^-1 p.
    Transform objectFromQmap;

    SquiggleParams squiggle;
    std::optional<FractureParams> fracture;  // absent: N is the identity

    Adaptive gap{1.0, 1.0, 0.0};    // g0 [1], gb [1], gr [0]; g0 > 0
    Adaptive width{0.1, 1.0, 0.0};  // w0 [0.1], wb [1], wr [0]; w0 >= 0
    std::vector<SlabSetParams> slabSets;  // 0..3; empty = the three major planes (z, x, y)
    bool widthAdjust = true;              // Eq. 10 on/off

    std::vector<std::string> marks{"01111111"};  // H, darkest first; 2^S chars of 0/1

    CompositeParams in{Colour{0.0, 0.0, 0.0, 1.0}, {}, 1.0, 1.0, false, false};
    CompositeParams out{Colour{1.0, 1.0, 1.0, 1.0}, {}, 1.0, 1.0, false, false};

    // Anti-aliased marks (issue 10): when the renderer gives a pixel
    // footprint (ShadeInput::footprint > 0), each slab set's pulse train is
    // box-filtered over the footprint and the marks become a coverage in
    // [0, 1] (see QMap::coverage). Off, or with no footprint: binary marks.
    bool filter = true;

    // Read from the first Q-map of a stack only (see Stack).
    double lightOpacity = 1.0;                  // 0..1
    std::optional<double> diffuseOpacity;       // 0..1; absent: the pigment's own

    std::string toString() const;
};

// ---------------------------------------------------------------------------
// Validation. Each check returns "" when the value is allowed, otherwise one
// sentence naming the keyword and the allowed range, e.g.
//   "gap must be > 0 (got -1)"
// (the parser prefixes file and line). Non-finite values (NaN, Inf) are
// reported for every number.
// The parser calls the single-value checks as it reads each keyword (so the
// error names the right line) and validate() at the closing brace.
// ---------------------------------------------------------------------------
// Limits on the tables a Q-map allocates (every one is a validate() error):
//   noise box and fracture samples 1..64 (lattices of N^3 doubles, 2 MB each;
//   fracture tables of N_N^3 3x3 matrices, 18.9 MB), at most kMaxMarks mark
//   expressions, at most kMaxColourMapEntries colour-map entries per case
//   (POV-Ray's own colour_map limit), and 0..3 slab sets. Per-band tables of
//   gap, width, amplitude and wavelength stop at 4096 bands (32 KB each);
//   more bands are computed on the fly. One Q-map's tables thus stay below
//   24 MB (QMap::tableBytes()).
constexpr std::size_t kMaxMarks = 256;
constexpr std::size_t kMaxColourMapEntries = 256;

enum class Keyword {
    Gap, GapBase, GapBands, Width, WidthBase, WidthBands,
    Amplitude, AmplitudeBase, AmplitudeBands,
    Wavelength, WavelengthBase, WavelengthBands,
    NoiseSamples, NoisePeriod, NoiseRange,  // NoiseRange: checks lo <= hi via checkRange
    FractureAngle, FracturePeriod, FractureSamples,
    Seed, Operator, LightOpacity, DiffuseOpacity, ColourMapValue,
};
const char* keywordName(Keyword k);  // the scene keyword, e.g. "gap_base"
std::string checkValue(Keyword k, double v);
// The adapted value (Eq. 8, 9) in the top band, value * base^(+-(bands - 1)),
// for a value, base and bands each allowed: finite, and > 0 for gap and
// wavelength (they divide). `value` names the quantity: Gap, Width,
// Amplitude or Wavelength.
std::string checkAdaptive(Keyword value, const Adaptive& a);
// Eq. 5 divides by lambda Lambda(y): the smallest adapted wavelength times the
// wavelength_noise range's lo must be a normal double (>= DBL_MIN), so that
// 1 / (lambda Lambda) is finite. Checked by validate() when amplitude != 0.
std::string checkSquiggleWavelength(const SquiggleParams& s);
std::string checkRange(double lo, double hi);              // noise box range
std::string checkWavelengthRange(double lo, double hi);    // wavelength_noise range: also lo > 0
std::string checkColour(const Colour& c);                  // finite, opacity in 0..1
std::string checkColourMapOrder(double previous, double value);  // values non-decreasing
std::string checkSlabNormal(const Vec3& n);                // non-zero, finite
std::string checkSlabSetCount(std::size_t count);          // 0..3
std::string checkMark(const std::string& mark, std::size_t slabSets);  // length 2^S, 0/1 only
std::string checkMarksCount(std::size_t count);            // 1..kMaxMarks

// The default mark expression for S slab sets when a scene writes no
// `marks`: cross-hatch, "in where any set is in" ("01", "0111", "01111111").
std::string crossHatchMark(std::size_t slabSets);

struct Problem {
    std::string keyword;  // e.g. "gap", "slab_set.normal", "marks[1]"
    std::string message;  // the full sentence, as the check functions give it
};
std::vector<Problem> validate(const QMapParams& p);

// Thrown by QMap's constructor when validate() reports problems.
class InvalidParams : public std::runtime_error {
public:
    explicit InvalidParams(std::vector<Problem> problems);
    const std::vector<Problem>& problems() const { return problems_; }
private:
    std::vector<Problem> problems_;
};

// ---------------------------------------------------------------------------
// Evaluation
// ---------------------------------------------------------------------------

// What the renderer knows about one shading point.
struct ShadeInput {
    Vec3 position;          // object-space point p (before M)
    Vec3 normal;            // unperturbed geometric normal, same space (any length > 0)
    Rgb light;              // L: the light leaving the point toward the eye (not premultiplied)
    Rgb diffuse;            // D: the top layer's pigment colour (not premultiplied)
    double diffuseOpacity;  // the pigment's own opacity, 1 - filter - transmit
    // The pixel's footprint, for `filter on`: the width of the ray's cone at
    // the point, measured across the ray (same space as position), and the
    // ray's direction (any length > 0). footprint = 0: a point sample.
    Vec3 direction{0.0, 0.0, 0.0};
    double footprint = 0.0;
};

// The point's new colour: premultiplied, alpha = opacity. With alpha = 1 the
// renderer uses rgb directly; with alpha < 1 it composites what lies behind
// (cut-away: result + (1 - alpha) * behind).
using ShadeResult = Colour;

// Implementation detail of QMap (see SlabSets::fold): the slab sets carried
// back to object space through M, for Q-maps without squiggle and fracture
// (and, for the footprint, the gradients G_s of every Q-map).
struct FoldedSlabs {
    double gx[3] = {}, gy[3] = {}, gz[3] = {}, k[3] = {};
    double nx[3] = {}, ny[3] = {}, nz[3] = {};
    double gLength[3] = {};  // |G_s| (+Inf outside 1e-50..1e50), for the footprint's quick exit
    Mat3 Q{1.0};
};

class QMap {
public:
    explicit QMap(const QMapParams& params);  // throws InvalidParams

    const QMapParams& params() const { return params_; }

    // Composes an object/texture transform onto this Q-map's frame:
    // objectFromQmap <- t * objectFromQmap (POV-Ray's Compose_Transforms order).
    void transform(const Transform& t);

    // Steps of the data path, exposed for tests and other renderers.
    // I is the intensity in [0,1] (Eq. 8, 9 use it for adaptation).
    Vec3 toQmapSpace(const Vec3& p) const;          // Eq. 1: y = M p
    Vec3 normalToQmapSpace(const Vec3& n) const;    // Eq. 4: inverse transpose, normalised
    Vec3 squiggle(const Vec3& y, double I) const;   // Eq. 5
    // Eq. 7: writes up to kMaxImages images of z (and of its normal, unless
    // normals is null) and returns how many; both arrays need kMaxImages room.
    static constexpr int kMaxImages = 27;
    int fracture(const Vec3& z, const Vec3& n, Vec3* images, Vec3* normals) const;
    // Eq. 10-14: mark status of one Q-map-space point with its unit normal.
    bool markAt(const Vec3& x, const Vec3& n, double I) const;
    // The whole of G for an object-space point: true when any image is in.
    bool inside(const Vec3& p, const Vec3& n, double I) const;
    // G averaged over a pixel footprint (filter on): the fraction P in [0, 1]
    // of the footprint that is in. Each set's slab train (Eq. 11-13) is box-
    // filtered over the footprint's extent along the set's normal, and
    //   P = sum_r b_r prod_s (c_s or 1 - c_s)     (Eq. 14, sets independent),
    // images of the fracture combine as 1 - prod_i (1 - P_i). With filter
    // off, or footprint <= 0, it is exactly inside(): 0 or 1.
    double coverage(const ShadeInput& in, double I) const;
    // True when this Q-map's result can depend on a footprint (filter on, and
    // its in and out cases differ): the renderer need only trace ray cones then.
    bool usesFootprint() const;

    // Memory held by the shared tables, in bytes (for reports).
    std::size_t tableBytes() const;

    struct Tables;  // precomputed, immutable (implementation detail)
private:
    QMapParams params_;
    Mat4 qmapFromObject_{1.0};   // cached inverse of params_.objectFromQmap
    Mat3 normalToQmap_{1.0};     // cached transpose of its linear part
    // The slab sets through M (SlabSets::fold). Each set's d (Eq. 13) as a
    // function of the object-space point has gradient G_s = M^T m_s (gx, gy,
    // gz); with a footprint it gives the extent along m_s, for every Q-map.
    FoldedSlabs folded_;
    void cacheFrame();
    std::shared_ptr<const Tables> tables_;
    friend class Stack;
};

// Intensity used by every adaptation: I = clamp(max(r, g, b), 0, 1).
inline double intensity(const Rgb& light) {
    const double gb = light.g < light.b ? light.b : light.g;  // std::max(r, std::max(g, b))
    const double m = light.r < gb ? gb : light.r;
    return m > 0.0 ? (m < 1.0 ? m : 1.0) : 0.0;  // clamp to [0, 1]; NaN -> 0
}

// A stack of Q-maps applied in order (Fig. 12). light/diffuse opacity come
// from the first Q-map. An empty stack returns L with opacity 1. With a
// coverage P strictly between 0 and 1 (filter on), a Q-map hands on
// P (X', Y')_in + (1 - P) (X', Y')_out.
class Stack {
public:
    Stack() = default;
    explicit Stack(std::vector<QMap> maps) : maps_(std::move(maps)) {}

    void push_back(const QMap& m) { maps_.push_back(m); }
    std::size_t size() const { return maps_.size(); }
    bool empty() const { return maps_.empty(); }
    const QMap& operator[](std::size_t i) const { return maps_[i]; }
    QMap& operator[](std::size_t i) { return maps_[i]; }

    void transform(const Transform& t);  // every Q-map's frame
    bool usesFootprint() const;          // any Q-map's does, or there is a line style

    // The finish's line style (lines.h), or null; shared and immutable.
    void setLines(std::shared_ptr<const LineStyle> lines) { lines_ = std::move(lines); }
    const LineStyle* lines() const { return lines_.get(); }

    ShadeResult shade(const ShadeInput& in) const;

    std::string toString() const;
private:
    std::vector<QMap> maps_;
    std::shared_ptr<const LineStyle> lines_;
};

}  // namespace qmap
