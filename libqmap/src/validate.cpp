// The contract's Errors list: every invalid value gives one sentence naming
// the scene keyword, the allowed range and the value got.
#include <qmap/validate.h>

#include <qmap/composite.h>

#include "format.h"
#include "tone.h"

#include <cmath>
#include <limits>

namespace qmap {

namespace {

using detail::number;

enum class Rule { Positive, NonNegative, Bands, Samples, Angle, Unit, Operator, Finite, AngleBands };

Rule ruleOf(Keyword k) {
    switch (k) {
    case Keyword::Gap: case Keyword::GapBase: case Keyword::WidthBase: case Keyword::AmplitudeBase:
    case Keyword::Wavelength: case Keyword::WavelengthBase: case Keyword::NoisePeriod:
    case Keyword::FracturePeriod: case Keyword::ImageWidth: case Keyword::ThresholdBase:
    case Keyword::FractureAngleBase: case Keyword::ToneGamma:
        return Rule::Positive;
    case Keyword::Width: case Keyword::Amplitude: return Rule::NonNegative;
    case Keyword::GapBands: case Keyword::WidthBands: case Keyword::AmplitudeBands:
    case Keyword::WavelengthBands: case Keyword::ThresholdBands: case Keyword::ScaleBands:
    case Keyword::RotateBands:
        return Rule::Bands;
    case Keyword::FractureAngleBands: return Rule::AngleBands;
    case Keyword::NoiseSamples: case Keyword::FractureSamples: return Rule::Samples;
    case Keyword::FractureAngle: return Rule::Angle;
    case Keyword::LightOpacity: case Keyword::DiffuseOpacity: case Keyword::ColourMapValue:
    case Keyword::ScreenGap: case Keyword::Threshold:
        return Rule::Unit;
    case Keyword::Operator: return Rule::Operator;
    case Keyword::NoiseRange: case Keyword::Seed: return Rule::Finite;
    }
    return Rule::Finite;
}

Keyword baseOf(Keyword value) {
    switch (value) {
    case Keyword::Width: return Keyword::WidthBase;
    case Keyword::Amplitude: return Keyword::AmplitudeBase;
    case Keyword::Wavelength: return Keyword::WavelengthBase;
    default: return Keyword::GapBase;
    }
}

Keyword bandsOf(Keyword value) {
    switch (value) {
    case Keyword::Width: return Keyword::WidthBands;
    case Keyword::Amplitude: return Keyword::AmplitudeBands;
    case Keyword::Wavelength: return Keyword::WavelengthBands;
    default: return Keyword::GapBands;
    }
}

bool whole(double v) { return std::isfinite(v) && std::floor(v) == v; }

bool allowed(Rule r, double v) {
    switch (r) {
    case Rule::Positive: return std::isfinite(v) && v > 0.0;
    case Rule::NonNegative: return std::isfinite(v) && v >= 0.0;
    case Rule::Bands: return whole(v) && v >= 0.0;
    case Rule::Samples: return whole(v) && v >= 1.0 && v <= 64.0;
    case Rule::Angle: return v >= 0.0 && v <= 180.0;
    case Rule::Unit: return v >= 0.0 && v <= 1.0;
    case Rule::Operator: return whole(v) && v >= 0.0 && v < kOperatorCount;
    case Rule::Finite: return std::isfinite(v);
    case Rule::AngleBands: return whole(v) && v >= 0.0 && v <= kMaxAngleBands;
    }
    return false;
}

// The allowed range as the sentence states it; `finite` says the value got
// was NaN or Inf, for the rules whose plain statement an Inf would satisfy.
std::string range(Rule r, bool finite) {
    const std::string a = finite ? "" : "a finite number ";
    switch (r) {
    case Rule::Positive: return a + "> 0";
    case Rule::NonNegative: return a + ">= 0";
    case Rule::Bands: return "a whole number >= 0";
    case Rule::Samples: return "a whole number in 1..64";
    case Rule::Angle: return "in 0..180";
    case Rule::Unit: return "in 0..1";
    case Rule::Operator: return "a whole number in 0..13";
    case Rule::Finite: return "a finite number";
    case Rule::AngleBands: return "a whole number in 0.." + number(kMaxAngleBands);
    }
    return "valid";
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const Mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

class Collector {
public:
    explicit Collector(std::vector<Problem>& out) : out_(out) {}
    void value(const std::string& where, Keyword k, double v) {
        add(where.empty() ? keywordName(k) : where + "." + keywordName(k), checkValue(k, v));
    }
    void add(const std::string& keyword, std::string message) {
        if (!message.empty()) out_.push_back(Problem{keyword, std::move(message)});
    }
    void adaptive(const std::string& where, const Adaptive& a, Keyword value, Keyword base, Keyword bands) {
        this->value(where, value, a.value);
        this->value(where, base, a.base);
        this->value(where, bands, a.bands);
        adapted(where, a, value);
    }
    // The adapted value in every band (Eq. 8, 9), once its three parts are each allowed.
    void adapted(const std::string& where, const Adaptive& a, Keyword value) {
        const Keyword base = baseOf(value), bands = bandsOf(value);
        if (checkValue(value, a.value).empty() && checkValue(base, a.base).empty() &&
            checkValue(bands, a.bands).empty()) {
            add(where.empty() ? keywordName(base) : where + "." + keywordName(base), checkAdaptive(value, a));
        }
    }
    void noise(const std::string& where, const NoiseBoxParams& n, bool wavelength) {
        value(where, Keyword::NoiseRange, n.lo);
        value(where, Keyword::NoiseRange, n.hi);
        if (std::isfinite(n.lo) && std::isfinite(n.hi)) {
            add(where + ".range", wavelength ? checkWavelengthRange(n.lo, n.hi) : checkRange(n.lo, n.hi));
        }
        value(where, Keyword::NoiseSamples, n.samples);
        value(where, Keyword::NoisePeriod, n.period);
        value(where, Keyword::Seed, n.seed);
    }
    void composite(const std::string& where, const CompositeParams& c) {
        add(where + ".color", checkColour(c.colour));
        if (c.colourMap.size() > kMaxColourMapEntries) {
            add(where + ".color_map", "color_map may hold at most " + std::to_string(kMaxColourMapEntries) +
                                          " entries (got " + std::to_string(c.colourMap.size()) + ")");
        }
        for (std::size_t i = 0; i < c.colourMap.size(); ++i) {
            const ColourMapEntry& e = c.colourMap[i];
            const std::string at = where + ".color_map[" + std::to_string(i) + "]";
            add(at, checkValue(Keyword::ColourMapValue, e.value));
            if (i > 0) add(at, checkColourMapOrder(c.colourMap[i - 1].value, e.value));
            add(at, checkColour(premultiply(e.rgb, e.alpha)));
        }
        value(where, Keyword::Operator, c.operator1);
        value(where, Keyword::Operator, c.operator2);
        if (c.operatorBands.size() > kMaxMarks) {
            add(where + ".operators", "operators { } may hold at most " + std::to_string(kMaxMarks) +
                                          " pairs (got " + std::to_string(c.operatorBands.size()) + ")");
        }
        for (std::size_t k = 0; k < c.operatorBands.size(); ++k) {
            const std::string at = where + ".operators[" + std::to_string(k) + "]";
            add(at, checkValue(Keyword::Operator, c.operatorBands[k][0]));
            add(at, checkValue(Keyword::Operator, c.operatorBands[k][1]));
        }
    }
private:
    std::vector<Problem>& out_;
};

}  // namespace

const char* keywordName(Keyword k) {
    switch (k) {
    case Keyword::Gap: return "gap";
    case Keyword::GapBase: return "gap_base";
    case Keyword::GapBands: return "gap_bands";
    case Keyword::Width: return "width";
    case Keyword::WidthBase: return "width_base";
    case Keyword::WidthBands: return "width_bands";
    case Keyword::Amplitude: return "amplitude";
    case Keyword::AmplitudeBase: return "amplitude_base";
    case Keyword::AmplitudeBands: return "amplitude_bands";
    case Keyword::Wavelength: return "wavelength";
    case Keyword::WavelengthBase: return "wavelength_base";
    case Keyword::WavelengthBands: return "wavelength_bands";
    case Keyword::NoiseSamples: return "samples";
    case Keyword::NoisePeriod: return "period";
    case Keyword::NoiseRange: return "range";
    case Keyword::FractureAngle: return "angle";
    case Keyword::FracturePeriod: return "period";
    case Keyword::FractureSamples: return "samples";
    case Keyword::Seed: return "seed";
    case Keyword::Operator: return "operators";
    case Keyword::LightOpacity: return "light_opacity";
    case Keyword::DiffuseOpacity: return "diffuse_opacity";
    case Keyword::ColourMapValue: return "color_map";
    case Keyword::ScreenGap: return "screen_gap";
    case Keyword::ImageWidth: return "image_width";
    case Keyword::Threshold: return "threshold";
    case Keyword::ThresholdBase: return "threshold_base";
    case Keyword::ThresholdBands: return "threshold_bands";
    case Keyword::ScaleBands: return "scale_bands";
    case Keyword::RotateBands: return "rotate_bands";
    case Keyword::FractureAngleBase: return "angle_base";
    case Keyword::FractureAngleBands: return "angle_bands";
    case Keyword::ToneGamma: return "tone_gamma";
    }
    return "?";
}

std::string checkValue(Keyword k, double v) {
    const Rule r = ruleOf(k);
    if (allowed(r, v)) return "";
    return std::string(keywordName(k)) + " must be " + range(r, std::isfinite(v)) + " (got " + number(v) + ")";
}

// Eq. 8, 9: value * base^(+-k) is monotonic in k, so its extreme is the top
// band k = bands - 1 (k = 0 is the value itself, already checked). It is
// computed exactly as AdaptiveTable computes it. gap and wavelength divide,
// so they must stay > 0; every quantity must stay finite.
std::string checkAdaptive(Keyword value, const Adaptive& a) {
    if (!(a.bands >= 2.0) || !std::isfinite(a.bands)) return "";
    const bool down = value == Keyword::Width;  // Eq. 9: w0 * wb^-k
    const double k = a.bands - 1.0;
    const double top = a.value * std::pow(a.base, down ? -k : k);
    const bool positive = value == Keyword::Gap || value == Keyword::Wavelength;
    if (std::isfinite(top) && (!positive || top > 0.0)) return "";
    const std::string v = keywordName(value), b = keywordName(baseOf(value)), n = keywordName(bandsOf(value));
    const std::string sign = down ? "-" : "";
    return v + " adapted over " + n + " must stay " + (positive ? "a finite number > 0" : "finite") + " (got " + v +
           " * " + b + "^" + sign + "(" + n + " - 1) = " + number(a.value) + " * " + number(a.base) + "^" + sign +
           number(k) + " = " + number(top) + ")";
}

// Eq. 5 divides by lambda Lambda(y): its smallest value, the smallest adapted
// wavelength times the noise range's lo, must leave 1 / (lambda Lambda) finite.
std::string checkSquiggleWavelength(const SquiggleParams& s) {
    const Adaptive& w = s.wavelength;
    const NoiseBoxParams& n = s.wavelengthNoise;
    if (!checkValue(Keyword::Wavelength, w.value).empty() || !checkValue(Keyword::WavelengthBase, w.base).empty() ||
        !checkValue(Keyword::WavelengthBands, w.bands).empty() || !checkWavelengthRange(n.lo, n.hi).empty() ||
        !checkAdaptive(Keyword::Wavelength, w).empty()) {
        return "";  // reported on its own
    }
    const double top = w.bands >= 2.0 ? w.value * std::pow(w.base, w.bands - 1.0) : w.value;
    const double smallest = std::fmin(w.value, top) * n.lo;
    if (smallest >= std::numeric_limits<double>::min()) return "";
    return "wavelength * wavelength_noise range must stay >= " + number(std::numeric_limits<double>::min()) +
           " (got " + number(std::fmin(w.value, top)) + " * " + number(n.lo) + " = " + number(smallest) + ")";
}

std::string checkScaleBase(const Vec3& base) {
    if (finite(base) && base.x > 0.0 && base.y > 0.0 && base.z > 0.0) return "";
    return "scale_base must be > 0 and finite in every component (got " + detail::vec(base) + ")";
}

std::string checkRotateBase(const Vec3& base) {
    if (finite(base)) return "";
    return "rotate_base must be a finite vector (got " + detail::vec(base) + ")";
}

// Band k of scale_bands scales by scale_base^k per component, monotonic in
// k: the top band k = scale_bands - 1 is the extreme (computed as the band
// table computes it, std::pow per component).
std::string checkFrameAdaptation(const FrameAdaptation& f) {
    std::string s;
    if (checkScaleBase(f.scaleBase).empty() && checkValue(Keyword::ScaleBands, f.scaleBands).empty() &&
        f.scaleBands >= 2.0) {
        const double k = f.scaleBands - 1.0;
        const Vec3 top(std::pow(f.scaleBase.x, k), std::pow(f.scaleBase.y, k), std::pow(f.scaleBase.z, k));
        const bool positive = top.x > 0.0 && top.y > 0.0 && top.z > 0.0;  // (no division by a zero below)
        const Vec3 inverse = positive ? Vec3(1.0 / top.x, 1.0 / top.y, 1.0 / top.z) : Vec3(0.0);
        if (!finite(top) || !positive || !finite(inverse)) {
            s = "scale adapted over scale_bands must stay finite and > 0, with a finite inverse (got scale_base^(scale_bands - 1) = " +
                detail::vec(f.scaleBase) + "^" + number(k) + " = " + detail::vec(top) + ")";
        }
    }
    if (s.empty() && checkRotateBase(f.rotateBase).empty() && checkValue(Keyword::RotateBands, f.rotateBands).empty() &&
        f.rotateBands >= 2.0) {
        const double k = f.rotateBands - 1.0;
        if (!finite(f.rotateBase * k)) {
            s = "rotation adapted over rotate_bands must stay finite (got (rotate_bands - 1) * rotate_base = " + number(k) +
                " * " + detail::vec(f.rotateBase) + ")";
        }
    }
    return s;
}

// theta * angle_base^k is monotonic in k: the top band is the extreme.
std::string checkFractureBands(const FractureParams& f) {
    if (!checkValue(Keyword::FractureAngle, f.angle).empty() || !checkValue(Keyword::FractureAngleBase, f.angleBase).empty() ||
        !checkValue(Keyword::FractureAngleBands, f.angleBands).empty() || !checkValue(Keyword::FractureSamples, f.samples).empty()) {
        return "";  // reported on their own
    }
    if (!(f.angleBands >= 2.0)) return "";
    const double k = f.angleBands - 1.0;
    const double top = f.angle * std::pow(f.angleBase, k);
    if (!(top >= 0.0 && top <= 180.0)) {
        return "angle adapted over angle_bands must stay in 0..180 (got angle * angle_base^(angle_bands - 1) = " +
               number(f.angle) + " * " + number(f.angleBase) + "^" + number(k) + " = " + number(top) + ")";
    }
    const double boxes = f.angleBands * f.samples * f.samples * f.samples;
    if (f.angle != 0.0 && f.angleBase != 1.0 && boxes > kMaxFractureBoxes) {
        return "angle_bands * samples^3 must be <= " + number(kMaxFractureBoxes) + " (one table of samples^3 boxes per band; got " +
               number(f.angleBands) + " * " + number(f.samples) + "^3 = " + number(boxes) + ")";
    }
    return "";
}

std::string checkRange(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        return "range must be finite (got <" + number(lo) + ", " + number(hi) + ">)";
    }
    if (lo <= hi) return "";
    return "range must have lo <= hi (got <" + number(lo) + ", " + number(hi) + ">)";
}

std::string checkWavelengthRange(double lo, double hi) {
    std::string s = checkRange(lo, hi);
    if (!s.empty()) return s;
    if (lo > 0.0) return "";
    return "wavelength_noise range must be > 0 (got <" + number(lo) + ", " + number(hi) + ">)";
}

std::string checkColour(const Colour& c) {
    if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) {
        return "color must be finite (got " + c.toString() + ")";
    }
    if (c.a >= 0.0 && c.a <= 1.0) return "";
    return "color opacity (1 - filter - transmit) must be in 0..1 (got " + number(c.a) + ")";
}

std::string checkColourMapOrder(double previous, double value) {
    if (!(value < previous)) return "";
    return "color_map values must be in increasing order (got " + number(value) + " after " +
           number(previous) + ")";
}

std::string checkSlabNormal(const Vec3& n) {
    if (finite(n) && (n.x != 0.0 || n.y != 0.0 || n.z != 0.0)) return "";
    return "slab_set normal must be a non-zero finite vector (got " + detail::vec(n) + ")";
}

std::string checkSlabSetCount(std::size_t count) {
    if (count <= 3) return "";
    return "slab_set may be given at most 3 times (got " + std::to_string(count) + ")";
}

std::string checkSetCount(std::size_t slabSets, std::size_t patterns) {
    if (slabSets + patterns <= 3 || patterns == 0) return "";
    return "slab_set and pattern may be given at most 3 times together (got " + std::to_string(slabSets) +
           " slab sets and " + std::to_string(patterns) + " patterns)";
}

std::string checkMark(const std::string& mark, std::size_t slabSets) {
    const std::size_t length = std::size_t{1} << (slabSets > 3 ? 3 : slabSets);
    bool ok = mark.size() == length;
    for (char c : mark) ok = ok && (c == '0' || c == '1');
    if (ok) return "";
    return "marks entries must be " + std::to_string(length) + " characters 0 or 1 for " +
           std::to_string(slabSets) + " slab sets (got \"" + mark + "\")";
}

std::string checkMarkCharacters(const std::string& mark) {
    if (mark.find_first_not_of("01") == std::string::npos) return "";
    return "marks entries hold only the characters 0 and 1 (got \"" + mark + "\")";
}

std::string checkMarksCount(std::size_t count) {
    if (count >= 1 && count <= kMaxMarks) return "";
    if (count > kMaxMarks) {
        return "marks may hold at most " + std::to_string(kMaxMarks) + " mark expressions (got " +
               std::to_string(count) + ")";
    }
    return "marks must hold at least one mark expression (got 0)";
}

std::vector<Problem> validate(const QMapParams& p) {
    std::vector<Problem> problems;
    Collector c(problems);

    if (!finite(p.objectFromQMap.forward) || !finite(p.objectFromQMap.inverse)) {
        c.add("transform", "transform must be finite and invertible (got " + p.objectFromQMap.toString() + ")");
    }
    // M's adaptive part
    c.add("scale_base", checkScaleBase(p.frameAdaptation.scaleBase));
    c.value("", Keyword::ScaleBands, p.frameAdaptation.scaleBands);
    c.add("rotate_base", checkRotateBase(p.frameAdaptation.rotateBase));
    c.value("", Keyword::RotateBands, p.frameAdaptation.rotateBands);
    c.add("scale_bands", checkFrameAdaptation(p.frameAdaptation));
    // R
    c.adaptive("", p.squiggle.amplitude, Keyword::Amplitude, Keyword::AmplitudeBase, Keyword::AmplitudeBands);
    c.adaptive("", p.squiggle.wavelength, Keyword::Wavelength, Keyword::WavelengthBase, Keyword::WavelengthBands);
    c.noise("amplitude_noise", p.squiggle.amplitudeNoise, false);
    c.noise("wavelength_noise", p.squiggle.wavelengthNoise, true);
    if (p.squiggle.amplitude.value != 0.0) c.add("wavelength", checkSquiggleWavelength(p.squiggle));
    // N
    if (p.fracture) {
        c.value("fracture", Keyword::FractureAngle, p.fracture->angle);
        c.value("fracture", Keyword::FracturePeriod, p.fracture->period);
        c.value("fracture", Keyword::FractureSamples, p.fracture->samples);
        c.value("fracture", Keyword::Seed, p.fracture->seed);
        c.value("fracture", Keyword::FractureAngleBase, p.fracture->angleBase);
        c.value("fracture", Keyword::FractureAngleBands, p.fracture->angleBands);
        c.add("fracture.angle_bands", checkFractureBands(*p.fracture));
    }
    // G
    c.adaptive("", p.gap, Keyword::Gap, Keyword::GapBase, Keyword::GapBands);
    c.adaptive("", p.width, Keyword::Width, Keyword::WidthBase, Keyword::WidthBands);
    c.add("slab_set", checkSlabSetCount(p.slabSets.size()));
    for (std::size_t i = 0; i < p.slabSets.size(); ++i) {
        const SlabSetParams& s = p.slabSets[i];
        const std::string at = "slab_set[" + std::to_string(i) + "]";
        c.add(at + ".normal", checkSlabNormal(s.normal));
        if (!finite(s.origin)) c.add(at + ".origin", "origin must be finite (got " + detail::vec(s.origin) + ")");
        // The set's own gap and width: its overrides over the block's values.
        if (s.gap || s.gapBase || s.gapBands) {
            c.adapted(at, Adaptive{s.gap.value_or(p.gap.value), s.gapBase.value_or(p.gap.base),
                                   s.gapBands.value_or(p.gap.bands)}, Keyword::Gap);
        }
        if (s.width || s.widthBase || s.widthBands) {
            c.adapted(at, Adaptive{s.width.value_or(p.width.value), s.widthBase.value_or(p.width.base),
                                   s.widthBands.value_or(p.width.bands)}, Keyword::Width);
        }
        if (s.gap) c.value(at, Keyword::Gap, *s.gap);
        if (s.gapBase) c.value(at, Keyword::GapBase, *s.gapBase);
        if (s.gapBands) c.value(at, Keyword::GapBands, *s.gapBands);
        if (s.width) c.value(at, Keyword::Width, *s.width);
        if (s.widthBase) c.value(at, Keyword::WidthBase, *s.widthBase);
        if (s.widthBands) c.value(at, Keyword::WidthBands, *s.widthBands);
    }
    // Binary textures: each takes the next slot of Eq. 14 after the slab sets.
    c.add("pattern", checkSetCount(p.slabSets.size(), p.patterns.size()));
    for (std::size_t i = 0; i < p.patterns.size(); ++i) {
        const PatternParams& t = p.patterns[i];
        const std::string at = "pattern[" + std::to_string(i) + "]";
        if (!t.pattern) c.add(at, "pattern must name a pattern (bozo, granite, function { }, ...) before its threshold");
        c.value(at, Keyword::Threshold, t.threshold.value);
        c.value(at, Keyword::ThresholdBase, t.threshold.base);
        c.value(at, Keyword::ThresholdBands, t.threshold.bands);
    }
    const std::size_t sets = p.setCount();
    c.add("marks", checkMarksCount(p.marks.size()));
    for (std::size_t i = 0; i < p.marks.size(); ++i) {
        c.add("marks[" + std::to_string(i) + "]", checkMark(p.marks[i], sets));
    }
    // K
    const std::size_t beforeCases = problems.size();
    c.composite("in", p.in);
    c.composite("out", p.out);
    const bool casesValid = problems.size() == beforeCases;  // (checkToneCases composites them)
    c.value("", Keyword::LightOpacity, p.lightOpacity);
    if (p.diffuseOpacity) c.value("", Keyword::DiffuseOpacity, *p.diffuseOpacity);
    // Screen-stable marks
    c.value("", Keyword::ScreenGap, p.screenGap);
    if (p.screenGap > 0.0) c.value("", Keyword::ImageWidth, p.imageWidth);
    if (p.screenGap > 0.0 && !p.patterns.empty())  // octaves nest slab planes; a pattern has none
        c.add("screen_gap", "screen_gap applies to slab sets only and cannot be used with a pattern");
    // Tone-true marks
    c.value("", Keyword::ToneGamma, p.tone.gamma);
    c.add("tone_curve", checkToneCurve(p.tone.curve));
    if (casesValid) c.add("tone", checkToneCases(p.tone, p.in, p.out));
    // The adaptive frame and fracture angle (section 5.1.1) have their own path, which draws slab
    // sets only: it takes no pattern.
    const bool anglesAdapt = p.fracture && p.fracture->angle != 0.0 && p.fracture->angleBands >= 2.0 &&
                             p.fracture->angleBase != 1.0;
    if ((p.frameAdaptation.adapts() || anglesAdapt) && !p.patterns.empty()) {
        const char* what = p.frameAdaptation.adapts() ? "scale_bands and rotate_bands" : "the fracture's angle_bands";
        c.add("pattern", std::string(what) + " cannot be used with a pattern");
    }
    return problems;
}

std::string checkToneCurvePoint(const std::vector<std::array<double, 2>>& curve, std::size_t index) {
    const double I = curve[index][0], share = curve[index][1];
    const std::string point = "tone_curve point " + std::to_string(index + 1) + " [" + number(I) + ", " + number(share) + "]";
    if (index >= kMaxToneCurvePoints)
        return "tone_curve may hold at most " + std::to_string(kMaxToneCurvePoints) + " points (got " + std::to_string(index + 1) + ")";
    if (!(I >= 0.0 && I <= 1.0)) return point + ": I must be in 0..1";
    if (!(share >= 0.0 && share <= 1.0)) return point + ": the share must be in 0..1";
    if (index == 0) return "";
    if (!(I > curve[index - 1][0]))
        return point + ": I must be greater than the previous point's (" + number(curve[index - 1][0]) + ")";
    // monotone: the direction of the first change holds throughout
    double direction = 0.0;
    for (std::size_t i = 1; i < index && direction == 0.0; ++i) direction = curve[i][1] - curve[i - 1][1];
    const double step = share - curve[index - 1][1];
    if ((direction < 0.0 && step > 0.0) || (direction > 0.0 && step < 0.0))
        return point + ": the shares must be monotone (all falling or all rising with I)";
    return "";
}

std::string checkToneCurve(const std::vector<std::array<double, 2>>& curve) {
    for (std::size_t i = 0; i < curve.size(); ++i) {
        std::string problem = checkToneCurvePoint(curve, i);
        if (!problem.empty()) return problem;
    }
    return "";
}

std::string checkToneCases(const ToneParams& tone, const CompositeParams& in, const CompositeParams& out) {
    if (!tone.on || !tone.curve.empty()) return "";
    const CompositeCase a(in), b(out);
    if (!a.constant() || !b.constant()) return "";
    const Colour& x = a.result().y;
    const Colour& y = b.result().y;
    const double lx = detail::luminance(x.r, x.g, x.b), ly = detail::luminance(y.r, y.g, y.b);
    if (std::fabs(lx - ly) > 1e-6) return "";
    return "tone needs in and out of different luminance to carry a tone (both give " + number(lx) + ")";
}

std::string sentences(const std::vector<Problem>& problems) {
    std::string s;
    for (std::size_t i = 0; i < problems.size(); ++i) s += (i ? "; " : "") + problems[i].message;
    return s;
}

InvalidParams::InvalidParams(std::vector<Problem> problems)
    : std::runtime_error("invalid qmap: " + sentences(problems)), problems_(std::move(problems)) {}

}  // namespace qmap
