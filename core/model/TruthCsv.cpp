#include "core/model/TruthCsv.h"

#include "core/Error.h"
#include "core/io/Csv.h"
#include "core/io/TextFile.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <cstdio>
#include <sstream>

namespace coart {

namespace {

const char* const kPoseColumns[6] = {"dx", "dy", "roll", "scale", "yaw", "pitch"};

std::vector<std::string> splitLine(const std::string& line, const std::string& where)
{
    try {
        return splitCsvLine(line);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
}

double number(const std::string& s, const std::string& where)
{
    double v = 0;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    while (b < e && *b == ' ')
        ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e)
        throw Error(where + ": \"" + s + "\" is not a number");
    // from_chars reads "nan" and "inf", which would pass every range check below (NaN compares false) and
    // reach the evaluation as a time or a pose.
    if (!std::isfinite(v))
        throw Error(where + ": \"" + s + "\" is not a finite number");
    return v;
}

void appendNumber(std::string& out, double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += buf;
}

} // namespace

TruthTable readTruthCsv(const std::string& text, const std::string& source)
{
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line))
        throw Error(source + ": empty truth file (expected a header line)");
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
    const auto header = splitLine(line, source + ": line 1");
    if (header.size() < 9 || header[0] != "frame" || header[1] != "time")
        throw Error(source + ": line 1: header must be frame,time,<muscles...>,dx,dy,roll,scale,yaw,pitch");
    for (int i = 0; i < 6; ++i)
        if (header[header.size() - 6 + static_cast<std::size_t>(i)] != kPoseColumns[i])
            throw Error(source + ": line 1: column " + std::to_string(header.size() - 5 + static_cast<std::size_t>(i)) + " must be \"" +
                        kPoseColumns[i] + "\"");
    TruthTable t;
    t.muscles.assign(header.begin() + 2, header.end() - 6);
    for (const auto& m : t.muscles)
        if (m.empty())
            throw Error(source + ": line 1: a muscle column has an empty name");
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        const std::string where = source + ": line " + std::to_string(lineNo);
        const auto cells = splitLine(line, where);
        if (cells.size() != header.size())
            throw Error(where + ": " + std::to_string(cells.size()) + " columns, the header has " + std::to_string(header.size()));
        TruthRow row;
        const double frame = number(cells[0], where + ", column frame");
        // The range first: casting a double beyond int's range is undefined (the fuzzer's 1e21, tests/data/fuzz).
        if (!(frame >= 0 && frame <= std::numeric_limits<int>::max()) || frame != std::floor(frame))
            throw Error(where + ": frame \"" + cells[0] + "\" is not a frame index");
        row.frame = static_cast<int>(frame);
        if (!t.rows.empty() && row.frame <= t.rows.back().frame)
            throw Error(where + ": frame " + std::to_string(row.frame) + " does not follow frame " + std::to_string(t.rows.back().frame));
        row.time = number(cells[1], where + ", column time");
        for (std::size_t m = 0; m < t.muscles.size(); ++m) {
            const double v = number(cells[2 + m], where + ", column " + t.muscles[m]);
            if (!(v >= 0 && v <= 1))
                throw Error(where + ", column " + t.muscles[m] + ": level " + cells[2 + m] + " is outside [0,1]");
            row.levels.push_back(v);
        }
        double p[6];
        for (std::size_t i = 0; i < 6; ++i)
            p[i] = number(cells[header.size() - 6 + i], where + ", column " + kPoseColumns[i]);
        row.pose = {p[0], p[1], p[2], p[3], p[4], p[5]};
        if (!(row.pose.scale > 0))
            throw Error(where + ", column scale: must be positive");
        t.rows.push_back(std::move(row));
    }
    return t;
}

TruthTable loadTruthCsv(const std::filesystem::path& path) { return readTruthCsv(readTextFile(path, "truth file"), path.string()); }

std::string writeTruthCsv(const TruthTable& t)
{
    std::string out = "frame,time";
    for (const auto& m : t.muscles)
        out += "," + csvCell(m);
    for (const char* c : kPoseColumns)
        out += std::string(",") + c;
    out += "\n";
    for (const auto& r : t.rows) {
        if (r.levels.size() != t.muscles.size())
            throw Error("truth csv: frame " + std::to_string(r.frame) + " has " + std::to_string(r.levels.size()) + " levels for " +
                        std::to_string(t.muscles.size()) + " muscles");
        out += std::to_string(r.frame) + ",";
        appendNumber(out, r.time);
        for (double v : r.levels) {
            out += ",";
            appendNumber(out, v);
        }
        for (double v : {r.pose.dx, r.pose.dy, r.pose.roll, r.pose.scale, r.pose.yaw, r.pose.pitch}) {
            out += ",";
            appendNumber(out, v);
        }
        out += "\n";
    }
    return out;
}

void saveTruthCsv(const TruthTable& t, const std::filesystem::path& path) { writeTextFileAtomic(path, writeTruthCsv(t), "truth file"); }

} // namespace coart
