// LinesReader: the lines block's grammar and rules, as a scene parser meets
// them item by item.
#include <qmap/lines_reader.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace qmap {
namespace {

using S = LinesSection;

TEST(LinesReader, ItemsSayWhatFollowsTheirKeyword) {
    const LinesItem profile = LinesReader::item(S::Lines, "profile");
    EXPECT_EQ(profile.kind, ItemKind::Nested);
    EXPECT_EQ(profile.section, S::Profile);
    EXPECT_EQ(LinesReader::item(S::Lines, "inner").section, S::Inner);
    EXPECT_EQ(LinesReader::item(S::Lines, "boundary").section, S::Boundary);
    const LinesItem q = LinesReader::item(S::Lines, "qmap");
    EXPECT_EQ(q.kind, ItemKind::Nested);
    EXPECT_EQ(q.section, S::QMap);
    EXPECT_EQ(LinesReader::item(S::Lines, "angle").kind, ItemKind::Number);
    EXPECT_EQ(LinesReader::item(S::Lines, "samples").kind, ItemKind::Number);
    for (S kind : {S::Profile, S::Inner, S::Boundary}) {
        EXPECT_TRUE(LinesReader::isKind(kind));
        EXPECT_EQ(LinesReader::item(kind, "width").kind, ItemKind::Number);
        EXPECT_EQ(LinesReader::item(kind, "width_base").kind, ItemKind::Number);
        EXPECT_EQ(LinesReader::item(kind, "width_bands").kind, ItemKind::Number);
        EXPECT_EQ(LinesReader::item(kind, "samples").kind, ItemKind::None);  // the block's only
        EXPECT_EQ(LinesReader::item(kind, "qmap").kind, ItemKind::None);
        EXPECT_EQ(LinesReader::item(kind, "profile").kind, ItemKind::None);
    }
    EXPECT_EQ(LinesReader::item(S::Inner, "angle").kind, ItemKind::Number);
    EXPECT_EQ(LinesReader::item(S::Profile, "angle").kind, ItemKind::None);
    EXPECT_EQ(LinesReader::item(S::Boundary, "angle").kind, ItemKind::None);
    // The block's own items and keywords are spelled as written.
    EXPECT_EQ(LinesReader::item(S::Lines, "width").kind, ItemKind::None);
    EXPECT_EQ(LinesReader::item(S::Lines, "outline").kind, ItemKind::None);
    EXPECT_EQ(LinesReader::item(S::Lines, "Profile").kind, ItemKind::None);
    EXPECT_FALSE(LinesReader::isKind(S::Lines));
    EXPECT_FALSE(LinesReader::isKind(S::QMap));
}

TEST(LinesReader, ExpectedListsEachSectionsItems) {
    EXPECT_STREQ(LinesReader::expected(S::Lines), "lines item: profile, inner, boundary, angle, samples, qmap or }");
    EXPECT_STREQ(LinesReader::expected(S::Inner),
                 "inner item: on, off, width, width_base, width_bands, color, angle or }");
    EXPECT_STREQ(LinesReader::expected(S::Profile), "line item: on, off, width, width_base, width_bands, color or }");
    EXPECT_STREQ(LinesReader::expected(S::Boundary), "line item: on, off, width, width_base, width_bands, color or }");
}

TEST(LinesReader, AngleOutsideInnerSaysWhereItBelongs) {
    EXPECT_EQ(LinesReader::misplaced(S::Profile, "angle"),
              "angle belongs to inner { } or to the lines block, not to profile { }");
    EXPECT_EQ(LinesReader::misplaced(S::Boundary, "angle"),
              "angle belongs to inner { } or to the lines block, not to boundary { }");
    EXPECT_EQ(LinesReader::misplaced(S::Inner, "angle"), "");
    EXPECT_EQ(LinesReader::misplaced(S::Lines, "angle"), "");
    EXPECT_EQ(LinesReader::misplaced(S::Profile, "radius"), "");  // unknown: the parser's own message
    LinesReader r;
    EXPECT_EQ(r.number(S::Profile, "angle", 30), LinesReader::misplaced(S::Profile, "angle"));
    EXPECT_EQ(r.params().creaseAngle, LineStyleParams{}.creaseAngle);
    EXPECT_EQ(r.number(S::Lines, "width", 0.01), "width is not an item of lines");
}

TEST(LinesReader, DefaultsAreTheLineStylesDefaults) {
    const LineStyleParams d;
    const LinesReader r;
    EXPECT_EQ(r.params().toString(), d.toString());
    EXPECT_EQ(r.close(), "");
    const std::shared_ptr<const LineStyle> s = r.build();
    EXPECT_EQ(s->params().toString(), d.toString());
    EXPECT_EQ(s->samples(), 8);
    EXPECT_FALSE(s->hasQMap());
    for (LineKind k : {LineKind::Profile, LineKind::Inner, LineKind::Boundary}) EXPECT_TRUE(s->enabled(k));
    EXPECT_EQ(d.profile.width.value, 0.004);
    EXPECT_EQ(d.inner.width.value, 0.002);
    EXPECT_EQ(d.creaseAngle, 60.0);
    EXPECT_EQ(LinesReader(nullptr).params().toString(), d.toString());  // no base: the defaults
}

TEST(LinesReader, NumbersAreStoredInTheirKindAndChecked) {
    LinesReader r;
    EXPECT_EQ(r.number(S::Profile, "width", 0.01), "");
    EXPECT_EQ(r.number(S::Inner, "width_base", 2), "");
    EXPECT_EQ(r.number(S::Boundary, "width_bands", 3), "");
    EXPECT_EQ(r.number(S::Inner, "angle", 45), "");
    EXPECT_EQ(r.number(S::Lines, "samples", 16), "");
    const LineStyleParams& p = r.params();
    EXPECT_EQ(p.profile.width.value, 0.01);
    EXPECT_EQ(p.inner.width.value, 0.002);  // only the kind that was named
    EXPECT_EQ(p.inner.width.base, 2.0);
    EXPECT_EQ(p.boundary.width.bands, 3.0);
    EXPECT_EQ(p.profile.width.bands, 0.0);
    EXPECT_EQ(p.creaseAngle, 45.0);
    EXPECT_EQ(p.samples, 16.0);
    EXPECT_EQ(r.number(S::Lines, "angle", 20), "");  // the block's angle is inner's
    EXPECT_EQ(r.params().creaseAngle, 20.0);
}

TEST(LinesReader, EachValueOutOfRangeIsItsOwnSentence) {
    LinesReader r;
    EXPECT_EQ(r.number(S::Profile, "width", -0.01),
              "profile width must be in 0..0.1 (a fraction of the image width) (got -0.01)");
    EXPECT_EQ(r.number(S::Inner, "width", 0.2), "inner width must be in 0..0.1 (a fraction of the image width) (got 0.2)");
    EXPECT_EQ(r.number(S::Boundary, "width_base", 0), "boundary width_base must be > 0 (got 0)");
    EXPECT_EQ(r.number(S::Profile, "width_bands", 1.5), "profile width_bands must be a whole number >= 0 (got 1.5)");
    EXPECT_EQ(r.number(S::Inner, "angle", 190), "inner angle must be in 0..180 degrees (got 190)");
    EXPECT_EQ(r.number(S::Lines, "angle", -5), "inner angle must be in 0..180 degrees (got -5)");
    EXPECT_EQ(r.number(S::Lines, "samples", 2), "lines samples must be a whole number in 4..64 (got 2)");
    EXPECT_EQ(r.number(S::Lines, "samples", 8.5), "lines samples must be a whole number in 4..64 (got 8.5)");
    EXPECT_EQ(r.number(S::Lines, "samples", 65), "lines samples must be a whole number in 4..64 (got 65)");
    EXPECT_EQ(r.params().profile.width.value, -0.01);  // stored either way: the parser reports the problem
    EXPECT_EQ(r.colour(S::Profile, Rgb{0, 0, 0}, 0, 1.5),
              "profile color opacity (1 - filter - transmit) must be in 0..1 (got -0.5)");
    EXPECT_EQ(r.colour(S::Inner, Rgb{0, 0, 0}, -0.5, 0),
              "inner color opacity (1 - filter - transmit) must be in 0..1 (got 1.5)");
    EXPECT_EQ(r.colour(S::Lines, Rgb{0, 0, 0}, 0, 0), "color is not an item of lines");
}

TEST(LinesReader, AKindIsSwitchedByItsValueOrItsBraces) {
    LinesReader r;
    r.flag(S::Inner, false);  // inner off
    EXPECT_FALSE(r.params().inner.enabled);
    EXPECT_TRUE(r.params().profile.enabled);
    r.open(S::Inner);  // inner { ... }: on again
    EXPECT_TRUE(r.params().inner.enabled);
    r.flag(S::Inner, false);  // inner { off ... }
    EXPECT_FALSE(r.params().inner.enabled);
    r.flag(S::Boundary, false);
    r.flag(S::Boundary, true);  // boundary on
    EXPECT_TRUE(r.params().boundary.enabled);
    r.flag(S::Lines, false);  // not a kind: nothing
    EXPECT_EQ(r.build()->enabled(LineKind::Inner), false);
    EXPECT_EQ(r.build()->enabled(LineKind::Profile), true);
}

TEST(LinesReader, ColourIsPremultipliedByOneMinusFilterMinusTransmit) {
    LinesReader r;
    EXPECT_EQ(r.colour(S::Boundary, Rgb{0.8, 0.4, 0.2}, 0.25, 0.25), "");
    EXPECT_EQ(r.params().boundary.colour, (Colour{0.4, 0.2, 0.1, 0.5}));
    EXPECT_EQ(r.params().profile.colour, (Colour{0, 0, 0, 1}));  // the others keep rgb 0
    EXPECT_EQ(r.colour(S::Profile, Rgb{1, 0, 0}, 0, 0), "");
    EXPECT_EQ(r.params().profile.colour, (Colour{1, 0, 0, 1}));
}

TEST(LinesReader, ABaseStyleIsWhereTheBlockStarts) {
    LineStyleParams p;
    p.profile.width.value = 0.02;
    p.inner.enabled = false;
    p.samples = 12;
    LineStyle base(p);
    QMapParams q;
    q.gap.value = 0.5;
    base.setQMap(QMap(q));
    LinesReader r(&base);
    EXPECT_EQ(r.params().toString(), p.toString());
    EXPECT_EQ(r.number(S::Boundary, "width", 0.006), "");  // finish { F lines { boundary { width 0.006 } } }
    const std::shared_ptr<const LineStyle> s = r.build();
    EXPECT_EQ(s->params().profile.width.value, 0.02);
    EXPECT_FALSE(s->enabled(LineKind::Inner));
    EXPECT_EQ(s->params().boundary.width.value, 0.006);
    EXPECT_EQ(s->samples(), 12);
    ASSERT_TRUE(s->hasQMap());
    EXPECT_EQ(s->qmap()->params().gap.value, 0.5);
}

TEST(LinesReader, AQMapItemGivesQMappedLines) {
    LinesReader r;
    QMapParams q;
    q.width.value = 0.25;
    r.setQMap(QMap(q));
    const std::shared_ptr<const LineStyle> s = r.build();
    ASSERT_TRUE(s->hasQMap());
    EXPECT_EQ(s->qmap()->params().width.value, 0.25);
}

TEST(LinesReader, BuildChecksTheWholeStyle) {
    LinesReader r;
    // Each value allowed, the top band's width (0.05 * 0.1^-2 = 5) not.
    EXPECT_EQ(r.number(S::Profile, "width", 0.05), "");
    EXPECT_EQ(r.number(S::Profile, "width_base", 0.1), "");
    EXPECT_EQ(r.number(S::Profile, "width_bands", 3), "");
    EXPECT_EQ(r.close(), "profile width * width_base^-(width_bands - 1) must be in 0..0.1 (got 5)");
    try {
        r.build();
        ADD_FAILURE() << "no error for a top band of width 5";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "profile width * width_base^-(width_bands - 1) must be in 0..0.1 (got 5)");
    }
    EXPECT_EQ(r.number(S::Profile, "width_bands", 1), "");
    EXPECT_EQ(r.close(), "");
    EXPECT_NO_THROW(r.build());
    // Values stored in spite of their own problem are reported again, all in one message.
    EXPECT_NE(r.number(S::Inner, "angle", 200), "");
    EXPECT_NE(r.number(S::Lines, "samples", 3), "");
    EXPECT_EQ(r.close(),
              "inner angle must be in 0..180 degrees (got 200); lines samples must be a whole number in 4..64 (got 3)");
    EXPECT_THROW(r.build(), std::invalid_argument);
}

TEST(LinesReader, UnknownItemsSuggestTheNearestKeyword) {
    const std::string lines = LinesReader::unknownItem(LinesSection::Lines, "profil");
    EXPECT_EQ(lines, "'profil' is not an item of lines (did you mean 'profile'?); its items are: profile, inner, "
                     "boundary, angle, samples, qmap")
        << lines;
    const std::string inner = LinesReader::unknownItem(LinesSection::Inner, "widht");
    EXPECT_EQ(inner, "'widht' is not an item of inner (did you mean 'width'?); its items are: on, off, width, "
                     "width_base, width_bands, angle, color")
        << inner;
    const std::string profile = LinesReader::unknownItem(LinesSection::Profile, "angle");
    EXPECT_EQ(profile.find("angle, "), std::string::npos) << profile;  // inner's alone
    EXPECT_EQ(LinesReader::unknownItem(LinesSection::Lines, "zzzz").find("did you mean"), std::string::npos);
}

}  // namespace
}  // namespace qmap
