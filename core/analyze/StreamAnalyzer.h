#pragma once
// StreamAnalyzer — the analysis pipeline of DESIGN.md for a stream of frames: align → normalise → classify every
// region → temporal filter (with hold-last-pose when tracking is lost) → one CurveFrame per input frame. The CLI's
// `coart analyze`/`eval`/`render --actor` and the studio's live preview all run this.
#include "core/analyze/Curves.h"
#include "core/analyze/FrameAnalyzer.h"
#include "core/analyze/TemporalFilter.h"
#include "core/face/FaceAligner.h"

#include <functional>
#include <memory>

namespace coart {

class FrameSource;

struct StreamOptions {
    SeparationMode mode = SeparationMode::Single;
    LevelRule level = LevelRule::Nearest; ///< how a region's actuation level is read (RegionClassifier.h)
    bool smooth = true;            ///< per-region temporal filtering (TemporalFilter); false: raw per-frame
    TemporalFilterOptions filter;
    /// Model path etc.; the aligner's name, lighting, canonical size and transform smoothing come from the model.
    AlignerOptions alignment;
};

/// Where the time of one StreamAnalyzer::push went (milliseconds, steady clock), for the live preview's readout.
struct StreamStageTimes {
    double align = 0;    ///< alignment and lighting normalisation (the aligner)
    double classify = 0; ///< the regions' classification and the temporal filter
};

class StreamAnalyzer {
public:
    /// Creates the model's aligner with the model's lighting and canonical size. Throws coart::Error on a bad model.
    StreamAnalyzer(const ActorModel& model, const StreamOptions& options = {});

    /// One input frame (8-bit grey or BGR) → its analysis; `aligned` receives the aligner's output and `times`
    /// the stages' durations, if given.
    CurveFrame push(const cv::Mat& frame, double time, AlignedFace* aligned = nullptr, StreamStageTimes* times = nullptr);
    void reset();
    /// Per-region smoothing and hysteresis, changed while streaming (the live preview's controls); the filter
    /// restarts from the next frame.
    void setFilterOptions(const TemporalFilterOptions& options);

    const FrameAnalyzer& analyzer() const { return analyzer_; }

private:
    FrameAnalyzer analyzer_;
    StreamOptions options_;
    std::unique_ptr<FaceAligner> aligner_;
    TemporalFilter filter_;
    int frame_ = 0;
};

/// Analyses a whole source. `onFrame` (optional) sees each input frame and its result, e.g. for rendering;
/// returning false stops early.
std::vector<CurveFrame> analyzeSource(FrameSource& source, const ActorModel& model, const StreamOptions& options,
                                      const std::function<bool(const cv::Mat&, const CurveFrame&)>& onFrame = {});

} // namespace coart
