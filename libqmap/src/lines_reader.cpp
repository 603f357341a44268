// The lines block's grammar and the rules for what a scene writes in it.
#include <qmap/lines_reader.h>

#include "item_table.h"

namespace qmap {

namespace {

// Where an item stands: in the lines block, in every kind's braces, or in
// inner's only. (Names here are unique in the library's unity build.)
enum class LinesWhere { Lines, Kind, Inner };

// A row: where it stands, keyword, kind, the check of a Number (Width by
// default) and the section a Nested item opens (item_table.h).
using LinesEntry = detail::ItemRow<LinesWhere, LineKeyword, LinesSection>;

constexpr ItemKind kNumber = ItemKind::Number;
constexpr LineKeyword kWidth = LineKeyword::Width;  // a Nested item's (unused) check

// Every item of every section (docs/qmap-reference.md, section 14).
const LinesEntry kLinesItems[] = {
    {LinesWhere::Lines, "profile", ItemKind::Nested, kWidth, LinesSection::Profile},
    {LinesWhere::Lines, "inner", ItemKind::Nested, kWidth, LinesSection::Inner},
    {LinesWhere::Lines, "boundary", ItemKind::Nested, kWidth, LinesSection::Boundary},
    {LinesWhere::Lines, "angle", kNumber, LineKeyword::Angle},
    {LinesWhere::Lines, "samples", kNumber, LineKeyword::Samples},
    {LinesWhere::Lines, "qmap", ItemKind::Nested, kWidth, LinesSection::QMap},

    {LinesWhere::Kind, "width", kNumber, LineKeyword::Width},
    {LinesWhere::Kind, "width_base", kNumber, LineKeyword::WidthBase},
    {LinesWhere::Kind, "width_bands", kNumber, LineKeyword::WidthBands},
    {LinesWhere::Inner, "angle", kNumber, LineKeyword::Angle},
};

bool linesStands(LinesWhere where, LinesSection section) {
    switch (where) {
    case LinesWhere::Lines: return section == LinesSection::Lines;
    case LinesWhere::Kind: return LinesReader::isKind(section);
    case LinesWhere::Inner: return section == LinesSection::Inner;
    }
    return false;
}

const LinesEntry* findLinesItem(LinesSection section, std::string_view keyword) {
    return detail::findItem(kLinesItems, section, keyword, linesStands);
}

LineKind lineKindOf(LinesSection kind) {
    return kind == LinesSection::Profile ? LineKind::Profile
                                         : (kind == LinesSection::Inner ? LineKind::Inner : LineKind::Boundary);
}

const char* linesSectionName(LinesSection section) {
    switch (section) {
    case LinesSection::Lines: return "lines";
    case LinesSection::QMap: return "qmap";
    default: return lineKindName(lineKindOf(section));
    }
}

}  // namespace

LinesReader::LinesReader(const LineStyle* base) {
    if (base == nullptr) return;
    params_ = base->params();
    if (base->qmap() != nullptr) qmap_ = *base->qmap();
}

LinesItem LinesReader::item(LinesSection section, std::string_view keyword) {
    const LinesEntry* e = findLinesItem(section, keyword);
    return e ? LinesItem{e->kind, e->nested} : LinesItem{};
}

bool LinesReader::isKind(LinesSection section) {
    return section == LinesSection::Profile || section == LinesSection::Inner || section == LinesSection::Boundary;
}

const char* LinesReader::expected(LinesSection section) {
    switch (section) {
    case LinesSection::Lines: return "lines item: profile, inner, boundary, angle, samples, qmap or }";
    case LinesSection::Inner: return "inner item: on, off, width, width_base, width_bands, color, angle or }";
    case LinesSection::QMap: return "qmap { ... }";  // BlockReader's items
    default: return "line item: on, off, width, width_base, width_bands, color or }";
    }
}

std::string LinesReader::unknownItem(LinesSection section, std::string_view word) {
    std::vector<std::string> items = detail::itemsOf(kLinesItems, section, linesStands);
    if (isKind(section)) {
        items.insert(items.begin(), {"on", "off"});
        items.push_back("color");
    }
    return detail::unknownItem(word, linesSectionName(section), items);
}

std::string LinesReader::misplaced(LinesSection section, std::string_view keyword) {
    if (!isKind(section) || section == LinesSection::Inner || keyword != "angle") return "";
    return std::string("angle belongs to inner { } or to the lines block, not to ") + linesSectionName(section) +
           " { }";
}

std::string LinesReader::number(LinesSection section, std::string_view keyword, double value) {
    const LinesEntry* e = findLinesItem(section, keyword);
    if (!e || e->kind != ItemKind::Number) {
        const std::string problem = misplaced(section, keyword);
        return problem.empty() ? std::string(keyword) + " is not an item of " + linesSectionName(section) : problem;
    }
    switch (e->number) {
    case LineKeyword::Angle:
        params_.creaseAngle = value;
        return checkLineValue(LineKind::Inner, e->number, value);
    case LineKeyword::Samples:
        params_.samples = value;
        return checkLineValue(LineKind::Profile, e->number, value);  // the kind is not named
    default: {
        const LineKind k = lineKindOf(section);
        Adaptive& width = params_.kind(k).width;  // Eq. 9 for lines
        (e->number == LineKeyword::Width ? width.value
         : e->number == LineKeyword::WidthBase ? width.base
                                               : width.bands) = value;
        return checkLineValue(k, e->number, value);
    }
    }
}

void LinesReader::flag(LinesSection kind, bool on) {
    if (isKind(kind)) params_.kind(lineKindOf(kind)).enabled = on;
}

void LinesReader::open(LinesSection kind) { flag(kind, true); }

std::string LinesReader::colour(LinesSection kind, const Rgb& rgb, double filter, double transmit) {
    if (!isKind(kind)) return std::string("color is not an item of ") + linesSectionName(kind);
    Colour& c = params_.kind(lineKindOf(kind)).colour;
    c = premultiply(rgb, opacityOf(filter, transmit));
    return checkLineColour(lineKindOf(kind), c);
}

std::string LinesReader::close() const {
    std::string problems = sentences(validate(params_));
    if (qmap_ && qmap_->tone()) {  // its coverage masks the lines: there is no in and out colour to solve
        if (!problems.empty()) problems += "; ";
        problems += "the qmap of a lines block masks the lines and cannot be tone-true: leave out tone, tone_gamma and tone_curve";
    }
    return problems;
}

std::shared_ptr<const LineStyle> LinesReader::build() const {
    auto style = std::make_shared<LineStyle>(params_);
    if (qmap_) style->setQMap(*qmap_);
    return style;
}

}  // namespace qmap
