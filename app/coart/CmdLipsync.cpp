// coart lipsync — the mouth cues of a voice: the audio of INPUT (any file FFmpeg decodes, a video's own track
// included) or of live sound (--live: a microphone, a test tone, a file played in real time) to Preston Blair mouth
// shapes in Rhubarb Lip Sync's JSON or TSV (docs/lipsync.md).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/audio/LiveAudioSource.h"
#include "core/io/TextFile.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCueFile.h"
#include "core/lipsync/PhoneticRecognizer.h"

#include <chrono>
#include <iomanip>
#include <algorithm>
#include <iostream>
#include <vector>

namespace coart::cli {

namespace {

// --live: the sound as it comes; the cues are made again every 0.1 s of new sound (the phonetic recogniser takes
// ~0.4 ms per second of audio, so the whole take so far is cheaper than any bookkeeping), and what each update
// waited for is reported: the newest chunk's length plus the analysis.
AudioClip recordLive(const std::string& spec, double seconds, LipSyncOptions& options, std::vector<double>& latencyMs)
{
    LiveAudioSource live(spec);
    AudioClip clip;
    clip.sampleRate = live.sampleRate();
    clip.source = spec;
    PhoneticRecognizer recognizer;
    double lastUpdate = 0;
    while (clip.duration() < seconds) {
        const size_t before = clip.samples.size();
        if (!live.read(clip.samples))
            break; // a file played to its end
        if (clip.duration() - lastUpdate < 0.1)
            continue;
        const auto begin = std::chrono::steady_clock::now();
        lipSync(clip, recognizer, options);
        const double analysis = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        latencyMs.push_back(1000 * (static_cast<double>(clip.samples.size() - before) / clip.sampleRate + analysis));
        lastUpdate = clip.duration();
    }
    return clip;
}

} // namespace

void addLipsyncCommand(CLI::App& app)
{
    auto* cmd = app.add_subcommand("lipsync", "Mouth cues (Preston Blair shapes A-H, X) from the voice in an audio or "
                                              "video file, as Rhubarb Lip Sync's JSON or TSV");
    static std::string input, out, recognizer = "pocketsphinx", dialog, shapes = "ABCDEFGHX";
    static std::string live;
    static double liveSeconds = 10;
    static LipSyncOptions options;
    cmd->add_option("INPUT", input, "Audio or video file (WAV, FLAC, OGG, MP3, MP4, MKV, WMV, ...)");
    cmd->add_option("--live", live, "Instead of INPUT, live sound: mic (the default capture device), test (a tone) or "
                                    "a file played in real time; the phonetic recogniser")
        ->excludes("INPUT");
    cmd->add_option("--seconds", liveSeconds, "With --live: how long to listen")
        ->check(CLI::Range(0.1, 36000.0))
        ->capture_default_str();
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
        if (input.empty() == live.empty())
            throw Error("give the INPUT file, or --live mic|test|FILE");
        options.recognizer = live.empty() ? recognizer : "phonetic";
        options.cues.shapes = MouthShapeSet(shapes);
        options.dialog = dialog.starts_with('@') ? readTextFile(dialog.substr(1), "dialogue") : dialog;
        if (out != "-")
            mouthCueFormat(out); // a wrong extension fails before the work
        const auto begin = std::chrono::steady_clock::now();
        std::vector<double> latencyMs;
        const AudioClip clip = live.empty() ? decodeAudio(input) : recordLive(live, liveSeconds, options, latencyMs);
        const LipSyncResult r = lipSync(clip, options);
        if (!live.empty())
            input = live;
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
        std::cout << ", " << voiced << " s voiced, " << r.phones.size() << " phones (" << options.recognizer << "), "
                  << r.cues.size() << " cues → " << out << " in " << seconds << " s ("
                  << std::setprecision(0) << (seconds > 0 ? clip.duration() / seconds : 0) << "x real time)\n";
        if (!latencyMs.empty()) {
            std::sort(latencyMs.begin(), latencyMs.end());
            std::cout << "live: " << latencyMs.size() << " updates, cue latency median " << std::setprecision(0)
                      << latencyMs[latencyMs.size() / 2] << " ms, worst " << latencyMs.back()
                      << " ms (newest chunk + analysis)\n";
        }
        if (!r.unknownWords.empty()) {
            std::cout << "dialogue words not in the dictionary (left to the recogniser):";
            for (const std::string& w : r.unknownWords)
                std::cout << " " << w;
            std::cout << "\n";
        }
    });
}

} // namespace coart::cli
