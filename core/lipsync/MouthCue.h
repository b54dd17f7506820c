#pragma once
// MouthCue — one mouth shape held from `start` to `end` (s, on the video's clock): Rhubarb Lip Sync's cue. A cue
// track covers the whole clip without gaps, in order.
#include "core/lipsync/MouthShape.h"

#include <vector>

namespace coart {

struct MouthCue {
    double start = 0;
    double end = 0;
    MouthShape shape = MouthShape::X;
};

using MouthCueTrack = std::vector<MouthCue>;

/// The shape a frame shown at `time` for `frameDuration` seconds should draw: the cue at `time`, except that a
/// closure (Ⓐ) anywhere in the frame's span wins — a closure shorter than a frame must still be seen. Ⓧ before the
/// first cue and after the last.
MouthShape shapeForFrame(const MouthCueTrack& cues, double time, double frameDuration);

} // namespace coart
