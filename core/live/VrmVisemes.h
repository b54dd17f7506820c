#pragma once
// VrmVisemes — the voice's mouth cue as VRM's lip-sync blendshapes (issue 25): the five vowel expressions of VRM 1.0
// (`aa ih ou ee oh`; VRM 0.x calls them A I U E O) and ARKit's `jawOpen`, for the OSC/VMC output while the voice
// drives the mouth (core/live/OscSender, docs/live-output.md has the table). Each Preston Blair shape picks the
// vowel whose mouth it draws; the jaw opens as the voice opens a character's jaw (core/analyze/VoiceMouth:
// jawDropOfOpenness of the shape's openness), so a 3D rig and a 2D character open their mouths alike.
#include "core/lipsync/MouthShape.h"

#include <array>

namespace coart {

/// The blendshape names, in the order VrmVisemeWeights::vowels holds them.
inline constexpr std::array<const char*, 5> kVrmVowels{"aa", "ih", "ou", "ee", "oh"};
inline constexpr const char* kJawOpen = "jawOpen";

struct VrmVisemeWeights {
    std::array<double, 5> vowels{}; ///< aa ih ou ee oh, each in [0,1]
    double jawOpen = 0;             ///< in [0,1]
};

/// The weights of `shape`: Ⓐ (closed) and Ⓧ (rest) send zeros.
VrmVisemeWeights vrmVisemes(MouthShape shape);

} // namespace coart
