#include "core/io/Csv.h"

#include "core/Error.h"

namespace coart {

std::vector<std::string> splitCsvLine(std::string_view line)
{
    if (!line.empty() && line.back() == '\r')
        line.remove_suffix(1);
    std::vector<std::string> cells(1);
    std::size_t i = 0;
    while (i <= line.size()) {
        std::string& cell = cells.back();
        if (i < line.size() && line[i] == '"') {
            // A quoted cell: up to the closing quote, "" standing for one quote; then a comma or the end.
            std::size_t j = i + 1;
            for (;;) {
                if (j >= line.size())
                    throw Error("unterminated quoted cell starting at column " + std::to_string(i + 1));
                if (line[j] == '"') {
                    if (j + 1 < line.size() && line[j + 1] == '"') {
                        cell += '"';
                        j += 2;
                        continue;
                    }
                    break;
                }
                cell += line[j++];
            }
            i = j + 1;
            if (i < line.size() && line[i] != ',')
                throw Error("text after a closing quote at column " + std::to_string(i + 1));
        } else {
            const std::size_t comma = line.find(',', i);
            const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
            cell.assign(line.substr(i, end - i));
            i = end;
        }
        if (i >= line.size())
            break;
        cells.emplace_back(); // line[i] is the comma before the next cell
        ++i;
    }
    return cells;
}

std::string csvCell(std::string_view cell)
{
    const bool quote = cell.find_first_of(",\"\r\n") != std::string_view::npos ||
                       (!cell.empty() && (cell.front() == ' ' || cell.back() == ' '));
    if (!quote)
        return std::string(cell);
    std::string out = "\"";
    for (char c : cell) {
        if (c == '"')
            out += '"';
        out += c;
    }
    return out + '"';
}

std::string csvLine(const std::vector<std::string>& cells)
{
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i)
            out += ',';
        out += csvCell(cells[i]);
    }
    return out;
}

} // namespace coart
