#pragma once
// PocketSphinxRecognizer — US-English phonemes by CMU PocketSphinx (the recogniser Rhubarb Lip Sync uses), decoding
// each voiced span as one utterance in its all-phone mode: the acoustic model `en-us` with the phone language
// model `en-us-phone.lm.bin` (Debian's pocketsphinx-en-us), no word dictionary, so any speech — names, made-up
// words — comes out as ARPAbet phonemes with 10 ms timing. Loading the model takes about half a second. A narrow
// beam decodes fast; an utterance whose best path it lost is decoded again with a wide one (the .cpp says why).
#include "core/lipsync/PhoneRecognizer.h"

#include <filesystem>
#include <memory>

namespace coart {

inline const std::filesystem::path kPocketSphinxModelDir = "/usr/share/pocketsphinx/model/en-us";

class PocketSphinxRecognizer : public PhoneRecognizer {
public:
    /// Loads the model from `modelDir` (holding `en-us/` and `en-us-phone.lm.bin`). Throws coart::Error naming the
    /// folder and the Debian package when it is missing, or when PocketSphinx refuses it.
    explicit PocketSphinxRecognizer(const std::filesystem::path& modelDir = kPocketSphinxModelDir);
    ~PocketSphinxRecognizer() override;
    PocketSphinxRecognizer(const PocketSphinxRecognizer&) = delete;
    PocketSphinxRecognizer& operator=(const PocketSphinxRecognizer&) = delete;

    /// `input.clip` must be 16 kHz, the acoustic model's rate; throws coart::Error otherwise.
    PhoneTrack recognize(const SpeechInput& input) override;
    std::string name() const override { return "pocketsphinx"; }

private:
    struct Decoder; // PocketSphinx's C objects, kept out of this header
    std::filesystem::path modelDir_;
    std::unique_ptr<Decoder> fast_;
    std::unique_ptr<Decoder> careful_; ///< loaded the first time the fast one loses its way
};

} // namespace coart
