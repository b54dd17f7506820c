#include "core/lipsync/MouthCueEdits.h"

#include "core/Error.h"

#include <algorithm>
#include <string>

namespace coart {

MouthCueTrack withCueShape(const MouthCueTrack& cues, std::size_t index, MouthShape shape)
{
    if (index >= cues.size())
        throw Error("no mouth cue " + std::to_string(index) + " (the track has " + std::to_string(cues.size()) + ")");
    MouthCueTrack edited = cues;
    edited[index].shape = shape;
    return edited;
}

MouthCueTrack withCueBoundary(const MouthCueTrack& cues, std::size_t index, double seconds, double minimum)
{
    if (index == 0 || index >= cues.size())
        throw Error("no boundary before mouth cue " + std::to_string(index) + " (the track has " +
                    std::to_string(cues.size()) + " cues)");
    MouthCueTrack edited = cues;
    MouthCue& before = edited[index - 1];
    MouthCue& after = edited[index];
    // Neither neighbour may vanish: a cue kept to at least `minimum` (or what it had, if less).
    const double low = before.start + std::min(minimum, before.end - before.start);
    const double high = after.end - std::min(minimum, after.end - after.start);
    const double t = std::clamp(seconds, low, std::max(low, high));
    before.end = t;
    after.start = t;
    return edited;
}

} // namespace coart
