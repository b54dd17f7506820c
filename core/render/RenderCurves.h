#pragma once
// Rendering a character from muscle curves: per frame, levels → region mixes (StateMapping) → optional cross-fade
// over time (StateCrossFade) → composited frame (Compositor) at the output size. The character may come from a
// folder, a project or video extraction; this part does not care.
#include "core/render/Character.h"
#include "core/render/CurvesCsv.h"
#include "core/render/StateMapping.h"

#include "core/render/Compositor.h"
#include "core/render/StateCrossFade.h"

#include <functional>

namespace coart {

struct RenderOptions {
    BlendMode blend = BlendMode::Hard;
    int crossFadeFrames = 0; ///< 0 = switch at once (regions and mouth drawings; with the linear blend the drawings
                             ///< still blend over two frames: that blend promises no hard switch)
    cv::Size size;           ///< empty = the character's canvas (rounded down to even for video)
};

/// The same rendering one frame at a time, for a stream whose frames arrive live (the studio's preview): each
/// call is the next frame of renderCurves, so a live character and a rendered take of the same levels agree.
class CharacterRenderer {
public:
    /// Validates the character (Compositor); it must outlive the renderer.
    CharacterRenderer(const Character& character, const RenderOptions& options);
    /// The next frame (CV_8UC4) for one frame's muscle levels, and the voice's mouth cue when it drives the
    /// mouth (Compositor::compose).
    cv::Mat render(const std::vector<double>& levels, std::optional<MouthShape> voice = {});
    /// Blend mode and cross-fade changed between frames; the cross-fades restart.
    void setOptions(const RenderOptions& options);
    const RenderOptions& options() const { return options_; }

private:
    const Character& character_;
    Compositor compositor_;
    RenderOptions options_;
    StateCrossFade fade_;
    MouthCrossFade mouthFade_; ///< the change between mouth drawings, as fade_ for the regions
};

/// Calls `sink(frameIndex, bgra)` once per row of `curves`, in order; `curves.mouth` (when not empty, one per row)
/// is the voice's mouth. Throws coart::Error from the parts.
void renderCurves(const Character& character, const MuscleCurves& curves, const RenderOptions& options,
                  const std::function<void(int, const cv::Mat&)>& sink);

} // namespace coart
