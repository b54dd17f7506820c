#pragma once
// MouthCueBuilder — timed phonemes to the mouth cues an animator would draw, with the co-articulation rules of
// hand lip sync (Preston Blair; Rhubarb Lip Sync's timing rules):
// - each phoneme shows its drawing (PhoneShapes); a diphthong shows its first drawing, then its second;
// - a pause shorter than `bridge` inside speech does not rest the mouth: it holds the shape before it, or closes
//   early when a closure (Ⓐ: M, B, P) follows — the lips shut before the burst is heard;
// - every change comes `lead` seconds before its sound, closures `closureLead` more (the lips lead the voice by
//   about 0.1 s: animators draw a shape a frame or two early);
// - no drawing is shown for less than one frame at `fps` (it would flicker or vanish) — except a closure, which
//   is held for its whole phoneme however short, since a missed M/B/P reads as a mumble;
// - drawings the character lacks fall back (MouthShapeSet); times are rounded to centiseconds, as Rhubarb's are.
#include "core/lipsync/MouthCue.h"
#include "core/lipsync/TimedPhone.h"

namespace coart {

struct MouthCueOptions {
    double fps = 24;           ///< the output's frame rate: the shortest non-closure shape is 1/fps
    double lead = 0.04;        ///< s every shape change comes before its sound
    double closureLead = 0.04; ///< s a closure comes before that
    double bridge = 0.15;      ///< s: shorter pauses inside speech do not rest the mouth
    MouthShapeSet shapes;      ///< the drawings the character has
};

class MouthCueBuilder {
public:
    explicit MouthCueBuilder(MouthCueOptions options = {}) : options_(options) {}

    /// The cues from `start` to `end` (the clip's span on the video's clock) for `phones` (sorted, within it):
    /// contiguous, in order, starting with and ending in Ⓧ (or its fallback) where the clip is silent there.
    MouthCueTrack build(const PhoneTrack& phones, double start, double end) const;

private:
    MouthCueOptions options_;
};

} // namespace coart
