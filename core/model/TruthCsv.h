#pragma once
// TruthCsv — per-frame ground truth of a performance as CSV, written by `coart synth performance` and read by
// `coart eval --truth`. Columns: frame, time (seconds), one column per muscle (named), then the head pose
// dx, dy, roll, scale, yaw, pitch (core/model/HeadPose.h). One header line, then one line per frame.
#include "core/model/HeadPose.h"

#include <filesystem>
#include <string>
#include <vector>

namespace coart {

struct TruthRow {
    int frame = 0;
    double time = 0;
    std::vector<double> levels; ///< parallel to TruthTable::muscles
    HeadPose pose;
};

struct TruthTable {
    std::vector<std::string> muscles;
    std::vector<TruthRow> rows;
};

/// Throws coart::Error naming `source`, the line and the column: bad header, wrong column count, a value that
/// is not a number, a level outside [0,1], frames not increasing.
TruthTable readTruthCsv(const std::string& text, const std::string& source = "<string>");
TruthTable loadTruthCsv(const std::filesystem::path& path);

std::string writeTruthCsv(const TruthTable& table);
/// Throws coart::Error naming the file when it cannot be written.
void saveTruthCsv(const TruthTable& table, const std::filesystem::path& path);

} // namespace coart
