#pragma once
// The options that say how a character video is rendered — `--out F.mp4|DIR`, `--size`, `--blend`,
// `--cross-fade`, `--audio` — shared by `coart render` and `coart take render`, which then call the same
// renderCharacterVideo.
#include "core/Error.h"
#include "core/io/SizeText.h"
#include "core/pipeline/CharacterVideo.h"

#include <CLI/CLI.hpp>

#include <string>

namespace coart::cli {

struct RenderOutput {
    std::string out, size, blend = "hard", audio;
    int crossFade = 0;

    void addOptions(CLI::App* cmd)
    {
        cmd->add_option("--out", out, "out.mp4 (H.264) or a folder for PNG frames")->required();
        cmd->add_option("--size", size, "Output WIDTHxHEIGHT (default: the character's canvas); aspect kept");
        cmd->add_option("--blend", blend, "hard (nearest state) or linear (two nearest states)")->capture_default_str();
        cmd->add_option("--cross-fade", crossFade, "Cross-fade state changes over this many frames (0: none)")
            ->check(CLI::NonNegativeNumber);
        cmd->add_option("--audio", audio, "Sound for the MP4 (WAV, MP3, a video's own track, ...), muxed as AAC on the "
                                          "frames' clock");
    }

    CharacterVideoOptions options() const
    {
        CharacterVideoOptions v;
        v.render.blend = parseBlendMode(blend);
        v.render.crossFadeFrames = crossFade;
        if (!size.empty())
            v.render.size = parseSizeText(size, "--size", 2);
        v.audio = audio;
        return v;
    }
};

} // namespace coart::cli
