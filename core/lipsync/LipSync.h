#pragma once
// LipSync — the voice to mouth cues in one call, what `coart lipsync`, `coart analyze --lipsync` and the studio
// share: 10 ms features → voice activity → phonemes (a PhoneRecognizer) → the transcript's correction when given
// (DialogAligner) → cues (MouthCueBuilder). The cues cover the video's clock from 0 to the end of the sound: a
// clip whose audio starts late is silent (Ⓧ) until its audio starts.
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCueBuilder.h"
#include "core/lipsync/PhoneRecognizer.h"

#include <string>
#include <vector>

namespace coart {

struct LipSyncOptions {
    std::string recognizer = "pocketsphinx"; ///< makePhoneRecognizer's names
    std::string dialog;                      ///< the words spoken, if known (English, CMU dictionary)
    MouthCueOptions cues;
    VoiceActivityOptions voice;
};

struct LipSyncResult {
    MouthCueTrack cues;
    PhoneTrack phones;               ///< after the transcript's correction
    std::vector<VoiceSegment> voice; ///< where the voice drives the mouth
    std::vector<std::string> unknownWords; ///< words of the dialogue the dictionary lacks
    double duration = 0;             ///< s: the end of the sound on the video's clock
};

/// Throws coart::Error for an unknown recogniser or a missing model.
LipSyncResult lipSync(const AudioClip& clip, const LipSyncOptions& options = {});
/// The same with a recogniser already loaded (PocketSphinx's model takes half a second: load it once for many clips).
LipSyncResult lipSync(const AudioClip& clip, PhoneRecognizer& recognizer, const LipSyncOptions& options);

} // namespace coart
