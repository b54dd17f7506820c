#include "core/pipeline/ClipFrames.h"

#include "core/Error.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/io/FrameSource.h"

#include <algorithm>

namespace coart {

std::vector<CanonicalFrame> analyseClipFrames(FrameSource& source, const ActorModel& model, long long clip,
                                              const StepProgress& progress)
{
    StreamOptions options;
    options.smooth = false;
    StreamAnalyzer stream(model, options);
    const double fps = source.fps() > 0 ? source.fps() : 30.0;
    const long long total = std::max(0, source.frameCount());
    std::vector<CanonicalFrame> out;
    cv::Mat frame;
    int index = 0;
    for (; source.read(frame); ++index) {
        AlignedFace aligned;
        const CurveFrame analysed = stream.push(frame, index / fps, &aligned);
        if (!aligned.lost && analysed.analysis.found)
            out.push_back({aligned.canonical.clone(), analysed.analysis.levels, clip, index});
        reportStep(progress, index + 1, total, source.description());
    }
    if (index == 0)
        throw Error(source.description() + ": no frames");
    if (out.empty())
        throw Error(source.description() + ": the face of actor \"" + model.actor + "\" was not found in any of its " +
                    std::to_string(index) + " frames");
    return out;
}

} // namespace coart
