#pragma once
// VoiceActivityDetector — when someone speaks: the spans of a clip whose loudness stands above both an absolute
// floor (so a silent or near-silent file has no voice at all) and the clip's own noise, relative to its loud
// speech (so a quiet recording and a loud one segment alike). Pauses shorter than `bridge` — the closure of a
// stop, a breath between words — stay inside the span; spans shorter than `minSpeech` are clicks and are dropped.
// The voice drives the mouth only inside these spans; outside them the mouth rests (Ⓧ).
#include "core/lipsync/SpeechFrames.h"

#include <vector>

namespace coart {

struct VoiceSegment {
    double start = 0; ///< s on the clip's clock
    double end = 0;
};

struct VoiceActivityOptions {
    double floorDb = -50;     ///< never voice below this (dB full scale; −50 ≈ a whisper at a metre)
    double noiseMarginDb = 12; ///< above the clip's noise (its 10th percentile of loudness)
    double belowPeakDb = 35;   ///< within this of its loud speech (95th percentile of the frames above the floor)
    double bridge = 0.20;      ///< s of quiet inside speech that does not end it
    double minSpeech = 0.06;   ///< s: shorter spans are dropped
};

class VoiceActivityDetector {
public:
    explicit VoiceActivityDetector(VoiceActivityOptions options = {}) : options_(options) {}

    /// The voiced spans of `frames` (speechFrames()), in order.
    std::vector<VoiceSegment> detect(const std::vector<SpeechFrame>& frames) const;
    /// The loudness above which a frame of `frames` counts as voice (dB full scale).
    double threshold(const std::vector<SpeechFrame>& frames) const;

private:
    VoiceActivityOptions options_;
};

} // namespace coart
