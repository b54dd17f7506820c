#include "core/render/CurvesCsv.h"

#include "core/Error.h"
#include "core/io/Csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

namespace coart {

namespace {

double number(const std::string& cell, const std::string& where)
{
    double v = 0;
    const char* end = cell.data() + cell.size();
    const auto r = std::from_chars(cell.data(), end, v);
    if (cell.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
        throw Error(where + ": \"" + cell + "\" is not a number");
    return v;
}

} // namespace

double MuscleCurves::framesPerSecond(double fallback) const
{
    if (times.size() < 2 || !(times.back() > times.front()))
        return fallback;
    return std::round((times.size() - 1) / (times.back() - times.front()) * 1000.0) / 1000.0;
}

MuscleCurves readCurvesCsv(const std::filesystem::path& file, const FaceTemplate& t)
{
    std::ifstream f(file);
    if (!f)
        throw Error(file.string() + ": not found or unreadable");
    std::string line;
    if (!std::getline(f, line))
        throw Error(file.string() + ": empty, expected a header frame,time,<muscle names>");
    std::vector<std::string> header;
    try {
        header = splitCsvLine(line);
    } catch (const Error& e) {
        throw Error(file.string() + ":1: " + e.what());
    }
    auto column = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name)
                return static_cast<int>(i);
        throw Error(file.string() + ": the header has no \"" + name + "\" column");
    };
    const int frameColumn = column("frame"), timeColumn = column("time");
    std::vector<int> muscleColumns;
    for (const auto& m : t.muscles)
        muscleColumns.push_back(column(m.name));
    // `coart analyze --lipsync` adds the voice's mouth cue of each frame.
    int cueColumn = -1;
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == "mouth_cue")
            cueColumn = static_cast<int>(i);

    MuscleCurves c;
    for (int lineNo = 2; std::getline(f, line); ++lineNo) {
        if (line.empty() || line == "\r")
            continue;
        const std::string where = file.string() + ":" + std::to_string(lineNo);
        std::vector<std::string> cells;
        try {
            cells = splitCsvLine(line);
        } catch (const Error& e) {
            throw Error(where + ": " + e.what());
        }
        if (cells.size() < header.size())
            throw Error(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                        std::to_string(header.size()));
        // A frame index: a whole number within int's range (casting a double beyond it is undefined behaviour).
        const std::string& frameCell = cells[static_cast<std::size_t>(frameColumn)];
        const double frame = number(frameCell, where + ", frame");
        if (!(frame >= 0 && frame <= std::numeric_limits<int>::max()) || frame != std::floor(frame))
            throw Error(where + ", frame: \"" + frameCell + "\" is not a frame index");
        c.frames.push_back(static_cast<int>(frame));
        c.times.push_back(number(cells[static_cast<std::size_t>(timeColumn)], where + ", time"));
        std::vector<double> levels;
        for (std::size_t m = 0; m < muscleColumns.size(); ++m) {
            const std::string cw = where + ", " + t.muscles[m].name;
            const double v = number(cells[static_cast<std::size_t>(muscleColumns[m])], cw);
            if (v < 0.0 || v > 1.0)
                throw Error(cw + ": level " + cells[static_cast<std::size_t>(muscleColumns[m])] + " is outside [0,1]");
            levels.push_back(v);
        }
        c.levels.push_back(std::move(levels));
        if (cueColumn >= 0) {
            const std::string& cue = cells[static_cast<std::size_t>(cueColumn)];
            if (cue.size() != 1)
                throw Error(where + ", mouth_cue: \"" + cue + "\" is not a mouth shape (A-H or X)");
            try {
                c.mouth.push_back(shapeFromLetter(cue[0]));
            } catch (const Error& e) {
                throw Error(where + ", mouth_cue: " + e.what());
            }
        }
    }
    if (c.levels.empty())
        throw Error(file.string() + ": no rows after the header");
    return c;
}

} // namespace coart
