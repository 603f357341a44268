// The keyword tables of the block readers (reader.cpp: the qmap block,
// lines_reader.cpp: the lines block): one row per item of a section.
#pragma once

#include <qmap/reader.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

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

// Edits between a and b (insert, delete, replace one letter, or swap two
// neighbours: the optimal string alignment distance), letters compared
// without case.
inline std::size_t editDistance(std::string_view a, std::string_view b) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::size_t> d((n + 1) * (m + 1));
    auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
    for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
    for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
                at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
        }
    return at(n, m);
}

// "'WORD' is not an item of SECTION (did you mean 'NEAREST'?); its items are: a, b, ..."
// for the keywords that may stand there (each once, in the table's order): the nearest
// one is named where at most a third of its letters (at least one) would have to change.
inline std::string unknownItem(std::string_view word, const char* section, const std::vector<std::string>& items) {
    std::string nearest;
    std::size_t best = 0;
    for (const std::string& k : items) {
        const std::size_t e = editDistance(word, k);
        if (nearest.empty() || e < best) nearest = k, best = e;
    }
    const std::size_t allowed = std::max<std::size_t>(1, std::max(word.size(), nearest.size()) / 3);
    std::string s = "'" + std::string(word) + "' is not an item of " + section;
    if (!nearest.empty() && best <= allowed && word != nearest) s += " (did you mean '" + nearest + "'?)";
    s += "; its items are: ";
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
    return s;
}

// The keywords of the rows that stand in `section`, each once, in the table's order.
template <class Row, std::size_t N, class Section, class Stands>
std::vector<std::string> itemsOf(const Row (&table)[N], Section section, Stands stands) {
    std::vector<std::string> items;
    for (const Row& row : table)
        if (stands(row.where, section) && std::find(items.begin(), items.end(), row.keyword) == items.end())
            items.push_back(row.keyword);
    return items;
}

}  // namespace qmap::detail
