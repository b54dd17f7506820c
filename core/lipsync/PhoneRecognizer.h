#pragma once
// PhoneRecognizer — speech to timed phonemes, the step between the voice and the mouth cues. Two kinds, chosen by
// name (`coart lipsync --recognizer`): "pocketsphinx" (PocketSphinxRecognizer, US-English phonemes) and
// "phonetic" (PhoneticRecognizer, any language: loudness and spectrum to the mouth's gestures). Both see only the
// voiced spans, so silence is Ⓧ whatever the recogniser.
#include "core/audio/AudioClip.h"
#include "core/lipsync/SpeechFrames.h"
#include "core/lipsync/TimedPhone.h"
#include "core/lipsync/VoiceActivityDetector.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace coart {

/// What a recogniser is given: the clip, its 10 ms features and where the voice is.
struct SpeechInput {
    const AudioClip& clip;
    const std::vector<SpeechFrame>& frames;
    const std::vector<VoiceSegment>& voice;
};

class PhoneRecognizer {
public:
    virtual ~PhoneRecognizer() = default;
    /// The phonemes heard inside `input.voice`, in order, on the clip's clock; what lies between is silence.
    virtual PhoneTrack recognize(const SpeechInput& input) = 0;
    virtual std::string name() const = 0;
};

/// "pocketsphinx" or "phonetic"; throws coart::Error naming the choices for any other name, or when
/// PocketSphinx's model is missing.
std::unique_ptr<PhoneRecognizer> makePhoneRecognizer(std::string_view name);

} // namespace coart
