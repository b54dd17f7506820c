#pragma once
// Muscle curves — the per-frame output of analysis as a table (CSV) or JSON: frame, time, whether the face was
// found, the template's muscle levels by name, and per region its state (entry, state index, confidence).
// Other tools (renderers, 3D rigs, plotting scripts) read these files (core/render/CurvesCsv.h reads the CSV);
// the format is in docs/curves-format.md.
#include "core/analyze/FrameAnalyzer.h"
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace coart {

/// One analysed frame with its time stamp.
struct CurveFrame {
    int frame = 0;
    double time = 0; ///< seconds
    FrameAnalysis analysis;
    /// The landmarks' inner-lip gap (MouthOpening.h), a measurement beside the curves to check the lips against;
    /// NaN with the markers aligner or a lost face. Not written to the curves files.
    double mouthOpening = std::numeric_limits<double>::quiet_NaN();
    std::optional<MouthShape> mouthCue = std::nullopt; ///< the voice's mouth shape at this frame (`coart analyze --lipsync`)
};

/// Names of the entries per region (for the state columns), from the actor model that produced the frames.
std::vector<std::vector<std::string>> entryNames(const ActorModel& model);

/// CSV: header `frame,time,found,<muscle names…>,<region>.entry,<region>.state,<region>.confidence…`, then
/// `mouth_cue` (A-H, X) when any frame has one; JSON frames then carry "mouth_cue".
std::string curvesToCsv(const FaceTemplate& t, const std::vector<std::vector<std::string>>& entries,
                        const std::vector<CurveFrame>& frames);
nlohmann::json curvesToJson(const FaceTemplate& t, const std::vector<std::vector<std::string>>& entries,
                            const std::vector<CurveFrame>& frames);
/// Writes CSV or JSON by the file's extension (.csv / .json), to a temporary file renamed over `path`; throws
/// coart::Error naming the file otherwise or when it cannot be written.
void writeCurvesFile(const std::filesystem::path& path, const FaceTemplate& t,
                     const std::vector<std::vector<std::string>>& entries, const std::vector<CurveFrame>& frames);

} // namespace coart
