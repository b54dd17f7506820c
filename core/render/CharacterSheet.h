#pragma once
// The character sheet: every state of every region in a labelled grid — one row per (region, muscle), state 0
// (neutral) first, each cell the composited face cropped around the region — with the neutral face on top.
// What an artist checks a character with (`coart character sheet`).
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

namespace coart {

/// CV_8UC3 on white. Muscle names come from the template (indices when it lacks them).
cv::Mat renderCharacterSheet(const Character& character, const FaceTemplate& faceTemplate);

} // namespace coart
