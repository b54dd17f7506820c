#pragma once
// SpeechFrames — short-time features of a clip, one frame per 10 ms over a 32 ms Hann window (the analysis rate of
// speech recognisers, PocketSphinx's included): loudness, zero crossings, and the energy in three bands that
// separate the mouth's gestures without knowing the language — low (F1 of open vowels, nasal murmur), mid (F2 of
// spread vowels) and high (fricatives: S, SH, F).
#include "core/audio/AudioClip.h"

#include <vector>

namespace coart {

struct SpeechFrame {
    double time = 0;       ///< s on the clip's clock of the window's centre
    double energyDb = 0;   ///< mean square in dB full scale (−120 for digital silence)
    double zeroCrossings = 0; ///< sign changes per sample, 0..1
    double lowDb = 0;      ///< 100–900 Hz, dB
    double midDb = 0;      ///< 900–2500 Hz, dB
    double highDb = 0;     ///< 2500–8000 Hz, dB
    double centroidHz = 0; ///< spectral centroid above 100 Hz
};

inline constexpr double kSpeechFrameStep = 0.010; ///< s between frames

/// The features of every 10 ms frame of `clip` (16 kHz expected, any rate works). Empty for an empty clip.
std::vector<SpeechFrame> speechFrames(const AudioClip& clip);

} // namespace coart
