#pragma once
// Rendering a character from muscle curves: per frame, levels → region mixes (StateMapping) → optional cross-fade
// over time (StateCrossFade) → composited frame (Compositor) at the output size. The character may come from a
// folder, a project or video extraction; this part does not care.
#include "core/render/Character.h"
#include "core/render/CurvesCsv.h"
#include "core/render/StateMapping.h"

#include <functional>

namespace coart {

struct RenderOptions {
    BlendMode blend = BlendMode::Hard;
    int crossFadeFrames = 0; ///< 0 = switch at once
    cv::Size size;           ///< empty = the character's canvas (rounded down to even for video)
};

/// Calls `sink(frameIndex, bgra)` once per row of `curves`, in order. Throws coart::Error from the parts.
void renderCurves(const Character& character, const MuscleCurves& curves, const RenderOptions& options,
                  const std::function<void(int, const cv::Mat&)>& sink);

} // namespace coart
