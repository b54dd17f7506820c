#pragma once
// Speech as a training step (issue 28; a pseudo-muscle in the paper's §5.1.1 sense): a session clip of the gesture
// "speech" holds the actor reading a sentence aloud. It trains, in each region it reaches, an entry named "speech"
// whose level drives the jaw's muscles (lips apart, jaw drop), so talking is learnt as talking, never as a smile
// (core/train/SpeechSamples.h).
#include "core/model/FaceTemplate.h"

#include <vector>

namespace coart {

inline constexpr const char* kSpeechGesture = "speech";

/// The muscles speech drives: those of the template's "mouth-open" gesture (the jaw's). Empty when it has none.
std::vector<int> speechMuscles(const FaceTemplate& t);

} // namespace coart
