#pragma once
// A character extracted from an actor's own training video — the paper's "Video Rewrite" style reconstruction set
// (§6: "the region under each CR is used as a mask to extract reconstruction pixel data from each discrete CR
// state"). For each state k of each muscle (level k/n) the frame whose level of that muscle matches best, with the
// region's other muscles as relaxed as possible, gives the pixels under the region's mask.
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "core/render/VideoSamples.h"

#include <string>
#include <vector>

namespace coart {

struct VideoCharacterOptions {
    int statesPerMuscle = 3;    ///< the discretisation, the same for every muscle
    int featherPixels = 10;
    double maxLevelError = 0.2; ///< a state without a frame within this level is an error
};

/// Throws coart::Error for no frames, frames of different sizes or types, levels not covering the template, or a
/// state no frame comes close to (naming the region, muscle, state and the closest level found). The neutral image
/// is the frame with the lowest maximum level (mostNeutralFrame); masks come from the template at the frames'
/// size; each state's frame is suggestStates' choice (VideoSamples.h).
Character extractVideoCharacter(const std::string& name, const FaceTemplate& faceTemplate,
                                const std::vector<CanonicalFrame>& frames, const VideoCharacterOptions& options = {});

} // namespace coart
