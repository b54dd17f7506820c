#pragma once
// The options that let the voice drive the mouth — `--lipsync`, `--recognizer` — shared by `coart analyze` (the cues
// join the curves) and `coart render` (the voice opens the character's mouth), which then make the cues the same
// way `coart lipsync` does (docs/lipsync.md).
#include "core/audio/AudioDecoder.h"
#include "core/lipsync/LipSync.h"

#include <CLI/CLI.hpp>

#include <string>

namespace coart::cli {

struct VoiceOptions {
    bool enabled = false;
    std::string recognizer = "phonetic"; // fast and for any language; pocketsphinx on request

    void addOptions(CLI::App* cmd, const std::string& lipsyncHelp)
    {
        cmd->add_flag("--lipsync", enabled, lipsyncHelp);
        cmd->add_option("--recognizer", recognizer, "With --lipsync: phonetic (any language) or pocketsphinx (English)")
            ->check(CLI::IsMember({"pocketsphinx", "phonetic"}))
            ->capture_default_str();
    }

    /// How the cues are made for frames at `fps`.
    LipSyncOptions lipSyncOptions(double fps) const
    {
        LipSyncOptions o;
        o.recognizer = recognizer;
        o.cues.fps = fps;
        return o;
    }

    /// The mouth cues of `audioFile`'s voice for frames at `fps`.
    MouthCueTrack cues(const std::string& audioFile, double fps) const
    {
        return lipSync(decodeAudio(audioFile), lipSyncOptions(fps)).cues;
    }
};

} // namespace coart::cli
