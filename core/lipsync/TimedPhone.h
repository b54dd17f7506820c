#pragma once
// TimedPhone — one phoneme heard between two times, named in ARPAbet as CMU's dictionary and PocketSphinx's
// US-English model spell them ("M", "AA", "SH", ...); "SIL" is silence. Every recogniser (PhoneRecognizer.h)
// produces these, and MouthCueBuilder turns them into mouth cues.
#include <string>
#include <vector>

namespace coart {

struct TimedPhone {
    double start = 0; ///< s on the audio clip's clock (AudioClip::start included)
    double end = 0;
    std::string phone;
};

using PhoneTrack = std::vector<TimedPhone>;

} // namespace coart
