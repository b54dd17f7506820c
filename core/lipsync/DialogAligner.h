#pragma once
// DialogAligner — the transcript, when the user gives one (`coart lipsync --dialog`), corrects what the recogniser
// heard. The text's words become the phonemes CMU's pronouncing dictionary gives them (the one PocketSphinx ships),
// and that sequence is aligned to the recognised one by edit distance — a substitution of a phoneme of the same
// mouth shape costs less than one of another — so each recognised phone takes the label the text says it is, keeping
// the recogniser's timing. A closure (M, B, P) of the text that the recogniser missed is put back, short, in the
// quietest moment between the phones heard around it: the mouth must shut on "b" even when the audio blurs it.
#include "core/lipsync/SpeechFrames.h"
#include "core/lipsync/TimedPhone.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace coart {

class DialogAligner {
public:
    /// Loads the dictionary (`word PH PH ...` lines; "word(2)" variants are skipped). Throws coart::Error naming
    /// the file when it cannot be read or holds no words.
    explicit DialogAligner(const std::filesystem::path& dictionary);

    /// The phonemes of `text` (stress digits dropped); words the dictionary lacks are left out.
    std::vector<std::string> phonemesOf(std::string_view text) const;
    /// Words of `text` the dictionary lacks (for a warning).
    std::vector<std::string> unknownWords(std::string_view text) const;
    /// `recognised` relabelled by the text (see above); `frames` (speechFrames() of the clip) place missed closures.
    PhoneTrack align(const PhoneTrack& recognised, std::string_view text, const std::vector<SpeechFrame>& frames) const;

private:
    std::unordered_map<std::string, std::vector<std::string>> words_;
};

} // namespace coart
