#include "render/benchmark/ResultTable.h"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

namespace penumbra {

ResultTable::ResultTable(std::vector<std::string> columns) : mColumns(std::move(columns)) {}

void ResultTable::addRow(std::vector<std::string> cells) {
    if (cells.size() != mColumns.size())
        throw std::invalid_argument("ResultTable::addRow: " + std::to_string(cells.size()) +
                                    " cells for " + std::to_string(mColumns.size()) + " columns");
    mRows.push_back(std::move(cells));
}

size_t ResultTable::columnIndex(const std::string& name) const {
    for (size_t i = 0; i < mColumns.size(); ++i) {
        if (mColumns[i] == name)
            return i;
    }
    throw std::out_of_range("ResultTable: no column '" + name + "'");
}

namespace {

std::string csvCell(const std::string& cell) {
    if (cell.find_first_of(",\"\n\r") == std::string::npos)
        return cell;
    std::string quoted = "\"";
    for (char c : cell) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

std::string markdownCell(const std::string& cell) {
    std::string escaped;
    for (char c : cell) {
        if (c == '|')
            escaped += '\\';
        escaped += c == '\n' ? ' ' : c;
    }
    return escaped;
}

} // namespace

void ResultTable::writeCsv(std::ostream& out) const {
    auto writeLine = [&](const std::vector<std::string>& cells) {
        for (size_t i = 0; i < cells.size(); ++i)
            out << (i ? "," : "") << csvCell(cells[i]);
        out << "\n";
    };
    writeLine(mColumns);
    for (const auto& row : mRows)
        writeLine(row);
}

void ResultTable::writeMarkdown(std::ostream& out, const std::vector<std::string>& only) const {
    std::vector<size_t> shown;
    if (only.empty()) {
        for (size_t i = 0; i < mColumns.size(); ++i)
            shown.push_back(i);
    } else {
        for (const auto& name : only)
            shown.push_back(columnIndex(name));
    }
    auto writeLine = [&](const std::vector<std::string>& cells) {
        out << "|";
        for (size_t i : shown)
            out << " " << markdownCell(cells[i]) << " |";
        out << "\n";
    };
    writeLine(mColumns);
    out << "|";
    for (size_t i = 0; i < shown.size(); ++i)
        out << "---|";
    out << "\n";
    for (const auto& row : mRows)
        writeLine(row);
}

std::string formatNumber(double value, int decimals) {
    if (std::isnan(value))
        return "";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

} // namespace penumbra
