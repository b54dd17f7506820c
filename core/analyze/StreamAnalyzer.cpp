#include "core/analyze/StreamAnalyzer.h"

#include "core/Error.h"
#include "core/analyze/OpeningFusion.h"
#include "core/face/MouthOpening.h"
#include "core/io/FrameSource.h"

#include <chrono>

namespace coart {

namespace {

AlignerOptions alignerOptionsFor(const ActorModel& model, const StreamOptions& o)
{
    AlignerOptions a = o.alignment;
    a.canonicalSize = model.normalisation.canonicalSize;
    a.lighting = parseLighting(model.normalisation.lighting);
    a.markerTransform = model.normalisation.markerTransform;
    a.smooth = model.normalisation.smoothTransform;
    a.reference = model.normalisation.reference;
    return a;
}

} // namespace

StreamAnalyzer::StreamAnalyzer(const ActorModel& model, const StreamOptions& options)
    : analyzer_(model, options.mode, options.level), options_(options),
      aligner_(createAligner(model.normalisation.aligner, alignerOptionsFor(model, options))),
      filter_(model.faceTemplate, options.filter)
{
    if (model.normalisation.canonicalSize != model.faceTemplate.canonicalSize)
        throw Error("actor \"" + model.actor + "\": the model's canonical size differs from its template's");
}

void StreamAnalyzer::reset()
{
    aligner_->reset();
    filter_.reset();
    frame_ = 0;
}

void StreamAnalyzer::setFilterOptions(const TemporalFilterOptions& options)
{
    options_.filter = options;
    filter_ = TemporalFilter(analyzer_.model().faceTemplate, options);
}

CurveFrame StreamAnalyzer::push(const cv::Mat& frame, double time, AlignedFace* aligned, StreamStageTimes* times)
{
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point a, Clock::time_point b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    };
    CurveFrame out;
    out.frame = frame_++;
    out.time = time;
    const Clock::time_point start = Clock::now();
    AlignedFace face = aligner_->align(frame);
    const Clock::time_point alignedAt = Clock::now();
    if (face.lost) {
        // Hold the last pose; never classify garbage.
        out.analysis = filter_.lost();
    } else {
        const FrameAnalysis raw = analyzer_.analyze(face.normalised);
        out.analysis = options_.smooth ? filter_.update(raw) : raw;
        out.mouthOpening = innerLipOpening(face.points);
        // After the filter: the measured muscles follow the lips without the mouth's smoothing lag (OpeningFusion.h).
        followMouthOpening(analyzer_.model(), out.mouthOpening, out.analysis);
    }
    if (times)
        *times = {ms(start, alignedAt), ms(alignedAt, Clock::now())};
    if (aligned)
        *aligned = std::move(face);
    return out;
}

std::vector<CurveFrame> analyzeSource(FrameSource& source, const ActorModel& model, const StreamOptions& options,
                                      const std::function<bool(const cv::Mat&, const CurveFrame&)>& onFrame)
{
    StreamAnalyzer stream(model, options);
    const double fps = source.fps() > 0 ? source.fps() : 30.0;
    std::vector<CurveFrame> frames;
    cv::Mat frame;
    while (source.read(frame)) {
        frames.push_back(stream.push(frame, frames.size() / fps));
        if (onFrame && !onFrame(frame, frames.back()))
            break;
    }
    if (frames.empty())
        throw Error(source.description() + ": no frames");
    return frames;
}

} // namespace coart
