#pragma once
// ClipFrames — a clip analysed frame by frame into the material of video-extracted samples (VideoSamples.h):
// each frame's canonical face image and the muscle levels the actor's model reads in it. What the studio's
// "extract from video" scrubs through and what `coart character extract` suggests states from.
#include "core/StepProgress.h"
#include "core/model/ActorModel.h"
#include "core/render/VideoSamples.h"

#include <vector>

namespace coart {

class FrameSource;

/// Runs the model's aligner and classifier (StreamAnalyzer, without temporal smoothing: a smoothed level lags the
/// image it would be paired with) over every frame of `source`. Frames where the face is not found are left out.
/// `clip` is recorded in every frame (the project's clip id). `progress` sees frames read out of the source's
/// count. Throws coart::Error when the source has no frames or the face is never found (naming the source);
/// StepCancelled when `progress` asks to stop.
std::vector<CanonicalFrame> analyseClipFrames(FrameSource& source, const ActorModel& model, long long clip,
                                              const StepProgress& progress = {});

} // namespace coart
