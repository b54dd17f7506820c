#pragma once
// VoicedCurves — the voice joins a character's muscle curves before rendering (`coart render --lipsync`, `coart take
// render --lipsync`; issue 25): each frame gets the mouth cue it shows, and the character decides what the cue
// does. A character that talks with its mouth drawings (core/render/MouthShapes.h) shows the cue's drawing while
// the voice speaks, and its face's levels stay as the face gave them (the voice raising jaw-drop would move the
// chin under a drawing that already opens the mouth); any other character opens its mouth regions with the
// voice (core/analyze/VoiceMouth.h: lips-apart and jaw-drop), so every character can talk.
#include "core/lipsync/MouthCue.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "core/render/CurvesCsv.h"

namespace coart {

/// Sets `curves.mouth` (one shape per row: shapeForFrame of `cues` over the row's time and the curves' frame rate)
/// and, when `character` does not talk with drawings, raises its mouth levels with openMouthWithVoice of
/// template `faceTemplate`.
void voiceTheCurves(const Character& character, const FaceTemplate& faceTemplate, const MouthCueTrack& cues,
                    MuscleCurves& curves);

/// One frame of voiceTheCurves, for a stream (the live preview): the levels `character` is drawn with while the
/// voice shows `shape` — the face's `levels` as they are for a character that talks with drawings, else raised by
/// openMouthWithVoice.
std::vector<double> voicedLevels(const Character& character, const FaceTemplate& faceTemplate, MouthShape shape,
                                 std::vector<double> levels);

} // namespace coart
