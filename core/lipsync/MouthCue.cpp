#include "core/lipsync/MouthCue.h"

#include <algorithm>

namespace coart {

MouthShape shapeForFrame(const MouthCueTrack& cues, double time, double frameDuration)
{
    const double from = time - frameDuration / 2, to = time + frameDuration / 2;
    // The first cue that ends after the frame's span begins; cues are sorted and contiguous.
    auto it = std::upper_bound(cues.begin(), cues.end(), from, [](double t, const MouthCue& c) { return t < c.end; });
    MouthShape at = MouthShape::X;
    for (; it != cues.end() && it->start < to; ++it) {
        if (it->shape == MouthShape::A)
            return MouthShape::A;
        if (it->start <= time && time < it->end)
            at = it->shape;
    }
    return at;
}

} // namespace coart
