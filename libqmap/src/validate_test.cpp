// The contract's Errors list: each invalid value is reported, and QMap's
// constructor throws InvalidParams naming it.
#include <qmap/qmap.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace qmap {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Applies `change` to default params and expects the QMap constructor to
// throw InvalidParams whose problems include `message` (at `keyword`).
void expectRejected(const std::function<void(QMapParams&)>& change, const std::string& keyword,
                    const std::string& message) {
    QMapParams p;
    change(p);
    try {
        QMap q(p);
        ADD_FAILURE() << "accepted: " << p.toString();
    } catch (const InvalidParams& e) {
        bool found = false;
        for (const Problem& problem : e.problems()) {
            found = found || (problem.keyword == keyword && problem.message == message);
        }
        EXPECT_TRUE(found) << "wanted [" << keyword << "] " << message << "\ngot: " << e.what();
    }
}

TEST(Validate, DefaultsAndTheFullModelAreValid) {
    EXPECT_TRUE(validate(QMapParams{}).empty());
    EXPECT_TRUE(validate(test::fullModel()).empty());
    EXPECT_NO_THROW(QMap{QMapParams{}});
}

TEST(Validate, KeywordsAreTheSceneKeywords) {
    EXPECT_STREQ(keywordName(Keyword::Gap), "gap");
    EXPECT_STREQ(keywordName(Keyword::GapBase), "gap_base");
    EXPECT_STREQ(keywordName(Keyword::WidthBands), "width_bands");
    EXPECT_STREQ(keywordName(Keyword::AmplitudeBase), "amplitude_base");
    EXPECT_STREQ(keywordName(Keyword::WavelengthBands), "wavelength_bands");
    EXPECT_STREQ(keywordName(Keyword::NoiseSamples), "samples");
    EXPECT_STREQ(keywordName(Keyword::FracturePeriod), "period");
    EXPECT_STREQ(keywordName(Keyword::NoiseRange), "range");
    EXPECT_STREQ(keywordName(Keyword::FractureAngle), "angle");
    EXPECT_STREQ(keywordName(Keyword::Seed), "seed");
    EXPECT_STREQ(keywordName(Keyword::Operator), "operators");
    EXPECT_STREQ(keywordName(Keyword::LightOpacity), "light_opacity");
    EXPECT_STREQ(keywordName(Keyword::DiffuseOpacity), "diffuse_opacity");
    EXPECT_STREQ(keywordName(Keyword::ColourMapValue), "color_map");
}

TEST(Validate, GapMustBePositive) {
    EXPECT_EQ(checkValue(Keyword::Gap, -1.0), "gap must be > 0 (got -1)");
    EXPECT_EQ(checkValue(Keyword::Gap, 0.0), "gap must be > 0 (got 0)");
    EXPECT_EQ(checkValue(Keyword::Gap, 0.5), "");
    expectRejected([](QMapParams& p) { p.gap.value = 0.0; }, "gap", "gap must be > 0 (got 0)");
}

TEST(Validate, WidthMustNotBeNegative) {
    EXPECT_EQ(checkValue(Keyword::Width, -0.1), "width must be >= 0 (got -0.1)");
    EXPECT_EQ(checkValue(Keyword::Width, 0.0), "");
    expectRejected([](QMapParams& p) { p.width.value = -0.1; }, "width", "width must be >= 0 (got -0.1)");
}

TEST(Validate, WavelengthMustBePositive) {
    EXPECT_EQ(checkValue(Keyword::Wavelength, 0.0), "wavelength must be > 0 (got 0)");
    expectRejected([](QMapParams& p) { p.squiggle.wavelength.value = -2.0; }, "wavelength",
                   "wavelength must be > 0 (got -2)");
}

TEST(Validate, AmplitudeMustNotBeNegative) {
    EXPECT_EQ(checkValue(Keyword::Amplitude, 0.0), "");
    expectRejected([](QMapParams& p) { p.squiggle.amplitude.value = -0.5; }, "amplitude",
                   "amplitude must be >= 0 (got -0.5)");
}

TEST(Validate, BandsMustBeWholeAndNotNegative) {
    EXPECT_EQ(checkValue(Keyword::GapBands, 1.5), "gap_bands must be a whole number >= 0 (got 1.5)");
    EXPECT_EQ(checkValue(Keyword::WidthBands, -1.0), "width_bands must be a whole number >= 0 (got -1)");
    EXPECT_EQ(checkValue(Keyword::GapBands, 3.0), "");
    expectRejected([](QMapParams& p) { p.gap.bands = 2.5; }, "gap_bands",
                   "gap_bands must be a whole number >= 0 (got 2.5)");
    expectRejected([](QMapParams& p) { p.width.bands = -1.0; }, "width_bands",
                   "width_bands must be a whole number >= 0 (got -1)");
    expectRejected([](QMapParams& p) { p.squiggle.amplitude.bands = 0.5; }, "amplitude_bands",
                   "amplitude_bands must be a whole number >= 0 (got 0.5)");
    expectRejected([](QMapParams& p) { p.squiggle.wavelength.bands = -3.0; }, "wavelength_bands",
                   "wavelength_bands must be a whole number >= 0 (got -3)");
}

TEST(Validate, BaseMustBePositive) {
    expectRejected([](QMapParams& p) { p.gap.base = 0.0; }, "gap_base", "gap_base must be > 0 (got 0)");
    expectRejected([](QMapParams& p) { p.width.base = -2.0; }, "width_base", "width_base must be > 0 (got -2)");
    expectRejected([](QMapParams& p) { p.squiggle.amplitude.base = 0.0; }, "amplitude_base",
                   "amplitude_base must be > 0 (got 0)");
    expectRejected([](QMapParams& p) { p.squiggle.wavelength.base = -1.0; }, "wavelength_base",
                   "wavelength_base must be > 0 (got -1)");
}

TEST(Validate, SamplesMustBeWholeFrom1To64) {
    EXPECT_EQ(checkValue(Keyword::NoiseSamples, 0.0), "samples must be a whole number in 1..64 (got 0)");
    EXPECT_EQ(checkValue(Keyword::NoiseSamples, 65.0), "samples must be a whole number in 1..64 (got 65)");
    EXPECT_EQ(checkValue(Keyword::FractureSamples, 2.5), "samples must be a whole number in 1..64 (got 2.5)");
    EXPECT_EQ(checkValue(Keyword::FractureSamples, 64.0), "");
    expectRejected([](QMapParams& p) { p.squiggle.amplitudeNoise.samples = 0.0; }, "amplitude_noise.samples",
                   "samples must be a whole number in 1..64 (got 0)");
    expectRejected([](QMapParams& p) { p.fracture = FractureParams{10.0, 1.0, 65.0, 0.0}; }, "fracture.samples",
                   "samples must be a whole number in 1..64 (got 65)");
}

TEST(Validate, PeriodMustBePositive) {
    expectRejected([](QMapParams& p) { p.squiggle.wavelengthNoise.period = 0.0; }, "wavelength_noise.period",
                   "period must be > 0 (got 0)");
    expectRejected([](QMapParams& p) { p.fracture = FractureParams{10.0, -4.0, 4.0, 0.0}; }, "fracture.period",
                   "period must be > 0 (got -4)");
}

TEST(Validate, AngleMustBeFrom0To180) {
    EXPECT_EQ(checkValue(Keyword::FractureAngle, 180.0), "");
    EXPECT_EQ(checkValue(Keyword::FractureAngle, 0.0), "");
    expectRejected([](QMapParams& p) { p.fracture = FractureParams{181.0, 1.0, 4.0, 0.0}; }, "fracture.angle",
                   "angle must be in 0..180 (got 181)");
    expectRejected([](QMapParams& p) { p.fracture = FractureParams{-5.0, 1.0, 4.0, 0.0}; }, "fracture.angle",
                   "angle must be in 0..180 (got -5)");
}

TEST(Validate, OpacitiesMustBeFrom0To1) {
    expectRejected([](QMapParams& p) { p.lightOpacity = 1.5; }, "light_opacity",
                   "light_opacity must be in 0..1 (got 1.5)");
    expectRejected([](QMapParams& p) { p.diffuseOpacity = -0.25; }, "diffuse_opacity",
                   "diffuse_opacity must be in 0..1 (got -0.25)");
    expectRejected([](QMapParams& p) { p.in.colour = Colour{0.0, 0.0, 0.0, 1.5}; }, "in.color",
                   "color opacity (1 - filter - transmit) must be in 0..1 (got 1.5)");
}

TEST(Validate, MarkMustHaveTwoToTheSCharacters) {
    EXPECT_EQ(checkMark("0111111", 3), "marks entries must be 8 characters 0 or 1 for 3 slab sets (got \"0111111\")");
    EXPECT_EQ(checkMark("0110", 2), "");
    EXPECT_EQ(checkMark("01", 1), "");
    expectRejected([](QMapParams& p) { p.marks = {"01111111", "0001"}; }, "marks[1]",
                   "marks entries must be 8 characters 0 or 1 for 3 slab sets (got \"0001\")");
}

TEST(Validate, MarkLengthFollowsTheNumberOfSlabSets) {
    expectRejected(
        [](QMapParams& p) {
            p.slabSets = {SlabSetParams{}, SlabSetParams{}};
            p.marks = {"01111111"};
        },
        "marks[0]", "marks entries must be 4 characters 0 or 1 for 2 slab sets (got \"01111111\")");
}

TEST(Validate, MarkMustBeZerosAndOnes) {
    EXPECT_EQ(checkMark("0111x111", 3), "marks entries must be 8 characters 0 or 1 for 3 slab sets (got \"0111x111\")");
    expectRejected([](QMapParams& p) { p.marks = {"0121"}; p.slabSets = {SlabSetParams{}, SlabSetParams{}}; },
                   "marks[0]", "marks entries must be 4 characters 0 or 1 for 2 slab sets (got \"0121\")");
}

TEST(Validate, MarksMustNotBeEmpty) {
    EXPECT_EQ(checkMarksCount(1), "");
    expectRejected([](QMapParams& p) { p.marks.clear(); }, "marks",
                   "marks must hold at least one mark expression (got 0)");
}

TEST(Validate, OperatorMustBeWholeFrom0To13) {
    EXPECT_EQ(checkValue(Keyword::Operator, 13.0), "");
    EXPECT_EQ(checkValue(Keyword::Operator, 0.0), "");
    expectRejected([](QMapParams& p) { p.in.operator1 = 14.0; }, "in.operators",
                   "operators must be a whole number in 0..13 (got 14)");
    expectRejected([](QMapParams& p) { p.out.operator2 = -1.0; }, "out.operators",
                   "operators must be a whole number in 0..13 (got -1)");
    expectRejected([](QMapParams& p) { p.out.operator1 = 2.5; }, "out.operators",
                   "operators must be a whole number in 0..13 (got 2.5)");
}

TEST(Validate, AtMostThreeSlabSets) {
    EXPECT_EQ(checkSlabSetCount(3), "");
    EXPECT_EQ(checkSlabSetCount(0), "");
    expectRejected([](QMapParams& p) { p.slabSets.resize(4); }, "slab_set",
                   "slab_set may be given at most 3 times (got 4)");
}

TEST(Validate, SlabNormalMustNotBeZero) {
    EXPECT_EQ(checkSlabNormal(Vec3(0, 0, 2)), "");
    expectRejected([](QMapParams& p) { p.slabSets = {SlabSetParams{}}; p.slabSets[0].normal = Vec3(0.0); p.marks = {"01"}; },
                   "slab_set[0].normal", "slab_set normal must be a non-zero finite vector (got <0, 0, 0>)");
}

TEST(Validate, SlabSetOverridesAreChecked) {
    expectRejected([](QMapParams& p) { p.slabSets = {SlabSetParams{}}; p.slabSets[0].gap = -1.0; p.marks = {"01"}; },
                   "slab_set[0].gap", "gap must be > 0 (got -1)");
    expectRejected([](QMapParams& p) { p.slabSets = {SlabSetParams{}}; p.slabSets[0].widthBands = 0.5; p.marks = {"01"}; },
                   "slab_set[0].width_bands", "width_bands must be a whole number >= 0 (got 0.5)");
}

TEST(Validate, NonFiniteNumbersAreRejectedEverywhere) {
    EXPECT_EQ(checkValue(Keyword::Gap, kInf), "gap must be a finite number > 0 (got inf)");
    EXPECT_EQ(checkValue(Keyword::Width, kNaN), "width must be a finite number >= 0 (got nan)");
    EXPECT_EQ(checkValue(Keyword::GapBands, kInf), "gap_bands must be a whole number >= 0 (got inf)");
    EXPECT_EQ(checkValue(Keyword::FractureAngle, kNaN), "angle must be in 0..180 (got nan)");
    EXPECT_EQ(checkValue(Keyword::Seed, kNaN), "seed must be a finite number (got nan)");
    EXPECT_EQ(checkValue(Keyword::Seed, -1e300), "");
    EXPECT_EQ(checkValue(Keyword::NoiseRange, -kInf), "range must be a finite number (got -inf)");
    EXPECT_EQ(checkValue(Keyword::LightOpacity, kNaN), "light_opacity must be in 0..1 (got nan)");
    EXPECT_EQ(checkValue(Keyword::Operator, kNaN), "operators must be a whole number in 0..13 (got nan)");
    EXPECT_NE(checkSlabNormal(Vec3(kNaN, 0, 1)), "");
    expectRejected([](QMapParams& p) { p.squiggle.amplitude.value = kInf; }, "amplitude",
                   "amplitude must be a finite number >= 0 (got inf)");
    expectRejected([](QMapParams& p) { p.squiggle.amplitudeNoise.seed = kNaN; }, "amplitude_noise.seed",
                   "seed must be a finite number (got nan)");
    expectRejected([](QMapParams& p) { p.squiggle.amplitudeNoise.hi = kInf; }, "amplitude_noise.range",
                   "range must be a finite number (got inf)");
    expectRejected([](QMapParams& p) { p.out.colour.g = kNaN; }, "out.color",
                   "color must be finite (got Colour{1, nan, 1, a 1})");
    expectRejected([](QMapParams& p) { p.objectFromQMap = Transform::scale(Vec3(0.0, 1.0, 1.0)); }, "transform",
                   "transform must be finite and invertible (got " + Transform::scale(Vec3(0.0, 1.0, 1.0)).toString() + ")");
}

TEST(Validate, NoiseRangeMustBeOrdered) {
    EXPECT_EQ(checkRange(1.0, 1.0), "");
    EXPECT_EQ(checkRange(2.0, 1.0), "range must have lo <= hi (got <2, 1>)");
    expectRejected([](QMapParams& p) { p.squiggle.amplitudeNoise.lo = 3.0; }, "amplitude_noise.range",
                   "range must have lo <= hi (got <3, 1>)");
}

TEST(Validate, WavelengthNoiseMustStayPositive) {  // lambda Lambda(y) divides in Eq. 5
    EXPECT_EQ(checkWavelengthRange(0.5, 2.0), "");
    expectRejected([](QMapParams& p) { p.squiggle.wavelengthNoise.lo = 0.0; }, "wavelength_noise.range",
                   "wavelength_noise range must be > 0 (got <0, 1>)");
}

TEST(Validate, ColourMapValuesMustBeFrom0To1AndSorted) {
    EXPECT_EQ(checkValue(Keyword::ColourMapValue, 1.5), "color_map must be in 0..1 (got 1.5)");
    EXPECT_EQ(checkColourMapOrder(0.2, 0.2), "");
    expectRejected([](QMapParams& p) { p.in.colourMap = {ColourMapEntry{-0.5, Rgb{}, 1.0}}; }, "in.color_map[0]",
                   "color_map must be in 0..1 (got -0.5)");
    expectRejected(
        [](QMapParams& p) { p.out.colourMap = {ColourMapEntry{0.7, Rgb{}, 1.0}, ColourMapEntry{0.5, Rgb{}, 1.0}}; },
        "out.color_map[1]", "color_map values must be in increasing order (got 0.5 after 0.7)");
    expectRejected([](QMapParams& p) { p.in.colourMap = {ColourMapEntry{0.5, Rgb{}, 2.0}}; }, "in.color_map[0]",
                   "color opacity (1 - filter - transmit) must be in 0..1 (got 2)");
}

TEST(Validate, EveryProblemIsReportedAtOnce) {
    QMapParams p;
    p.gap.value = -1.0;
    p.width.value = -1.0;
    p.marks = {"0"};
    const std::vector<Problem> problems = validate(p);
    ASSERT_EQ(problems.size(), 3u);
    try {
        QMap q(p);
        FAIL();
    } catch (const InvalidParams& e) {
        EXPECT_EQ(e.problems().size(), 3u);
        EXPECT_NE(std::string(e.what()).find("gap must be > 0 (got -1)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("width must be >= 0 (got -1)"), std::string::npos);
    }
}

// ---- Hardening: regressions from fuzz/qmap_params_fuzz.cpp ------------------

TEST(ValidateHardening, AdaptedGapMustStayFiniteAndPositive) {
    // gap 1 gap_base 1e-300 gap_bands 4: 1e-900 underflows to 0 in the top band and
    // SlabSets::adapt divided by zero (the fuzzer's first UBSan report in libqmap).
    expectRejected([](QMapParams& p) { p.gap = Adaptive{1.0, 1e-300, 4.0}; }, "gap_base",
                   "gap adapted over gap_bands must stay a finite number > 0 "
                   "(got gap * gap_base^(gap_bands - 1) = 1 * 1e-300^3 = 0)");
    expectRejected([](QMapParams& p) { p.gap = Adaptive{1.0, 1e300, 3.0}; }, "gap_base",
                   "gap adapted over gap_bands must stay a finite number > 0 "
                   "(got gap * gap_base^(gap_bands - 1) = 1 * 1e+300^2 = inf)");
    EXPECT_TRUE(validate([] { QMapParams p; p.gap = Adaptive{1.0, 2.0, 1000.0}; return p; }()).empty());  // 2^999
    EXPECT_TRUE(validate([] { QMapParams p; p.gap = Adaptive{1.0, 1e-300, 1.0}; return p; }()).empty());  // one band
}

TEST(ValidateHardening, AdaptedWidthAmplitudeWavelengthMustStayFinite) {
    expectRejected([](QMapParams& p) { p.width = Adaptive{0.1, 1e-200, 3.0}; }, "width_base",
                   "width adapted over width_bands must stay finite "
                   "(got width * width_base^-(width_bands - 1) = 0.1 * 1e-200^-2 = inf)");
    EXPECT_TRUE(validate([] { QMapParams p; p.width = Adaptive{0.1, 1e200, 3.0}; return p; }()).empty());  // -> 0
    expectRejected([](QMapParams& p) { p.squiggle.amplitude = Adaptive{0.2, 1e200, 3.0}; }, "amplitude_base",
                   "amplitude adapted over amplitude_bands must stay finite "
                   "(got amplitude * amplitude_base^(amplitude_bands - 1) = 0.2 * 1e+200^2 = inf)");
    expectRejected(
        [](QMapParams& p) {
            p.squiggle.amplitude.value = 0.2;
            p.squiggle.wavelength = Adaptive{1.0, 1e-200, 3.0};
        },
        "wavelength_base",
        "wavelength adapted over wavelength_bands must stay a finite number > 0 "
        "(got wavelength * wavelength_base^(wavelength_bands - 1) = 1 * 1e-200^2 = 0)");
}

TEST(ValidateHardening, SlabSetOverridesAreCheckedWithTheBlockValues) {
    expectRejected(
        [](QMapParams& p) {
            p.gap.bands = 4.0;
            SlabSetParams s;
            s.gapBase = 1e-300;  // with the block's gap 1 and gap_bands 4
            p.slabSets = {s};
            p.marks = {"01"};
        },
        "slab_set[0].gap_base",
        "gap adapted over gap_bands must stay a finite number > 0 "
        "(got gap * gap_base^(gap_bands - 1) = 1 * 1e-300^3 = 0)");
}

TEST(ValidateHardening, SquiggleWavelengthTimesNoiseMustNotUnderflow) {
    // wavelength 1e-200 and wavelength_noise range <1e-200, 1e-200> are each > 0, but
    // lambda Lambda = 1e-400 = 0 and Eq. 5 divided by it.
    expectRejected(
        [](QMapParams& p) {
            p.squiggle.amplitude.value = 0.2;
            p.squiggle.wavelength.value = 1e-200;
            p.squiggle.wavelengthNoise.lo = p.squiggle.wavelengthNoise.hi = 1e-200;
        },
        "wavelength", "wavelength * wavelength_noise range must stay >= 2.2250738585072014e-308 (got 1e-200 * 1e-200 = 0)");
    QMapParams ok;  // no squiggle (amplitude 0): the wavelength is never used
    ok.squiggle.wavelength.value = 1e-200;
    ok.squiggle.wavelengthNoise.lo = ok.squiggle.wavelengthNoise.hi = 1e-200;
    EXPECT_TRUE(validate(ok).empty());
}

TEST(ValidateHardening, MarkAndColourMapTablesAreBounded) {
    EXPECT_EQ(checkMarksCount(kMaxMarks), "");
    EXPECT_EQ(checkMarksCount(kMaxMarks + 1), "marks may hold at most 256 mark expressions (got 257)");
    expectRejected([](QMapParams& p) { p.marks.assign(300, "00000001"); }, "marks",
                   "marks may hold at most 256 mark expressions (got 300)");
    expectRejected(
        [](QMapParams& p) {
            for (int i = 0; i < 257; ++i) p.in.colourMap.push_back(ColourMapEntry{i / 256.0, Rgb{}, 1.0});
        },
        "in.color_map", "color_map may hold at most 256 entries (got 257)");
}

TEST(ValidateHardening, LargestTablesStayBelowTheDocumentedBound) {
    const QMapParams p = test::largestModel();  // every table at its limit
    ASSERT_TRUE(validate(p).empty()) << validate(p).front().message;
    const QMap q(p);
    EXPECT_LT(q.tableBytes(), std::size_t{24} << 20);
}

}  // namespace
}  // namespace qmap

namespace qmap {
namespace {

// Values are printed as a scene writes them, with the fewest digits that read
// back exactly; scientific notation only far from 1.
TEST(ValidateMessages, PrintValuesAsWritten) {
    EXPECT_EQ(checkValue(Keyword::Gap, -200), "gap must be > 0 (got -200)");
    EXPECT_EQ(checkValue(Keyword::NoiseSamples, 100000), "samples must be a whole number in 1..64 (got 100000)");
    EXPECT_EQ(checkValue(Keyword::FractureAngle, 180.5), "angle must be in 0..180 (got 180.5)");
    EXPECT_EQ(checkValue(Keyword::Width, -0.0001), "width must be >= 0 (got -0.0001)");
    EXPECT_EQ(checkValue(Keyword::Width, -0.1), "width must be >= 0 (got -0.1)");
    EXPECT_EQ(checkValue(Keyword::Width, -1e-7), "width must be >= 0 (got -1e-07)");
    EXPECT_EQ(checkValue(Keyword::GapBands, -1e20), "gap_bands must be a whole number >= 0 (got -1e+20)");
    EXPECT_EQ(checkValue(Keyword::Operator, 0.1 + 0.2), "operators must be a whole number in 0..13 (got 0.30000000000000004)");
}

}  // namespace
}  // namespace qmap
