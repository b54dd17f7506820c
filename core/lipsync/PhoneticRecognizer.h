#pragma once
// PhoneticRecognizer — the language-independent recogniser: no phoneme model, only what the mouth does to the
// sound. Per 10 ms frame of voice: a deep dip in loudness or a nasal murmur (energy below 900 Hz only) is a closed
// mouth; hiss (high band above the low one, many zero crossings) is teeth together; otherwise a vowel whose
// openness follows its loudness relative to the speaker's loud speech, and whose roundness a weak 900–2500 Hz band
// shows (rounded lips lower F2). The labels are ARPAbet stand-ins for those gestures (M, S, AA, EH, IH, AO, UW), so
// the same PhoneShapes and MouthCueBuilder rules time them. Fast: one 512-point FFT per frame.
#include "core/lipsync/PhoneRecognizer.h"

namespace coart {

class PhoneticRecognizer : public PhoneRecognizer {
public:
    PhoneTrack recognize(const SpeechInput& input) override;
    std::string name() const override { return "phonetic"; }
};

} // namespace coart
