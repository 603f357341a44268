// What a scene writes in one qmap block: the parameters of M, R, N, G and K,
// each with its default and allowed range (docs/qmap-reference.md);
// validate() (qmap/validate.h) reports every value outside them.
#pragma once

#include <qmap/colour.h>
#include <qmap/pattern.h>
#include <qmap/transform.h>
#include <qmap/vec.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace qmap {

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
    // theta adapted to I (Eq. 8 form): theta * angleBase^k, k the band of I
    // over angleBands bands; every band's angle in 0..180. One table per band
    // (shared between equal angles): angleBands whole, 0..kMaxAngleBands, and
    // angleBands * samples^3 <= 64^3 (validate.h).
    double angleBase = 1.0;   // > 0
    double angleBands = 0.0;  // whole, 0..16
};

// The part of M that adapts to I (docs/qmap-reference.md, section 5.1.1).
// In band k of scaleBands the Q-map space is scaled by scaleBase^k (per
// component), and in band k' of rotateBands rotated by k' * rotateBase
// (degrees, about x, then y, then z): the texture transform
//   A = scale scaleBase^k, then rotate k' * rotateBase,
// applied first, before the block's own transform items (and so before every
// texture and object transform): objectFromQMap_I = A followedBy
// objectFromQMap, y = A^-1 M p. Band k = 0 (the darkest, and bands = 0) is
// the fixed frame itself.
struct FrameAdaptation {
    Vec3 scaleBase{1.0, 1.0, 1.0};   // > 0 per component
    double scaleBands = 0.0;         // whole >= 0
    Vec3 rotateBase{0.0, 0.0, 0.0};  // degrees per band, finite
    double rotateBands = 0.0;        // whole >= 0
    bool scales() const { return scaleBands >= 2.0 && scaleBase != Vec3(1.0); }
    bool rotates() const { return rotateBands >= 2.0 && rotateBase != Vec3(0.0); }
    bool adapts() const { return scales() || rotates(); }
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
    // Operators per intensity band, darkest first (the band of I is
    // min(floor(n I), n - 1), as for marks): {O_1, O_2} each, at most
    // kMaxMarks pairs. Empty: operator1, operator2 at every intensity.
    std::vector<std::array<double, 2>> operatorBands;
};

// One binary texture of a qmap block (section 15 of the reference):
// `pattern { granite ... threshold 0.5 threshold_base 0.8 threshold_bands 4 }`,
// in where the pattern's value v(x) < t(I). It takes the place of a slab set
// in the mark expression (Eq. 14): the slots after the block's slab sets, in
// the order the patterns are written.
struct PatternParams {
    std::shared_ptr<const PatternEvaluator> pattern;  // required
    // t(I) = threshold * threshold_base^k, k the band of I (Eq. 8, as gap):
    // threshold in 0..1, threshold_base > 0, threshold_bands whole >= 0.
    Adaptive threshold{0.5, 1.0, 0.0};
};

// Tone-true marks (`tone`, docs/qmap-reference.md section 5.10), an
// extension: off by default, the paper's literal Eq. 9. On, the marks'
// in-share s at each point is solved so that the composited colour averaged
// over a mark period has the target tone: with the in and out cases' results
// Y'_in and Y'_out (Fig. 12), (1 - s) lum(Y'_out) + s lum(Y'_in) = target,
// target = lum(L)^gamma (linear light, Rec. 709 weights), clamped to what the
// two cases reach. A non-empty `curve` gives the in-share itself as a
// function of I instead: (I, share) pairs, I strictly increasing in 0..1,
// shares in 0..1 and monotone, linear between them and constant beyond the
// ends. The share is reached by a common factor on every set's width of
// I's band (Eq. 9, after Eq. 10), so gap still steps (Eq. 8) and the lines
// still nest.
struct ToneParams {
    bool on = false;
    double gamma = 1.0;                          // > 0
    std::vector<std::array<double, 2>> curve;    // (I, share); at most kMaxToneCurvePoints
};

struct QMapParams {
    // M's inverse: the accumulated POV-Ray-style transform that carries Q-map
    // space to object space. A point p is mapped to y = M p = objectFromQMap^-1 p.
    Transform objectFromQMap;
    FrameAdaptation frameAdaptation;  // off by default: M is fixed

    SquiggleParams squiggle;
    std::optional<FractureParams> fracture;  // absent: N is the identity

    Adaptive gap{1.0, 1.0, 0.0};    // g0 [1], gb [1], gr [0]; g0 > 0
    Adaptive width{0.1, 1.0, 0.0};  // w0 [0.1], wb [1], wr [0]; w0 >= 0
    std::vector<SlabSetParams> slabSets;  // 0..3; empty = the three major planes (z, x, y)
    bool widthAdjust = true;              // Eq. 10 on/off

    std::vector<std::string> marks{"01111111"};  // H, darkest first; 2^S chars of 0/1

    CompositeParams in{Colour{0.0, 0.0, 0.0, 1.0}, {}, 1.0, 1.0, false, false, {}};
    CompositeParams out{Colour{1.0, 1.0, 1.0, 1.0}, {}, 1.0, 1.0, false, false, {}};

    // Anti-aliased marks: when the renderer gives a pixel footprint
    // (ShadeInput::footprint > 0), each slab set's pulse train is box-filtered
    // over the footprint and the marks become a coverage in [0, 1] (see
    // QMap::coverage). Off, or with no footprint: binary marks.
    bool filter = true;

    // Screen-stable marks (`screen_gap`, docs/qmap-reference.md section 5.9):
    // with screenGap > 0 each slab set's gap and width are scaled by 2^o,
    // the octave o chosen from the pixel footprint so that the set's own
    // gap (before Eq. 8's bands) stays near screenGap image widths on screen, and the next finer
    // octave's in-between planes fade in with the footprint (see
    // detail::ScreenOctave). 0: off, the object-space marks. Needs the
    // footprint (QMap::usesFootprint), with filter on or off.
    double screenGap = 0.0;   // 0..1 (a fraction of the image width)
    // `screen_foreshortening` (on by default): the octave follows the
    // footprint the pixel would have if the surface faced the ray (W |G_t|,
    // G_t the gradient of d within the surface), so distance no longer
    // scales the marks but a surface's slant still crowds the lines across
    // it, as in a perspective drawing; where they crowd closer than
    // kScreenCrowdFull pixels they fade to their mean tone (with filter on).
    // Off: the octave follows the footprint's own extent along each set
    // (W |H|), so the lines across a slanted surface keep the spacing too.
    bool screenForeshortening = true;
    // The image's width in pixels, which screenGap is a fraction of; the
    // renderer's parser sets it (a footprint is one pixel across). > 0.
    double imageWidth = 160.0;

    ToneParams tone;  // off: Eq. 9 as written

    // Read from the first Q-map of a stack only (see Stack).
    double lightOpacity = 1.0;                  // 0..1
    std::optional<double> diffuseOpacity;       // 0..1; absent: the pigment's own

    // Binary textures (PatternParams), after the slab sets in Eq. 14's r; at
    // most 3 slab sets and patterns together. A block with patterns and no
    // slab_set has no slab sets (not the default three planes).
    std::vector<PatternParams> patterns;
    // The number of sets of Eq. 14: slab sets (3 when none is given and there
    // is no pattern) plus patterns.
    std::size_t slabSetCount() const { return slabSets.empty() ? (patterns.empty() ? 3 : 0) : slabSets.size(); }
    std::size_t setCount() const { return slabSetCount() + patterns.size(); }

    std::string toString() const;
};

}  // namespace qmap
