#pragma once
// A table of benchmark results, written as CSV (for tools) and as a Markdown table (for README
// and docs). Cells are text; numbers are formatted by the caller with formatNumber() so the two
// outputs agree digit for digit.

#include <iosfwd>
#include <string>
#include <vector>

namespace penumbra {

class ResultTable {
public:
    explicit ResultTable(std::vector<std::string> columns);

    // Throws std::invalid_argument when the row's width differs from the column count.
    void addRow(std::vector<std::string> cells);

    const std::vector<std::string>& columns() const { return mColumns; }
    const std::vector<std::vector<std::string>>& rows() const { return mRows; }
    size_t columnIndex(const std::string& name) const; // throws std::out_of_range

    // RFC 4180: cells with a comma, quote or newline are quoted, quotes doubled.
    void writeCsv(std::ostream& out) const;
    // GitHub-flavoured Markdown; only the named columns (all when empty), '|' escaped.
    void writeMarkdown(std::ostream& out, const std::vector<std::string>& only = {}) const;

private:
    std::vector<std::string> mColumns;
    std::vector<std::vector<std::string>> mRows;
};

// Fixed decimals, or "" for NaN (a figure that does not apply to the row).
std::string formatNumber(double value, int decimals);

} // namespace penumbra
