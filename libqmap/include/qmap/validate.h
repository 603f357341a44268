// The contract's Errors: every value a scene may write, checked one at a
// time (as a parser reads it) or as a whole block (validate).
#pragma once

#include <qmap/colour.h>
#include <qmap/params.h>
#include <qmap/vec.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace qmap {

// Each check returns "" when the value is allowed, otherwise one sentence
// naming the keyword and the allowed range, e.g.
//   "gap must be > 0 (got -1)"
// (a parser prefixes file and line). Non-finite values (NaN, Inf) are
// reported for every number. BlockReader (qmap/reader.h) calls the
// single-value checks as each keyword is read, and QMap's constructor calls
// validate() on the whole block.
//
// Limits on the tables a Q-map allocates (every one is a validate() error):
//   noise box and fracture samples 1..64 (lattices of N^3 doubles, 2 MB each;
//   fracture tables of N_N^3 3x3 matrices, 18.9 MB), at most kMaxMarks mark
//   expressions, at most kMaxColourMapEntries colour-map entries per case
//   (POV-Ray's own colour_map limit), and 0..3 slab sets. Per-band tables of
//   gap, width, amplitude and wavelength stop at 4096 bands (32 KB each);
//   more bands are computed on the fly. One Q-map's tables thus stay below
//   24 MB (QMap::tableBytes()).
// A fracture whose angle adapts to I holds one table per band (equal angles
// share one): at most kMaxAngleBands bands, and angle_bands * samples^3 at
// most kMaxFractureBoxes, so all its tables together hold no more boxes than
// one 64^3 table (18.9 MB; candidate bytes only below 11^3 boxes per band,
// at most 16 x 64 KB). The adaptive frame (FrameAdaptation) holds no table.
constexpr std::size_t kMaxMarks = 256;
constexpr std::size_t kMaxColourMapEntries = 256;
constexpr double kMaxAngleBands = 16.0;
constexpr double kMaxFractureBoxes = 64.0 * 64.0 * 64.0;
constexpr std::size_t kMaxToneCurvePoints = 256;

enum class Keyword {
    Gap, GapBase, GapBands, Width, WidthBase, WidthBands,
    Amplitude, AmplitudeBase, AmplitudeBands,
    Wavelength, WavelengthBase, WavelengthBands,
    NoiseSamples, NoisePeriod, NoiseRange,  // NoiseRange: checks lo <= hi via checkRange
    FractureAngle, FracturePeriod, FractureSamples,
    Seed, Operator, LightOpacity, DiffuseOpacity, ColourMapValue,
    ScreenGap, ImageWidth,  // screen_gap (0..1) and the image width it is relative to (> 0)
    Threshold, ThresholdBase, ThresholdBands,  // pattern { } (binary textures)
    ScaleBands, RotateBands,                    // the adaptive frame (FrameAdaptation)
    FractureAngleBase, FractureAngleBands,      // the fracture's adaptive angle
    ToneGamma,                                  // tone_gamma (> 0)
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
// The adaptive frame: scale_base > 0 and finite in every component,
// rotate_base finite; and, with both allowed, scale_base^(scale_bands - 1)
// finite and > 0 with a finite reciprocal in every component, and
// (rotate_bands - 1) * rotate_base finite.
std::string checkScaleBase(const Vec3& base);
std::string checkRotateBase(const Vec3& base);
std::string checkFrameAdaptation(const FrameAdaptation& f);
// The fracture's adaptive angle: every band's angle, angle * angle_base^k,
// in 0..180, and angle_bands * samples^3 <= kMaxFractureBoxes (each part
// allowed on its own first).
std::string checkFractureBands(const FractureParams& f);
std::string checkRange(double lo, double hi);              // noise box range
std::string checkWavelengthRange(double lo, double hi);    // wavelength_noise range: also lo > 0
std::string checkColour(const Colour& c);                  // finite, opacity in 0..1
std::string checkColourMapOrder(double previous, double value);  // values non-decreasing
std::string checkSlabNormal(const Vec3& n);                // non-zero, finite
std::string checkSlabSetCount(std::size_t count);          // 0..3
std::string checkSetCount(std::size_t slabSets, std::size_t patterns);  // slab sets + patterns: 0..3
std::string checkMark(const std::string& mark, std::size_t slabSets);  // length 2^S, 0/1 only
std::string checkMarkCharacters(const std::string& mark);  // 0/1 only, whatever the length
std::string checkMarksCount(std::size_t count);            // 1..kMaxMarks
// tone_curve: point `index` (I, share) after the points before it: I and
// share in 0..1, I strictly increasing, the shares monotone (all
// non-increasing or all non-decreasing), at most kMaxToneCurvePoints.
std::string checkToneCurvePoint(const std::vector<std::array<double, 2>>& curve, std::size_t index);
std::string checkToneCurve(const std::vector<std::array<double, 2>>& curve);  // every point, and not empty
// tone on with in and out that are constant (they read neither L, D nor the
// previous Q-map) and of the same luminance: no share can carry a tone. The
// two cases' own values must be allowed (validate() checks them first).
std::string checkToneCases(const ToneParams& tone, const CompositeParams& in, const CompositeParams& out);

struct Problem {
    std::string keyword;  // e.g. "gap", "slab_set.normal", "marks[1]"
    std::string message;  // the full sentence, as the check functions give it
};
std::vector<Problem> validate(const QMapParams& p);

// The problems as one message: their sentences joined by "; ", in order.
std::string sentences(const std::vector<Problem>& problems);

// Thrown by QMap's constructor when validate() reports problems; what() is
// "invalid qmap: " followed by sentences(problems()).
class InvalidParams : public std::runtime_error {
public:
    explicit InvalidParams(std::vector<Problem> problems);
    const std::vector<Problem>& problems() const { return problems_; }
private:
    std::vector<Problem> problems_;
};

}  // namespace qmap
