#pragma once
// VoiceMouth — the voice joins the face's curves (`coart analyze --lipsync`, `coart render --lipsync`): each frame
// gets the mouth cue it shows (shapeForFrame: a closure shorter than a frame is still seen), and, so that every
// character can talk — those without mouth drawings too — the cue's openness (shapeOpenness) raises the template's
// lips-apart and jaw-drop muscles: each becomes the larger of the face's level and the voice's. The jaw only drops
// for the open shapes (openness above 0.3). The face keeps everything else, and the mouth when silent (Ⓧ, 0).
#include "core/analyze/Curves.h"
#include "core/lipsync/MouthCue.h"
#include "core/model/FaceTemplate.h"

#include <vector>

namespace coart {

/// The jaw-drop level of a mouth shape's openness.
double jawDropOfOpenness(double openness);

/// Raises the lips-apart-* and jaw-drop levels of template `t` (the muscles it has of those names) in `levels` (one
/// per muscle) to the openness of `shape`.
void openMouthWithVoice(const FaceTemplate& t, MouthShape shape, std::vector<double>& levels);

/// Sets `frame.mouthCue` from `cues` (the frame lasts 1/fps) and opens the mouth with it (openMouthWithVoice).
void applyMouthCue(const FaceTemplate& t, const MouthCueTrack& cues, double fps, CurveFrame& frame);
/// applyMouthCue for every frame.
void applyMouthCues(const FaceTemplate& t, const MouthCueTrack& cues, double fps, std::vector<CurveFrame>& frames);

} // namespace coart
