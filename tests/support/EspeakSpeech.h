#pragma once
// EspeakSpeech — synthetic speech with known timing, the truth the voice tests and the lip-sync measurement
// (tests/lipsync_eval.cpp, docs/lipsync.md) compare against: espeak-ng (libespeak-ng, US English) speaks a text into
// a 16-bit mono WAV, and its phoneme events say when each phoneme starts. The phonemes are turned from eSpeak's
// names into ARPAbet, so the same PhoneShapes rules give the true mouth shapes.
#include "core/lipsync/TimedPhone.h"

#include <filesystem>
#include <string>

namespace coart::test {

struct Speech {
    PhoneTrack phones; ///< ARPAbet; "SIL" for eSpeak's pauses
    double duration = 0;
    int sampleRate = 0;
};

/// Speaks `text` at `wordsPerMinute` into `wav`, after `leadingSilence` seconds of silence. Throws coart::Error when
/// espeak-ng cannot start (no voice data) or the file cannot be written.
Speech speakToWav(const std::string& text, const std::filesystem::path& wav, int wordsPerMinute = 160,
                  double leadingSilence = 0.0);

/// The ARPAbet phoneme for an eSpeak English phoneme name ("SIL" for pauses, "" when unknown).
std::string arpabetOfEspeak(const std::string& name);

} // namespace coart::test
