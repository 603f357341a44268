// The keyword tables of the block readers (reader.cpp: the qmap block,
// lines_reader.cpp: the lines block): one row per item of a section.
#pragma once

#include <qmap/reader.h>

#include <cstddef>
#include <string_view>

namespace qmap::detail {

// Where the item stands (a section, or a set of them), its keyword as a scene
// spells it, and what follows it: for a Number the check and the field it
// sets, for Nested the section it opens.
template <class Where, class Check, class Nested>
struct ItemRow {
    Where where;
    const char* keyword;
    ItemKind kind;
    Check number{};
    Nested nested{};
};

// The row of `keyword` among those that stand in `section` (stands(where,
// section)), or null.
template <class Row, std::size_t N, class Section, class Stands>
const Row* findItem(const Row (&table)[N], Section section, std::string_view keyword, Stands stands) {
    for (const Row& row : table)
        if (stands(row.where, section) && keyword == row.keyword) return &row;
    return nullptr;
}

}  // namespace qmap::detail
