#pragma once
// Reading muscle curves: the CSV `coart analyze` writes and `coart render` reads. Header `frame,time,` then one
// column per template muscle (by name, any order), and the voice's `mouth_cue` (A-H, X) when `coart analyze
// --lipsync` wrote one; other columns are ignored. One row per frame; levels in [0,1].
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"

#include <filesystem>
#include <vector>

namespace coart {

struct MuscleCurves {
    std::vector<int> frames;                 ///< the `frame` column
    std::vector<double> times;               ///< seconds, the `time` column
    std::vector<std::vector<double>> levels; ///< per row, one level per template muscle
    /// Per row, the mouth shape the voice says (core/lipsync), or empty when no voice drives the mouth.
    std::vector<MouthShape> mouth;
    /// Frames per second from the time column (rounded to 1/1000), or `fallback` with fewer than 2 rows or
    /// times that do not increase.
    double framesPerSecond(double fallback = 30.0) const;
};

/// Throws coart::Error naming the file and line: a missing frame, time or muscle column, a non-numeric cell, a frame
/// that is not a whole number in 0..2^31-1, a level outside [0,1], a mouth cue that is not a shape, a short row; no
/// rows at all is an error too.
MuscleCurves readCurvesCsv(const std::filesystem::path& file, const FaceTemplate& faceTemplate);

} // namespace coart
