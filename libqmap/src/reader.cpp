// The qmap block's grammar and the contract's rules for what a scene writes.
#include <qmap/reader.h>

#include "item_table.h"

#include <qmap/marks.h>
#include <qmap/validate.h>


namespace qmap {

namespace {

// A row: its section, keyword, kind, the check of a Number (Gap by default)
// and the section a Nested item opens (item_table.h).
using Entry = detail::ItemRow<Section, Keyword, Section>;

constexpr ItemKind N = ItemKind::Number;

// Every item of every section (docs/qmap-reference.md, section 2).
const Entry kItems[] = {
    {Section::Block, "gap", N, Keyword::Gap},
    {Section::Block, "gap_base", N, Keyword::GapBase},
    {Section::Block, "gap_bands", N, Keyword::GapBands},
    {Section::Block, "width", N, Keyword::Width},
    {Section::Block, "width_base", N, Keyword::WidthBase},
    {Section::Block, "width_bands", N, Keyword::WidthBands},
    {Section::Block, "light_opacity", N, Keyword::LightOpacity},
    {Section::Block, "diffuse_opacity", N, Keyword::DiffuseOpacity},
    {Section::Block, "screen_gap", N, Keyword::ScreenGap},
    {Section::Block, "scale_base", ItemKind::Vector},
    {Section::Block, "scale_bands", N, Keyword::ScaleBands},
    {Section::Block, "rotate_base", ItemKind::Vector},
    {Section::Block, "rotate_bands", N, Keyword::RotateBands},
    {Section::Block, "width_adjust", ItemKind::Flag},
    {Section::Block, "filter", ItemKind::Flag},
    {Section::Block, "screen_foreshortening", ItemKind::Flag},
    {Section::Block, "tone", ItemKind::Flag},
    {Section::Block, "tone_gamma", N, Keyword::ToneGamma},
    {Section::Block, "tone_curve", ItemKind::Curve},
    {Section::Block, "squiggle", ItemKind::Nested, Keyword::Gap, Section::Squiggle},
    {Section::Block, "fracture", ItemKind::Nested, Keyword::Gap, Section::Fracture},
    {Section::Block, "slab_set", ItemKind::Nested, Keyword::Gap, Section::SlabSet},
    {Section::Block, "marks", ItemKind::Nested, Keyword::Gap, Section::Marks},
    {Section::Block, "in", ItemKind::Nested, Keyword::Gap, Section::In},
    {Section::Block, "out", ItemKind::Nested, Keyword::Gap, Section::Out},
    {Section::Block, "pattern", ItemKind::Nested, Keyword::Gap, Section::Pattern},

    {Section::Squiggle, "amplitude", N, Keyword::Amplitude},
    {Section::Squiggle, "amplitude_base", N, Keyword::AmplitudeBase},
    {Section::Squiggle, "amplitude_bands", N, Keyword::AmplitudeBands},
    {Section::Squiggle, "wavelength", N, Keyword::Wavelength},
    {Section::Squiggle, "wavelength_base", N, Keyword::WavelengthBase},
    {Section::Squiggle, "wavelength_bands", N, Keyword::WavelengthBands},
    {Section::Squiggle, "amplitude_noise", ItemKind::Nested, Keyword::Gap, Section::AmplitudeNoise},
    {Section::Squiggle, "wavelength_noise", ItemKind::Nested, Keyword::Gap, Section::WavelengthNoise},

    {Section::AmplitudeNoise, "range", ItemKind::Range},
    {Section::AmplitudeNoise, "samples", N, Keyword::NoiseSamples},
    {Section::AmplitudeNoise, "period", N, Keyword::NoisePeriod},
    {Section::AmplitudeNoise, "seed", N, Keyword::Seed},
    {Section::WavelengthNoise, "range", ItemKind::Range},
    {Section::WavelengthNoise, "samples", N, Keyword::NoiseSamples},
    {Section::WavelengthNoise, "period", N, Keyword::NoisePeriod},
    {Section::WavelengthNoise, "seed", N, Keyword::Seed},

    {Section::Fracture, "angle", N, Keyword::FractureAngle},
    {Section::Fracture, "period", N, Keyword::FracturePeriod},
    {Section::Fracture, "samples", N, Keyword::FractureSamples},
    {Section::Fracture, "seed", N, Keyword::Seed},
    {Section::Fracture, "angle_base", N, Keyword::FractureAngleBase},
    {Section::Fracture, "angle_bands", N, Keyword::FractureAngleBands},

    {Section::SlabSet, "normal", ItemKind::Vector},
    {Section::SlabSet, "origin", ItemKind::Vector},
    {Section::SlabSet, "gap", N, Keyword::Gap},
    {Section::SlabSet, "gap_base", N, Keyword::GapBase},
    {Section::SlabSet, "gap_bands", N, Keyword::GapBands},
    {Section::SlabSet, "width", N, Keyword::Width},
    {Section::SlabSet, "width_base", N, Keyword::WidthBase},
    {Section::SlabSet, "width_bands", N, Keyword::WidthBands},

    {Section::Pattern, "threshold", N, Keyword::Threshold},
    {Section::Pattern, "threshold_base", N, Keyword::ThresholdBase},
    {Section::Pattern, "threshold_bands", N, Keyword::ThresholdBands},

    {Section::In, "operators", ItemKind::Operators},
    {Section::In, "restore_light", ItemKind::Flag},
    {Section::In, "restore_diffuse", ItemKind::Flag},
    {Section::In, "color_map", ItemKind::ColourMap},
    {Section::In, "colour_map", ItemKind::ColourMap},
    {Section::Out, "operators", ItemKind::Operators},
    {Section::Out, "restore_light", ItemKind::Flag},
    {Section::Out, "restore_diffuse", ItemKind::Flag},
    {Section::Out, "color_map", ItemKind::ColourMap},
    {Section::Out, "colour_map", ItemKind::ColourMap},
};

const Entry* find(Section section, std::string_view keyword) {
    return detail::findItem(kItems, section, keyword, [](Section a, Section b) { return a == b; });
}

// The part of an adapted quantity (Eq. 8, 9) that `k` names.
double& part(Adaptive& a, Keyword k) {
    switch (k) {
    case Keyword::GapBase: case Keyword::WidthBase: case Keyword::AmplitudeBase: case Keyword::WavelengthBase:
        return a.base;
    case Keyword::GapBands: case Keyword::WidthBands: case Keyword::AmplitudeBands: case Keyword::WavelengthBands:
        return a.bands;
    default: return a.value;
    }
}

bool isGap(Keyword k) { return k == Keyword::Gap || k == Keyword::GapBase || k == Keyword::GapBands; }
bool isAmplitude(Keyword k) {
    return k == Keyword::Amplitude || k == Keyword::AmplitudeBase || k == Keyword::AmplitudeBands;
}

// A slab set's own override of the block's gap or width.
std::optional<double>& override(SlabSetParams& s, Keyword k) {
    switch (k) {
    case Keyword::Gap: return s.gap;
    case Keyword::GapBase: return s.gapBase;
    case Keyword::GapBands: return s.gapBands;
    case Keyword::Width: return s.width;
    case Keyword::WidthBase: return s.widthBase;
    default: return s.widthBands;
    }
}

const char* sectionName(Section section) {
    switch (section) {
    case Section::Block: return "qmap";
    case Section::Squiggle: return "squiggle";
    case Section::AmplitudeNoise: return "amplitude_noise";
    case Section::WavelengthNoise: return "wavelength_noise";
    case Section::Fracture: return "fracture";
    case Section::SlabSet: return "slab_set";
    case Section::Marks: return "marks";
    case Section::In: return "in";
    case Section::Out: return "out";
    case Section::Pattern: return "pattern";
    }
    return "?";
}

std::string notAnItem(Section section, std::string_view keyword) {
    return std::string(keyword) + " is not an item of " + sectionName(section);
}

}  // namespace

std::string BlockReader::unknownItem(Section section, std::string_view word) {
    std::vector<std::string> items = detail::itemsOf(kItems, section, [](Section a, Section b) { return a == b; });
    if (section == Section::Block)
        for (const char* t : {"translate", "rotate", "scale", "matrix", "transform"}) items.push_back(t);
    if (takesColour(section)) items.insert(items.begin(), "color");
    if (section == Section::Marks)
        return "'" + std::string(word) + "' is not an item of marks: it holds mark strings, such as \"01111111\"";
    return detail::unknownItem(word, sectionName(section), items);
}

BlockReader::BlockReader(const QMap& base) : params_(base.params()), base_(base) {}

Item BlockReader::item(Section section, std::string_view keyword) {
    const Entry* e = find(section, keyword);
    return e ? Item{e->kind, e->nested} : Item{};
}

SlabSetParams& BlockReader::slabSet() {
    if (params_.slabSets.empty()) params_.slabSets.emplace_back();  // an item before any slab_set { }
    return params_.slabSets.back();
}

CompositeParams& BlockReader::composite(Section section) {
    return section == Section::In ? params_.in : params_.out;
}

NoiseBoxParams& BlockReader::noise(Section section) {
    return section == Section::WavelengthNoise ? params_.squiggle.wavelengthNoise : params_.squiggle.amplitudeNoise;
}

std::string BlockReader::number(Section section, std::string_view keyword, double value) {
    const Entry* e = find(section, keyword);
    if (!e || e->kind != ItemKind::Number) return notAnItem(section, keyword);
    modified_ = true;
    const Keyword k = e->number;
    switch (section) {
    case Section::Block:
        if (k == Keyword::LightOpacity) params_.lightOpacity = value;
        else if (k == Keyword::DiffuseOpacity) params_.diffuseOpacity = value;
        else if (k == Keyword::ScreenGap) params_.screenGap = value;
        else if (k == Keyword::ScaleBands) params_.frameAdaptation.scaleBands = value;
        else if (k == Keyword::RotateBands) params_.frameAdaptation.rotateBands = value;
        else if (k == Keyword::ToneGamma) params_.tone.gamma = value, params_.tone.on = true;  // a target: tone on
        else part(isGap(k) ? params_.gap : params_.width, k) = value;
        break;
    case Section::SlabSet: override(slabSet(), k) = value; break;
    case Section::Pattern: {
        if (params_.patterns.empty()) params_.patterns.emplace_back();
        Adaptive& t = params_.patterns.back().threshold;
        (k == Keyword::ThresholdBase ? t.base : k == Keyword::ThresholdBands ? t.bands : t.value) = value;
        break;
    }
    case Section::Squiggle:
        part(isAmplitude(k) ? params_.squiggle.amplitude : params_.squiggle.wavelength, k) = value;
        break;
    case Section::AmplitudeNoise:
    case Section::WavelengthNoise: {
        NoiseBoxParams& n = noise(section);
        (k == Keyword::NoiseSamples ? n.samples : k == Keyword::NoisePeriod ? n.period : n.seed) = value;
        break;
    }
    case Section::Fracture: {
        FractureParams& f = params_.fracture ? *params_.fracture : params_.fracture.emplace();
        (k == Keyword::FractureAngle ? f.angle
         : k == Keyword::FracturePeriod ? f.period
         : k == Keyword::FractureSamples ? f.samples
         : k == Keyword::FractureAngleBase ? f.angleBase
         : k == Keyword::FractureAngleBands ? f.angleBands
                                          : f.seed) = value;
        break;
    }
    default: break;
    }
    return checkValue(k, value);
}

void BlockReader::flag(Section section, std::string_view keyword, bool on) {
    modified_ = true;
    if (keyword == "width_adjust") params_.widthAdjust = on;
    else if (keyword == "filter") params_.filter = on;
    else if (keyword == "screen_foreshortening") params_.screenForeshortening = on;
    else if (keyword == "tone") params_.tone.on = on;
    else if (takesColour(section) && keyword == "restore_light") composite(section).restoreLight = on;
    else if (takesColour(section) && keyword == "restore_diffuse") composite(section).restoreDiffuse = on;
}

std::string BlockReader::vector(Section section, std::string_view keyword, const Vec3& value) {
    if (section == Section::Block && (keyword == "scale_base" || keyword == "rotate_base")) {
        modified_ = true;
        if (keyword == "scale_base") {
            params_.frameAdaptation.scaleBase = value;
            return checkScaleBase(value);
        }
        params_.frameAdaptation.rotateBase = value;
        return checkRotateBase(value);
    }
    if (section != Section::SlabSet || (keyword != "normal" && keyword != "origin")) return notAnItem(section, keyword);
    modified_ = true;
    if (keyword == "origin") {
        slabSet().origin = value;  // validate() checks that it is finite
        return "";
    }
    slabSet().normal = value;
    return checkSlabNormal(value);
}

std::string BlockReader::range(Section section, double lo, double hi) {
    modified_ = true;
    NoiseBoxParams& n = noise(section);
    n.lo = lo;
    n.hi = hi;
    return checkRange(lo, hi);
}

std::string BlockReader::operators(Section section, double first, double second) {
    modified_ = true;
    CompositeParams& c = composite(section);
    c.operator1 = first;
    c.operator2 = second;
    c.operatorBands.clear();
    const std::string problem = checkValue(Keyword::Operator, first);
    return problem.empty() ? checkValue(Keyword::Operator, second) : problem;
}

void BlockReader::clearOperatorBands(Section section) {
    modified_ = true;
    composite(section).operatorBands.clear();
}

std::string BlockReader::operatorBand(Section section, double first, double second) {
    std::vector<std::array<double, 2>>& bands = composite(section).operatorBands;
    bands.push_back({first, second});
    if (bands.size() > kMaxMarks) {
        return "operators { } may hold at most " + std::to_string(kMaxMarks) + " pairs (got " +
               std::to_string(bands.size()) + ")";
    }
    const std::string problem = checkValue(Keyword::Operator, first);
    return problem.empty() ? checkValue(Keyword::Operator, second) : problem;
}

std::string BlockReader::colour(Section section, const Rgb& rgb, double filter, double transmit) {
    modified_ = true;
    CompositeParams& c = composite(section);
    c.colour = premultiply(rgb, opacityOf(filter, transmit));
    c.colourMap.clear();
    return checkColour(c.colour);
}

void BlockReader::clearColourMap(Section section) {
    modified_ = true;
    composite(section).colourMap.clear();
}

std::string BlockReader::colourMapEntry(Section section, double value, const Rgb& rgb, double filter,
                                        double transmit) {
    std::vector<ColourMapEntry>& map = composite(section).colourMap;
    const ColourMapEntry e = ColourMapEntry::fromFilterTransmit(value, rgb, filter, transmit);
    std::string problem = checkValue(Keyword::ColourMapValue, value);
    if (problem.empty() && !map.empty()) problem = checkColourMapOrder(map.back().value, value);
    if (problem.empty()) problem = checkColour(e.premultiplied());
    map.push_back(e);
    return problem;
}

void BlockReader::clearCurve(Section, std::string_view) {
    modified_ = true;
    params_.tone.curve.clear();
    params_.tone.on = true;  // a curve is a target: tone on
}

std::string BlockReader::curvePoint(Section section, std::string_view keyword, double x, double y) {
    if (section != Section::Block || keyword != "tone_curve") return notAnItem(section, keyword);
    std::vector<std::array<double, 2>>& curve = params_.tone.curve;
    curve.push_back({x, y});
    return checkToneCurvePoint(curve, curve.size() - 1);
}

std::string BlockReader::mark(const std::string& expression) {
    params_.marks.push_back(expression);
    return checkMarkCharacters(expression);
}

std::string BlockReader::open(Section section) {
    modified_ = true;
    switch (section) {
    case Section::SlabSet:
        if (!slabSetsGiven_) params_.slabSets.clear();
        slabSetsGiven_ = true;
        params_.slabSets.emplace_back();
        return checkSlabSetCount(params_.slabSets.size());
    case Section::Fracture:
        if (!params_.fracture) params_.fracture.emplace();
        return "";
    case Section::Pattern:
        if (!patternsGiven_) params_.patterns.clear();
        patternsGiven_ = true;
        params_.patterns.emplace_back();
        return checkSetCount(params_.slabSets.size(), params_.patterns.size());
    case Section::Marks:
        marksGiven_ = true;
        params_.marks.clear();
        return "";
    default: return "";
    }
}

void BlockReader::pattern(std::shared_ptr<const PatternEvaluator> evaluator) {
    modified_ = true;
    if (params_.patterns.empty()) params_.patterns.emplace_back();
    params_.patterns.back().pattern = std::move(evaluator);
}

std::string BlockReader::close(Section section) {
    if (section == Section::Marks) return checkMarksCount(params_.marks.size());
    if (section == Section::Pattern && (params_.patterns.empty() || !params_.patterns.back().pattern))
        return "pattern must name a pattern first (bozo, granite, crackle, wood, function { }, image_pattern { }, ...)";
    if (section == Section::WavelengthNoise) {
        const NoiseBoxParams& n = params_.squiggle.wavelengthNoise;
        return checkWavelengthRange(n.lo, n.hi);  // Lambda divides (Eq. 5)
    }
    return "";
}

void BlockReader::transform(const Transform& t) { moved_ = moved_.followedBy(t); }

std::string BlockReader::imageWidth(double pixels) {
    if (!(pixels == params_.imageWidth)) {
        params_.imageWidth = pixels;
        if (params_.screenGap > 0.0) modified_ = true;  // a new scale for the inherited screen_gap
    }
    return checkValue(Keyword::ImageWidth, pixels);
}

QMap BlockReader::build() const {
    if (base_ && !modified_) {  // only moved: keep the base's shared tables
        QMap moved(*base_);
        moved.transform(moved_);
        return moved;
    }
    QMapParams p = params_;
    p.objectFromQMap = p.objectFromQMap.followedBy(moved_);
    if (!marksGiven_ && (slabSetsGiven_ || patternsGiven_)) keepDefaultMarks(p.marks, p.setCount());
    return QMap(p, sampleContext_);
}

}  // namespace qmap
