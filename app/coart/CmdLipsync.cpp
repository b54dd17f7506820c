// coart lipsync — the mouth cues of a voice: the audio of INPUT (any file FFmpeg decodes, a video's own track
// included) or of live sound (--live: a microphone, a test tone, a file played in real time) to Preston Blair mouth
// shapes in Rhubarb Lip Sync's JSON or TSV (docs/lipsync.md).
#include "app/coart/Commands.h"
#include "core/Error.h"
#include "core/audio/AudioDecoder.h"
#include "core/io/TextFile.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCueFile.h"
#include "core/pipeline/LiveVoice.h"

#include <chrono>
#include <iomanip>
#include <algorithm>
#include <iostream>
#include <vector>

namespace coart::cli {

namespace {

// --live: the sound as it comes, through the live preview's listener (core/pipeline/LiveVoice: the cues made again
// every few tens of ms from the newest seconds of sound, what each update waited for measured). The sound is kept
// and its cues are made once more from all of it at the end, for the file.
AudioClip recordLive(const std::string& spec, double seconds, const LipSyncOptions& options, LiveVoiceStats& stats)
{
    LiveVoiceOptions o;
    o.lipSync = options;
    LiveVoice voice(spec, o);
    voice.keepAudio(true);
    AudioClip clip;
    clip.source = spec;
    const auto append = [&] {
        const AudioClip more = voice.takeAudio();
        clip.sampleRate = more.sampleRate;
        clip.samples.insert(clip.samples.end(), more.samples.begin(), more.samples.end());
    };
    while (clip.duration() < seconds && !voice.waitForEnd(std::chrono::milliseconds(20)))
        append();
    voice.stop();
    append();
    clip.samples.resize(std::min(clip.samples.size(), static_cast<std::size_t>(seconds * clip.sampleRate)));
    stats = voice.stats();
    if (!stats.error.empty())
        throw Error(stats.error);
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
        LiveVoiceStats liveStats;
        const AudioClip clip = live.empty() ? decodeAudio(input) : recordLive(live, liveSeconds, options, liveStats);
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
        if (liveStats.updates > 0)
            std::cout << "live: " << liveStats.updates << " updates, cue latency median " << std::setprecision(0)
                      << liveStats.latencyMedian << " ms, p95 " << liveStats.latency95
                      << " ms (newest chunk + its wait + analysis), " << std::setprecision(2)
                      << 1000 * liveStats.cpuPerSecond << " ms CPU per second of sound\n";
        if (!r.unknownWords.empty()) {
            std::cout << "dialogue words not in the dictionary (left to the recogniser):";
            for (const std::string& w : r.unknownWords)
                std::cout << " " << w;
            std::cout << "\n";
        }
    });
}

} // namespace coart::cli
