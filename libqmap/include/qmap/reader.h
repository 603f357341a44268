// Reading a qmap block item by item, as a scene parser meets it: the
// grammar's sections and items and the contract's rules for them
// (docs/qmap-reference.md, sections 2 and 10), so that a renderer's parser
// handles only its own tokens, values and positions.
//
// A parser reads the keyword of an item, asks item() what follows it, reads
// that value in its own syntax and hands it on. Every call that takes a value
// stores it and returns "" when it is allowed, or the problem sentence, which
// the parser reports at the item's keyword with its file and line. build(),
// at the block's closing brace, applies the default marks and makes the
// Q-map.
#pragma once

#include <qmap/colour.h>
#include <qmap/params.h>
#include <qmap/qmap.h>
#include <qmap/transform.h>
#include <qmap/vec.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace qmap {

// The blocks of the grammar; Block is the qmap block itself.
enum class Section { Block, Squiggle, AmplitudeNoise, WavelengthNoise, Fracture, SlabSet, Marks, In, Out, Pattern };

// What follows an item's keyword.
enum class ItemKind {
    None,       // not an item of this section: the section's items end here
    Number,     // a float                       gap 0.5
    Flag,       // on/off; the value may be left out (width_adjust = on)
    Vector,     // a 3-vector                    normal <0, 0, 1>
    Range,      // a 2-vector <lo, hi>           range <0.5, 1.5>
    Operators,  // two floats, comma-separated   operators 1, 1
                // or per band, in braces         operators { <1, 1>, <2, 1> }
    ColourMap,  // a colour map over I           color_map { ... }
    Curve,      // [x, y] pairs in braces         tone_curve { [0, 1] [1, 0] }
    Nested,     // a section in braces           squiggle { ... }
};

struct Item {
    ItemKind kind = ItemKind::None;
    Section section = Section::Block;  // for Nested: the section it opens
};

class BlockReader {
public:
    BlockReader() = default;                 // a new block: the defaults
    explicit BlockReader(const QMap& base);  // qmap { Pen ... }: Pen's parameters, then the block's items

    // The item `keyword` (as a scene spells it) in `section`. Transforms
    // (translate, rotate, scale, matrix, transform) are the parser's own,
    // handed on with transform(); colours in `in` and `out` with colour().
    static Item item(Section section, std::string_view keyword);
    // Whether `section` takes a colour (in and out).
    static bool takesColour(Section section) { return section == Section::In || section == Section::Out; }
    // The message for a word that is no item of `section`: it names the
    // nearest keyword by edit distance, where one is close ("did you mean
    // 'gap'?"), and lists the section's items (the parser's transforms in the
    // block, color in in and out).
    static std::string unknownItem(Section section, std::string_view word);

    std::string number(Section section, std::string_view keyword, double value);
    void flag(Section section, std::string_view keyword, bool on);
    std::string vector(Section section, std::string_view keyword, const Vec3& value);
    std::string range(Section section, double lo, double hi);
    // `operators O1, O2`, or `operators { <O1, O2>, ... }` (per intensity
    // band, darkest first): clearOperatorBands, then each pair in order.
    // Either form replaces the other.
    std::string operators(Section section, double first, double second);
    void clearOperatorBands(Section section);
    std::string operatorBand(Section section, double first, double second);
    // A POV-Ray style colour: straight rgb with filter and transmit; its
    // opacity is 1 - filter - transmit, and it replaces a colour map.
    std::string colour(Section section, const Rgb& rgb, double filter, double transmit);
    // A colour map replaces the colour: clearColourMap, then each entry in order.
    void clearColourMap(Section section);
    std::string colourMapEntry(Section section, double value, const Rgb& rgb, double filter, double transmit);
    // A curve of [x, y] pairs (`tone_curve { [0, 0.9], [1, 0] }`): clearCurve,
    // then each point in order; each point's problem names it.
    void clearCurve(Section section, std::string_view keyword);
    std::string curvePoint(Section section, std::string_view keyword, double x, double y);
    // One mark expression of `marks { }`: the characters 0 and 1 only (the
    // length is checked by build(), once the number of slab sets is known).
    std::string mark(const std::string& expression);

    // A nested section's braces. open(): at most three slab sets (the first
    // replaces the inherited ones); fracture starts from its defaults; marks
    // replaces the inherited ones. close(): marks holds 1..kMaxMarks
    // expressions; a wavelength_noise range is > 0.
    std::string open(Section section);
    std::string close(Section section);

    // A binary texture, `pattern { granite ... threshold 0.5 }` (section 15
    // of the reference): open(Section::Pattern) starts one (the first
    // replaces the inherited ones; at most three slab sets and patterns
    // together), the parser hands the pattern it read to pattern(), its
    // threshold items to number(), and close() checks that it has a pattern.
    void pattern(std::shared_ptr<const PatternEvaluator> evaluator);

    // A transform item of the block, in order (M's inverse, Eq. 1, 4).
    void transform(const Transform& t);

    // The renderer's image width in pixels, which screen_gap is a fraction
    // of (QMapParams::imageWidth); a parser gives it once the block's items
    // are read. "" or the problem (> 0).
    std::string imageWidth(double pixels);

    // The closing brace. A block that sets its slab sets but writes no marks
    // keeps the default cross-hatch for its number of sets
    // (keepDefaultMarks). A block that only moves its base keeps the base's
    // shared tables. Throws InvalidParams; sentences(e.problems()) is the
    // message a parser reports.
    QMap build() const;
    // What the patterns' evaluators need to be read while build() makes the
    // Q-map (tone-true marks sample each pattern's distribution; QMap's
    // sampleContext): the parser's own thread data, say. Null by default.
    void sampleContext(void* context) { sampleContext_ = context; }

    const QMapParams& params() const { return params_; }

private:
    SlabSetParams& slabSet();
    CompositeParams& composite(Section section);
    NoiseBoxParams& noise(Section section);

    QMapParams params_;
    std::optional<QMap> base_;
    Transform moved_;               // the block's transform items, in order
    bool modified_ = false;         // an item other than a transform was given
    bool slabSetsGiven_ = false;    // the first slab_set replaces the inherited ones
    bool marksGiven_ = false;       // the block wrote its own marks
    bool patternsGiven_ = false;    // the first pattern replaces the inherited ones
    void* sampleContext_ = nullptr; // for build(): QMap's sampleContext
};

}  // namespace qmap
