// BlockReader: the qmap block's grammar and the contract's rules, as a
// scene parser meets them item by item.
#include <qmap/reader.h>

#include <qmap/marks.h>
#include <qmap/validate.h>

#include <gtest/gtest.h>

namespace qmap {
namespace {

TEST(BlockReader, ItemsSayWhatFollowsTheirKeyword) {
    EXPECT_EQ(BlockReader::item(Section::Block, "gap").kind, ItemKind::Number);
    EXPECT_EQ(BlockReader::item(Section::Block, "filter").kind, ItemKind::Flag);
    EXPECT_EQ(BlockReader::item(Section::SlabSet, "normal").kind, ItemKind::Vector);
    EXPECT_EQ(BlockReader::item(Section::WavelengthNoise, "range").kind, ItemKind::Range);
    EXPECT_EQ(BlockReader::item(Section::Out, "operators").kind, ItemKind::Operators);
    EXPECT_EQ(BlockReader::item(Section::In, "color_map").kind, ItemKind::ColourMap);
    EXPECT_EQ(BlockReader::item(Section::In, "colour_map").kind, ItemKind::ColourMap);
    const Item squiggle = BlockReader::item(Section::Block, "squiggle");
    EXPECT_EQ(squiggle.kind, ItemKind::Nested);
    EXPECT_EQ(squiggle.section, Section::Squiggle);
    EXPECT_EQ(BlockReader::item(Section::Squiggle, "wavelength_noise").section, Section::WavelengthNoise);
    // Items belong to their own section only: the section ends at any other keyword.
    EXPECT_EQ(BlockReader::item(Section::Block, "range").kind, ItemKind::None);
    EXPECT_EQ(BlockReader::item(Section::Squiggle, "gap").kind, ItemKind::None);
    EXPECT_EQ(BlockReader::item(Section::Block, "Gap").kind, ItemKind::None);
    EXPECT_TRUE(BlockReader::takesColour(Section::In));
    EXPECT_FALSE(BlockReader::takesColour(Section::Block));
}

TEST(BlockReader, NumbersAreStoredAndCheckedAgainstTheirKeywordsRange) {
    BlockReader r;
    EXPECT_EQ(r.number(Section::Block, "gap", 0.5), "");
    EXPECT_EQ(r.number(Section::Block, "gap", -1), "gap must be > 0 (got -1)");
    EXPECT_EQ(r.number(Section::Block, "width_bands", 3), "");
    EXPECT_EQ(r.number(Section::Squiggle, "amplitude", 0.2), "");
    EXPECT_EQ(r.number(Section::Fracture, "samples", 65), "samples must be a whole number in 1..64 (got 65)");
    EXPECT_EQ(r.number(Section::AmplitudeNoise, "period", 4), "");
    EXPECT_EQ(r.number(Section::Block, "diffuse_opacity", 0.5), "");
    EXPECT_NE(r.number(Section::Block, "range", 1), "");  // not an item of the block
    const QMapParams& p = r.params();
    EXPECT_EQ(p.gap.value, -1.0);  // stored either way: the parser reports the problem
    EXPECT_EQ(p.width.bands, 3.0);
    EXPECT_EQ(p.squiggle.amplitude.value, 0.2);
    ASSERT_TRUE(p.fracture);
    EXPECT_EQ(p.fracture->samples, 65.0);
    EXPECT_EQ(p.squiggle.amplitudeNoise.period, 4.0);
    EXPECT_EQ(p.diffuseOpacity.value_or(-1), 0.5);
}

TEST(BlockReader, TheFirstSlabSetReplacesTheInheritedOnesAndAFourthIsAnError) {
    QMapParams base;
    base.slabSets = {SlabSetParams{}, SlabSetParams{}};
    base.marks = {"0111"};
    BlockReader r{QMap(base)};
    EXPECT_EQ(r.open(Section::SlabSet), "");
    EXPECT_EQ(r.vector(Section::SlabSet, "normal", Vec3(1, 0, 0)), "");
    EXPECT_EQ(r.number(Section::SlabSet, "gap", 2), "");
    ASSERT_EQ(r.params().slabSets.size(), 1u);
    EXPECT_EQ(r.params().slabSets[0].normal, Vec3(1, 0, 0));
    EXPECT_EQ(r.params().slabSets[0].gap.value_or(0), 2.0);
    EXPECT_EQ(r.vector(Section::SlabSet, "normal", Vec3(0)), "slab_set normal must be a non-zero finite vector (got <0, 0, 0>)");
    EXPECT_EQ(r.open(Section::SlabSet), "");
    EXPECT_EQ(r.open(Section::SlabSet), "");
    EXPECT_EQ(r.open(Section::SlabSet), "slab_set may be given at most 3 times (got 4)");
}

TEST(BlockReader, ABlockThatSetsItsSlabSetsKeepsTheDefaultCrossHatch) {
    BlockReader two;  // two sets and no marks: "0111", not the three-set default
    two.open(Section::SlabSet);
    two.open(Section::SlabSet);
    EXPECT_EQ(two.build().params().marks, std::vector<std::string>{"0111"});

    QMapParams three;  // inherited default marks follow the block's new count
    BlockReader one{QMap(three)};
    one.open(Section::SlabSet);
    EXPECT_EQ(one.build().params().marks, std::vector<std::string>{"01"});

    QMapParams own;  // marks a scene wrote stay, and must then fit
    own.marks = {"00000001"};
    BlockReader mismatched{QMap(own)};
    mismatched.open(Section::SlabSet);
    EXPECT_THROW(mismatched.build(), InvalidParams);

    BlockReader written;  // marks written in the block itself are never replaced
    written.open(Section::SlabSet);
    written.open(Section::Marks);
    EXPECT_EQ(written.mark("10"), "");
    EXPECT_EQ(written.close(Section::Marks), "");
    EXPECT_EQ(written.build().params().marks, std::vector<std::string>{"10"});

    EXPECT_EQ(defaultMark(1), "01");
    EXPECT_EQ(defaultMark(2), "0111");
    EXPECT_EQ(defaultMark(3), "01111111");
}

TEST(BlockReader, MarksHoldOnlyZerosAndOnesAndAtLeastOneExpression) {
    BlockReader r;
    r.open(Section::Marks);
    EXPECT_EQ(r.close(Section::Marks), "marks must hold at least one mark expression (got 0)");
    EXPECT_EQ(r.mark("01x"), "marks entries hold only the characters 0 and 1 (got \"01x\")");
    EXPECT_EQ(r.mark("00000001"), "");
    EXPECT_EQ(r.close(Section::Marks), "");
}

TEST(BlockReader, ColoursTakeTheOpacityOneMinusFilterMinusTransmit) {
    BlockReader r;
    EXPECT_EQ(r.colour(Section::In, Rgb{1, 0.5, 0}, 0.25, 0.25), "");
    EXPECT_EQ(r.params().in.colour, (Colour{0.5, 0.25, 0.0, 0.5}));
    EXPECT_NE(r.colour(Section::Out, Rgb{1, 1, 1}, 1.0, 0.5), "");  // opacity -0.5
    r.clearColourMap(Section::Out);
    EXPECT_EQ(r.colourMapEntry(Section::Out, 0.0, Rgb{0, 0, 0}, 0.0, 0.5), "");
    EXPECT_EQ(r.colourMapEntry(Section::Out, 1.0, Rgb{1, 1, 1}, 0.0, 0.0), "");
    EXPECT_EQ(r.colourMapEntry(Section::Out, 0.5, Rgb{1, 1, 1}, 0.0, 0.0),
              "color_map values must be in increasing order (got 0.5 after 1)");
    EXPECT_EQ(r.colourMapEntry(Section::Out, 1.5, Rgb{1, 1, 1}, 0.0, 0.0), "color_map must be in 0..1 (got 1.5)");
    const std::vector<ColourMapEntry>& map = r.params().out.colourMap;
    ASSERT_EQ(map.size(), 4u);
    EXPECT_EQ(map[0].alpha, 0.5);
    EXPECT_EQ(map[1].alpha, 1.0);
    // A colour replaces a colour map.
    EXPECT_EQ(r.colour(Section::Out, Rgb{1, 1, 1}, 0, 0), "");
    EXPECT_TRUE(r.params().out.colourMap.empty());
}

TEST(BlockReader, OperatorsRangesAndFlags) {
    BlockReader r;
    EXPECT_EQ(r.operators(Section::In, 2, 1), "");
    EXPECT_EQ(r.operators(Section::In, 14, 1), "operators must be a whole number in 0..13 (got 14)");
    EXPECT_EQ(r.operators(Section::Out, 1, 0.5), "operators must be a whole number in 0..13 (got 0.5)");
    EXPECT_EQ(r.range(Section::AmplitudeNoise, 2, 1), "range must have lo <= hi (got <2, 1>)");
    EXPECT_EQ(r.range(Section::WavelengthNoise, 0, 1), "");
    EXPECT_EQ(r.close(Section::WavelengthNoise), "wavelength_noise range must be > 0 (got <0, 1>)");
    r.flag(Section::Block, "filter", false);
    r.flag(Section::Block, "width_adjust", false);
    r.flag(Section::Out, "restore_light", true);
    EXPECT_FALSE(r.params().filter);
    EXPECT_FALSE(r.params().widthAdjust);
    EXPECT_TRUE(r.params().out.restoreLight);
    EXPECT_FALSE(r.params().in.restoreLight);
}

TEST(BlockReader, TransformsComposeInOrderOntoTheBasesFrame) {
    QMapParams base;
    base.objectFromQMap = Transform::scale(Vec3(2));
    const QMap pen(base);
    BlockReader moved(pen);
    moved.transform(Transform::translate(Vec3(1, 0, 0)));
    moved.transform(Transform::scale(Vec3(3)));
    const QMap m = moved.build();
    const Vec3 o = Vec3(m.params().objectFromQMap.forward * glm::dvec4(1, 1, 1, 1));
    EXPECT_EQ(o, Vec3(9, 6, 6));  // scale 2, then translate x, then scale 3
    EXPECT_EQ(m.tableBytes(), pen.tableBytes());

    BlockReader changed(pen);  // any other item rebuilds from the modified parameters
    changed.transform(Transform::translate(Vec3(1, 0, 0)));
    changed.number(Section::Block, "gap", 0.5);
    const QMap c = changed.build();
    EXPECT_EQ(c.params().gap.value, 0.5);
    EXPECT_EQ(Vec3(c.params().objectFromQMap.forward * glm::dvec4(0, 0, 0, 1)), Vec3(1, 0, 0));
}

TEST(BlockReader, BuildReportsEveryProblemInOneMessage) {
    BlockReader r;
    r.number(Section::Block, "gap", -1);
    r.number(Section::Block, "width", -2);
    try {
        r.build();
        FAIL() << "no InvalidParams";
    } catch (const InvalidParams& e) {
        EXPECT_EQ(sentences(e.problems()), "gap must be > 0 (got -1); width must be >= 0 (got -2)");
        EXPECT_EQ(std::string(e.what()), "invalid qmap: gap must be > 0 (got -1); width must be >= 0 (got -2)");
    }
}

TEST(BlockReader, OperatorBandsReplaceTheSinglePairAndAreChecked) {
    BlockReader r;
    EXPECT_EQ(r.operators(Section::In, 1, 1), "");
    r.clearOperatorBands(Section::In);
    EXPECT_EQ(r.operatorBand(Section::In, 1, 1), "");
    EXPECT_EQ(r.operatorBand(Section::In, 2, 14), "operators must be a whole number in 0..13 (got 14)");
    EXPECT_EQ(r.params().in.operatorBands.size(), 2u);
    EXPECT_EQ(r.operators(Section::In, 2, 1), "");  // a single pair again replaces the bands
    EXPECT_TRUE(r.params().in.operatorBands.empty());
    r.clearOperatorBands(Section::Out);
    r.operatorBand(Section::Out, 1, 1);
    r.operatorBand(Section::Out, 2, 1);
    const QMap q = r.build();
    EXPECT_EQ(q.params().out.operatorBands.size(), 2u);
    QMapParams bad;
    bad.in.operatorBands = {{1, 1}, {0.5, 1}};
    const std::vector<Problem> problems = validate(bad);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].keyword, "in.operators[1]");
}

// A typo names the nearest keyword and the section's items; a word far from every
// keyword names none.
TEST(BlockReader, UnknownItemsSuggestTheNearestKeyword) {
    const std::string gab = BlockReader::unknownItem(Section::Block, "gab");
    EXPECT_EQ(gab.rfind("'gab' is not an item of qmap (did you mean 'gap'?); its items are: gap, gap_base, ", 0), 0u) << gab;
    EXPECT_NE(gab.find("tone_curve, squiggle, fracture, slab_set, marks, in, out, pattern, translate, rotate, scale, "
                       "matrix, transform"),
              std::string::npos)
        << gab;
    EXPECT_NE(BlockReader::unknownItem(Section::Block, "widht").find("(did you mean 'width'?)"), std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::Block, "Screen_Gap").find("(did you mean 'screen_gap'?)"), std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::Squiggle, "amplitud").find("of squiggle (did you mean 'amplitude'?)"),
              std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::Fracture, "angel").find("(did you mean 'angle'?)"), std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::SlabSet, "orgin").find("(did you mean 'origin'?)"), std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::Pattern, "treshold").find("(did you mean 'threshold'?)"), std::string::npos);
    EXPECT_NE(BlockReader::unknownItem(Section::AmplitudeNoise, "sample").find("(did you mean 'samples'?)"),
              std::string::npos);
    const std::string in = BlockReader::unknownItem(Section::In, "operator");
    EXPECT_NE(in.find("of in (did you mean 'operators'?); its items are: color, operators, "), std::string::npos) << in;
    const std::string far = BlockReader::unknownItem(Section::Block, "banana");
    EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
    EXPECT_EQ(far.rfind("'banana' is not an item of qmap; its items are: gap, ", 0), 0u) << far;
    EXPECT_NE(BlockReader::unknownItem(Section::Marks, "gap").find("holds mark strings"), std::string::npos);
}

}  // namespace
}  // namespace qmap
