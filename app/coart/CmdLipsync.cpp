// coart lipsync — the mouth cues of a voice: the audio of INPUT (any file FFmpeg decodes, a video's own track
// included) to Preston Blair mouth shapes in Rhubarb Lip Sync's JSON or TSV (docs/lipsync.md).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/io/TextFile.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCueFile.h"

#include <chrono>
#include <iomanip>
#include <iostream>

namespace coart::cli {

void addLipsyncCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("lipsync", "Mouth cues (Preston Blair shapes A-H, X) from the voice in an audio or "
                                              "video file, as Rhubarb Lip Sync's JSON or TSV");
    static std::string input, out, recognizer = "pocketsphinx", dialog, shapes = "ABCDEFGHX";
    static LipSyncOptions options;
    cmd->add_option("INPUT", input, "Audio or video file (WAV, FLAC, OGG, MP3, MP4, MKV, WMV, ...)")->required();
    cmd->add_option("--out", out, "CUES.json or CUES.tsv (Rhubarb's formats); - prints the JSON")->required();
    cmd->add_option("--recognizer", recognizer,
                    "pocketsphinx (US-English phonemes) or phonetic (any language: loudness and spectrum)")
        ->check(CLI::IsMember({"pocketsphinx", "phonetic"}))
        ->capture_default_str();
    cmd->add_option("--dialog", dialog, "The words spoken (English), or @FILE to read them: improves the shapes");
    cmd->add_option("--shapes", shapes, "The mouth shapes the character has: A-F required, G H X optional "
                                        "(missing ones fall back: G to B, H to C, X to A)")
        ->capture_default_str();
    cmd->add_option("--fps", options.cues.fps, "Output frame rate: no shape but a closure is shorter than a frame")
        ->check(CLI::Range(1.0, 240.0))
        ->capture_default_str();
    cmd->add_option("--lead", options.cues.lead, "Seconds each shape comes before its sound (the lips lead)")
        ->check(CLI::Range(0.0, 0.5))
        ->capture_default_str();
    cmd->callback([] {
        options.recognizer = recognizer;
        options.cues.shapes = MouthShapeSet(shapes);
        options.dialog = dialog.starts_with('@') ? readTextFile(dialog.substr(1), "dialogue") : dialog;
        if (out != "-")
            mouthCueFormat(out); // a wrong extension fails before the work
        const auto begin = std::chrono::steady_clock::now();
        const AudioClip clip = decodeAudio(input);
        const LipSyncResult r = lipSync(clip, options);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const MouthCueMetadata metadata{input, r.duration};
        if (out == "-") {
            std::cout << mouthCuesJson(r.cues, metadata);
            return;
        }
        writeMouthCueFile(out, r.cues, metadata);
        double voiced = 0;
        for (const VoiceSegment& v : r.voice)
            voiced += v.end - v.start;
        std::cout << std::fixed << std::setprecision(2) << input << ": " << clip.duration() << " s of audio";
        if (clip.start > 0)
            std::cout << " starting at " << clip.start << " s";
        std::cout << ", " << voiced << " s voiced, " << r.phones.size() << " phones (" << recognizer << "), "
                  << r.cues.size() << " cues → " << out << " in " << seconds << " s ("
                  << std::setprecision(0) << (seconds > 0 ? clip.duration() / seconds : 0) << "x real time)\n";
        if (!r.unknownWords.empty()) {
            std::cout << "dialogue words not in the dictionary (left to the recogniser):";
            for (const std::string& w : r.unknownWords)
                std::cout << " " << w;
            std::cout << "\n";
        }
    });
}

} // namespace coart::cli
