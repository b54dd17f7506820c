#pragma once
// Csv — the one reader and writer of comma-separated cells the curves and truth files use (RFC 4180 quoting): a
// cell holding a comma, a double quote, a line break or edge spaces is written in double quotes with its quotes
// doubled, and read back exactly. Files are read line by line, so a quoted cell may not span lines (the writer
// never makes one: names are validated to a safe alphabet, FaceTemplate.h). A line's trailing '\r' is dropped.
#include <string>
#include <string_view>
#include <vector>

namespace coart {

/// The cells of one line. Throws coart::Error ("unterminated quoted cell", "text after a closing quote at
/// column N") for the caller to prefix with the file and line.
std::vector<std::string> splitCsvLine(std::string_view line);

/// `cell` as it must appear in a CSV line: as is, or quoted.
std::string csvCell(std::string_view cell);

/// Cells joined by commas, each through csvCell (no line break).
std::string csvLine(const std::vector<std::string>& cells);

} // namespace coart
