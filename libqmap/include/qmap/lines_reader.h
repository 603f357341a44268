// Reading a lines block item by item, as a scene parser meets it: the block's
// grammar and its rules (docs/qmap-reference.md, section 14), as BlockReader
// (reader.h) has them for a qmap block, so that a renderer's parser handles
// only its own tokens, values and positions.
//
//   lines {
//     [profile  on|off | profile  { [on|off] [width W] [width_base B] [width_bands N] [color C] }]
//     [inner    on|off | inner    { ... [angle A] }]
//     [boundary on|off | boundary { ... }]
//     [angle A]       the inner lines' crease angle (as inner { angle A })
//     [samples K]     stencil rays per ring
//     [qmap { ... }]  Q-mapped lines: a qmap block, which BlockReader reads
//   }
//
// A parser reads the keyword of an item, asks item() what follows it, reads
// that value in its own syntax and hands it on. Every call that takes a value
// stores it and returns "" when it is allowed, or the problem sentence, which
// the parser reports at the item's keyword with its file and line. close(),
// at the block's closing brace, checks the whole style, and build() makes it.
#pragma once

#include <qmap/colour.h>
#include <qmap/lines.h>
#include <qmap/qmap.h>
#include <qmap/reader.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace qmap {

// The blocks of the grammar: the lines block, one per kind of line (in the
// order of LineKind), and the qmap block of Q-mapped lines.
enum class LinesSection { Lines, Profile, Inner, Boundary, QMap };

struct LinesItem {
    ItemKind kind = ItemKind::None;              // None, Number or Nested
    LinesSection section = LinesSection::Lines;  // for Nested: the section it opens
};

class LinesReader {
public:
    LinesReader() = default;                      // a new style: the defaults
    explicit LinesReader(const LineStyle* base);  // finish { F lines { .. } }: F's style, or the defaults if null

    // The item `keyword` (as a scene spells it) in `section`: a Number, or
    // Nested, a kind or the qmap block. A kind is followed by its braces or by
    // an on|off value, which may be left out (on). A kind's braces also take
    // a colour and bare on|off values, the parser's own tokens (isKind).
    static LinesItem item(LinesSection section, std::string_view keyword);
    static bool isKind(LinesSection section);
    // What may follow in `section`, for the parser's "expected" message,
    // e.g. "lines item: profile, inner, boundary, angle, samples, qmap or }".
    static const char* expected(LinesSection section);
    // The message for a word that is no item of `section`, with the nearest
    // keyword where one is close and the section's items (as
    // BlockReader::unknownItem).
    static std::string unknownItem(LinesSection section, std::string_view word);
    // The problem of a keyword that is an item of another section only (angle
    // in profile or boundary), or "".
    static std::string misplaced(LinesSection section, std::string_view keyword);

    std::string number(LinesSection section, std::string_view keyword, double value);
    // A kind on or off: `profile off`, `profile` alone (on), or on|off inside
    // its braces.
    void flag(LinesSection kind, bool on);
    // A kind's opening brace: the kind is on unless its braces say off.
    void open(LinesSection kind);
    // A POV-Ray style colour: straight rgb with filter and transmit; its
    // opacity is 1 - filter - transmit (opacityOf).
    std::string colour(LinesSection kind, const Rgb& rgb, double filter, double transmit);
    // `qmap { ... }`: the lines are drawn only where this Q-map is in.
    void setQMap(const QMap& q) { qmap_ = q; }

    // The closing brace: every problem of the whole style (validate(), such as
    // the top band's width) as one message (sentences()), or "".
    std::string close() const;
    // The style (its widths are fractions of the renderer's image width).
    // Throws std::invalid_argument with close()'s message when that is not "".
    std::shared_ptr<const LineStyle> build() const;

    const LineStyleParams& params() const { return params_; }

private:
    LineStyleParams params_;
    std::optional<QMap> qmap_;
};

}  // namespace qmap
